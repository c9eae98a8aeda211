#include "surround/lane/lane_tracker.hpp"

#include <gtest/gtest.h>

#include "render_road.hpp"

namespace surround::lane {
namespace {

using testing::PaintedBoundary;
using testing::find;
using testing::render_road;
using testing::road_camera;

struct Drive {
  std::vector<LaneFrameOutput> outputs;
};

// Drives `frames` frames at speed [m/s] past the boundaries, 25 Hz.
Drive drive(const std::vector<PaintedBoundary>& boundaries, int frames, double speed,
            std::optional<camera::PinholeCamera> cam = road_camera(), double lateral_speed = 0.0) {
  auto tracker = LaneTracker::create(LaneParams{}, cam);
  EXPECT_TRUE(tracker.ok()) << tracker.status().to_string();
  Drive d;
  for (int k = 0; k < frames; ++k) {
    const double t = k / 25.0;
    std::vector<PaintedBoundary> shifted = boundaries;
    for (auto& b : shifted) b.x -= lateral_speed * t;  // the ego vehicle moves right: the road moves left
    const cv::Mat img = render_road(road_camera(), shifted, speed * t, 100 + k);
    auto out = (*tracker)->process(img, seconds_to_ns(t), speed, 0.0);
    EXPECT_TRUE(out.ok()) << out.status().to_string();
    d.outputs.push_back(*out);
  }
  return d;
}

TEST(LaneTracker, TracksRenderedEgoBoundariesWithinTenCentimetres) {
  const Drive d = drive({{-1.8, MarkingType::kSolid}, {1.7, MarkingType::kSolid}}, 12, 20.0);
  const LaneFrameOutput& last = d.outputs.back();
  const LaneEstimate* l = find(last, BoundaryPosition::kEgoLeft);
  const LaneEstimate* r = find(last, BoundaryPosition::kEgoRight);
  ASSERT_NE(l, nullptr);
  ASSERT_NE(r, nullptr);
  EXPECT_NEAR(lane_boundary_x(l->boundary, 20.0), -1.8, 0.10);
  EXPECT_NEAR(lane_boundary_x(r->boundary, 20.0), 1.7, 0.10);
  EXPECT_NEAR(l->boundary.heading, 0.0, 0.01);
  EXPECT_GT(l->boundary.confidence, 0.5);
  EXPECT_GE(l->image_polyline.size(), 2u);
  // The polyline runs top to bottom.
  EXPECT_LT(l->image_polyline.front().y(), l->image_polyline.back().y());
  bool has_stage = false;
  for (const auto& s : last.timings) has_stage = has_stage || s.stage == "filter";
  EXPECT_TRUE(has_stage);
}

TEST(LaneTracker, TypesRenderedSolidDashedAndDottedBoundaries) {
  PaintedBoundary dashed{-1.8, MarkingType::kDashed};
  PaintedBoundary solid{1.8, MarkingType::kSolid};
  PaintedBoundary dots{5.4, MarkingType::kBottsDots};
  dots.width = 0.12;
  PaintedBoundary outer_solid{-5.4, MarkingType::kSolid};
  const Drive d = drive({dashed, solid, dots, outer_solid}, 25, 25.0);
  int right_frames = 0, typed_frames = 0;
  for (std::size_t k = 5; k < d.outputs.size(); ++k) {
    const auto* l = find(d.outputs[k], BoundaryPosition::kEgoLeft);
    const auto* r = find(d.outputs[k], BoundaryPosition::kEgoRight);
    ASSERT_NE(l, nullptr) << k;
    ASSERT_NE(r, nullptr) << k;
    ++typed_frames;
    if (l->boundary.marking == MarkingType::kDashed && r->boundary.marking == MarkingType::kSolid) ++right_frames;
  }
  EXPECT_EQ(right_frames, typed_frames);
  const auto* rr = find(d.outputs.back(), BoundaryPosition::kRightOfRightLane);
  ASSERT_NE(rr, nullptr);
  EXPECT_EQ(rr->boundary.marking, MarkingType::kBottsDots);
  const auto* ll = find(d.outputs.back(), BoundaryPosition::kLeftOfLeftLane);
  ASSERT_NE(ll, nullptr);
  EXPECT_EQ(ll->boundary.marking, MarkingType::kSolid);
  EXPECT_NEAR(ll->boundary.lateral_offset, -5.4, 0.15);
}

TEST(LaneTracker, HoldsLaneThroughShortDropout) {
  auto tracker = LaneTracker::create(LaneParams{}, road_camera());
  ASSERT_TRUE(tracker.ok());
  const std::vector<PaintedBoundary> road = {{-1.8, MarkingType::kSolid}, {1.8, MarkingType::kSolid}};
  const cv::Mat blank = render_road(road_camera(), {}, 0.0, 7);
  int k = 0;
  for (; k < 8; ++k) ASSERT_TRUE((*tracker)->process(render_road(road_camera(), road, k, k), seconds_to_ns(k / 25.0), 25.0, 0.0).ok());
  // 0.5 s of blank road (e.g. glare): the boundaries are still reported, with falling confidence.
  double conf = 1.0;
  for (int j = 0; j < 12; ++j, ++k) {
    auto out = (*tracker)->process(blank, seconds_to_ns(k / 25.0), 25.0, 0.0);
    ASSERT_TRUE(out.ok());
    const auto* l = find(*out, BoundaryPosition::kEgoLeft);
    if (!l) break;
    EXPECT_NEAR(l->boundary.lateral_offset, -1.8, 0.2);
    EXPECT_LE(l->boundary.confidence, conf + 1e-9);
    conf = l->boundary.confidence;
  }
  auto back = (*tracker)->process(render_road(road_camera(), road, k, k), seconds_to_ns(k / 25.0), 25.0, 0.0);
  ASSERT_TRUE(back.ok());
  EXPECT_NE(find(*back, BoundaryPosition::kEgoLeft), nullptr);
}

TEST(LaneTracker, LaneChangeReindexesTheBoundaries) {
  // Four boundaries; the ego vehicle moves right at 1.5 m/s across the right one.
  std::vector<PaintedBoundary> road = {{-5.4, MarkingType::kSolid},
                                       {-1.8, MarkingType::kDashed},
                                       {1.8, MarkingType::kDashed},
                                       {5.4, MarkingType::kSolid}};
  const Drive d = drive(road, 75, 25.0, road_camera(), 1.5);
  int changes = 0;
  for (const auto& o : d.outputs) changes += o.lane_change;
  EXPECT_EQ(changes, 1) << "exactly one change to the right";
  // At the end (t = 3 s, moved 4.5 m right) the old right boundary (now at 1.8 - 4.5 = -2.7) is the left one.
  const auto* l = find(d.outputs.back(), BoundaryPosition::kEgoLeft);
  const auto* r = find(d.outputs.back(), BoundaryPosition::kEgoRight);
  ASSERT_NE(l, nullptr);
  ASSERT_NE(r, nullptr);
  const double travelled = 1.5 * 74 / 25.0;
  EXPECT_NEAR(l->boundary.lateral_offset, 1.8 - travelled, 0.25);
  EXPECT_NEAR(r->boundary.lateral_offset, 5.4 - travelled, 0.25);
}

TEST(LaneTracker, WorksWithoutACalibration) {
  const Drive d = drive({{-1.8, MarkingType::kSolid}, {1.8, MarkingType::kDashed}}, 30, 20.0, std::nullopt);
  const auto& last = d.outputs.back();
  EXPECT_FALSE(last.calibrated);
  const auto* l = find(last, BoundaryPosition::kEgoLeft);
  const auto* r = find(last, BoundaryPosition::kEgoRight);
  ASSERT_NE(l, nullptr);
  ASSERT_NE(r, nullptr);
  // The horizon estimate lands near the true one.
  EXPECT_NEAR(last.vanishing_point_px.y(), road_camera().horizon_row_px(), 6.0);
  // The image polylines lie on the painted lines (the metric scale depends on the assumed height).
  auto uv = road_camera().project(-1.8, 15.0, 0.0);
  double best = 1e9;
  for (const auto& p : l->image_polyline) best = std::min(best, (p - *uv).norm());
  EXPECT_LT(best, 6.0);
  EXPECT_EQ(r->boundary.marking, MarkingType::kDashed);
}

TEST(LaneTracker, RejectsBadInput) {
  auto tracker = LaneTracker::create(LaneParams{}, road_camera());
  ASSERT_TRUE(tracker.ok());
  EXPECT_FALSE((*tracker)->process(cv::Mat(), 0, std::nullopt, std::nullopt).ok());
  const cv::Mat wrong_size(100, 100, CV_8UC3, cv::Scalar(0));
  auto r = (*tracker)->process(wrong_size, 0, std::nullopt, std::nullopt);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("calibration"), std::string::npos);
  const cv::Mat ok(480, 704, CV_8UC3, cv::Scalar(90, 90, 90));
  ASSERT_TRUE((*tracker)->process(ok, 1000, std::nullopt, std::nullopt).ok());
  EXPECT_EQ((*tracker)->process(ok, 999, std::nullopt, std::nullopt).status().code(), StatusCode::kOutOfRange);
  EXPECT_FALSE((*tracker)->process(ok, 2000, std::nan(""), std::nullopt).ok());
}

}  // namespace
}  // namespace surround::lane
