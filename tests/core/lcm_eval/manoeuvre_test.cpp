#include "surround/lcm_eval/manoeuvre.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "surround/lcm_eval/baselines.hpp"
#include "surround/sim/scenario.hpp"

namespace surround::lcm_eval {
namespace {

TEST(RssDistance, MatchesHandComputedValues) {
  const RssParams p;  // rho 1 s, a_max 3.5, b_min 4, b_max 8
  // 25 + 1.75 + 28.5^2 / 8 - 25^2 / 16 = 89.21875
  EXPECT_NEAR(rss_min_safe_distance(25.0, 25.0, p), 89.21875, 1e-9);
  // Standing still: 1.75 + 3.5^2 / 8 = 3.28125
  EXPECT_NEAR(rss_min_safe_distance(0.0, 0.0, p), 3.28125, 1e-9);
  // 10 + 1.75 + 13.5^2 / 8 - 20^2 / 16 = 9.53125
  EXPECT_NEAR(rss_min_safe_distance(10.0, 20.0, p), 9.53125, 1e-9);
  // A much faster front vehicle: clamped at 0.
  EXPECT_EQ(rss_min_safe_distance(10.0, 30.0, p), 0.0);
}

TEST(RssDistance, GrowsWithRearSpeedAndShrinksWithFrontSpeed) {
  const RssParams p;
  for (double v = 0.0; v < 40.0; v += 1.0) {
    EXPECT_LE(rss_min_safe_distance(v, 20.0, p), rss_min_safe_distance(v + 1.0, 20.0, p));
    EXPECT_GE(rss_min_safe_distance(20.0, v, p), rss_min_safe_distance(20.0, v + 1.0, p));
  }
}

// Steps a seeded free-flow drive until a vehicle in the lane on `side` is almost alongside the ego.
std::optional<sim::Simulator> find_close_neighbour(Side side) {
  auto config = sim::preset("dense", 3).value();
  config.ego.autonomous_lane_changes = false;
  config.ego.start_lane = 1;
  sim::Simulator sim = sim::Simulator::create(config).value();
  const int direction = side == Side::kLeft ? -1 : +1;
  for (int k = 0; k < 12000; ++k) {
    sim.step();
    const sim::World& w = sim.world();
    if (!target_lane_open(w, side)) continue;
    for (std::size_t i = 1; i < w.vehicles.size(); ++i) {
      const sim::Vehicle& v = w.vehicles[i];
      if (v.lane == w.ego().lane + direction && !v.lane_change && std::abs(v.station - w.ego().station - 3.0) < 5.0) {
        return sim;
      }
    }
  }
  return std::nullopt;
}

TEST(ExecuteManoeuvre, CuttingInRightInFrontOfACloseCarIsUnsafe) {
  for (const Side side : {Side::kLeft, Side::kRight}) {
    auto sim = find_close_neighbour(side);
    ASSERT_TRUE(sim.has_value()) << "no close neighbour found in the seeded drive";
    const ManoeuvreOutcome o = execute_manoeuvre(*sim, {side, 0.0, 0.0}, SafetyParams{});
    EXPECT_TRUE(o.executed);
    EXPECT_TRUE(o.unsafe());
    EXPECT_LT(o.min_rss_margin, 0.0);
  }
}

TEST(ExecuteManoeuvre, ChangeOnAnEmptyRoadIsSafe) {
  auto config = sim::preset("free-flow", 5).value();
  config.traffic.density = 0.0;
  config.ego.start_lane = 1;
  sim::Simulator sim = sim::Simulator::create(config).value();
  for (int k = 0; k < 100; ++k) sim.step();
  ASSERT_EQ(sim.world().vehicles.size(), 1u);
  for (const Side side : {Side::kLeft, Side::kRight}) {
    sim::Simulator fork = sim;
    const ManoeuvreOutcome o = execute_manoeuvre(fork, {side, 1.0, 2.0}, SafetyParams{});
    EXPECT_TRUE(o.executed);
    EXPECT_TRUE(o.safe());
    EXPECT_FALSE(o.collision);
    EXPECT_FALSE(o.rss_violation);
    EXPECT_TRUE(time_gap_accepts(sim.world(), side, TimeGapBaselineParams{}));
  }
}

TEST(ExecuteManoeuvre, JudgingMoreVehiclesInTheTargetLaneOnlyRemovesSafeOutcomes) {
  // A seeded urban drive at the evaluation's density; every 0.5 s both sides' change now and after
  // 2 s at -1 m/s^2, judged as usual and with the ego lane's leader and follower as target-lane
  // vehicles (the fairer oracle's question).
  auto config = sim::preset("urban", 5).value();
  config.traffic.density *= 0.35;
  config.ego.autonomous_lane_changes = false;
  config.ego.start_lane = 1;
  sim::Simulator sim = sim::Simulator::create(config).value();
  int safe = 0, robust = 0;
  for (int k = 0; k < 900; ++k) {
    sim.step();
    if (k % 5 != 0 || sim.world().ego().lane_change) continue;
    const sim::World& w = sim.world();
    const std::vector<std::int32_t> ids = ego_lane_neighbours(w, JudgeLanes::kIndex);
    // The nearest ego-lane vehicles ahead and behind: nothing in the ego lane is nearer.
    for (std::int32_t id : ids) {
      const sim::Vehicle* n = nullptr;
      for (const sim::Vehicle& v : w.vehicles) {
        if (v.id == id) n = &v;
      }
      ASSERT_NE(n, nullptr);
      ASSERT_TRUE(n->occupies(w.ego().lane));
      const bool ahead = n->station >= w.ego().station;
      for (std::size_t i = 1; i < w.vehicles.size(); ++i) {
        const sim::Vehicle& v = w.vehicles[i];
        if (!v.occupies(w.ego().lane) || (v.station >= w.ego().station) != ahead) continue;
        EXPECT_GE(std::abs(v.station - w.ego().station), std::abs(n->station - w.ego().station));
      }
    }
    for (const Side side : {Side::kLeft, Side::kRight}) {
      for (const Manoeuvre m : {Manoeuvre{side, 0.0, 0.0}, Manoeuvre{side, -1.0, 2.0}}) {
        sim::Simulator a = sim, b = sim;
        const ManoeuvreOutcome plain = execute_manoeuvre(a, m, SafetyParams{});
        const ManoeuvreOutcome with = execute_manoeuvre(b, m, SafetyParams{}, ids);
        // The same run (the list only adds a judgement): the plain verdict is unchanged.
        EXPECT_EQ(plain.safe(), with.safe());
        EXPECT_EQ(plain.min_rss_margin, with.min_rss_margin);
        EXPECT_EQ(plain.robust_rss_violation, plain.rss_violation);  // empty list: nothing more
        if (with.robust_safe()) {
          EXPECT_TRUE(with.safe());
        }
        safe += with.safe();
        robust += with.robust_safe();
      }
    }
  }
  EXPECT_GT(robust, 0);     // the drive has robustly safe changes ...
  EXPECT_LT(robust, safe);  // ... and safe ones that a neighbour changing along would make unsafe
}

// An empty three-lane free-flow road with the ego in the middle lane where both boundaries are dashed.
sim::World empty_three_lane_world() {
  auto config = sim::preset("free-flow", 5).value();
  config.traffic.density = 0.0;
  config.ego.start_lane = 1;
  config.ego.autonomous_lane_changes = false;
  sim::Simulator sim = sim::Simulator::create(config).value();
  for (int k = 0; k < 3000; ++k) {
    sim.step();
    if (k > 10 && target_lane_open(sim.world(), Side::kLeft) && target_lane_open(sim.world(), Side::kRight)) break;
  }
  return sim.world();
}

// A car `ahead` [m] in front of the ego whose lane index is `lane` (with a change from `from_lane`
// just decided when they differ) and whose centre is at `lateral` [m].
sim::Vehicle car_at(const sim::World& w, double ahead, int lane, int from_lane, double lateral) {
  sim::Vehicle v;
  v.id = 77;
  v.width = 1.8;
  v.length = 4.5;
  v.station = w.ego().station + ahead;
  v.speed = w.ego().speed;
  v.lateral = lateral;
  v.lane = lane;
  if (lane != from_lane) v.lane_change = sim::LaneChange{from_lane, lane, lateral, 0.0, 5.0};
  return v;
}

// The lateral coordinate mirrored about the middle lane's centre (lane 1 of 3 <-> itself, 0 <-> 2).
double mirrored(const sim::World& w, double lateral, double station) {
  return 2.0 * w.road->lane_center(1, station) - lateral;
}

TEST(JudgeLanes, AVehicleWhoseIndexSwitchedButWhoseBodyIsInItsOldLaneIsNotInTheTargetLaneByOverlap) {
  const sim::World w = empty_three_lane_world();
  ASSERT_EQ(w.ego().lane, 1);
  const double s = w.ego().station + 20.0;
  // An ego-lane car that has just decided to change left: index 0, still on the ego lane's centre.
  const sim::Vehicle v = car_at(w, 20.0, 0, 1, w.road->lane_center(1, s));
  EXPECT_TRUE(in_lane(w, v, 0, JudgeLanes::kIndex));
  EXPECT_FALSE(in_lane(w, v, 0, JudgeLanes::kOverlap));
  EXPECT_TRUE(in_lane(w, v, 1, JudgeLanes::kOverlap));  // it is where its body is
  EXPECT_TRUE(in_lane(w, v, 1, JudgeLanes::kIndex));    // origin lane mid-change
  // Its side exactly on the boundary (touching) is not yet in; 1 cm over it is.
  const double boundary = w.road->lane_center(0, s) + 0.5 * w.road->lane_width(0, s);
  EXPECT_FALSE(in_lane(w, car_at(w, 20.0, 0, 1, boundary + 0.9), 0, JudgeLanes::kOverlap));
  EXPECT_TRUE(in_lane(w, car_at(w, 20.0, 0, 1, boundary + 0.89), 0, JudgeLanes::kOverlap));
  // A car beyond the road's lanes (lane -1) is in no lane.
  EXPECT_FALSE(in_lane(w, v, -1, JudgeLanes::kOverlap));
}

TEST(JudgeLanes, AVehicleStraddlingTheLineIsInBothLanes) {
  const sim::World w = empty_three_lane_world();
  const double s = w.ego().station + 20.0;
  const double boundary = w.road->lane_center(0, s) + 0.5 * w.road->lane_width(0, s);
  for (const sim::Vehicle& v : {car_at(w, 20.0, 0, 1, boundary), car_at(w, 20.0, 1, 1, boundary - 0.5)}) {
    EXPECT_TRUE(in_lane(w, v, 0, JudgeLanes::kOverlap)) << v.lateral;
    EXPECT_TRUE(in_lane(w, v, 1, JudgeLanes::kOverlap)) << v.lateral;
    EXPECT_FALSE(in_lane(w, v, 2, JudgeLanes::kOverlap)) << v.lateral;
  }
  // Index 1 and no change: the index rule counts it only in lane 1, whatever its body straddles.
  EXPECT_FALSE(in_lane(w, car_at(w, 20.0, 1, 1, boundary - 0.5), 0, JudgeLanes::kIndex));
}

TEST(JudgeLanes, MirroredSceneGivesMirroredVerdicts) {
  const sim::World w = empty_three_lane_world();
  ASSERT_TRUE(target_lane_open(w, Side::kLeft) && target_lane_open(w, Side::kRight));
  const double s = w.ego().station + 8.0;
  int in_left = 0, out_left = 0;
  for (double lateral = w.road->lane_center(0, s) - 1.0; lateral <= w.road->lane_center(1, s) + 1.0; lateral += 0.05) {
    for (const JudgeLanes rule : {JudgeLanes::kIndex, JudgeLanes::kOverlap}) {
      const sim::Vehicle left = car_at(w, 8.0, 0, 1, lateral);
      const sim::Vehicle right = car_at(w, 8.0, 2, 1, mirrored(w, lateral, s));
      for (int lane = 0; lane < 3; ++lane) {
        EXPECT_EQ(in_lane(w, left, lane, rule), in_lane(w, right, 2 - lane, rule)) << lateral << " lane " << lane;
      }
      // A decision on the hand-built world: the time-gap baseline (10 m minimum gap) against a car
      // 8 m ahead that has just decided to change into the target lane.
      sim::World wl = w, wr = w;
      wl.vehicles.push_back(left);
      wr.vehicles.push_back(right);
      const TimeGapBaselineParams gap;
      const bool accept_left = time_gap_accepts(wl, Side::kLeft, gap, rule);
      EXPECT_EQ(accept_left, time_gap_accepts(wr, Side::kRight, gap, rule)) << lateral;
      // Accepted exactly when the judge's rule does not count the car in the target lane.
      EXPECT_EQ(accept_left, !in_lane(wl, wl.vehicles.back(), 0, rule)) << lateral;
      if (rule == JudgeLanes::kOverlap) (accept_left ? out_left : in_left) += 1;
    }
  }
  EXPECT_GT(in_left, 0);   // the sweep covers both verdicts
  EXPECT_GT(out_left, 0);
}

TEST(JudgeLanes, SeededDriveHasIndexSwitchedVehiclesTheOverlapRuleLeavesInTheirOldLane) {
  // In the simulator a change switches Vehicle::lane at its first step; the body moves later.
  auto config = sim::preset("dense", 2).value();
  sim::Simulator sim = sim::Simulator::create(config).value();
  int fresh = 0;
  for (int k = 0; k < 3000; ++k) {
    sim.step();
    const sim::World& w = sim.world();
    for (std::size_t i = 1; i < w.vehicles.size(); ++i) {
      const sim::Vehicle& v = w.vehicles[i];
      if (!v.lane_change || v.lane_change->elapsed > 0.15) continue;
      ++fresh;
      EXPECT_TRUE(in_lane(w, v, v.lane_change->to_lane, JudgeLanes::kIndex));
      EXPECT_FALSE(in_lane(w, v, v.lane_change->to_lane, JudgeLanes::kOverlap)) << "moved " << v.lateral - v.lane_change->start_lateral;
      EXPECT_TRUE(in_lane(w, v, v.lane_change->from_lane, JudgeLanes::kOverlap));
    }
  }
  EXPECT_GT(fresh, 0) << "no lane change started in the seeded drive";
}

TEST(JudgeLanes, TheOverlapJudgeIsNeverStricterThanTheIndexJudge) {
  // Seeded drives; every 0.5 s both sides' change now, judged by index and by overlap. Away from
  // an on-ramp taper the overlap set is a subset of the index set, so index safe => overlap safe
  // with a margin at least as large, and collisions are the same.
  SafetyParams index_judge, overlap_judge;
  index_judge.lanes = JudgeLanes::kIndex;
  overlap_judge.lanes = JudgeLanes::kOverlap;
  int judged = 0, safe_by_index = 0;
  for (const char* preset : {"free-flow", "dense", "urban"}) {
    auto config = sim::preset(preset, 2).value();
    config.traffic.density *= 0.35;
    config.ego.autonomous_lane_changes = false;
    config.ego.start_lane = 1;
    sim::Simulator sim = sim::Simulator::create(config).value();
    for (int k = 0; k < 3000; ++k) {
      sim.step();
      if (k % 5 != 0 || sim.world().ego().lane_change) continue;
      for (const Side side : {Side::kLeft, Side::kRight}) {
        sim::Simulator a = sim, b = sim;
        const ManoeuvreOutcome by_index = execute_manoeuvre(a, {side, 0.0, 0.0}, index_judge);
        const ManoeuvreOutcome by_overlap = execute_manoeuvre(b, {side, 0.0, 0.0}, overlap_judge);
        if (!by_index.executed) continue;
        ++judged;
        EXPECT_EQ(by_index.collision, by_overlap.collision);
        if (!by_index.rss_violation) {
          ++safe_by_index;
          EXPECT_FALSE(by_overlap.rss_violation) << preset << " t " << ns_to_seconds(sim.now());
          EXPECT_GE(by_overlap.min_rss_margin, by_index.min_rss_margin);
        }
      }
    }
  }
  EXPECT_GT(judged, 1000);
  EXPECT_GT(safe_by_index, 0);
}

TEST(JudgeLanes, ACarAlreadyAcrossIntoTheLaneBeyondMakesAChangeUnsafeByIndexOnly) {
  // The case measured on held-out merge seed 100 (t 13.9, change left now, docs/lcm_eval.md): the
  // ego on the ramp; a car 12 m behind 3.4 s into its change out of the target lane, 3.5 m across.
  auto config = sim::preset("merge", 100).value();
  config.traffic.density *= 0.35;  // the evaluation's density_scale
  sim::Simulator sim = sim::Simulator::create(config).value();
  while (ns_to_seconds(sim.now()) < 13.9 - 1e-6) sim.step();
  ASSERT_FALSE(sim.world().ego().lane_change);
  const int target = sim.world().ego().lane - 1;
  SafetyParams index_judge, overlap_judge;
  index_judge.lanes = JudgeLanes::kIndex;
  overlap_judge.lanes = JudgeLanes::kOverlap;
  sim::Simulator a = sim, b = sim;
  const ManoeuvreOutcome by_index = execute_manoeuvre(a, {Side::kLeft, 0.0, 0.0}, index_judge);
  const ManoeuvreOutcome by_overlap = execute_manoeuvre(b, {Side::kLeft, 0.0, 0.0}, overlap_judge);
  ASSERT_TRUE(by_index.executed);
  EXPECT_TRUE(by_index.rss_violation);
  const sim::Vehicle* worst = nullptr;
  for (const sim::Vehicle& v : sim.world().vehicles) {
    if (v.id == by_index.worst_vehicle) worst = &v;
  }
  ASSERT_NE(worst, nullptr);
  ASSERT_TRUE(worst->lane_change.has_value());
  EXPECT_EQ(worst->lane_change->from_lane, target);  // leaving the target lane
  EXPECT_TRUE(in_lane(sim.world(), *worst, target, JudgeLanes::kIndex));
  EXPECT_FALSE(in_lane(sim.world(), *worst, target, JudgeLanes::kOverlap));
  EXPECT_FALSE(by_overlap.unsafe()) << "margin " << by_overlap.min_rss_margin << " worst " << by_overlap.worst_vehicle;
}

TEST(JudgeLanes, ParsesIndexAndOverlapAndRejectsAnythingElseNamingTheValue) {
  EXPECT_EQ(parse_judge_lanes("index").value(), JudgeLanes::kIndex);
  EXPECT_EQ(parse_judge_lanes("overlap").value(), JudgeLanes::kOverlap);
  for (const char* bad : {"", "Overlap", "geometry", "index "}) {
    const auto r = parse_judge_lanes(bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.status().message().find(std::string("'") + bad + "'"), std::string::npos) << r.status().message();
    EXPECT_NE(r.status().message().find("index or overlap"), std::string::npos);
  }
  EXPECT_STREQ(to_string(JudgeLanes::kIndex), "index");
  EXPECT_STREQ(to_string(JudgeLanes::kOverlap), "overlap");
}

TEST(ExecuteManoeuvre, RefusedWhenThereIsNoLane) {
  auto config = sim::preset("free-flow", 5).value();
  config.traffic.density = 0.0;
  config.ego.start_lane = 0;
  sim::Simulator sim = sim::Simulator::create(config).value();
  sim.step();
  const ManoeuvreOutcome o = execute_manoeuvre(sim, {Side::kLeft, 0.0, 0.0}, SafetyParams{});
  EXPECT_FALSE(o.executed);
  EXPECT_FALSE(o.safe());
  EXPECT_FALSE(target_lane_open(sim.world(), Side::kLeft));
}

}  // namespace
}  // namespace surround::lcm_eval
