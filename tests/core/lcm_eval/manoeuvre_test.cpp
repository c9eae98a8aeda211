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
    const std::vector<std::int32_t> ids = ego_lane_neighbours(w);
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
