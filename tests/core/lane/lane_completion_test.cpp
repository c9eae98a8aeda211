// Completing a one-sided first fit (lane.fit.complete_lane): an ego boundary whose paint shows only far
// away (worn near the camera) is found parallel to the other one, a lane width away; nothing is invented
// where the road shows no paint on that side.
#include <gtest/gtest.h>

#include <cmath>

#include "render_road.hpp"
#include "surround/lane/lane_tracker.hpp"

namespace surround::lane {
namespace {

using testing::find;
using testing::render_ground;
using testing::road_camera;

constexpr double kLeftX = -1.8, kRightX = 1.7;  // [m]
constexpr double kWornUntil = 28.0;              // [m] the right line's paint is gone nearer than this

// A straight road: the left line solid over the view, the right one painted only beyond `right_from`.
cv::Mat worn_road(double right_from, std::uint32_t seed) {
  return render_ground(
      road_camera(),
      [=](double x, double z) {
        if (std::abs(x - kLeftX) < 0.075) return 220;
        if (z > right_from && std::abs(x - kRightX) < 0.075) return 220;
        return 100;
      },
      seed);
}

LaneFrameOutput first_frame(const LaneParams& p, const cv::Mat& img) {
  auto tracker = LaneTracker::create(p, road_camera());
  EXPECT_TRUE(tracker.ok());
  auto out = (*tracker)->process(img, 0, std::nullopt, std::nullopt);
  EXPECT_TRUE(out.ok()) << out.status().to_string();
  return out.ok() ? *out : LaneFrameOutput{};
}

TEST(LaneCompletion, WornBoundaryVisibleOnlyFarAwayIsFoundParallelToTheOther) {
  const cv::Mat img = worn_road(kWornUntil, 7);
  LaneParams p;
  ASSERT_TRUE(p.fit.complete_lane) << "on by default";
  const LaneFrameOutput out = first_frame(p, img);
  const LaneEstimate* l = find(out, BoundaryPosition::kEgoLeft);
  const LaneEstimate* r = find(out, BoundaryPosition::kEgoRight);
  ASSERT_NE(l, nullptr);
  ASSERT_NE(r, nullptr) << "the far paint of the right line was not used";
  EXPECT_NEAR(l->boundary.lateral_offset, kLeftX, 0.1);
  EXPECT_NEAR(r->boundary.lateral_offset, kRightX, 0.1);
  EXPECT_NEAR(std::tan(r->boundary.heading), 0.0, 0.01);

  // Without the completion the first fit seeds its histograms on z 6-26 m only and misses it.
  p.fit.complete_lane = false;
  const LaneFrameOutput without = first_frame(p, img);
  ASSERT_NE(find(without, BoundaryPosition::kEgoLeft), nullptr);
  EXPECT_EQ(find(without, BoundaryPosition::kEgoRight), nullptr);
}

TEST(LaneCompletion, NoBoundaryIsInventedWhereTheRoadShowsNoPaint) {
  const LaneFrameOutput out = first_frame(LaneParams{}, worn_road(1e9, 8));
  ASSERT_NE(find(out, BoundaryPosition::kEgoLeft), nullptr);
  EXPECT_EQ(find(out, BoundaryPosition::kEgoRight), nullptr);
}

// A first fit prefers a lane seen along the vanishing point's road direction (lane.fit.initial_heading_sigma)
// over a brighter pair of stripes turned 0.12 across the view (as a car's edges in a jam).
TEST(LaneHeadingPrior, FirstFitPrefersTheLaneAlongTheRoadOverABrighterTurnedPair) {
  const cv::Mat img = render_ground(
      road_camera(),
      [](double x, double z) {
        const double turn = 0.12 * (z - 6.0);
        if (std::abs(x - (-0.6 + turn)) < 0.1 || std::abs(x - (3.0 + turn)) < 0.1) return 230;  // turned, bright
        if (std::abs(x - kLeftX) < 0.075 || std::abs(x - kRightX) < 0.075) return 190;            // the lane, fainter
        return 100;
      },
      9);
  LaneParams p;
  ASSERT_GT(p.fit.initial_heading_sigma, 0.0) << "on by default";
  const LaneFrameOutput out = first_frame(p, img);
  const LaneEstimate* l = find(out, BoundaryPosition::kEgoLeft);
  const LaneEstimate* r = find(out, BoundaryPosition::kEgoRight);
  ASSERT_NE(l, nullptr);
  ASSERT_NE(r, nullptr);
  EXPECT_NEAR(l->boundary.lateral_offset, kLeftX, 0.1);
  EXPECT_NEAR(r->boundary.lateral_offset, kRightX, 0.1);
  EXPECT_NEAR(std::tan(l->boundary.heading), 0.0, 0.02);

  // Without the prior the brighter turned pair wins.
  p.fit.initial_heading_sigma = 0.0;
  const LaneFrameOutput without = first_frame(p, img);
  const LaneEstimate* lw = find(without, BoundaryPosition::kEgoLeft);
  ASSERT_NE(lw, nullptr);
  EXPECT_GT(std::abs(std::tan(lw->boundary.heading)), 0.08);
}

}  // namespace
}  // namespace surround::lane
