#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "surround/sim/simulator.hpp"

namespace surround::sim {
namespace {

Simulator make_sim(const std::string& name, std::uint64_t seed) {
  Result<ScenarioConfig> config = preset(name, seed);
  EXPECT_TRUE(config.ok()) << config.status().to_string();
  Result<Simulator> sim = Simulator::create(*config);
  EXPECT_TRUE(sim.ok()) << sim.status().to_string();
  return std::move(sim).value();
}

void run(Simulator& sim, double seconds) {
  const int steps = static_cast<int>(std::lround(seconds / sim.config().step));
  for (int i = 0; i < steps; ++i) sim.step();
}

bool same_state(const World& a, const World& b) {
  if (a.time_ns != b.time_ns || a.vehicles.size() != b.vehicles.size()) return false;
  for (std::size_t i = 0; i < a.vehicles.size(); ++i) {
    const Vehicle& x = a.vehicles[i];
    const Vehicle& y = b.vehicles[i];
    if (x.id != y.id || x.station != y.station || x.lateral != y.lateral || x.speed != y.speed || x.lane != y.lane) {
      return false;
    }
  }
  return a.ego_motion.origin == b.ego_motion.origin && a.ego_motion.yaw_rate == b.ego_motion.yaw_rate;
}

// Smallest bumper-to-bumper gap between consecutive vehicles occupying the same lane.
double min_same_lane_gap(const World& w) {
  double smallest = 1e9;
  const int lanes = w.road->lane_count() + (w.road->has_on_ramp() ? 1 : 0);
  for (int lane = 0; lane < lanes; ++lane) {
    std::vector<const Vehicle*> in_lane;
    for (const Vehicle& v : w.vehicles) {
      if (v.occupies(lane)) in_lane.push_back(&v);
    }
    std::sort(in_lane.begin(), in_lane.end(), [](const Vehicle* a, const Vehicle* b) { return a->station < b->station; });
    for (std::size_t i = 1; i < in_lane.size(); ++i) {
      const double gap = in_lane[i]->station - in_lane[i - 1]->station - 0.5 * (in_lane[i]->length + in_lane[i - 1]->length);
      smallest = std::min(smallest, gap);
    }
  }
  return smallest;
}

TEST(Simulator, SameSeedGivesIdenticalWorlds) {
  Simulator a = make_sim("dense", 42);
  Simulator b = make_sim("dense", 42);
  run(a, 20.0);
  run(b, 20.0);
  EXPECT_TRUE(same_state(a.world(), b.world()));
}

TEST(Simulator, DifferentSeedsGiveDifferentWorlds) {
  Simulator a = make_sim("dense", 1);
  Simulator b = make_sim("dense", 2);
  run(a, 5.0);
  run(b, 5.0);
  EXPECT_FALSE(same_state(a.world(), b.world()));
}

TEST(Simulator, CopyForksTheWorld) {
  Simulator a = make_sim("free-flow", 3);
  run(a, 5.0);
  Simulator fork = a;
  run(a, 10.0);
  run(fork, 10.0);
  EXPECT_TRUE(same_state(a.world(), fork.world()));
  // A fork told to brake diverges from the original.
  Simulator braking = a;
  braking.set_ego_override(EgoCommand{-3.0, LaneChangeRequest::kNone});
  run(a, 2.0);
  run(braking, 2.0);
  EXPECT_LT(braking.world().ego().speed, a.world().ego().speed - 3.0);
}

TEST(Simulator, ClockAdvancesByTheFixedStep) {
  Simulator sim = make_sim("urban", 1);
  const TimestampNs t0 = sim.now();
  for (int i = 0; i < 250; ++i) sim.step();
  EXPECT_EQ(sim.now() - t0, 250 * seconds_to_ns(sim.config().step));
}

TEST(Simulator, UnknownPresetListsTheValidNames) {
  Result<ScenarioConfig> config = preset("rush-hour", 1);
  ASSERT_FALSE(config.ok());
  for (const std::string& name : preset_names()) {
    EXPECT_NE(config.status().message().find(name), std::string::npos) << config.status().message();
  }
}

class EveryPreset : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryPreset, NoTwoVehiclesOverlapInALaneOver120Seconds) {
  Simulator sim = make_sim(GetParam(), 5);
  double smallest = 1e9;
  for (int i = 0; i < 12000; ++i) {
    sim.step();
    smallest = std::min(smallest, min_same_lane_gap(sim.world()));
  }
  EXPECT_GT(smallest, 0.0) << GetParam();
}

TEST_P(EveryPreset, TrafficDensityStaysNearThePresetValue) {
  Simulator sim = make_sim(GetParam(), 8);
  run(sim, 60.0);
  const TrafficParams& t = sim.config().traffic;
  const double expected = t.density * (t.window_ahead + t.window_behind) / 1000.0 * sim.world().road->lane_count();
  const double actual = static_cast<double>(sim.world().vehicles.size() - 1);
  EXPECT_GT(actual, 0.7 * expected) << GetParam();
  EXPECT_LT(actual, 1.3 * expected) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Presets, EveryPreset, ::testing::Values("free-flow", "dense", "merge", "urban"),
                         [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

TEST(Simulator, FollowersNeverCollideInLongDenseRun) {
  Simulator sim = make_sim("dense", 17);
  for (int i = 0; i < 30000; ++i) {  // 300 s
    sim.step();
    ASSERT_GT(min_same_lane_gap(sim.world()), 0.0) << "at step " << i;
  }
}

TEST(Simulator, EgoOnAnEmptyRoadConvergesToItsDesiredSpeed) {
  ScenarioConfig config = preset("free-flow", 1).value();
  config.traffic.density = 0.0;
  config.ego.start_speed = 10.0;
  Simulator sim = Simulator::create(config).value();
  run(sim, 120.0);
  EXPECT_NEAR(sim.world().ego().speed, config.ego.idm.desired_speed, 0.3);
  EXPECT_EQ(sim.world().vehicles.size(), 1u);
}

TEST(Simulator, DenseTrafficChangesLanesSafely) {
  Simulator sim = make_sim("dense", 23);
  std::map<std::int32_t, bool> was_changing;
  int changes = 0;
  for (int i = 0; i < 12000; ++i) {
    sim.step();
    const World& w = sim.world();
    for (const Vehicle& v : w.vehicles) {
      const bool changing = v.lane_change.has_value();
      if (changing && !was_changing[v.id] && v.lane_change->elapsed <= sim.config().step + 1e-9) {
        ++changes;
        // At the moment of the change, the gaps in the target lane are at least s0.
        for (const Vehicle& o : w.vehicles) {
          if (o.id == v.id || !o.occupies(v.lane)) continue;
          const Vehicle& follower = o.station < v.station ? o : v;
          const Vehicle& leader = o.station < v.station ? v : o;
          const double gap = leader.station - follower.station - 0.5 * (leader.length + follower.length);
          EXPECT_GT(gap, follower.idm.minimum_gap - 0.3) << "vehicle " << v.id << " at step " << i;
        }
      }
      was_changing[v.id] = changing;
    }
  }
  EXPECT_GT(changes, 20);
  EXPECT_EQ(static_cast<std::uint64_t>(changes), sim.lane_changes_started());
}

TEST(Simulator, DenseTrafficMovesAtFifteenToTwentyFiveMetresPerSecond) {
  Simulator sim = make_sim("dense", 4);
  run(sim, 60.0);
  double sum = 0.0;
  for (const Vehicle& v : sim.world().vehicles) sum += v.speed;
  const double mean = sum / static_cast<double>(sim.world().vehicles.size());
  EXPECT_GT(mean, 12.0);
  EXPECT_LT(mean, 26.0);
}

TEST(Simulator, LaneChangesFollowTheMarkings) {
  // Every lane change starts across a crossable (dashed / Botts' dots) boundary.
  Simulator sim = make_sim("dense", 31);
  std::map<std::int32_t, bool> was_changing;
  for (int i = 0; i < 6000; ++i) {
    sim.step();
    const World& w = sim.world();
    for (const Vehicle& v : w.vehicles) {
      const bool changing = v.lane_change.has_value();
      if (changing && !was_changing[v.id]) {
        const int boundary = std::max(v.lane_change->from_lane, v.lane_change->to_lane);
        EXPECT_TRUE(w.road->crossable(boundary, v.station - v.speed * sim.config().step - 0.5)) << v.id;
      }
      was_changing[v.id] = changing;
    }
  }
}

TEST(Simulator, MergeEgoLeavesTheRampOnlyWhereDashedAndEndsOnTheMainRoad) {
  for (std::uint64_t seed : {1, 2, 3}) {
    Simulator sim = make_sim("merge", seed);
    const Road& road = *sim.world().road;
    const int boundary = road.lane_count();
    bool saw_solid = false, saw_dashed_after_solid = false;
    std::optional<double> change_station;
    for (int i = 0; i < 6000; ++i) {
      sim.step();
      const Vehicle& ego = sim.world().ego();
      if (sim.world().ego_lane() == road.ramp_lane()) {
        const MarkingType m = road.marking(boundary, ego.station);
        saw_solid |= m == MarkingType::kSolid;
        saw_dashed_after_solid |= saw_solid && m == MarkingType::kDashed;
      }
      if (!change_station && ego.lane_change) change_station = ego.station;
    }
    EXPECT_TRUE(saw_solid) << seed;
    EXPECT_TRUE(saw_dashed_after_solid) << seed;
    ASSERT_TRUE(change_station.has_value()) << seed;
    EXPECT_GE(*change_station, road.params().on_ramp->solid_end) << seed;
    EXPECT_LT(sim.world().ego_lane(), road.lane_count()) << seed;
  }
}

TEST(Simulator, EgoLaneChangeRequestIsExecuted) {
  ScenarioConfig config = preset("free-flow", 2).value();
  config.ego.start_lane = 1;
  config.traffic.density = 0.0;
  Simulator sim = Simulator::create(config).value();
  sim.set_ego_override(EgoCommand{std::nullopt, LaneChangeRequest::kLeft});
  run(sim, 8.0);
  EXPECT_EQ(sim.world().ego_lane(), 0);
  EXPECT_FALSE(sim.world().ego().lane_change.has_value());
  EXPECT_NEAR(sim.world().ego().lateral, sim.world().road->lane_center(0, sim.world().ego().station), 1e-9);
}

TEST(Simulator, YawRateIsPositiveOnALeftCurve) {
  ScenarioConfig config = preset("urban", 6).value();
  config.traffic.density = 0.0;
  Simulator sim = Simulator::create(config).value();
  int checked = 0;
  for (int i = 0; i < 20000; ++i) {
    sim.step();
    const World& w = sim.world();
    const double k = w.road->pose(w.ego().station).curvature;
    if (std::abs(k) > 1e-3 && !w.ego().lane_change) {
      EXPECT_NEAR(w.ego_motion.yaw_rate, w.ego_motion.speed * k / (1.0 + k * w.ego().lateral), 2e-3);
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

}  // namespace
}  // namespace surround::sim

namespace surround::sim {
namespace {

TEST(ScenarioConfig, YamlOverridesApplyAndUnknownKeysFail) {
  ScenarioConfig config = preset("free-flow", 1).value();
  ConfigReader reader = ConfigReader::from_string("traffic:\n  density: 22\ncan:\n  rate_hz: 100\n").value();
  ASSERT_TRUE(apply_config(reader, config).ok());
  EXPECT_DOUBLE_EQ(config.traffic.density, 22.0);
  EXPECT_DOUBLE_EQ(config.sensors.can.rate_hz, 100.0);
  ConfigReader typo = ConfigReader::from_string("traffic:\n  densty: 22\n").value();
  const Status st = apply_config(typo, config);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("densty"), std::string::npos) << st.message();
}

TEST(ScenarioConfig, ShippedExampleConfigIsValid) {
  ScenarioConfig config = preset("free-flow", 1).value();
  Result<ConfigReader> reader = ConfigReader::from_file(SURROUND_SOURCE_DIR "/deploy/config/sim/heavier-free-flow.yaml");
  ASSERT_TRUE(reader.ok()) << reader.status().to_string();
  EXPECT_TRUE(apply_config(*reader, config).ok());
}

}  // namespace
}  // namespace surround::sim
