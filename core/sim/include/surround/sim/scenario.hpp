// Everything that defines a synthetic drive: road, traffic, ego vehicle, sensors, camera, seed.
// Presets are code (preset()); a YAML file can override any field (apply_config()).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "surround/camera/pinhole_camera.hpp"
#include "surround/common/config.hpp"
#include "surround/common/status.hpp"
#include "surround/sim/camera_renderer.hpp"
#include "surround/sim/road.hpp"
#include "surround/sim/sensors.hpp"
#include "surround/sim/traffic.hpp"

namespace surround::sim {

struct TrafficParams {
  double density = 15.0;                  // [veh/km] per main lane, kept in the window around the ego vehicle
  double truck_fraction = 0.1;            // [-] share of spawned vehicles that are trucks
  double car_min_desired_speed = 28.0;    // [m/s] v0 drawn uniformly per car
  double car_max_desired_speed = 33.0;    // [m/s]
  double truck_min_desired_speed = 23.0;  // [m/s]
  double truck_max_desired_speed = 26.0;  // [m/s]
  double min_time_headway = 1.0;          // [s] T drawn uniformly per vehicle
  double max_time_headway = 1.6;          // [s]
  double min_politeness = 0.1;            // [-] MOBIL p drawn uniformly per vehicle
  double max_politeness = 0.5;            // [-]
  IdmParams car_idm{30.0, 1.4, 2.0, 1.4, 2.0, 4.0};    // desired_speed and time_headway are drawn
  IdmParams truck_idm{25.0, 1.6, 3.0, 0.8, 1.5, 4.0};  // desired_speed and time_headway are drawn
  MobilParams mobil;                      // politeness is drawn
  double car_min_length = 4.2, car_max_length = 5.0;       // [m]
  double car_min_width = 1.75, car_max_width = 1.95;       // [m]
  double truck_min_length = 10.0, truck_max_length = 16.5; // [m]
  double truck_width = 2.5;                                // [m]
  double window_behind = 600.0;           // [m] vehicles live in [ego - behind, ego + ahead]
  double window_ahead = 900.0;            // [m]
  double spawn_interval = 0.5;            // [s] between density checks
  double decision_interval = 0.5;         // [s] between MOBIL decisions
  double max_deceleration = 9.0;          // [m/s^2] physical braking limit
  double slowdown_rate = 0.0;             // [1/s] stop-and-go perturbations per second (0 = none)
  double slowdown_speed = 1.0;            // [m/s] desired speed of a perturbed vehicle
  double slowdown_min_duration = 4.0;     // [s]
  double slowdown_max_duration = 8.0;     // [s]
  double min_lane_change_speed = 5.0;     // [m/s] no discretionary lane change slower than this
  double max_lane_change_heading = 0.1;   // [rad] slow vehicles stretch a lane change to stay below this angle
  double lane_end_urgency = 3.0;          // [m/s^2] MOBIL incentive to leave a lane that ends ahead
  double lane_end_lookahead = 500.0;      // [m] a lane ending closer than this is left / not entered
};

struct EgoParams {
  IdmParams idm{30.0, 1.3, 2.0, 1.5, 2.0, 4.0};
  MobilParams mobil{0.2, 4.0, 0.15, 0.1, 4.0, 6.0, 5.0};
  double length = 4.7;                // [m]
  double width = 1.85;                // [m]
  double height = 1.45;               // [m]
  double rear_axle_to_center = 1.35;  // [m] ego frame origin (rear axle) to the box centre
  double wheelbase = 2.8;             // [m] for the steering angle on CAN
  double start_station = 800.0;       // [m]
  int start_lane = -1;                // absolute lane; -1 = drawn from the main lanes
  double start_speed = -1.0;          // [m/s]; < 0 = the desired speed
  bool autonomous_lane_changes = true;
};

struct ScenarioConfig {
  std::string preset_name = "custom";
  std::uint64_t seed = 0;
  double step = 0.01;                 // [s] fixed simulation step
  TimestampNs start_time_ns = 0;      // [ns] clock of the first state
  RoadParams road;
  TrafficParams traffic;
  EgoParams ego;
  SensorSuiteParams sensors;
  camera::Intrinsics camera_intrinsics;
  camera::Extrinsics camera_extrinsics;
  CameraRenderParams camera_render;
};

// The preset names: free-flow, dense, merge, urban.
const std::vector<std::string>& preset_names();
// A preset; an unknown name fails with a message listing the valid ones.
Result<ScenarioConfig> preset(const std::string& name, std::uint64_t seed);
// Checks every field; the message names the field and its range.
Status validate(const ScenarioConfig& config);
// Overrides fields from a YAML config (sections road, traffic, ego, can, camera_render).
Status apply_config(ConfigReader& reader, ScenarioConfig& config);

}  // namespace surround::sim
