#include "surround/tracking/tracker_params.hpp"

namespace surround::tracking {

namespace {
void read_noise(ConfigReader section, SensorNoise& noise) {
  section.read("position_sigma_x", noise.position_sigma_x, 0.01, 10.0);
  section.read("position_sigma_z", noise.position_sigma_z, 0.01, 10.0);
  section.read("velocity_sigma", noise.velocity_sigma, 0.01, 20.0);
}
}  // namespace

Result<TrackerParams> load_tracker_params(ConfigReader section) {
  TrackerParams p;
  section.read("sigma_a", p.sigma_a, 0.01, 20.0);
  section.read("gate_chi2", p.gate_chi2, 1.0, 100.0);
  section.read("confirm_hits", p.confirm_hits, 1, 50);
  section.read("confirm_window", p.confirm_window, 1, 50);
  section.read("max_coast", p.max_coast, 0.0, 10.0);
  section.read("max_position_sigma", p.max_position_sigma, 0.1, 100.0);
  section.read("max_tracks", p.max_tracks, 1, 10000);
  section.read("merge_chi2", p.merge_chi2, 0.0, 100.0);
  section.read("merge_max_distance", p.merge_max_distance, 0.0, 10.0);
  section.read("initial_velocity_sigma", p.initial_velocity_sigma, 0.1, 100.0);
  section.read("attribute_smoothing", p.attribute_smoothing, 0.01, 1.0);
  section.read("min_speed_for_heading", p.min_speed_for_heading, 0.0, 50.0);
  section.read("timestamp_tolerance", p.timestamp_tolerance, 0.0, 1.0);
  read_noise(section.section("radar"), p.radar);
  read_noise(section.section("lidar"), p.lidar);
  if (section.status().ok() && p.confirm_hits > p.confirm_window) {
    section.fail("confirm_hits", "= " + std::to_string(p.confirm_hits) + " must not exceed confirm_window = " +
                                     std::to_string(p.confirm_window));
  }
  SURROUND_RETURN_IF_ERROR(section.status());
  return p;
}

}  // namespace surround::tracking
