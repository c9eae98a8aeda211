#include "surround/lcm/recommender.hpp"

#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "core/dpdm/dpdm_scene.hpp"
#include "core/lcm/scene_params.hpp"

namespace surround::lcm {
namespace {

using dpdm::testing::make_boundary;
using dpdm::testing::make_car;
using dpdm::testing::mirrored;
using dpdm::testing::three_lanes;

constexpr TimestampNs kStep = 100'000'000;  // [ns] 10 Hz

struct Scene {
  std::vector<LaneBoundary> lanes = three_lanes(MarkingType::kDashed, MarkingType::kDashed);
  std::vector<TrackedObject> objects;
  double ego_speed = 25.0;  // [m/s]
  double ego_yaw_rate = 0.0;
};

// The map after `frames` identical updates (P(D) settled).
dpdm::DrivabilityMap settled_map(const Scene& scene, int frames = 30, const dpdm::DpdmParams& params = {}) {
  auto map = dpdm::DrivabilityMap::create(params);
  EXPECT_TRUE(map.ok());
  for (int k = 0; k < frames; ++k) {
    EXPECT_TRUE(map->update(k * kStep, scene.lanes, scene.objects, scene.ego_speed, scene.ego_yaw_rate).ok());
  }
  return std::move(map).value();
}

std::string describe(const ManeuverPlan& plan) {
  std::ostringstream os;
  os << "valid " << plan.valid << " cost " << plan.cost << " a " << plan.acceleration << " t " << plan.timing
     << " offset " << plan.target_offset << "\n";
  for (int i = 0; i < 2; ++i) {
    os << (i == 0 ? "  ego:    " : "  target: ");
    for (std::size_t j = 0; j < plan.cells[i].size(); ++j) {
      os << plan.cells[i][j].local << (plan.cells[i][j].feasible ? "" : "!") << " ";
    }
    os << "\n";
  }
  return os.str();
}

// Most scenes here test the DP and the cost terms: fully observed (no unseen vehicle assumed at the
// edge of the sensors' reach) and predicted at constant speed (no drift margins, no follower
// pulling out). The margins have
// tests of their own below and in cost_terms_test.cpp.
LcmParams nominal() {
  LcmParams p = testing::fully_observed_constant_speed();
  p.preparation_time_step = 0.0;  // Algorithm 2's one preparation time (quicker_preparation_test.cpp)
  return p;
}

bool path_contains(const std::vector<PathCell>& path, int lane, int row) {
  for (const PathCell& c : path) {
    if (c.lane == lane && c.row == row) return true;
  }
  return false;
}

TEST(Recommender, AnEmptyRoadGivesConstantVelocityChangesNowOnBothSides) {
  const dpdm::DrivabilityMap map = settled_map(Scene{});
  const std::vector<Recommendation> r = recommend(map, 25.0, nominal());
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].side, Side::kLeft);
  EXPECT_EQ(r[1].side, Side::kRight);
  for (const Recommendation& rec : r) {
    EXPECT_TRUE(rec.valid);
    EXPECT_EQ(rec.kind, ManeuverKind::kLaneChange);
    EXPECT_EQ(rec.acceleration, 0.0);
    EXPECT_EQ(rec.timing, 0.0);
    EXPECT_EQ(rec.target_row, map.ego_row());
    EXPECT_LT(rec.cost, 5.0);
  }
}

// The seed's Fig. 7.7: a merge with no vehicles; the left boundary is solid, then dashed.
TEST(Recommender, ASolidBoundaryBlocksTheMergeUntilItTurnsDashed) {
  auto map = dpdm::DrivabilityMap::create({});
  ASSERT_TRUE(map.ok());
  const LcmParams params = nominal();
  ManeuverContext merge;
  merge.merge_side = Side::kLeft;
  merge.ego_lane_end = 150.0;  // [m] far enough not to matter here
  int first_valid = -1;
  for (int k = 0; k < 60; ++k) {
    const bool dashed = k >= 30;
    const auto lanes = three_lanes(dashed ? MarkingType::kDashed : MarkingType::kSolid, MarkingType::kSolid);
    ASSERT_TRUE(map->update(k * kStep, lanes, {}, 22.0, 0.0).ok());
    const auto plans = plan_maneuvers(*map, 22.0, params, merge);
    const Recommendation& left = plans[0].best;
    EXPECT_EQ(left.kind, ManeuverKind::kMerge);
    EXPECT_EQ(plans[1].best.kind, ManeuverKind::kLaneChange);
    EXPECT_FALSE(plans[1].best.valid) << k;  // the right boundary stays solid
    if (!dashed) {
      EXPECT_FALSE(left.valid) << k;
      EXPECT_FALSE(plans[0].crossing_allowed);
      // As in Fig. 7.7(a) the cost itself is high once P(D) of the left cells has dropped.
      if (k >= 3) {
        EXPECT_GT(left.cost, params.max_valid_cost) << k;
      }
    } else if (left.valid && first_valid < 0) {
      first_valid = k;
    }
    if (first_valid >= 0) {
      EXPECT_TRUE(left.valid) << k;
      EXPECT_EQ(left.acceleration, 0.0);  // Fig. 7.7(c): a constant-velocity merge
      EXPECT_EQ(left.timing, 0.0);
      EXPECT_EQ(left.target_row, map->ego_row());
      EXPECT_LT(left.cost, 20.0);
    }
  }
  ASSERT_GE(first_valid, 30);
  EXPECT_LE(first_valid, 32);  // P(D) recovers within a couple of frames
}

