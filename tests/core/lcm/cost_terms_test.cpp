#include "surround/lcm/cost_terms.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace surround::lcm {
namespace {

TEST(CostTerms, SpatialAndDistanceCostsFollowEquations79To711) {
  EXPECT_DOUBLE_EQ(spatial_cost(1.0, 100.0), 0.0);
  EXPECT_DOUBLE_EQ(spatial_cost(0.0, 100.0), 100.0);
  EXPECT_DOUBLE_EQ(spatial_cost(0.75, 100.0), 25.0);
  EXPECT_DOUBLE_EQ(distance_acceleration(25.0, 5.0), 2.0);  // 25 m ahead in 5 s: 2 m/s^2
  EXPECT_DOUBLE_EQ(distance_acceleration(-10.0, 5.0), -0.8);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-30.0, 30.0);
  for (int n = 0; n < 100; ++n) {
    const double d = u(rng);
    EXPECT_GE(distance_cost(distance_acceleration(d, 4.0 + std::abs(d) / 30.0), d), 0.0);
  }
}

TEST(SafeDynamics, AFarVehicleAtTheSameSpeedIsNotPertinent) {
  const LcmParams p;
  const SafeDynamics s = safe_dynamics(60.0, 25.0, 4.5, 25.0, p);  // v_ego = v_o: TTC = x_o / 0
  EXPECT_FALSE(s.pertinent);
  EXPECT_TRUE(s.feasible);
  EXPECT_TRUE(std::isinf(s.ttc));
  EXPECT_EQ(s.cost, 0.0);
  EXPECT_EQ(s.acceleration, 0.0);
}

TEST(SafeDynamics, AFasterFollowerAsksForAccelerationAndASlowerLeaderForBraking) {
  LcmParams p;
  const double half = 0.5 * (p.ego_length + 4.5);
  // Follower at 8 m/s, 19 m bumper gap behind the ego at 4 m/s: TTC 4.75 s < 5 s; room 19 - 2 - 8 = 9 m.
  const SafeDynamics f = safe_dynamics(-(19.0 + half), 8.0, 4.5, 4.0, p);
  ASSERT_TRUE(f.pertinent);
  ASSERT_TRUE(f.feasible);
  EXPECT_NEAR(f.ttc, 19.0 / 4.0, 1e-12);
  EXPECT_NEAR(f.acceleration, 1.5 * 16.0 / 9.0, 1e-12);  // Eq. 7.12: 3/2 dv^2 / room
  EXPECT_NEAR(f.time, 4.0 / f.acceleration, 1e-12);      // t_safe = dv / a_safe
  EXPECT_NEAR(f.distance, 0.5 * f.acceleration * f.time * f.time, 1e-12);
  EXPECT_NEAR(f.cost, 0.5 * 16.0, 1e-12);  // a_safe D_safe = dv^2 / 2
  // Mirror image: a leader at 4 m/s, 19 m ahead of the ego at 8 m/s; room 19 - 2 - 4 = 13 m.
  const SafeDynamics l = safe_dynamics(19.0 + half, 4.0, 4.5, 8.0, p);
  ASSERT_TRUE(l.pertinent);
  ASSERT_TRUE(l.feasible);
  EXPECT_NEAR(l.acceleration, -1.5 * 16.0 / 13.0, 1e-12);
  EXPECT_GT(l.time, 0.0);
  EXPECT_NEAR(l.cost, 8.0, 1e-12);
}

TEST(SafeDynamics, AnOpeningGapIsNotPertinent) {
  const LcmParams p;
  EXPECT_FALSE(safe_dynamics(20.0, 30.0, 4.5, 20.0, p).pertinent);   // leader pulling away
  EXPECT_FALSE(safe_dynamics(-20.0, 10.0, 4.5, 20.0, p).pertinent);  // follower falling back
  EXPECT_TRUE(safe_dynamics(-20.0, 10.0, 4.5, 20.0, p).feasible);
}

TEST(SafeDynamics, TheSingularAndIllPosedCasesAreInfeasibleNotInfinite) {
  LcmParams p;
  const double half = 0.5 * (p.ego_length + 4.5);
  // v_o t_s = gap - min_gap exactly: the seed's denominator is zero.
  const SafeDynamics zero = safe_dynamics(-(2.0 + 8.0 + half), 8.0, 4.5, 4.0, p);
  EXPECT_TRUE(zero.pertinent);
  EXPECT_FALSE(zero.feasible);
  EXPECT_TRUE(std::isfinite(zero.acceleration));
  // Beyond it (closing, inside the headway): the seed's a_safe would flip sign.
  EXPECT_FALSE(safe_dynamics(12.0, 20.0, 4.5, 25.0, p).feasible);
  // Overlapping or touching.
  EXPECT_FALSE(safe_dynamics(1.0, 25.0, 4.5, 25.0, p).feasible);
  EXPECT_FALSE(safe_dynamics(-(half + 1.0), 25.0, 4.5, 25.0, p).feasible);
  // Same speed but inside the safe headway: stays unsafe.
  EXPECT_FALSE(safe_dynamics(half + 10.0, 25.0, 4.5, 25.0, p).feasible);
  // Demanding more than max_acceleration.
  p.max_acceleration = 1.0;
  EXPECT_FALSE(safe_dynamics(-(19.0 + half), 8.0, 4.5, 4.0, p).feasible);
}

