// The lane-width prior of Eq. 5.5's road model: an ego boundary hidden (here under a vehicle box) while
// the other is seen is reported at the measured lane width with a lower confidence; nothing is invented
// where no boundary is seen, or when the seen one runs under the vehicle. Off by default
// (lane.output.inferred_confidence 0); these tests turn it on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render_road.hpp"
#include "surround/lane/lane_tracker.hpp"

namespace surround::lane {
namespace {

using testing::PaintedBoundary;
using testing::box_over_ground;
using testing::find;
using testing::render_road;
using testing::road_camera;

// The lane-width prior on (the default, 0, never reports an unseen side).
LaneParams inferring() {
  LaneParams p;
  p.output.inferred_confidence = 0.5;
  return p;
}

// A lane 3.2 m wide (narrower than track.prior_lane_width, 3.6 m), the camera 0.2 m right of its centre.
constexpr double kLeftX = -1.8, kRightX = 1.4, kWidth = kRightX - kLeftX;  // [m]
const std::vector<PaintedBoundary> kRoad = {{kLeftX, MarkingType::kSolid}, {kRightX, MarkingType::kSolid}};

// Independent images of the road (as surround-lanes treats an image set): tracks reset before each,
// timestamps 10 s apart. Returns the last output.
LaneFrameOutput independent_images(LaneTracker& tracker, int images, std::uint32_t seed) {
  LaneFrameOutput last;
  for (int k = 0; k < images; ++k) {
    tracker.reset_tracks();
    auto out = tracker.process(render_road(road_camera(), kRoad, 3.0 * k, seed + k), seconds_to_ns(10.0 * k), 20.0,
                               0.0);
    EXPECT_TRUE(out.ok()) << out.status().to_string();
    if (out.ok()) last = *out;
  }
  return last;
}

TEST(LaneWidthPrior, WidthMeasuredWithBothSidesIsKeptOverResets) {
  auto tracker = LaneTracker::create(inferring(), road_camera());
  ASSERT_TRUE(tracker.ok());
  EXPECT_FALSE((*tracker)->measured_lane_width().has_value());
  independent_images(**tracker, 3, 10);
  EXPECT_FALSE((*tracker)->measured_lane_width().has_value()) << "needs 5 agreeing measurements";
  independent_images(**tracker, 3, 20);
  const auto w = (*tracker)->measured_lane_width();
  ASSERT_TRUE(w.has_value());
  EXPECT_NEAR(*w, kWidth, 0.1);
}

TEST(LaneWidthPrior, BoundaryHiddenByABoxIsReportedAtTheMeasuredWidthWithLowerConfidence) {
  const camera::PinholeCamera cam = road_camera();
  auto tracker = LaneTracker::create(inferring(), cam);
  ASSERT_TRUE(tracker.ok());
  independent_images(**tracker, 6, 30);
  ASSERT_TRUE((*tracker)->measured_lane_width().has_value());
  // A vehicle over the right marking from 5 to 45 m: its candidates are all masked (Eq. 5.8).
  const VehicleBox box = box_over_ground(cam, kRightX - 0.5, kRightX + 1.2, 5.0, 45.0, 1.5);
  (*tracker)->reset_tracks();
  auto out = (*tracker)->process(render_road(cam, kRoad, 100.0, 77), seconds_to_ns(100.0), 20.0, 0.0, {box});
  ASSERT_TRUE(out.ok()) << out.status().to_string();
  EXPECT_GT(out->candidates_on_vehicles, 100);
  const LaneEstimate* l = find(*out, BoundaryPosition::kEgoLeft);
  const LaneEstimate* r = find(*out, BoundaryPosition::kEgoRight);
  ASSERT_NE(l, nullptr);
  ASSERT_NE(r, nullptr) << "the hidden right boundary is reported from the lane-width prior";
  EXPECT_NEAR(lane_boundary_x(l->boundary, 15.0), kLeftX, 0.1);
  EXPECT_NEAR(lane_boundary_x(r->boundary, 15.0), kRightX, 0.15);  // at the measured 3.2 m, not the 3.6 m prior
  const LaneParams d = inferring();
  EXPECT_NEAR(r->boundary.confidence, d.output.inferred_confidence * l->boundary.confidence, 1e-9);
  EXPECT_LT(r->boundary.confidence, l->boundary.confidence);
  EXPECT_GE(r->boundary.confidence, d.output.min_confidence);
}

TEST(LaneWidthPrior, FreshTrackerInfersAtTheConfiguredPriorWidth) {
  const camera::PinholeCamera cam = road_camera();
  auto tracker = LaneTracker::create(inferring(), cam);
  ASSERT_TRUE(tracker.ok());
  const std::vector<PaintedBoundary> left_only = {{kLeftX, MarkingType::kSolid}};
  auto out = (*tracker)->process(render_road(cam, left_only, 0.0, 5), 0, 20.0, 0.0);
  ASSERT_TRUE(out.ok());
  const LaneEstimate* r = find(*out, BoundaryPosition::kEgoRight);
  ASSERT_NE(r, nullptr);
  EXPECT_NEAR(lane_boundary_x(r->boundary, 15.0), kLeftX + LaneParams{}.track.prior_lane_width, 0.15);
}

TEST(LaneWidthPrior, ByDefaultOnlyTheSeenSideIsReported) {
  const camera::PinholeCamera cam = road_camera();
  EXPECT_EQ(LaneParams{}.output.inferred_confidence, 0.0);
  auto tracker = LaneTracker::create(LaneParams{}, cam);
  ASSERT_TRUE(tracker.ok());
  const std::vector<PaintedBoundary> left_only = {{kLeftX, MarkingType::kSolid}};
  auto out = (*tracker)->process(render_road(cam, left_only, 0.0, 5), 0, 20.0, 0.0);
  ASSERT_TRUE(out.ok());
  EXPECT_NE(find(*out, BoundaryPosition::kEgoLeft), nullptr);
  EXPECT_EQ(find(*out, BoundaryPosition::kEgoRight), nullptr);
}

TEST(LaneWidthPrior, NoLaneIsInventedOnAnEmptyRoad) {
  const camera::PinholeCamera cam = road_camera();
  auto tracker = LaneTracker::create(inferring(), cam);
  ASSERT_TRUE(tracker.ok());
  independent_images(**tracker, 6, 40);  // a width is known, so inference would be possible
  for (int k = 0; k < 3; ++k) {
    (*tracker)->reset_tracks();
    auto out = (*tracker)->process(render_road(cam, {}, 0.0, 90 + k), seconds_to_ns(100.0 + 10 * k), 20.0, 0.0);
    ASSERT_TRUE(out.ok());
    EXPECT_TRUE(out->lanes.empty()) << out->lanes.size() << " lanes on a road without paint";
    EXPECT_FALSE(out->valid);
  }
}

TEST(LaneWidthPrior, NothingIsInferredFromABoundaryUnderTheVehicle) {
  // One line 0.4 m right of the camera (the vehicle straddles it, e.g. mid lane change): which lane
  // the vehicle is in is open, so the other side is not invented.
  const camera::PinholeCamera cam = road_camera();
  auto tracker = LaneTracker::create(inferring(), cam);
  ASSERT_TRUE(tracker.ok());
  auto out = (*tracker)->process(render_road(cam, {{0.4, MarkingType::kSolid}}, 0.0, 6), 0, 20.0, 0.0);
  ASSERT_TRUE(out.ok());
  EXPECT_LE(out->lanes.size(), 1u);
  for (const auto& e : out->lanes) EXPECT_NEAR(lane_boundary_x(e.boundary, 15.0), 0.4, 0.1);
}

}  // namespace
}  // namespace surround::lane