TEST(Recommender, TheDpFindsTheOvertakingPathAroundASlowerCarAheadInTheEgoLane) {
  Scene scene;
  scene.objects = {make_car(1, 0.0, 12.0, 22.0)};  // z 9.75 .. 14.25: rows ego + 1, ego + 2
  const dpdm::DrivabilityMap map = settled_map(scene);
  const auto plans = plan_maneuvers(map, 25.0, nominal());
  const int ego = map.ego_row();
  for (const SidePlan& side : plans) {
    const ManeuverPlan& fwd = side.forward;
    SCOPED_TRACE(describe(fwd));
    EXPECT_TRUE(fwd.valid);
    EXPECT_EQ(fwd.target_offset, 0);  // change now, then pass it in the adjacent lane
    // Past the car, the cheapest way into the target lane is to switch before it and drive on in
    // the target lane, never through its cells.
    for (int j = 3; j <= 4; ++j) {
      EXPECT_FALSE(fwd.switched_at[j]) << j;
      const std::vector<PathCell> path = fwd.path_to(j);
      ASSERT_FALSE(path.empty());
      EXPECT_FALSE(path_contains(path, 0, ego + 1));
      EXPECT_FALSE(path_contains(path, 0, ego + 2));
      EXPECT_EQ(path.front().lane, 0);
      EXPECT_EQ(path.front().row, ego);
      EXPECT_EQ(path.back().lane, side.side == Side::kLeft ? -1 : 1);
      EXPECT_EQ(path.back().row, ego + j);
      EXPECT_LT(fwd.cumulative[1][j], nominal().infeasible_cost);
    }
    EXPECT_GE(fwd.cumulative[0][2], nominal().infeasible_cost);  // through the car: infeasible
  }
}

TEST(Recommender, TheDpFindsTheUndertakingPathAroundACarBehindInTheEgoLane) {
  Scene scene;
  scene.objects = {make_car(1, 0.0, -9.0, 25.0)};  // z -11.25 .. -6.75: rows ego - 3, ego - 2
  const dpdm::DrivabilityMap map = settled_map(scene);
  const auto plans = plan_maneuvers(map, 25.0, nominal());
  const int ego = map.ego_row();
  for (const SidePlan& side : plans) {
    const ManeuverPlan& back = side.rearward;
    SCOPED_TRACE(describe(back));
    for (int j = 3; j <= 4; ++j) {
      EXPECT_FALSE(back.switched_at[j]) << j;
      const std::vector<PathCell> path = back.path_to(j);
      ASSERT_FALSE(path.empty());
      EXPECT_FALSE(path_contains(path, 0, ego - 2));
      EXPECT_FALSE(path_contains(path, 0, ego - 3));
      EXPECT_EQ(path.back().row, ego - j);
      EXPECT_LT(back.cumulative[1][j], nominal().infeasible_cost);
    }
  }
}

// Where the car sits in the target lane relative to the ego when the lane change starts.
double offset_when_changing(const TrackedObject& car, const Recommendation& r, double ego_speed, double cell_length) {
  const LcmParams p = nominal();
  return car.position.y() - p.ego_centre_z + (car.velocity.y() - ego_speed) * r.timing -
         (r.target_row - dpdm::DpdmParams{}.rows_behind) * cell_length;
}