TEST(KeepsGapWhilePreparing, RejectsPassingThroughAVehicle) {
  const LcmParams p;
  // 20 m ahead, 3 m/s slower, ego accelerating 0.8 m/s^2 for 5 s: it would catch up by 25 m.
  EXPECT_FALSE(keeps_gap_while_preparing(20.0, 22.0, 4.5, 25.0, 0.8, 5.0, p));
  // The same leader at constant speed for 1 s: still 17 m ahead.
  EXPECT_TRUE(keeps_gap_while_preparing(20.0, 22.0, 4.5, 25.0, 0.0, 1.0, p));
  // A follower at the same speed while the ego brakes: it closes in.
  EXPECT_FALSE(keeps_gap_while_preparing(-12.0, 25.0, 4.5, 25.0, -0.8, 5.0, p));
  EXPECT_TRUE(keeps_gap_while_preparing(-12.0, 25.0, 4.5, 25.0, 0.8, 5.0, p));
}

TEST(RssMinSafeDistance, MatchesDefinition1AndIsMonotone) {
  const LcmParams p;
  // 25 + 1.75 + 28.5^2 / 8 - 25^2 / 16 [m]
  EXPECT_NEAR(rss_min_safe_distance(25.0, 25.0, p), 89.21875, 1e-9);
  EXPECT_NEAR(rss_min_safe_distance(0.0, 0.0, p), 3.28125, 1e-9);
  EXPECT_EQ(rss_min_safe_distance(10.0, 30.0, p), 0.0);  // a much faster front car: clamped at 0
  for (double v = 0.0; v < 40.0; v += 1.0) {
    EXPECT_LE(rss_min_safe_distance(v, 20.0, p), rss_min_safe_distance(v + 1.0, 20.0, p));
    EXPECT_GE(rss_min_safe_distance(20.0, v, p), rss_min_safe_distance(20.0, v + 1.0, p));
  }
}

TEST(KeepsRssDistance, ChecksEveryInstantOfTheChange) {
  LcmParams p;
  p.rss_other_accel = 0.0;  // everyone at constant speed for these known answers
  p.rss_ego_change_accel = 0.0;
  // Equal speeds 25 m/s, no preparation: RSS wants 89.2 m bumper to bumper.
  EXPECT_FALSE(keeps_rss_distance(30.0, 25.0, 4.5, 25.0, 0.0, 0.0, p));
  EXPECT_TRUE(keeps_rss_distance(150.0, 25.0, 4.5, 25.0, 0.0, 0.0, p));
  // Behind, the other car is the rear one: 35 m/s closing on 25 m/s needs 183 m.
  EXPECT_FALSE(keeps_rss_distance(-80.0, 35.0, 4.5, 25.0, 0.0, 0.0, p));
  EXPECT_TRUE(keeps_rss_distance(-300.0, 35.0, 4.5, 25.0, 0.0, 0.0, p));
  // Safe at the start (100 m ahead, 95.35 m gap) but a 20 m/s leader is 30 m closer at the end.
  EXPECT_TRUE(keeps_rss_distance(100.0, 25.0, 4.5, 25.0, 0.0, 0.0, p));
  EXPECT_FALSE(keeps_rss_distance(100.0, 20.0, 4.5, 25.0, 0.0, 0.0, p));
  // Braking 2 m/s^2 for 5 s behind a 30 m ahead equal-speed car opens the gap to 55 m at 15 m/s.
  EXPECT_TRUE(keeps_rss_distance(30.0, 25.0, 4.5, 25.0, -2.0, 5.0, p));
  // Disabled or not, the distance itself does not depend on rss_enabled (the recommender gates it).
  LcmParams off = p;
  off.rss_enabled = false;
  EXPECT_EQ(rss_min_safe_distance(25.0, 25.0, off), rss_min_safe_distance(25.0, 25.0, p));
}

