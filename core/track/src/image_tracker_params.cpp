#include <cmath>
#include <sstream>
#include <string>

#include "surround/track/image_tracker.hpp"
#include "surround/track/particle_image_tracker.hpp"

namespace surround::track {

std::unique_ptr<ImageTracker> make_kalman_image_tracker(const ImageTrackerParams& params);  // kalman_image_tracker.cpp
std::unique_ptr<ParticleImageTracker> make_particle_image_tracker(const ImageTrackerParams& params);  // particle_image_tracker.cpp

namespace {

std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// closed_low / closed_high: whether the bound itself is allowed.
Status check_range(const char* field, double value, double low, bool closed_low, double high, bool closed_high) {
  const bool above_low = closed_low ? value >= low : value > low;
  const bool below_high = closed_high ? value <= high : value < high;
  if (std::isfinite(value) && above_low && below_high) return Status::ok_status();
  return invalid_argument(std::string(field) + " must be in " + (closed_low ? "[" : "(") + format_number(low) + ", " +
                          format_number(high) + (closed_high ? "]" : ")") + ", got " + format_number(value));
}

}  // namespace

Status validate_image_tracker_params(const ImageTrackerParams& p) {
  if (p.method != "kalman" && p.method != "particle") {
    return invalid_argument("method must be \"kalman\" or \"particle\", got \"" + p.method + "\"");
  }
  SURROUND_RETURN_IF_ERROR(check_range("confirm_frames", p.confirm_frames, 1, true, 100, true));
  SURROUND_RETURN_IF_ERROR(check_range("max_missed_frames", p.max_missed_frames, 1, true, 1000, true));
  SURROUND_RETURN_IF_ERROR(check_range("instant_confirm_score", p.instant_confirm_score, 0, true, 1, true));
  SURROUND_RETURN_IF_ERROR(check_range("gate_min_iou", p.gate_min_iou, 0, true, 1, true));
  SURROUND_RETURN_IF_ERROR(
      check_range("gate_max_center_distance_px", p.gate_max_center_distance_px, 0, true, 10000, true));
  SURROUND_RETURN_IF_ERROR(check_range("track_score_gain", p.track_score_gain, 0, false, 1, true));
  SURROUND_RETURN_IF_ERROR(
      check_range("track_score_miss_evidence", p.track_score_miss_evidence, 0, true, 1, true));
  SURROUND_RETURN_IF_ERROR(
      check_range("part_min_inside_fraction", p.part_min_inside_fraction, 0, false, 1, true));
  SURROUND_RETURN_IF_ERROR(check_range("part_max_area_ratio", p.part_max_area_ratio, 0, false, 1, false));
  SURROUND_RETURN_IF_ERROR(check_range("part_max_frames", p.part_max_frames, 0, true, 1000, true));
  SURROUND_RETURN_IF_ERROR(check_range("part_border_margin_px", p.part_border_margin_px, 0, true, 1000, true));
  SURROUND_RETURN_IF_ERROR(check_range("image_width_px", p.image_width_px, 0, true, 100000, true));
  SURROUND_RETURN_IF_ERROR(check_range("image_height_px", p.image_height_px, 0, true, 100000, true));
  SURROUND_RETURN_IF_ERROR(
      check_range("kalman_process_noise_px_per_s2", p.kalman_process_noise_px_per_s2, 0, false, 1e6, true));
  SURROUND_RETURN_IF_ERROR(
      check_range("kalman_measurement_noise_px", p.kalman_measurement_noise_px, 0, false, 1000, true));
  SURROUND_RETURN_IF_ERROR(check_range("kalman_initial_velocity_sigma_px_per_s",
                                       p.kalman_initial_velocity_sigma_px_per_s, 0, false, 1e6, true));
  SURROUND_RETURN_IF_ERROR(check_range("particle_count", p.particle_count, 10, true, 1000000, true));
  SURROUND_RETURN_IF_ERROR(check_range("particle_gamma", p.particle_gamma, 0, false, 1, false));
  SURROUND_RETURN_IF_ERROR(
      check_range("particle_position_noise_px", p.particle_position_noise_px, 0, true, 1000, true));
  SURROUND_RETURN_IF_ERROR(check_range("particle_size_noise_px", p.particle_size_noise_px, 0, true, 1000, true));
  SURROUND_RETURN_IF_ERROR(
      check_range("particle_velocity_noise_px_per_s", p.particle_velocity_noise_px_per_s, 0, true, 1e6, true));
  SURROUND_RETURN_IF_ERROR(check_range("particle_init_spread_px", p.particle_init_spread_px, 0, false, 1000, true));
  SURROUND_RETURN_IF_ERROR(
      check_range("particle_likelihood_sigma_px", p.particle_likelihood_sigma_px, 0, false, 1000, true));
  return Status::ok_status();
}

Result<ImageTrackerParams> load_image_tracker_params(ConfigReader section) {
  ImageTrackerParams p;
  // Wide read ranges (types and finiteness); validate_image_tracker_params has the exact ranges.
  constexpr double kAny = 1e12;
  section.read("method", p.method, {"kalman", "particle"});
  section.read("confirm_frames", p.confirm_frames, 1, 100);
  section.read("max_missed_frames", p.max_missed_frames, 1, 1000);
  section.read("instant_confirm_score", p.instant_confirm_score, -kAny, kAny);
  section.read("gate_min_iou", p.gate_min_iou, 0.0, 1.0);
  section.read("gate_max_center_distance_px", p.gate_max_center_distance_px, 0.0, 10000.0);
  section.read("track_score_gain", p.track_score_gain, -kAny, kAny);
  section.read("track_score_miss_evidence", p.track_score_miss_evidence, 0.0, 1.0);
  section.read("part_observations", p.part_observations);
  section.read("part_min_inside_fraction", p.part_min_inside_fraction, -kAny, kAny);
  section.read("part_max_area_ratio", p.part_max_area_ratio, -kAny, kAny);
  section.read("part_max_frames", p.part_max_frames, -1000000, 1000000);
  section.read("part_border_margin_px", p.part_border_margin_px, -kAny, kAny);
  section.read("image_width_px", p.image_width_px, -kAny, kAny);
  section.read("image_height_px", p.image_height_px, -kAny, kAny);
  section.read("kalman_process_noise_px_per_s2", p.kalman_process_noise_px_per_s2, -kAny, kAny);
  section.read("kalman_measurement_noise_px", p.kalman_measurement_noise_px, -kAny, kAny);
  section.read("kalman_initial_velocity_sigma_px_per_s", p.kalman_initial_velocity_sigma_px_per_s, -kAny, kAny);
  section.read("particle_count", p.particle_count, 10, 1000000);
  section.read("particle_gamma", p.particle_gamma, -kAny, kAny);
  section.read("particle_position_noise_px", p.particle_position_noise_px, 0.0, 1000.0);
  section.read("particle_size_noise_px", p.particle_size_noise_px, 0.0, 1000.0);
  section.read("particle_velocity_noise_px_per_s", p.particle_velocity_noise_px_per_s, 0.0, 1e6);
  section.read("particle_init_spread_px", p.particle_init_spread_px, -kAny, kAny);
  section.read("particle_likelihood_sigma_px", p.particle_likelihood_sigma_px, -kAny, kAny);
  int seed = static_cast<int>(p.seed);
  section.read("seed", seed, 0, 2147483647);
  p.seed = static_cast<std::uint64_t>(seed);
  SURROUND_RETURN_IF_ERROR(section.status());
  if (const Status s = validate_image_tracker_params(p); !s.ok()) {
    return invalid_argument(section.full_key("") + s.message());
  }
  return p;
}

Result<std::unique_ptr<ImageTracker>> create_image_tracker(const ImageTrackerParams& params) {
  SURROUND_RETURN_IF_ERROR(validate_image_tracker_params(params));
  if (params.method == "particle") return std::unique_ptr<ImageTracker>(make_particle_image_tracker(params));
  return make_kalman_image_tracker(params);
}

Result<std::unique_ptr<ParticleImageTracker>> create_particle_image_tracker(const ImageTrackerParams& params) {
  SURROUND_RETURN_IF_ERROR(validate_image_tracker_params(params));
  return make_particle_image_tracker(params);
}

}  // namespace surround::track