TEST(Recommender, OvertakesASlowerCarBesideTheEgo) {
  Scene scene;
  // 3 m/s slower, 25 m behind: beside the ego RSS (66 m at 22/25 m/s) would leave no change within
  // max_valid_cost; from here it is behind at the RSS distance after a 15 m forward preparation.
  const TrackedObject slower = make_car(1, -3.7, 1.4 - 25.0, 22.0);
  scene.objects = {slower};
  const dpdm::DrivabilityMap map = settled_map(scene);
  const auto plans = plan_maneuvers(map, 25.0, nominal());
  const SidePlan& left = plans[0];
  SCOPED_TRACE(describe(left.forward));
  EXPECT_FALSE(left.forward.cells[1][0].feasible);  // right beside it: no
  ASSERT_TRUE(left.best.valid);
  EXPECT_GT(left.best.acceleration, 0.0);
  EXPECT_GT(left.best.target_row, map.ego_row());
  EXPECT_LT(offset_when_changing(slower, left.best, 25.0, map.cell_length()), 0.0);  // it ends behind
  EXPECT_TRUE(plans[1].best.valid);  // the right lane is empty
  EXPECT_EQ(plans[1].best.acceleration, 0.0);
}

TEST(Recommender, SpeedingUpToChangeIsCheckedAgainstTheEgoLaneLeaderChangingToo) {
  // The overtaking scene above plus an ego-lane leader 110 m ahead at 24 m/s: accelerating past the
  // slower car closes in on that leader, which may change into the same lane meanwhile; with
  // rss_leader_may_change no accelerating manoeuvre to the left is valid. Constant-speed changes to
  // the right are not affected.
  Scene scene;
  scene.objects = {make_car(1, -3.7, 1.4 - 25.0, 22.0), make_car(2, 0.0, 1.4 + 110.0, 24.0)};
  const dpdm::DrivabilityMap map = settled_map(scene);
  const auto without = plan_maneuvers(map, 25.0, nominal());
  SCOPED_TRACE(describe(without[0].forward));
  ASSERT_TRUE(without[0].best.valid);
  ASSERT_GT(without[0].best.acceleration, 0.0);
  LcmParams watch_leader = nominal();
  watch_leader.rss_leader_may_change = true;
  const auto with = plan_maneuvers(map, 25.0, watch_leader);
  SCOPED_TRACE(describe(with[0].forward));
  EXPECT_FALSE(with[0].best.valid && with[0].best.acceleration > 0.0);
  EXPECT_EQ(with[1].best.valid, without[1].best.valid);
  EXPECT_EQ(with[1].best.acceleration, without[1].best.acceleration);
}

TEST(Recommender, FallsInBehindAFasterCarBesideTheEgo) {
  Scene scene;
  // 3 m/s faster, 25 m ahead (the mirror of the slower car above, for RSS).
  const TrackedObject faster = make_car(1, 3.7, 1.4 + 25.0, 28.0);
  scene.objects = {faster};
  const dpdm::DrivabilityMap map = settled_map(scene);
  const auto plans = plan_maneuvers(map, 25.0, nominal());
  const SidePlan& right = plans[1];
  SCOPED_TRACE(describe(right.rearward));
  ASSERT_TRUE(right.rearward.valid);
  EXPECT_LT(right.rearward.acceleration, 0.0);
  EXPECT_LT(right.rearward.target_row, map.ego_row());
  ASSERT_TRUE(right.best.valid);
  EXPECT_GT(offset_when_changing(faster, right.best, 25.0, map.cell_length()), 0.0);  // it ends ahead
}

TEST(Recommender, SlowingDownToFallInIsCheckedAgainstTheEgoLaneFollowerPullingOut) {
  // The scene above plus an ego-lane follower 60 m behind at the ego's speed: braking to fall in
  // behind the faster car invites the follower to pull out into that very lane (the simulator's
  // MOBIL drivers do), so with rss_follower_may_pass no braking manoeuvre is valid.
  Scene scene;
  scene.objects = {make_car(1, 3.7, 1.4 + 25.0, 28.0), make_car(2, 0.0, 1.4 - 60.0, 25.0)};
  const dpdm::DrivabilityMap map = settled_map(scene);
  LcmParams ignore_follower = nominal();
  ignore_follower.rss_follower_may_pass = false;
  const SidePlan without = plan_maneuvers(map, 25.0, ignore_follower)[1];
  SCOPED_TRACE(describe(without.rearward));
  ASSERT_TRUE(without.rearward.valid);
  EXPECT_LT(without.rearward.acceleration, 0.0);
  LcmParams watch_follower = nominal();
  watch_follower.rss_follower_may_pass = true;
  const SidePlan with = plan_maneuvers(map, 25.0, watch_follower)[1];
  SCOPED_TRACE(describe(with.rearward));
  EXPECT_FALSE(with.rearward.valid);
  EXPECT_FALSE(with.best.valid && with.best.acceleration < 0.0);
  // Without a follower the rule changes nothing.
  Scene alone;
  alone.objects = {scene.objects[0]};
  EXPECT_TRUE(plan_maneuvers(settled_map(alone), 25.0, watch_follower)[1].rearward.valid);
}