TEST(KeepsRssDistance, TheDistanceMarginIsAskedBeyondTheRssMinimum) {
  LcmParams p;
  p.rss_other_accel = 0.0;  // constant speeds: the gap stays what it is now
  p.rss_ego_change_accel = 0.0;
  // Equal speeds 25 m/s: RSS wants 89.22 m bumper to bumper; this car leaves 89.72 m.
  const double offset = 89.21875 + 0.5 + 0.5 * (p.ego_length + 4.5);  // [m] centre to centre
  p.rss_distance_margin = 0.0;
  EXPECT_TRUE(keeps_rss_distance(offset, 25.0, 4.5, 25.0, 0.0, 0.0, p));
  p.rss_distance_margin = 0.4;
  EXPECT_TRUE(keeps_rss_distance(offset, 25.0, 4.5, 25.0, 0.0, 0.0, p));
  p.rss_distance_margin = 0.6;  // 0.5 m spare is less than the margin
  EXPECT_FALSE(keeps_rss_distance(offset, 25.0, 4.5, 25.0, 0.0, 0.0, p));
  // The same behind: a follower at equal speed 89.72 m back.
  EXPECT_FALSE(keeps_rss_distance(-offset, 25.0, 4.5, 25.0, 0.0, 0.0, p));
  p.rss_distance_margin = 0.0;
  EXPECT_TRUE(keeps_rss_distance(-offset, 25.0, 4.5, 25.0, 0.0, 0.0, p));
}

TEST(KeepsRssDistance, AnEgoThatSpedUpFallsBackToItsCruiseSpeed) {
  // 2 m/s^2 for 5 s from 20 m/s puts a 20 m/s car that was 30 m behind 55 m behind (50.35 m gap)
  // at 30 m/s, where RSS wants 34.5 m; holding 30 m/s the gap only grows. Braking back to 20 m/s
  // at 4 m/s^2 ends 62.85 m ahead of it at equal speeds, where RSS wants 65.75 m.
  LcmParams holds;
  holds.rss_other_accel = 0.0;
  holds.rss_ego_change_accel = 0.0;
  holds.rss_ego_return_decel = 0.0;
  LcmParams returns = holds;
  returns.rss_ego_return_decel = 4.0;
  EXPECT_TRUE(keeps_rss_distance(-30.0, 20.0, 4.5, 20.0, 2.0, 5.0, holds));
  EXPECT_FALSE(keeps_rss_distance(-30.0, 20.0, 4.5, 20.0, 2.0, 5.0, returns));
}

TEST(KeepsRssDistance, AssumesTheOtherAndTheEgoDriftTowardEachOther) {
  LcmParams still;
  still.rss_other_accel = 0.0;
  still.rss_ego_change_accel = 0.0;
  const LcmParams drifting;  // defaults: the other 0.3 m/s^2, the ego 1.0 m/s^2 toward each other
  // 150 m ahead at equal speeds is safe when nobody changes speed, not when they drift together:
  // after 6 s the ego does 31 m/s and the leader 23.2 m/s, 122 m apart where RSS wants 148 m.
  EXPECT_TRUE(keeps_rss_distance(150.0, 25.0, 4.5, 25.0, 0.0, 0.0, still));
  EXPECT_FALSE(keeps_rss_distance(150.0, 25.0, 4.5, 25.0, 0.0, 0.0, drifting));
  EXPECT_TRUE(keeps_rss_distance(250.0, 25.0, 4.5, 25.0, 0.0, 0.0, drifting));
  // Capped at its cruise speed + 2 m/s, the ego reaches 27 m/s, not 31: 150 m is enough.
  LcmParams capped = drifting;
  capped.rss_ego_speed_margin = 2.0;
  EXPECT_TRUE(keeps_rss_distance(150.0, 25.0, 4.5, 25.0, 0.0, 0.0, capped));
  // The same behind: the follower speeds up, the ego slows down.
  EXPECT_TRUE(keeps_rss_distance(-135.0, 25.0, 4.5, 25.0, 0.0, 0.0, still));
  EXPECT_FALSE(keeps_rss_distance(-135.0, 25.0, 4.5, 25.0, 0.0, 0.0, drifting));
  // Monotone: more drift never makes an unsafe change safe.
  for (double x = -300.0; x <= 300.0; x += 10.0) {
    if (!keeps_rss_distance(x, 24.0, 4.5, 25.0, 0.0, 2.0, still)) {
      EXPECT_FALSE(keeps_rss_distance(x, 24.0, 4.5, 25.0, 0.0, 2.0, drifting)) << x;
    }
  }
}

}  // namespace
}  // namespace surround::lcm

