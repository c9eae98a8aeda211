// Shared set-up for the core/sim tests: scenarios and hand-made worlds.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "surround/sim/simulator.hpp"

namespace surround::sim::testing {

inline Simulator make_simulator(const std::string& name, std::uint64_t seed) {
  Result<ScenarioConfig> config = preset(name, seed);
  EXPECT_TRUE(config.ok()) << config.status().to_string();
  Result<Simulator> sim = Simulator::create(*config);
  EXPECT_TRUE(sim.ok()) << sim.status().to_string();
  return std::move(sim).value();
}

// A world with only the ego vehicle (lane 1 of free-flow), after `seconds` of driving.
inline World empty_world(std::uint64_t seed = 1, double seconds = 1.0) {
  ScenarioConfig config = preset("free-flow", seed).value();
  config.traffic.density = 0.0;
  config.ego.start_lane = 1;
  Simulator sim = Simulator::create(config).value();
  for (int i = 0; i < static_cast<int>(seconds / config.step); ++i) sim.step();
  return sim.world();
}

// Adds a vehicle `ahead` metres (centre station) ahead of the ego vehicle in an absolute lane.
inline Vehicle& add_vehicle(World& world, std::int32_t id, int lane, double ahead, double speed,
                            ObjectClass object_class = ObjectClass::kCar) {
  Vehicle v;
  v.id = id;
  v.object_class = object_class;
  v.station = world.ego().station + ahead;
  v.lane = lane;
  v.lateral = world.road->lane_center(lane, v.station);
  v.speed = speed;
  if (object_class == ObjectClass::kTruck) {
    v.length = 12.0;
    v.width = 2.5;
    v.height = 3.8;
  }
  world.vehicles.push_back(v);
  return world.vehicles.back();
}

}  // namespace surround::sim::testing