TEST(Recommender, AFasterFollowerAtUrbanSpeedAsksForAcceleration) {
  // The seed's Fig. 7.11: a car approaching from behind in the left lane. A known answer of Eq. 7.12
  // alone: RSS (22 m at 8 m/s) forbids every gap with TTC < 5 s here, so it is off.
  Scene scene;
  LcmParams p = nominal();
  p.rss_enabled = false;
  const double half = 0.5 * (p.ego_length + 4.5);
  scene.ego_speed = 4.0;
  scene.objects = {make_car(1, -3.7, p.ego_centre_z - (19.0 + half), 8.0)};  // 19 m gap, closing 4 m/s
  const dpdm::DrivabilityMap map = settled_map(scene);
  const auto plans = plan_maneuvers(map, 4.0, p);
  const Recommendation& left = plans[0].best;
  SCOPED_TRACE(describe(plans[0].forward));
  ASSERT_TRUE(left.valid);
  EXPECT_EQ(left.target_row, map.ego_row());
  EXPECT_NEAR(left.acceleration, 1.5 * 16.0 / 9.0, 1e-9);  // Eq. 7.12
  EXPECT_NEAR(left.timing, 4.0 / left.acceleration, 1e-9);
  EXPECT_GT(left.cost, 8.0 - 1e-9);  // includes the dynamics cost dv^2 / 2
}

// A left-lane car `ahead` [m] (centre to centre) at `speed`: the left recommendation, RSS on or off.
Recommendation left_with_car(double ahead, double speed, bool rss) {
  Scene scene;
  const LcmParams defaults = nominal();
  scene.objects = {make_car(1, -3.7, defaults.ego_centre_z + ahead, speed)};
  const dpdm::DrivabilityMap map = settled_map(scene);
  EXPECT_EQ(map.objects().size(), 1u);
  if (!map.objects().empty()) {
    EXPECT_EQ(map.objects()[0].lane, -1);
  }
  LcmParams p = nominal();
  p.rss_enabled = rss;
  const auto plans = plan_maneuvers(map, 25.0, p);
  EXPECT_TRUE(plans[1].best.valid);  // the right lane is empty
  return plans[0].best;
}

TEST(Recommender, RssForbidsACarThirtyMetresAheadAtEqualSpeedButNotOneAt150) {
  // At 25 m/s RSS wants 89.2 m bumper to bumper; 30 m centre to centre is a 25.35 m gap.
  EXPECT_FALSE(left_with_car(30.0, 25.0, true).valid);
  EXPECT_TRUE(left_with_car(150.0, 25.0, true).valid);
  EXPECT_TRUE(left_with_car(150.0, 25.0, false).valid);
}

TEST(Recommender, RssForbidsChangingInFrontOfACarClosingFastFromBehind) {
  // 80 m behind at 35 m/s: TTC 7.5 s > tau, so Eq. 7.12 ignores it; RSS wants 183 m.
  EXPECT_TRUE(left_with_car(-80.0, 35.0, false).valid);
  EXPECT_FALSE(left_with_car(-80.0, 35.0, true).valid);
  EXPECT_TRUE(left_with_car(-300.0, 35.0, true).valid);
}

TEST(Recommender, AMirroredSceneGivesMirroredRecommendations) {
  std::mt19937 rng(10);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int valid = 0, invalid = 0;
  for (int n = 0; n < 40; ++n) {
    Scene scene;
    const MarkingType kinds[] = {MarkingType::kSolid, MarkingType::kDashed, MarkingType::kBottsDots};
    scene.lanes = three_lanes(kinds[n % 3], kinds[(n / 3) % 3], 3.4 + 0.5 * u(rng), 0.04 * u(rng) - 0.02,
                              2e-3 * u(rng) - 1e-3, 2e-5 * u(rng) - 1e-5);
    scene.ego_speed = 5.0 + 25.0 * u(rng);
    scene.ego_yaw_rate = 0.1 * u(rng) - 0.05;
    const int count = static_cast<int>(8 * u(rng));
    for (int i = 0; i < count; ++i) {
      const double lane = std::floor(5 * u(rng)) - 2;
      scene.objects.push_back(make_car(i + 1, 3.6 * lane + 0.6 * u(rng) - 0.3, 80 * u(rng) - 40,
                                       scene.ego_speed + 10 * u(rng) - 5));
      scene.objects.back().heading = 0.04 * u(rng) - 0.02;
    }
    Scene mirror = scene;
    mirror.lanes = mirrored(scene.lanes);
    mirror.objects = mirrored(scene.objects);
    mirror.ego_yaw_rate = -scene.ego_yaw_rate;
    const dpdm::DrivabilityMap a = settled_map(scene, 10);
    const dpdm::DrivabilityMap b = settled_map(mirror, 10);
    const auto ra = plan_maneuvers(a, scene.ego_speed, nominal());
    const auto rb = plan_maneuvers(b, scene.ego_speed, nominal());
    for (int s = 0; s < 2; ++s) {
      const Recommendation& x = ra[s].best;
      const Recommendation& y = rb[1 - s].best;
      SCOPED_TRACE("scene " + std::to_string(n) + " side " + std::to_string(s));
      EXPECT_NE(x.side, y.side);
      EXPECT_EQ(x.valid, y.valid);
      EXPECT_NEAR(x.cost, y.cost, 1e-9 * std::max(1.0, std::abs(x.cost)));
      EXPECT_NEAR(x.acceleration, y.acceleration, 1e-9);
      EXPECT_NEAR(x.timing, y.timing, 1e-9);
      EXPECT_EQ(x.target_row, y.target_row);
      (x.valid ? valid : invalid)++;
    }
  }
  EXPECT_GT(valid, 10);  // the scenes exercise both outcomes
  EXPECT_GT(invalid, 10);
}

