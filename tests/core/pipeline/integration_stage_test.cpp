// The integration stage (core/fusion in the pipeline) driven directly through the private
// SharedState: image tracks as the image_tracking stage leaves them, radar tracks as the tracking
// stage leaves them, then the drivability map.
#include <gtest/gtest.h>

#include "stages.hpp"

namespace surround::pipeline {
namespace {

constexpr double kLaneWidth = 3.7;  // [m]

track::ImageTrack track_at(const camera::PinholeCamera& cam, std::int32_t id, double x, double z) {
  const auto left = cam.project(x - 0.9, z, 0.0);
  const auto right = cam.project(x + 0.9, z, 0.0);
  const auto top = cam.project(x, z, 1.5);
  track::ImageTrack t;
  t.id = id;
  t.left_px = left->x();
  t.top_px = top->y();
  t.width_px = right->x() - left->x();
  t.height_px = left->y() - top->y();
  t.velocity_u_px_per_s = 10.0;
  t.velocity_v_px_per_s = -4.0;
  t.confirmed = true;
  t.age_frames = 4;
  return t;
}

std::vector<LaneEstimate> lanes() {
  std::vector<LaneEstimate> out;
  const std::pair<BoundaryPosition, double> b[] = {{BoundaryPosition::kLeftOfLeftLane, -1.5 * kLaneWidth},
                                                   {BoundaryPosition::kEgoLeft, -0.5 * kLaneWidth},
                                                   {BoundaryPosition::kEgoRight, 0.5 * kLaneWidth},
                                                   {BoundaryPosition::kRightOfRightLane, 1.5 * kLaneWidth}};
  for (const auto& [pos, x] : b) {
    LaneEstimate l;
    l.boundary.position = pos;
    l.boundary.lateral_offset = x;
    l.boundary.marking = MarkingType::kDashed;
    l.boundary.confidence = 1.0;
    out.push_back(l);
  }
  return out;
}

struct Fixture {
  Fixture() : shared(std::make_shared<SharedState>(PipelineParams{}, camera::PinholeCamera())) {
    shared->fusion = std::move(fusion::VehicleFusion::create(shared->params.fusion)).value();
    stage = make_integration_stage(shared);
  }
  // One frame at time t [s] with these image tracks and radar tracks.
  Result<PerceptionResult> run(double t, std::vector<track::ImageTrack> image_tracks,
                               std::vector<TrackedObject> radar = {}) {
    input.timestamp_ns = seconds_to_ns(t);
    shared->image_tracks = std::move(image_tracks);
    shared->last_image_track_ns = input.timestamp_ns;
    FrameContext context;
    context.input = &input;
    context.result.lanes = lanes();
    context.result.tracks = std::move(radar);
    context.result.ego_speed = 20.0;
    SURROUND_RETURN_IF_ERROR(stage->process(context));
    shared->lane_change = 0;  // the lane stage's reset of the next frame
    return context.result;
  }
  std::shared_ptr<SharedState> shared;
  std::unique_ptr<Stage> stage;
  FrameInput input;
  const camera::PinholeCamera cam;
};

TEST(IntegrationStage, FillsVehiclesWithLaneHorizonAndFusedTrack) {
  Fixture f;
  TrackedObject radar;
  radar.track_id = 3;
  radar.position = {kLaneWidth, 30.0 + radar.length / 2};
  radar.confirmed = true;
  track::ImageTrack tentative = track_at(f.cam, 9, 0.0, 20.0);
  tentative.confirmed = false;
  auto r = f.run(1.0, {tentative, track_at(f.cam, 1, kLaneWidth, 30.0), track_at(f.cam, 2, -kLaneWidth, 15.0)},
                 {radar});
  ASSERT_TRUE(r.ok()) << r.status().to_string();
  EXPECT_TRUE(r->vehicles_valid);
  EXPECT_NEAR(r->horizon_row_px, f.cam.horizon_row_px(), 1e-9);
  ASSERT_EQ(r->vehicles.size(), 2u);  // the tentative track is not a vehicle
  EXPECT_EQ(r->vehicles[0].track_id, 1);
  EXPECT_EQ(r->vehicles[0].lane_index, 1);
  EXPECT_EQ(r->vehicles[0].fused_track_id, 3);
  EXPECT_EQ(r->vehicles[1].lane_index, -1);
  EXPECT_EQ(r->vehicles[1].fused_track_id, -1);
  // The unfused one is now a camera-only track, after the radar track.
  ASSERT_EQ(r->tracks.size(), 2u);
  EXPECT_EQ(r->tracks[0].lane_index, 1);
  EXPECT_EQ(r->tracks[1].track_id, fusion::kCameraTrackIdBase + 2u);
  EXPECT_EQ(r->tracks[1].lane_index, -1);
}

TEST(IntegrationStage, CameraOnlyVehiclesReachTheDrivabilityMap) {
  Fixture f;
  auto map = dpdm::DrivabilityMap::create(f.shared->params.map);
  ASSERT_TRUE(map.ok()) << map.status().to_string();
  f.shared->map = std::move(map).value();
  auto map_stage = make_map_stage(f.shared);
  f.input.timestamp_ns = seconds_to_ns(1.0);
  f.shared->image_tracks = {track_at(f.cam, 5, -kLaneWidth, 12.0)};
  f.shared->last_image_track_ns = f.input.timestamp_ns;
  FrameContext context;
  context.input = &f.input;
  context.result.lanes = lanes();
  context.result.ego_speed = 20.0;
  ASSERT_TRUE(f.stage->process(context).ok());
  ASSERT_TRUE(map_stage->process(context).ok());
  ASSERT_TRUE(context.result.map_valid);
  const std::uint32_t id = fusion::kCameraTrackIdBase + 5u;
  int occupied_lane = 99;
  for (const DrivabilityCell& c : context.result.cells) {
    for (std::uint32_t o : c.occupant_track_ids) {
      if (o == id) occupied_lane = c.lane;
    }
  }
  EXPECT_EQ(occupied_lane, -1);  // the camera-seen car occupies a left-lane cell
}

TEST(IntegrationStage, PassesTheEgoLaneChangeOn) {
  Fixture f;
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(f.run(1.0 + 0.1 * i, {track_at(f.cam, 1, -kLaneWidth, 25.0)}).ok());
  // The ego moves into its left lane; the lane tracker renumbers its boundaries in this frame and
  // the car, 0.3 m inside the new ego lane, is renumbered with it (no hysteresis delay).
  f.shared->lane_change = -1;
  auto r = f.run(1.3, {track_at(f.cam, 1, 0.5 * kLaneWidth - 0.3, 25.0)});
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->vehicles.size(), 1u);
  EXPECT_EQ(r->vehicles[0].lane_index, 0);
}

TEST(IntegrationStage, WithoutImageTracksOfThisFrameNothingIsReported) {
  Fixture f;
  ASSERT_TRUE(f.run(1.0, {track_at(f.cam, 1, 0.0, 20.0)}).ok());
  f.input.timestamp_ns = seconds_to_ns(1.1);  // the image tracker did not run at 1.1 s
  FrameContext context;
  context.input = &f.input;
  ASSERT_TRUE(f.stage->process(context).ok());
  EXPECT_FALSE(context.result.vehicles_valid);
  EXPECT_TRUE(context.result.vehicles.empty());
  EXPECT_DOUBLE_EQ(context.result.horizon_row_px, -1.0);
}

TEST(IntegrationStage, ANaNImageBoxFailsTheFrameNamingTheTrack) {
  Fixture f;
  track::ImageTrack bad = track_at(f.cam, 4, 0.0, 20.0);
  bad.top_px = std::nan("");
  auto r = f.run(1.0, {bad});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("image track 4"), std::string::npos) << r.status().message();
}