namespace surround::lcm {
namespace {

TEST(EgoIdm, HoldsItsCruiseSpeedOnAFreeRoadAndBrakesBehindACloseSlowLeader) {
  const LcmParams p;
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NEAR(ego_idm_acceleration(25.0, 25.0, inf, 0.0, p), 0.0, 1e-12);
  EXPECT_NEAR(ego_idm_acceleration(0.0, 25.0, inf, 0.0, p), p.ego_idm_max_accel, 1e-12);
  EXPECT_LT(ego_idm_acceleration(30.0, 25.0, inf, 0.0, p), -1.0);  // above its cruise speed
  // 25 m/s, 20 m behind a 20 m/s car: the desired gap (2 + 35 + ~37 m) is far larger: brakes hard.
  EXPECT_LT(ego_idm_acceleration(25.0, 25.0, 20.0, 20.0, p), -p.ego_idm_comfortable_decel);
  EXPECT_GE(ego_idm_acceleration(25.0, 25.0, 0.01, 0.0, p), -p.ego_idm_max_decel);
  // Farther away it matters less.
  EXPECT_LT(ego_idm_acceleration(25.0, 30.0, 40.0, 25.0, p), ego_idm_acceleration(25.0, 30.0, 80.0, 25.0, p));
}

// The fixed drift assumes the ego slows down 1 m/s^2 toward a follower for the whole change; a
// car-following ego at its cruise speed keeps it (up to the model error), so the same follower
// 135 m behind is fine; an ego whose cruise speed is lower does slow down, and is not.
TEST(KeepsRssDistance, TheEgoAsItsOwnIdmDriverKeepsItsCruiseSpeed) {
  LcmParams drift;  // the fixed drift
  drift.rss_ego_idm = false;
  LcmParams idm = drift;
  idm.rss_ego_idm = true;
  EgoDriver at_cruise;
  at_cruise.cruise_speed = 25.0;
  EXPECT_FALSE(keeps_rss_distance(-135.0, 25.0, 4.5, 25.0, 0.0, 0.0, drift, &at_cruise));  // rss_ego_idm off
  EXPECT_TRUE(keeps_rss_distance(-135.0, 25.0, 4.5, 25.0, 0.0, 0.0, idm, &at_cruise));
  EXPECT_FALSE(keeps_rss_distance(-135.0, 25.0, 4.5, 25.0, 0.0, 0.0, idm, nullptr));  // no driver: the drift
  EgoDriver slower = at_cruise;
  slower.cruise_speed = 15.0;
  EXPECT_FALSE(keeps_rss_distance(-135.0, 25.0, 4.5, 25.0, 0.0, 0.0, idm, &slower));
  // Braking 2 m/s^2 for 3 s to fall in 130 m in front of a 22 m/s follower: the IDM ego returns
  // toward 25 m/s, which the drift model (slowing on to 13 m/s) does not allow.
  EXPECT_TRUE(keeps_rss_distance(-130.0, 22.0, 4.5, 25.0, -2.0, 3.0, idm, &at_cruise));
  EXPECT_FALSE(keeps_rss_distance(-130.0, 22.0, 4.5, 25.0, -2.0, 3.0, drift, &at_cruise));
}

TEST(KeepsRssDistance, TheIdmEgoIsHeldBackByTheVehicleItFollows) {
  LcmParams idm;
  idm.rss_ego_idm = true;
  EgoDriver free_road;
  free_road.cruise_speed = 25.0;
  EgoDriver behind_slow = free_road;
  behind_slow.leaders[0] = {40.0, 15.0, 4.5};  // a 15 m/s car 40 m ahead
  behind_slow.leader_count = 1;
  EXPECT_TRUE(keeps_rss_distance(-135.0, 25.0, 4.5, 25.0, 0.0, 0.0, idm, &free_road));
  EXPECT_FALSE(keeps_rss_distance(-135.0, 25.0, 4.5, 25.0, 0.0, 0.0, idm, &behind_slow));
  // A leader checked itself pulls a faster ego toward it only as its IDM does: 150 m ahead at
  // equal speeds is safe (the drift model's 31 m/s ego is not).
  EXPECT_TRUE(keeps_rss_distance(150.0, 25.0, 4.5, 25.0, 0.0, 0.0, idm, &free_road));
  // But an ego whose cruise speed is well above closes in on it.
  EgoDriver eager = free_road;
  eager.cruise_speed = 35.0;
  EXPECT_FALSE(keeps_rss_distance(120.0, 25.0, 4.5, 25.0, 0.0, 0.0, idm, &eager));
  // More model error never makes an unsafe change safe.
  LcmParams wider = idm;
  wider.rss_ego_model_error = 1.0;
  for (double x = -300.0; x <= 300.0; x += 10.0) {
    if (!keeps_rss_distance(x, 24.0, 4.5, 25.0, 0.0, 2.0, idm, &free_road)) {
      EXPECT_FALSE(keeps_rss_distance(x, 24.0, 4.5, 25.0, 0.0, 2.0, wider, &free_road)) << x;
    }
  }
}

}  // namespace
}  // namespace surround::lcm