TEST(Recommender, TheEgoLaneEndingForcesTheMergeBeforeIt) {
  Scene scene;
  scene.objects = {make_car(1, -3.7, 1.4, 25.0)};  // beside the ego, same speed: no change now
  ManeuverContext merge;
  merge.merge_side = Side::kLeft;
  const dpdm::DrivabilityMap map = settled_map(scene);
  const auto open_road = plan_maneuvers(map, 25.0, nominal(), merge);
  merge.ego_lane_end = 5.0;  // [m] the on-ramp ends 5 m ahead of the rear axle
  const auto ending = plan_maneuvers(map, 25.0, nominal(), merge);
  EXPECT_EQ(ending[0].kind, ManeuverKind::kMerge);
  // Cells of the ego lane past its end cost the full spatial cost K.
  EXPECT_GE(ending[0].forward.cells[0][1].spatial, 100.0 - 1e-9);
  EXPECT_LT(open_road[0].forward.cells[0][1].spatial, 10.0);
  EXPECT_GE(ending[0].forward.cost, open_road[0].forward.cost);
}

TEST(Recommender, WithoutAnAdjacentLaneOrASaneSpeedNothingIsValid) {
  dpdm::DpdmParams one_lane;
  one_lane.lanes = 1;
  const dpdm::DrivabilityMap narrow = settled_map(Scene{}, 5, one_lane);
  for (const Recommendation& r : recommend(narrow, 25.0, nominal())) EXPECT_FALSE(r.valid);
  const dpdm::DrivabilityMap map = settled_map(Scene{}, 5);
  for (const Recommendation& r : recommend(map, std::nan(""), nominal())) EXPECT_FALSE(r.valid);
  auto fresh = dpdm::DrivabilityMap::create({});
  for (const Recommendation& r : recommend(*fresh, 25.0, nominal())) EXPECT_FALSE(r.valid);  // never updated
}

TEST(Recommender, AnUnobservedTargetLaneIsNotAssumedEmpty) {
  // 25 m/s on an empty road: with the default reach (80 m behind) an unseen car closing at 2 m/s
  // could be within the RSS distance, so no change is proven safe; a 1000 m reach proves it.
  const dpdm::DrivabilityMap map = settled_map(Scene{});
  LcmParams far = LcmParams{};
  far.observed_range_ahead = far.observed_range_behind = 1000.0;
  for (const Recommendation& r : recommend(map, 25.0, LcmParams{})) EXPECT_FALSE(r.valid);
  for (const Recommendation& r : recommend(map, 25.0, far)) EXPECT_TRUE(r.valid);
  // At 6 m/s the default reach is enough.
  const dpdm::DrivabilityMap slow = settled_map(Scene{.ego_speed = 6.0});
  for (const Recommendation& r : recommend(slow, 6.0, LcmParams{})) EXPECT_TRUE(r.valid);
}

