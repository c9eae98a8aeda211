#include "surround/fusion/geometry.hpp"

#include <gtest/gtest.h>

#include "scene.hpp"

namespace surround::fusion {
namespace {

using testing::box_of_vehicle;
using testing::kLaneWidth;
using testing::straight_lanes;

TEST(GroundPlacement, BottomEdgeCentreLandsWhereTheVehicleStands) {
  const camera::PinholeCamera cam;
  for (double z : {6.0, 15.0, 40.0, 70.0}) {
    for (double x : {-7.4, -3.7, 0.0, 2.0, 7.4}) {
      const BoxPx box = box_of_vehicle(cam, x, z);
      const Eigen::Vector2d p = bottom_centre_px(box);  // Eq. 5.10
      EXPECT_NEAR(p.x(), box.left_px + box.width_px / 2, 1e-12);
      EXPECT_NEAR(p.y(), box.top_px + box.height_px, 1e-12);
      const auto ground = place_on_ground(cam, box);
      ASSERT_TRUE(ground.has_value()) << "x " << x << " z " << z;
      EXPECT_NEAR(ground->x(), x, 1e-6 * z);
      EXPECT_NEAR(ground->y(), z, 1e-6 * z);
      const auto width = ground_width(cam, box);
      ASSERT_TRUE(width.has_value());
      EXPECT_NEAR(*width, 1.8, 1e-6);
    }
  }
}

TEST(GroundPlacement, NothingAboveTheHorizonIsOnTheGround) {
  const camera::PinholeCamera cam;
  const double horizon = cam.horizon_row_px();
  const BoxPx above{300, horizon - 60, 50, 50};  // bottom edge 10 px above the horizon
  EXPECT_FALSE(place_on_ground(cam, above).has_value());
  EXPECT_FALSE(below_horizon(above, horizon, 0.0));
  const BoxPx below{300, horizon - 40, 50, 50};
  EXPECT_TRUE(place_on_ground(cam, below).has_value());
  EXPECT_TRUE(below_horizon(below, horizon, 2.0));
  EXPECT_FALSE(below_horizon(below, horizon, 20.0));  // the margin is honoured
}

TEST(LaneLocalization, EachOfTheFiveLanesGetsItsIndex) {
  const FusionParams params;
  for (double z : {5.0, 20.0, 50.0}) {
    for (int lane = -2; lane <= 2; ++lane) {
      const LanePosition p = lane_position({lane * kLaneWidth, z}, straight_lanes(true), params);
      EXPECT_EQ(p.lane, lane) << "z " << z;
      EXPECT_NEAR(p.depth, kLaneWidth / 2, 1e-9);
    }
  }
}

TEST(LaneLocalization, OnlyEgoBoundariesReachOneLaneEachSide) {
  FusionParams params;
  const auto lanes = straight_lanes(false);
  EXPECT_EQ(lane_position({-kLaneWidth, 20}, lanes, params).lane, -1);
  EXPECT_EQ(lane_position({0.0, 20}, lanes, params).lane, 0);
  EXPECT_EQ(lane_position({kLaneWidth, 20}, lanes, params).lane, 1);
  EXPECT_EQ(lane_position({-2 * kLaneWidth, 20}, lanes, params).lane, kLaneUnknown);
  EXPECT_EQ(lane_position({2 * kLaneWidth, 20}, lanes, params).lane, kLaneUnknown);
  params.max_extrapolated_lanes = 2;
  EXPECT_EQ(lane_position({-2 * kLaneWidth, 20}, lanes, params).lane, -2);
  EXPECT_EQ(lane_position({2 * kLaneWidth, 20}, lanes, params).lane, 2);
  params.max_extrapolated_lanes = 0;
  EXPECT_EQ(lane_position({kLaneWidth, 20}, lanes, params).lane, kLaneUnknown);
}

TEST(LaneLocalization, FollowsACurvedBoundary) {
  const FusionParams params;
  auto lanes = straight_lanes(true);
  for (auto& l : lanes) l.boundary.curvature = 0.004;  // bends right: x grows with z^2 / 2 * C0
  const double z = 24.0, bend = 0.5 * 0.004 * z * z;   // 1.15 m
  EXPECT_EQ(lane_position({bend, z}, lanes, params).lane, 0);
  EXPECT_EQ(lane_position({bend + kLaneWidth, z}, lanes, params).lane, 1);
  EXPECT_EQ(lane_position({0.5 * kLaneWidth + 0.2, z}, lanes, params).lane, 0);  // right of a straight boundary, still ego lane
}

TEST(LaneLocalization, UnknownWithoutLanesTooFarOrWithImplausibleWidths) {
  const FusionParams params;
  EXPECT_EQ(lane_position({0, 20}, {}, params).lane, kLaneUnknown);
  EXPECT_EQ(lane_position({0, params.max_lane_range + 1}, straight_lanes(), params).lane, kLaneUnknown);
  auto undetected = straight_lanes();
  for (auto& l : undetected) l.boundary.marking = MarkingType::kNotDetected;
  EXPECT_EQ(lane_position({0, 20}, undetected, params).lane, kLaneUnknown);
  auto narrow = straight_lanes(false);
  narrow[0].boundary.lateral_offset = 1.0;  // a 0.85 m "lane"
  EXPECT_EQ(lane_position({1.2, 20}, narrow, params).lane, kLaneUnknown);
  EXPECT_EQ(lane_position({std::nan(""), 20}, straight_lanes(), params).lane, kLaneUnknown);
}

TEST(LaneHysteresis, NoFlickerForAPointOnABoundary) {
  const FusionParams params;
  LaneHysteresis h(params.lane_hold_frames, params.lane_switch_margin);
  const auto lanes = straight_lanes();
  int changes = 0, last = kLaneUnknown;
  for (int i = 0; i < 30; ++i) {
    const double x = 0.5 * kLaneWidth + (i % 2 == 0 ? -0.1 : 0.1);  // straddles the ego-right boundary
    const int held = h.update(lane_position({x, 20}, lanes, params));
    if (i > 0 && held != last) ++changes;
    last = held;
  }
  EXPECT_EQ(changes, 0);
  EXPECT_EQ(last, 0);  // the first observation (inside the ego lane) holds
  // Without hysteresis the raw index flips every frame.
  int raw_changes = 0;
  for (int i = 1; i < 30; ++i) {
    const int a = lane_position({0.5 * kLaneWidth + (i % 2 == 0 ? -0.1 : 0.1), 20}, lanes, params).lane;
    const int b = lane_position({0.5 * kLaneWidth + ((i - 1) % 2 == 0 ? -0.1 : 0.1), 20}, lanes, params).lane;
    raw_changes += a != b;
  }
  EXPECT_EQ(raw_changes, 29);
}

TEST(LaneHysteresis, ChangesAfterHoldFramesOrAtOnceBeyondTheMargin) {
  const FusionParams params;  // hold 3 frames, margin 0.5 m
  const auto lanes = straight_lanes();
  LaneHysteresis h(params.lane_hold_frames, params.lane_switch_margin);
  EXPECT_EQ(h.update(lane_position({0.0, 20}, lanes, params)), 0);
  // 0.2 m past the boundary: held for two frames, changed on the third.
  EXPECT_EQ(h.update(lane_position({0.5 * kLaneWidth + 0.2, 20}, lanes, params)), 0);
  EXPECT_EQ(h.update(lane_position({0.5 * kLaneWidth + 0.2, 20}, lanes, params)), 0);
  EXPECT_EQ(h.update(lane_position({0.5 * kLaneWidth + 0.2, 20}, lanes, params)), 1);
  // Deep inside the ego lane again: at once.
  EXPECT_EQ(h.update(lane_position({-0.3, 20}, lanes, params)), 0);
}

TEST(LaneHysteresis, EgoLaneChangeRenumbersHeldAndPendingLanes) {
  LaneHysteresis h(3, 0.5);
  h.update({-1, 1.8});
  h.on_ego_lane_change(-1);  // the ego entered its left lane: that car is now in the ego lane
  EXPECT_EQ(h.lane(), 0);
  h.on_ego_lane_change(+1);  // and back: left lane again
  EXPECT_EQ(h.lane(), -1);
  h.on_ego_lane_change(+1);
  EXPECT_EQ(h.lane(), -2);
  h.on_ego_lane_change(+1);
  EXPECT_EQ(h.lane(), kLaneUnknown);  // beyond the five modelled lanes
}

}  // namespace
}  // namespace surround::fusion
