#include "surround/sim/scenario.hpp"

#include <cmath>
#include <string>

namespace surround::sim {
namespace {

Status check(const char* key, double value, double lo, double hi) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    return invalid_argument(std::string(key) + " = " + std::to_string(value) + " is out of range: allowed [" +
                            std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return Status::ok_status();
}

Status check_order(const char* lo_key, double lo, const char* hi_key, double hi) {
  if (lo > hi) return invalid_argument(std::string(lo_key) + " must not exceed " + hi_key);
  return Status::ok_status();
}

ScenarioConfig highway_base(std::uint64_t seed) {
  ScenarioConfig c;
  c.seed = seed;
  c.road.lane_width = 3.7;
  c.road.min_curve_radius = 800.0;
  c.road.max_curve_radius = 3000.0;
  return c;
}

ScenarioConfig free_flow(std::uint64_t seed) {
  ScenarioConfig c = highway_base(seed);
  c.preset_name = "free-flow";
  c.road.lane_count = 3;
  c.traffic.density = 15.0;
  c.traffic.truck_fraction = 0.1;
  c.traffic.car_min_desired_speed = 28.0;
  c.traffic.car_max_desired_speed = 33.0;
  c.ego.idm.desired_speed = 31.0;
  return c;
}

ScenarioConfig dense(std::uint64_t seed) {
  ScenarioConfig c = highway_base(seed);
  c.preset_name = "dense";
  c.road.lane_count = 4;
  c.road.lane_width = 3.6;
  c.traffic.density = 36.0;
  c.traffic.truck_fraction = 0.08;
  c.traffic.car_min_desired_speed = 19.0;
  c.traffic.car_max_desired_speed = 27.0;
  c.traffic.truck_min_desired_speed = 17.0;
  c.traffic.truck_max_desired_speed = 21.0;
  c.traffic.min_time_headway = 0.8;
  c.traffic.max_time_headway = 1.3;
  c.traffic.min_politeness = 0.0;
  c.traffic.max_politeness = 0.3;
  c.traffic.mobil.threshold = 0.1;
  c.traffic.mobil.keep_right_bias = 0.05;
  c.traffic.mobil.cooldown = 3.0;
  c.ego.idm.desired_speed = 25.0;
  c.ego.idm.time_headway = 1.1;
  c.ego.mobil.threshold = 0.1;
  return c;
}

ScenarioConfig merge(std::uint64_t seed) {
  ScenarioConfig c = highway_base(seed);
  c.preset_name = "merge";
  c.road.lane_count = 3;
  c.ego.start_station = 800.0;
  OnRampParams ramp;
  ramp.solid_end = c.ego.start_station + 250.0;
  ramp.taper_start = ramp.solid_end + 350.0;
  ramp.taper_end = ramp.taper_start + 120.0;
  c.road.on_ramp = ramp;
  c.road.initial_straight_length = ramp.taper_end + 300.0;
  c.traffic.density = 18.0;
  c.traffic.car_min_desired_speed = 27.0;
  c.traffic.car_max_desired_speed = 32.0;
  c.ego.start_lane = c.road.lane_count;  // the ramp lane
  c.ego.start_speed = 20.0;
  c.ego.idm.desired_speed = 29.0;
  return c;
}

ScenarioConfig urban(std::uint64_t seed) {
  ScenarioConfig c;
  c.seed = seed;
  c.preset_name = "urban";
  c.road.lane_count = 2 + static_cast<int>(derive_seed(seed, 7) % 2);
  c.road.lane_width = 3.4;
  c.road.shoulder_width = 1.5;
  c.road.initial_straight_length = 1000.0;
  c.road.min_straight_length = 100.0;
  c.road.max_straight_length = 400.0;
  c.road.min_curve_radius = 150.0;
  c.road.max_curve_radius = 500.0;
  c.road.min_arc_length = 40.0;
  c.road.max_arc_length = 200.0;
  c.road.min_transition_length = 30.0;
  c.road.max_transition_length = 60.0;
  c.road.min_marking_section = 150.0;
  c.road.max_marking_section = 500.0;
  c.road.botts_dots_probability = 0.3;
  c.traffic.density = 30.0;
  c.traffic.truck_fraction = 0.05;
  c.traffic.car_min_desired_speed = 12.0;
  c.traffic.car_max_desired_speed = 15.0;
  c.traffic.truck_min_desired_speed = 10.0;
  c.traffic.truck_max_desired_speed = 12.5;
  c.traffic.truck_min_length = 10.0;
  c.traffic.truck_max_length = 12.0;
  c.traffic.min_time_headway = 1.0;
  c.traffic.max_time_headway = 1.5;
  c.traffic.car_idm.max_acceleration = 1.5;
  c.traffic.window_behind = 400.0;
  c.traffic.window_ahead = 600.0;
  c.traffic.slowdown_rate = 1.0 / 20.0;
  c.traffic.slowdown_speed = 0.5;
  c.ego.idm.desired_speed = 14.0;
  c.ego.idm.max_acceleration = 1.5;
  c.ego.start_station = 500.0;
  c.camera_render.shadow_probability = 0.3;
  return c;
}

}  // namespace

const std::vector<std::string>& preset_names() {
  static const std::vector<std::string> kNames{"free-flow", "dense", "merge", "urban"};
  return kNames;
}

Result<ScenarioConfig> preset(const std::string& name, std::uint64_t seed) {
  if (name == "free-flow") return free_flow(seed);
  if (name == "dense") return dense(seed);
  if (name == "merge") return merge(seed);
  if (name == "urban") return urban(seed);
  std::string list;
  for (const std::string& n : preset_names()) list += (list.empty() ? "" : ", ") + n;
  return invalid_argument("unknown preset '" + name + "': valid presets are " + list);
}

Status validate(const ScenarioConfig& c) {
  SURROUND_RETURN_IF_ERROR(check("step", c.step, 1e-4, 0.1));
  SURROUND_RETURN_IF_ERROR(validate(c.road));
  const TrafficParams& t = c.traffic;
  SURROUND_RETURN_IF_ERROR(check("traffic.density", t.density, 0.0, 150.0));
  SURROUND_RETURN_IF_ERROR(check("traffic.truck_fraction", t.truck_fraction, 0.0, 1.0));
  SURROUND_RETURN_IF_ERROR(check("traffic.car_min_desired_speed", t.car_min_desired_speed, 1.0, 70.0));
  SURROUND_RETURN_IF_ERROR(check("traffic.car_max_desired_speed", t.car_max_desired_speed, 1.0, 70.0));
  SURROUND_RETURN_IF_ERROR(check_order("traffic.car_min_desired_speed", t.car_min_desired_speed,
                                       "traffic.car_max_desired_speed", t.car_max_desired_speed));
  SURROUND_RETURN_IF_ERROR(check("traffic.truck_min_desired_speed", t.truck_min_desired_speed, 1.0, 70.0));
  SURROUND_RETURN_IF_ERROR(check("traffic.truck_max_desired_speed", t.truck_max_desired_speed, 1.0, 70.0));
  SURROUND_RETURN_IF_ERROR(check_order("traffic.truck_min_desired_speed", t.truck_min_desired_speed,
                                       "traffic.truck_max_desired_speed", t.truck_max_desired_speed));
  SURROUND_RETURN_IF_ERROR(check("traffic.min_time_headway", t.min_time_headway, 0.3, 4.0));
  SURROUND_RETURN_IF_ERROR(check("traffic.max_time_headway", t.max_time_headway, 0.3, 4.0));
  SURROUND_RETURN_IF_ERROR(check_order("traffic.min_time_headway", t.min_time_headway, "traffic.max_time_headway",
                                       t.max_time_headway));
  SURROUND_RETURN_IF_ERROR(check("traffic.min_politeness", t.min_politeness, 0.0, 2.0));
  SURROUND_RETURN_IF_ERROR(check("traffic.max_politeness", t.max_politeness, 0.0, 2.0));
  SURROUND_RETURN_IF_ERROR(check_order("traffic.min_politeness", t.min_politeness, "traffic.max_politeness",
                                       t.max_politeness));
  SURROUND_RETURN_IF_ERROR(validate(t.car_idm, "traffic.car_idm"));
  SURROUND_RETURN_IF_ERROR(validate(t.truck_idm, "traffic.truck_idm"));
  SURROUND_RETURN_IF_ERROR(validate(t.mobil, "traffic.mobil"));
  SURROUND_RETURN_IF_ERROR(check("traffic.window_behind", t.window_behind, 50.0, 5000.0));
  SURROUND_RETURN_IF_ERROR(check("traffic.window_ahead", t.window_ahead, 50.0, 5000.0));
  SURROUND_RETURN_IF_ERROR(check("traffic.spawn_interval", t.spawn_interval, c.step, 60.0));
  SURROUND_RETURN_IF_ERROR(check("traffic.decision_interval", t.decision_interval, c.step, 60.0));
  SURROUND_RETURN_IF_ERROR(check("traffic.max_deceleration", t.max_deceleration, 1.0, 15.0));
  SURROUND_RETURN_IF_ERROR(check("traffic.slowdown_rate", t.slowdown_rate, 0.0, 10.0));
  SURROUND_RETURN_IF_ERROR(check("traffic.slowdown_speed", t.slowdown_speed, 0.0, 70.0));
  SURROUND_RETURN_IF_ERROR(check("traffic.slowdown_min_duration", t.slowdown_min_duration, 0.0, 120.0));
  SURROUND_RETURN_IF_ERROR(check("traffic.slowdown_max_duration", t.slowdown_max_duration, 0.0, 120.0));
  SURROUND_RETURN_IF_ERROR(check_order("traffic.slowdown_min_duration", t.slowdown_min_duration,
                                       "traffic.slowdown_max_duration", t.slowdown_max_duration));
  SURROUND_RETURN_IF_ERROR(check("traffic.min_lane_change_speed", t.min_lane_change_speed, 0.0, 30.0));
  SURROUND_RETURN_IF_ERROR(check("traffic.max_lane_change_heading", t.max_lane_change_heading, 0.01, 0.5));
  SURROUND_RETURN_IF_ERROR(check("traffic.lane_end_urgency", t.lane_end_urgency, 0.0, 20.0));
  SURROUND_RETURN_IF_ERROR(check("traffic.lane_end_lookahead", t.lane_end_lookahead, 0.0, 5000.0));
  const EgoParams& e = c.ego;
  SURROUND_RETURN_IF_ERROR(validate(e.idm, "ego.idm"));
  SURROUND_RETURN_IF_ERROR(validate(e.mobil, "ego.mobil"));
  SURROUND_RETURN_IF_ERROR(check("ego.length", e.length, 2.0, 20.0));
  SURROUND_RETURN_IF_ERROR(check("ego.width", e.width, 1.0, 3.0));
  SURROUND_RETURN_IF_ERROR(check("ego.height", e.height, 1.0, 4.5));
  SURROUND_RETURN_IF_ERROR(check("ego.rear_axle_to_center", e.rear_axle_to_center, -5.0, 5.0));
  SURROUND_RETURN_IF_ERROR(check("ego.wheelbase", e.wheelbase, 1.0, 8.0));
  SURROUND_RETURN_IF_ERROR(check("ego.start_station", e.start_station, std::max(t.window_behind, 1.0), 1e6));
  SURROUND_RETURN_IF_ERROR(check("ego.start_speed", e.start_speed, -1.0, 70.0));
  const int lanes = c.road.lane_count + (c.road.on_ramp ? 1 : 0);
  if (e.start_lane < -1 || e.start_lane >= lanes) {
    return invalid_argument("ego.start_lane = " + std::to_string(e.start_lane) + " is out of range: allowed [-1, " +
                            std::to_string(lanes - 1) + "]");
  }
  if (c.road.on_ramp && e.start_lane == c.road.lane_count && e.start_station >= c.road.on_ramp->taper_start) {
    return invalid_argument("ego.start_station must lie before road.on_ramp.taper_start when the ego starts on the ramp");
  }
  SURROUND_RETURN_IF_ERROR(validate(c.sensors.can));
  for (const ObjectSensorParams& s : c.sensors.object_sensors) SURROUND_RETURN_IF_ERROR(validate(s));
  SURROUND_RETURN_IF_ERROR(validate(c.camera_render));
  return Status::ok_status();
}

Status apply_config(ConfigReader& reader, ScenarioConfig& c) {
  ConfigReader road = reader.section("road");
  road.read("lane_count", c.road.lane_count, 1, 8);
  road.read("lane_width", c.road.lane_width, 2.5, 5.0);
  road.read("min_curve_radius", c.road.min_curve_radius, 30.0, 1e6);
  road.read("max_curve_radius", c.road.max_curve_radius, 30.0, 1e6);
  road.read("botts_dots_probability", c.road.botts_dots_probability, 0.0, 1.0);
  road.read("solid_section_probability", c.road.solid_section_probability, 0.0, 1.0);

  ConfigReader traffic = reader.section("traffic");
  traffic.read("density", c.traffic.density, 0.0, 150.0);
  traffic.read("truck_fraction", c.traffic.truck_fraction, 0.0, 1.0);
  traffic.read("car_min_desired_speed", c.traffic.car_min_desired_speed, 1.0, 70.0);
  traffic.read("car_max_desired_speed", c.traffic.car_max_desired_speed, 1.0, 70.0);
  traffic.read("min_time_headway", c.traffic.min_time_headway, 0.3, 4.0);
  traffic.read("max_time_headway", c.traffic.max_time_headway, 0.3, 4.0);
  traffic.read("min_politeness", c.traffic.min_politeness, 0.0, 2.0);
  traffic.read("max_politeness", c.traffic.max_politeness, 0.0, 2.0);
  traffic.read("slowdown_rate", c.traffic.slowdown_rate, 0.0, 10.0);

  ConfigReader ego = reader.section("ego");
  ego.read("desired_speed", c.ego.idm.desired_speed, 0.5, 70.0);
  ego.read("time_headway", c.ego.idm.time_headway, 0.3, 5.0);
  ego.read("start_speed", c.ego.start_speed, -1.0, 70.0);
  ego.read("start_lane", c.ego.start_lane, -1, 8);
  ego.read("autonomous_lane_changes", c.ego.autonomous_lane_changes);

  ConfigReader can = reader.section("can");
  can.read("rate_hz", c.sensors.can.rate_hz, 1.0, 1000.0);
  can.read("speed_noise", c.sensors.can.speed_noise, 0.0, 10.0);
  can.read("yaw_rate_noise", c.sensors.can.yaw_rate_noise, 0.0, 1.0);

  ConfigReader render = reader.section("camera_render");
  render.read("frame_rate_hz", c.camera_render.frame_rate_hz, 1.0, 120.0);
  render.read("pixel_noise", c.camera_render.pixel_noise, 0.0, 50.0);
  render.read("brightness_jitter", c.camera_render.brightness_jitter, 0.0, 50.0);
  render.read("shadow_probability", c.camera_render.shadow_probability, 0.0, 1.0);
  render.read("diagnostic_occluder_vehicles", c.camera_render.diagnostic_occluder_vehicles);
  render.read("diagnostic_paint_over_vehicles", c.camera_render.diagnostic_paint_over_vehicles);
  render.read("diagnostic_vehicle_shadow", c.camera_render.diagnostic_vehicle_shadow);

  SURROUND_RETURN_IF_ERROR(reader.finish());
  return validate(c);
}

}  // namespace surround::sim