TEST(Recommender, ASeenVehicleShieldsTheEgoFromUnseenOnesBeyondIt) {
  // 12 m/s, default reach, the fixed drift margins. Left: a slower car 70 m behind and a faster one
  // 98 m ahead, both far enough; an unseen car beyond either would have to pass through it. Right:
  // nothing seen, so an unseen car 80 m behind closing at 2 m/s is assumed, and with the ego
  // drifting 1 m/s^2 slower it could come too close.
  Scene scene;
  scene.ego_speed = 12.0;
  LcmParams p;
  p.rss_ego_idm = false;
  scene.objects = {make_car(1, -3.7, p.ego_centre_z - 70.0, 10.0), make_car(2, -3.7, p.ego_centre_z + 98.0, 15.0)};
  const dpdm::DrivabilityMap map = settled_map(scene);
  const auto plans = plan_maneuvers(map, 12.0, p);
  EXPECT_TRUE(plans[0].best.valid) << describe(plans[0].forward);
  EXPECT_FALSE(plans[1].best.valid) << describe(plans[1].forward);
}

TEST(Recommender, AVehicleDriftingIntoTheTargetLaneCountsThere) {
  // A car two lanes to the right, level with the ego, drifting left at 0.6 m/s: it may be in the
  // right lane by the time the ego gets there, so changing right now is not valid; still in its
  // lane (no drift) it does not matter.
  Scene scene;
  scene.lanes = three_lanes(MarkingType::kDashed, MarkingType::kDashed);
  scene.ego_speed = 12.0;
  const LcmParams p = nominal();
  TrackedObject car = make_car(1, 7.4, p.ego_centre_z, 12.0);
  scene.objects = {car};
  const auto still = plan_maneuvers(settled_map(scene), 12.0, p);
  car.velocity.x() = -0.6;
  scene.objects = {car};
  const auto drifting = plan_maneuvers(settled_map(scene), 12.0, p);
  ASSERT_TRUE(still[1].lane_exists);
  EXPECT_TRUE(still[1].forward.cells[1][0].feasible) << describe(still[1].forward);
  EXPECT_EQ(still[1].best.timing, 0.0);  // change now
  EXPECT_FALSE(drifting[1].forward.cells[1][0].feasible) << describe(drifting[1].forward);
  EXPECT_FALSE(drifting[1].best.valid && drifting[1].best.timing == 0.0);  // not right now
  EXPECT_TRUE(drifting[0].best.valid);  // the left side does not care
}

// The cell beside the ego on the right, for a car two lanes right level with the ego drifting left
// at `lateral_speed` [m/s] (its side 0.95 m from the right lane's edge), with lane_entry_time [s].
bool right_beside_feasible(double lateral_speed, double lane_entry_time) {
  Scene scene;
  scene.ego_speed = 12.0;
  LcmParams p = nominal();
  p.lane_entry_time = lane_entry_time;
  TrackedObject car = make_car(1, 7.4, p.ego_centre_z, 12.0);
  car.velocity.x() = lateral_speed;
  scene.objects = {car};
  const auto plans = plan_maneuvers(settled_map(scene), 12.0, p);
  EXPECT_TRUE(plans[0].best.valid);  // the left side does not care
  return plans[1].forward.cells[1][0].feasible;
}

TEST(Recommender, AVehicleSlowlyDriftingTowardTheTargetLaneIsItsOccupantWithinTheLaneEntryTime) {
  // 0.15 m/s is below lane_entry_speed (0.3): only the time-to-line-crossing rule sees it, 0.95 m
  // in 6.3 s, within an 8 s horizon but not a 5 s one.
  EXPECT_TRUE(right_beside_feasible(-0.15, 0.0));
  EXPECT_FALSE(right_beside_feasible(-0.15, 8.0));
  EXPECT_TRUE(right_beside_feasible(-0.15, 5.0));
  // Driving straight, drifting slower than lane_entry_time_min_speed, or away: not an occupant.
  EXPECT_TRUE(right_beside_feasible(0.0, 8.0));
  EXPECT_TRUE(right_beside_feasible(-0.05, 8.0));
  EXPECT_TRUE(right_beside_feasible(+0.15, 8.0));
}

TEST(Recommender, AnEgoLaneFollowerDriftingTowardTheTargetLaneIsCheckedThere) {
  // The ego-lane follower 40 m behind at the ego's speed, no follower-may-pass rule: straight it
  // does not matter to the left lane; drifting left at 0.15 m/s (side 0.95 m from the line, 6.3 s)
  // it is RSS-checked as a left-lane vehicle and too close (RSS wants ~60 m at 20 m/s).
  Scene scene;
  scene.ego_speed = 20.0;
  LcmParams p = nominal();
  p.lane_entry_time = 8.0;
  TrackedObject car = make_car(1, 0.0, p.ego_centre_z - 40.0, 20.0);
  scene.objects = {car};
  const auto straight = plan_maneuvers(settled_map(scene), 20.0, p);
  car.velocity.x() = -0.15;
  scene.objects = {car};
  const auto drifting = plan_maneuvers(settled_map(scene), 20.0, p);
  EXPECT_TRUE(straight[0].forward.cells[1][0].feasible) << describe(straight[0].forward);
  EXPECT_FALSE(drifting[0].forward.cells[1][0].feasible) << describe(drifting[0].forward);
  EXPECT_TRUE(drifting[1].forward.cells[1][0].feasible) << describe(drifting[1].forward);  // away from the right
}

