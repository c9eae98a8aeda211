// rss_track_sigmas and rss_track_acceleration: the RSS check from the track's uncertainty and its
// estimated acceleration (opt-in, docs/lcm_eval.md "Session 7").
#include <gtest/gtest.h>

#include "core/dpdm/dpdm_scene.hpp"
#include "core/lcm/scene_params.hpp"
#include "surround/lcm/recommender.hpp"

namespace surround::lcm {
namespace {

using dpdm::testing::make_car;
using dpdm::testing::three_lanes;

constexpr TimestampNs kStep = 100'000'000;  // [ns] 10 Hz
constexpr double kSpeed = 25.0;             // [m/s]

// Constant speeds, no drift, fully observed: only what the test sets moves the prediction.
LcmParams exact() { return testing::fully_observed_constant_speed(); }

// A right-lane follower 100 m behind at the ego's speed: the RSS distance at 25 m/s is 89 m, so a
// change now is feasible with the track taken as exact.
TrackedObject follower(double speed_variance) {
  TrackedObject o = make_car(7, 3.7, -100.0 + 1.4, kSpeed);
  o.covariance = Eigen::Matrix4d::Identity() * 0.01;
  o.covariance(3, 3) = speed_variance;  // vz [m^2/s^2]
  return o;
}

dpdm::DrivabilityMap settled(const std::vector<TrackedObject>& objects) {
  auto map = dpdm::DrivabilityMap::create({});
  EXPECT_TRUE(map.ok());
  const auto lanes = three_lanes(MarkingType::kDashed, MarkingType::kDashed);
  for (int k = 0; k < 30; ++k) EXPECT_TRUE(map->update(k * kStep, lanes, objects, kSpeed, 0.0).ok());
  return std::move(map).value();
}

bool change_now_feasible(const dpdm::DrivabilityMap& map, const LcmParams& p, const ManeuverContext& context = {}) {
  return plan_maneuvers(map, kSpeed, p, context)[1].forward.cells[1][0].feasible;
}

TEST(TrackUncertainty, AnUncertainSpeedMakesTheChangeInfeasibleOnlyWithTrackSigmas) {
  const dpdm::DrivabilityMap sure = settled({follower(0.0001)});
  const dpdm::DrivabilityMap unsure = settled({follower(1.0)});  // sigma_vz 1 m/s
  LcmParams p = exact();
  EXPECT_TRUE(change_now_feasible(sure, p));
  EXPECT_TRUE(change_now_feasible(unsure, p));  // off: the covariance is ignored
  p.rss_track_sigmas = 3.0;
  EXPECT_TRUE(change_now_feasible(sure, p));     // 3 x 0.01 m/s changes nothing
  EXPECT_FALSE(change_now_feasible(unsure, p));  // 3 m/s faster: 18 m closer after 6 s
}

TEST(TrackUncertainty, AFollowerSpeedingUpBlocksTheChangeOnlyWithTrackAcceleration) {
  const dpdm::DrivabilityMap map = settled({follower(0.0001)});
  auto speeding_up = TrackAccelerations::create(1.0, 5);
  auto slowing = TrackAccelerations::create(1.0, 5);
  ASSERT_TRUE(speeding_up.ok() && slowing.ok());
  for (int k = 0; k <= 10; ++k) {
    TrackedObject up = follower(0.0001), down = follower(0.0001);
    up.velocity.y() = kSpeed - 1.0 + 0.1 * k;  // +1 m/s^2, at 25 m/s now
    down.velocity.y() = kSpeed + 1.0 - 0.1 * k;
    speeding_up->update(k * kStep, {up});
    slowing->update(k * kStep, {down});
  }
  ASSERT_NEAR(*speeding_up->acceleration(7), 1.0, 1e-9);
  ManeuverContext up, down;
  up.track_accelerations = &*speeding_up;
  down.track_accelerations = &*slowing;
  LcmParams p = exact();
  EXPECT_TRUE(change_now_feasible(map, p, up));  // off: the estimate is ignored
  p.rss_track_acceleration = true;
  EXPECT_FALSE(change_now_feasible(map, p, up));   // 18 m closer after 6 s
  EXPECT_TRUE(change_now_feasible(map, p, down));
  EXPECT_TRUE(change_now_feasible(map, p));        // no estimates: constant speed
}

}  // namespace
}  // namespace surround::lcm