TEST(IntegrationStage, KeepsLastFramesVehicleBoxesPredictedForTheLaneTracker) {
  Fixture f;
  EXPECT_TRUE(f.shared->predicted_vehicle_boxes(seconds_to_ns(1.0)).empty());
  const track::ImageTrack t = track_at(f.cam, 1, 0.0, 20.0);
  ASSERT_TRUE(f.run(1.0, {t}).ok());
  const auto boxes = f.shared->predicted_vehicle_boxes(seconds_to_ns(1.4));
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_NEAR(boxes[0].x, t.left_px + 10.0 * 0.4, 1e-6);  // + velocity dt
  EXPECT_NEAR(boxes[0].y, t.top_px - 4.0 * 0.4, 1e-6);
  EXPECT_NEAR(boxes[0].width, t.width_px, 1e-9);
  EXPECT_NEAR(boxes[0].height, t.height_px, 1e-9);
  EXPECT_TRUE(f.shared->predicted_vehicle_boxes(seconds_to_ns(2.0)).empty());  // too old to move on
  EXPECT_TRUE(f.shared->predicted_vehicle_boxes(seconds_to_ns(0.9)).empty());  // before them
}

TEST(LaneStage, HandsThePredictedVehicleBoxesToTheLaneTracker) {
  auto shared = std::make_shared<SharedState>(PipelineParams{}, camera::PinholeCamera());
  auto lanes = lane::LaneTracker::create(shared->params.lanes, shared->camera);
  ASSERT_TRUE(lanes.ok()) << lanes.status().to_string();
  shared->lanes = std::move(lanes).value();
  auto stage = make_lane_stage(shared);
  FrameInput input;
  input.timestamp_ns = seconds_to_ns(1.1);
  FrameContext context;
  context.input = &input;
  context.image = cv::Mat(480, 704, CV_8UC3, cv::Scalar(80, 80, 80));
  shared->lane_change = 1;  // left over from an earlier frame
  // A box the lane tracker must refuse proves the boxes reach it.
  shared->last_vehicle_boxes = {SharedState::VehicleBox{cv::Rect2d(100, 300, -5, 40)}};
  shared->last_vehicle_boxes_ns = seconds_to_ns(1.0);
  const Status refused = stage->process(context);
  EXPECT_EQ(refused.code(), StatusCode::kInvalidArgument) << refused.to_string();
  // A plausible box is accepted, and the stage's lane change is this frame's.
  shared->last_vehicle_boxes = {SharedState::VehicleBox{cv::Rect2d(100, 300, 60, 40)}};
  const Status ok = stage->process(context);
  EXPECT_TRUE(ok.ok()) << ok.to_string();
  EXPECT_EQ(shared->lane_change, 0);
  // Off: the bad box is not passed.
  shared->params.lane_vehicle_mask = false;
  shared->last_vehicle_boxes = {SharedState::VehicleBox{cv::Rect2d(100, 300, -5, 40)}};
  input.timestamp_ns = seconds_to_ns(1.2);
  EXPECT_TRUE(stage->process(context).ok());
}