// Left forward cells of the first row beyond the ego's that `before` finds feasible and `after` does not;
// every cell `after` finds feasible must be feasible in `before` too (the change only ever removes cells).
int cells_made_infeasible(const std::array<SidePlan, 2>& before, const std::array<SidePlan, 2>& after) {
  int blocked = 0;
  for (std::size_t j = 1; j < before[0].forward.cells[1].size(); ++j) {
    const bool was = before[0].forward.cells[1][j].feasible;
    const bool is = after[0].forward.cells[1][j].feasible;
    EXPECT_TRUE(was || !is) << "cell " << j;
    blocked += was && !is;
  }
  return blocked;
}

TEST(Recommender, ACarPassedWhilePreparingNoLongerShieldsTheOnesBeyondIt) {
  // Left lane: a slower car alongside (19 m/s) and one 150 m ahead (21.6 m/s); the ego at 24 m/s.
  // Accelerating to a cell ahead, the ego passes the near car before changing, and the far one is
  // then its leader: it must be RSS-checked (before, only cars within lane_order_margin of the
  // nearest one *now* were). Without the far car the same cell is feasible.
  Scene scene;
  scene.ego_speed = 24.0;
  const LcmParams p = nominal();
  scene.objects = {make_car(1, -3.7, p.ego_centre_z + 3.0, 19.0)};
  const auto near_only = plan_maneuvers(settled_map(scene), 24.0, p);
  scene.objects.push_back(make_car(2, -3.7, p.ego_centre_z + 150.0, 21.6));
  const auto both = plan_maneuvers(settled_map(scene), 24.0, p);
  // A car more can only remove feasible cells.
  EXPECT_GT(cells_made_infeasible(near_only, both), 0) << describe(near_only[0].forward) << describe(both[0].forward);
}

TEST(Recommender, ACarPassedWhilePreparingMayDriveOffWithRssPassedAccel) {
  // Urban: a car stopped 31 m ahead in the left lane (0.5 m/s), the ego at 9 m/s. The cheapest left
  // manoeuvres pass it while preparing and change in front of it; if it may drive off at 2 m/s^2
  // no manoeuvre that passes it is feasible any more.
  Scene scene;
  scene.ego_speed = 9.0;
  LcmParams p = nominal();
  scene.objects = {make_car(1, -3.7, p.ego_centre_z + 31.0, 0.5)};
  const dpdm::DrivabilityMap map = settled_map(scene);
  const auto constant = plan_maneuvers(map, 9.0, p);
  p.rss_passed_accel = 2.0;
  const auto drive_off = plan_maneuvers(map, 9.0, p);
  EXPECT_GT(cells_made_infeasible(constant, drive_off), 0) << describe(constant[0].forward)
                                                           << describe(drive_off[0].forward);
  // The right side, with nothing in it, does not change.
  EXPECT_EQ(constant[1].best.valid, drive_off[1].best.valid);
  EXPECT_EQ(constant[1].best.cost, drive_off[1].best.cost);
}

TEST(Recommender, ACarAlongsideLeftBehindWhilePreparingMayDriveOffToo) {
  // A slow car beside the ego (its centre 0.5 m behind the ego's) in the left lane, the ego at 13.6 m/s:
  // the manoeuvres that leave it behind before changing in front of it are "passed while preparing"
  // like those that pass a car ahead, so rss_passed_accel removes some of them.
  Scene scene;
  scene.ego_speed = 13.6;
  LcmParams p = nominal();
  scene.objects = {make_car(1, -3.7, p.ego_centre_z - 0.5, 4.7)};
  const dpdm::DrivabilityMap map = settled_map(scene);
  const auto constant = plan_maneuvers(map, 13.6, p);
  p.rss_passed_accel = 2.0;
  const auto drive_off = plan_maneuvers(map, 13.6, p);
  EXPECT_GT(cells_made_infeasible(constant, drive_off), 0) << describe(constant[0].forward)
                                                           << describe(drive_off[0].forward);
}

