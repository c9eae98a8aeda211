// The integration evaluation's scoring (core/fusion_eval): tracking, lane-assignment confusion and
// lane error from hand-made results and truth, and its errors on unusable drives.
#include "surround/fusion_eval/evaluation.hpp"

#include <gtest/gtest.h>

namespace surround::fusion_eval {
namespace {

drive::VehicleTruth truth_vehicle(int id, int lane, double left, double top, double w, double h, double visible = 1.0) {
  drive::VehicleTruth v;
  v.id = id;
  v.lane_index = lane;
  v.image_box = drive::ImageBoxTruth{left, top, w, h, visible};
  return v;
}

ImageVehicle vehicle(int id, int lane, double left, double top, double w, double h) {
  ImageVehicle v;
  v.track_id = id;
  v.lane_index = lane;
  v.left_px = left;
  v.top_px = top;
  v.width_px = w;
  v.height_px = h;
  return v;
}

LaneBoundary boundary(BoundaryPosition p, double offset) {
  LaneBoundary b;
  b.position = p;
  b.lateral_offset = offset;
  b.marking = MarkingType::kDashed;
  return b;
}

TEST(FusionEval, AVehicleOnItsTruthInTheRightLaneIsTrackedAndCorrect) {
  FrameScorer scorer{EvalOptions{}};
  for (int f = 1; f <= 5; ++f) {
    drive::GroundTruthFrame truth;
    truth.vehicles = {truth_vehicle(7, -1, 100, 200, 60, 50), truth_vehicle(8, 0, 300, 210, 80, 60)};
    PerceptionResult result;
    result.vehicles = {vehicle(1, -1, 102, 201, 60, 50), vehicle(2, 0, 300, 210, 80, 60)};
    scorer.add(f, result, truth);
  }
  const Report r = scorer.finish();
  EXPECT_EQ(r.frames_scored, 5);
  EXPECT_EQ(r.lanes.matched, 10);
  EXPECT_EQ(r.lanes.correct, 10);
  EXPECT_DOUBLE_EQ(r.lanes.accuracy(), 1.0);
  EXPECT_EQ(r.lanes.counts[-1 - kMinLane][-1 - kMinLane], 5);
  EXPECT_EQ(r.lanes.counts[0 - kMinLane][0 - kMinLane], 5);
  EXPECT_DOUBLE_EQ(r.tracking.clear.mota, 1.0);
  EXPECT_DOUBLE_EQ(r.tracking.clear.identity.idf1, 1.0);
  EXPECT_EQ(r.tracking.clear.false_positives, 0);
}

TEST(FusionEval, WrongAndUnknownLanesLandOffTheDiagonal) {
  FrameScorer scorer{EvalOptions{}};
  drive::GroundTruthFrame truth;
  truth.vehicles = {truth_vehicle(7, 1, 100, 200, 60, 50), truth_vehicle(8, 2, 400, 200, 60, 50)};
  PerceptionResult result;
  result.vehicles = {vehicle(1, 0, 100, 200, 60, 50), vehicle(2, kLaneUnknown, 400, 200, 60, 50)};
  scorer.add(1, result, truth);
  const Report r = scorer.finish();
  EXPECT_EQ(r.lanes.matched, 2);
  EXPECT_EQ(r.lanes.correct, 0);
  EXPECT_EQ(r.lanes.unknown, 1);
  EXPECT_EQ(r.lanes.counts[1 - kMinLane][0 - kMinLane], 1);
  EXPECT_EQ(r.lanes.counts[2 - kMinLane][kLaneCount], 1);
  EXPECT_DOUBLE_EQ(r.lanes.accuracy_when_known(), 0.0);
}

TEST(FusionEval, SmallOrHiddenTruthIsDontCareAndAVehicleOffEveryTruthIsAFalsePositive) {
  FrameScorer scorer{EvalOptions{}};
  drive::GroundTruthFrame truth;
  truth.vehicles = {truth_vehicle(7, 0, 100, 200, 20, 15),          // under 20 px tall
                    truth_vehicle(8, 1, 300, 200, 60, 50, 0.2)};    // mostly hidden
  PerceptionResult result;
  result.vehicles = {vehicle(1, 0, 100, 200, 20, 15), vehicle(2, 1, 300, 200, 60, 50), vehicle(3, 0, 500, 100, 50, 50)};
  scorer.add(1, result, truth);
  const Report r = scorer.finish();
  EXPECT_EQ(r.lanes.matched, 0);
  EXPECT_EQ(r.tracking.clear.ground_truth_count, 0);
  EXPECT_EQ(r.tracking.clear.false_positives, 1);
  EXPECT_EQ(r.tracking.ignored_tracks, 2);
}

TEST(FusionEval, LaneErrorIsTheLateralOffsetAtEachDistance) {
  FrameScorer scorer{EvalOptions{}};
  drive::GroundTruthFrame truth;
  truth.boundaries = {boundary(BoundaryPosition::kEgoLeft, -1.85), boundary(BoundaryPosition::kEgoRight, 1.85)};
  PerceptionResult result;
  result.lanes = {LaneEstimate{boundary(BoundaryPosition::kEgoLeft, -1.55), {}}};
  scorer.add(1, result, truth);
  scorer.add(2, result, truth);
  const Report r = scorer.finish();
  const BoundaryErrors& left = r.boundaries.at(BoundaryPosition::kEgoLeft);
  EXPECT_EQ(left.frames_with_truth, 2);
  EXPECT_EQ(left.frames_reported, 2);
  for (const ErrorStats& e : left.at) {
    EXPECT_EQ(e.samples, 2);
    EXPECT_NEAR(e.mean_abs(), 0.3, 1e-12);
  }
  const BoundaryErrors& right = r.boundaries.at(BoundaryPosition::kEgoRight);
  EXPECT_EQ(right.frames_reported, 0);
  EXPECT_EQ(right.at[0].samples, 0);
}

TEST(FusionEval, CommonFrameErrorsUseOnlyTheFramesBothRunsReport) {
  drive::GroundTruthFrame truth;
  truth.boundaries = {boundary(BoundaryPosition::kEgoRight, 1.85)};
  PerceptionResult near, far, none;
  near.lanes = {LaneEstimate{boundary(BoundaryPosition::kEgoRight, 1.95), {}}};  // 0.1 m off
  far.lanes = {LaneEstimate{boundary(BoundaryPosition::kEgoRight, 2.25), {}}};   // 0.4 m off
  FrameScorer a{EvalOptions{}}, b{EvalOptions{}};
  // Frame 1: both report; frame 2: only b (a large error there must not count); frame 3: only a.
  a.add(1, near, truth);
  b.add(1, far, truth);
  a.add(2, none, truth);
  b.add(2, far, truth);
  a.add(3, far, truth);
  b.add(3, none, truth);
  const Report ra = a.finish(), rb = b.finish();
  ASSERT_EQ(ra.lane_frames.size(), 3u);
  EXPECT_EQ(ra.lane_frames[1].error.count(BoundaryPosition::kEgoRight), 0u);
  const auto common = common_frame_errors(ra, rb);
  ASSERT_EQ(common.count(BoundaryPosition::kEgoRight), 1u);
  for (const CommonFrameErrors& c : common.at(BoundaryPosition::kEgoRight)) {
    EXPECT_EQ(c.frames, 1);
    EXPECT_NEAR(c.a.mean_abs(), 0.1, 1e-9);
    EXPECT_NEAR(c.b.mean_abs(), 0.4, 1e-9);
  }
  const std::string json = comparison_to_json(ra, "with_mask", rb, "without_mask");
  EXPECT_NE(json.find("\"common_frames\""), std::string::npos);
  EXPECT_NE(json.find("\"mae_with_mask\""), std::string::npos);
}

TEST(FusionEval, LaneMaskCoverageCountsTruthPixelsUnderTheMaskBelowTheRegionTop) {
  FrameScorer scorer{EvalOptions{}};
  scorer.set_mask_region_top(100.0);
  drive::GroundTruthFrame truth;
  truth.vehicles = {truth_vehicle(1, 0, 100, 100, 40, 20),             // 800 px below row 100
                    truth_vehicle(2, 1, 300, 100, 40, 20, 0.0)};        // wholly hidden: not counted
  PerceptionResult result;
  pipeline::LaneMaskReport mask;
  mask.object_boxes = {cv::Rect2d(120, 90, 40, 30)};  // below row 100: 20 x 20 px on the truth box, 20 x 20 px off it
  mask.camera_boxes = {cv::Rect2d(100, 100, 10, 20)};  // 10 x 20 px on it
  mask.candidates = 50;
  mask.candidates_on_vehicles = 5;
  scorer.add(1, result, truth, &mask);
  const LaneMaskStats m = scorer.finish().lane_mask;
  EXPECT_EQ(m.frames, 1);
  EXPECT_EQ(m.object_boxes, 1);
  EXPECT_EQ(m.camera_boxes, 1);
  EXPECT_EQ(m.candidates, 50);
  EXPECT_EQ(m.candidates_on_vehicles, 5);
  EXPECT_EQ(m.truth_pixels, 800);
  EXPECT_EQ(m.truth_pixels_masked, 400 + 200);
  EXPECT_EQ(m.mask_pixels, 800 + 200);
  EXPECT_EQ(m.mask_pixels_off_truth, 400);
}

TEST(FusionEval, DrivesWithoutCameraTruthOrImageBoxesAreRefusedWithTheReason) {
  drive::Drive d;
  d.directory = "/tmp/nowhere";
  auto no_camera = evaluate_drive(d, EvalOptions{});
  ASSERT_FALSE(no_camera.ok());
  EXPECT_NE(no_camera.status().message().find("no camera frames"), std::string::npos);
  d.camera_frames.push_back(drive::CameraFrame{});
  auto no_truth = evaluate_drive(d, EvalOptions{});
  ASSERT_FALSE(no_truth.ok());
  EXPECT_NE(no_truth.status().message().find("no ground truth"), std::string::npos);
  drive::GroundTruthFrame gt;
  drive::VehicleTruth v;  // no image box
  gt.vehicles.push_back(v);
  d.ground_truth.push_back(gt);
  auto no_boxes = evaluate_drive(d, EvalOptions{});
  ASSERT_FALSE(no_boxes.ok());
  EXPECT_NE(no_boxes.status().message().find("no image boxes"), std::string::npos);
  EvalOptions bad;
  bad.min_iou = 0.0;
  auto invalid = evaluate_drive(d, bad);
  ASSERT_FALSE(invalid.ok());
  EXPECT_NE(invalid.status().message().find("min_iou"), std::string::npos);
}

}  // namespace
}  // namespace surround::fusion_eval