// The pipeline builds its image tracker before it has seen a frame; the image tracking stage gives it the
// first frame's size, so a track kept alive by a part of its vehicle is clipped at the image edge.
TEST(ImageTrackingStage, GivesTheTrackerTheFramesSizeSoPartFollowedBoxesStayInTheImage) {
  auto run = [](bool wants_size) {
    auto shared = std::make_shared<SharedState>(PipelineParams{}, std::nullopt);
    shared->image_tracker = std::move(track::create_image_tracker(shared->params.image_tracker)).value();
    shared->image_tracker_wants_image_size = wants_size;
    auto stage = make_image_tracking_stage(shared);
    FrameInput input;
    FrameContext context;
    context.input = &input;
    context.image = cv::Mat(480, 704, CV_8UC3, cv::Scalar::all(0));
    context.result.detections_valid = true;
    std::vector<track::ImageTrack> last;
    for (int k = 0; k < 8; ++k) {
      input.timestamp_ns = seconds_to_ns(0.04 * k);
      ImageDetection d;
      d.score = 0.9;
      if (k < 4) {  // the whole vehicle, 120 x 80 px, right edge at 680
        d.left_px = 560, d.top_px = 200, d.width_px = 120, d.height_px = 80;
      } else {      // then only a part of it, moving right 20 px a frame
        d.left_px = 600 + 20 * (k - 4), d.top_px = 230, d.width_px = 40, d.height_px = 30;
      }
      context.result.detections = {d};
      EXPECT_TRUE(stage->process(context).ok());
      last = shared->image_tracks;
    }
    return last;
  };
  ASSERT_TRUE(PipelineParams{}.image_tracker.part_observations) << "the test needs part observations on";
  const auto sized = run(true), unsized = run(false);
  ASSERT_EQ(sized.size(), 1u);
  ASSERT_EQ(unsized.size(), 1u);
  EXPECT_TRUE(sized[0].confirmed);
  EXPECT_LE(sized[0].left_px + sized[0].width_px, 704.0 + 1e-9) << "the box leaves the 704 px image";
  EXPECT_GT(unsized[0].left_px + unsized[0].width_px, 704.0) << "without a size nothing is clipped (the test's contrast)";
}

}  // namespace
}  // namespace surround::pipeline
