#include <gtest/gtest.h>

#include <cmath>

#include "surround/sim/traffic.hpp"

namespace surround::sim {
namespace {

TEST(Idm, FreeRoadSpeedConvergesToDesiredSpeed) {
  IdmParams p;
  double v = 5.0;
  for (int i = 0; i < 20000; ++i) v += idm_acceleration(p, v, kNoLeaderGap, 0.0) * 0.01;
  EXPECT_NEAR(v, p.desired_speed, 0.05);
}

TEST(Idm, BrakesHarderForSmallerGaps) {
  IdmParams p;
  double previous = 1e9;
  for (double gap = 100.0; gap > 2.0; gap -= 5.0) {
    const double a = idm_acceleration(p, 25.0, gap, 25.0);
    EXPECT_LT(a, previous);
    previous = a;
  }
}

TEST(Idm, EquilibriumSpeedHoldsTheGap) {
  IdmParams p;
  for (double gap : {5.0, 15.0, 30.0, 60.0}) {
    const double v = idm_equilibrium_speed(p, gap);
    EXPECT_NEAR(idm_acceleration(p, v, gap, v), 0.0, 1e-6) << gap;
  }
}

TEST(LaneChangeProfile, IsSmoothAndMonotone) {
  EXPECT_DOUBLE_EQ(lane_change_profile(0.0), 0.0);
  EXPECT_DOUBLE_EQ(lane_change_profile(1.0), 1.0);
  EXPECT_DOUBLE_EQ(lane_change_profile_rate(0.0), 0.0);
  EXPECT_DOUBLE_EQ(lane_change_profile_rate(1.0), 0.0);
  double previous = 0.0;
  for (double t = 0.01; t <= 1.0; t += 0.01) {
    EXPECT_GE(lane_change_profile(t), previous);
    previous = lane_change_profile(t);
  }
}

}  // namespace
}  // namespace surround::sim