TEST(Recommender, TheLaneBeyondTheTargetIsCheckedWhenItsVehiclesMayEnterIt) {
  // A car two lanes right, 40 m behind at the ego's 20 m/s, driving straight: not a right-lane
  // vehicle, unless the rule says the lane beyond may change into the target lane (RSS ~60 m).
  Scene scene;
  scene.ego_speed = 20.0;
  LcmParams p = nominal();
  scene.objects = {make_car(1, 7.4, p.ego_centre_z - 40.0, 20.0)};
  const dpdm::DrivabilityMap map = settled_map(scene);
  const auto off = plan_maneuvers(map, 20.0, p);
  p.rss_beyond_lane_may_enter = true;
  const auto on = plan_maneuvers(map, 20.0, p);
  EXPECT_TRUE(off[1].forward.cells[1][0].feasible) << describe(off[1].forward);
  EXPECT_FALSE(on[1].forward.cells[1][0].feasible) << describe(on[1].forward);
  EXPECT_TRUE(on[0].forward.cells[1][0].feasible) << describe(on[0].forward);  // nothing beyond the left lane
}

TEST(Recommender, AMirroredSceneWithDriftingCarsGivesMirroredRecommendations) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  LcmParams p = nominal();
  p.lane_entry_time = 8.0;
  int valid = 0, invalid = 0;
  for (int n = 0; n < 30; ++n) {
    Scene scene;
    scene.ego_speed = 8.0 + 20.0 * u(rng);
    const int count = 1 + static_cast<int>(5 * u(rng));
    for (int i = 0; i < count; ++i) {
      const double lane = std::floor(5 * u(rng)) - 2;
      scene.objects.push_back(make_car(i + 1, 3.7 * lane + 0.6 * u(rng) - 0.3, 120 * u(rng) - 60,
                                       scene.ego_speed + 6 * u(rng) - 3));
      scene.objects.back().velocity.x() = 0.5 * u(rng) - 0.25;
    }
    Scene mirror = scene;
    mirror.lanes = mirrored(scene.lanes);
    mirror.objects = mirrored(scene.objects);
    const auto ra = plan_maneuvers(settled_map(scene, 10), scene.ego_speed, p);
    const auto rb = plan_maneuvers(settled_map(mirror, 10), scene.ego_speed, p);
    for (int s = 0; s < 2; ++s) {
      SCOPED_TRACE("scene " + std::to_string(n) + " side " + std::to_string(s));
      const Recommendation& x = ra[s].best;
      const Recommendation& y = rb[1 - s].best;
      EXPECT_EQ(x.valid, y.valid);
      EXPECT_NEAR(x.cost, y.cost, 1e-9 * std::max(1.0, std::abs(x.cost)));
      EXPECT_NEAR(x.acceleration, y.acceleration, 1e-9);
      EXPECT_NEAR(x.timing, y.timing, 1e-9);
      (x.valid ? valid : invalid)++;
    }
  }
  EXPECT_GT(valid, 5);
  EXPECT_GT(invalid, 5);
}

TEST(Recommender, WaitsForAFasterCarAlongsideToPassBeforeChanging) {
  // A car 8 m/s faster right beside the ego in the left lane at 12 m/s: changing now is infeasible;
  // after it has passed (a few seconds at constant speed) the change beside the ego is. With
  // waiting disabled the cell beside the ego stays infeasible.
  Scene scene;
  scene.ego_speed = 12.0;
  LcmParams p = nominal();
  scene.objects = {make_car(1, -3.7, p.ego_centre_z - 2.0, 20.0)};
  const dpdm::DrivabilityMap map = settled_map(scene);
  const auto waits = plan_maneuvers(map, 12.0, p);
  const CellCost& beside = waits[0].forward.cells[1][0];
  EXPECT_TRUE(beside.feasible) << describe(waits[0].forward);
  EXPECT_GT(beside.preparation_time, 0.0);
  EXPECT_LE(beside.preparation_time, p.max_wait_time);
  EXPECT_EQ(beside.preparation_acceleration, 0.0);
  p.wait_step = 0.0;
  const auto now_only = plan_maneuvers(map, 12.0, p);
  EXPECT_FALSE(now_only[0].forward.cells[1][0].feasible);
}

TEST(Recommender, ALaneThatEndsAheadIsNoTarget) {
  const dpdm::DrivabilityMap map = settled_map(Scene{.ego_speed = 12.0});
  ManeuverContext context;
  context.right_lane_end = 60.0;  // [m] an on-ramp's taper ahead on the right
  const auto plans = plan_maneuvers(map, 12.0, nominal(), context);
  EXPECT_TRUE(plans[0].best.valid);
  EXPECT_FALSE(plans[1].best.valid);
  context.right_lane_end = 5000.0;  // far enough to finish the change and drive on
  EXPECT_TRUE(plan_maneuvers(map, 12.0, nominal(), context)[1].best.valid);
}

}  // namespace
}  // namespace surround::lcm
