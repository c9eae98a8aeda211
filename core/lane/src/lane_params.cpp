#include "surround/lane/lane_params.hpp"

namespace surround::lane {

Result<LaneParams> load_lane_params(ConfigReader section) {
  LaneParams p;
  ConfigReader ipm = section.section("ipm");
  ipm.read("x_min", p.ipm.x_min, -30.0, 0.0);
  ipm.read("x_max", p.ipm.x_max, 0.0, 30.0);
  ipm.read("z_min", p.ipm.z_min, 1.0, 50.0);
  ipm.read("z_max", p.ipm.z_max, 5.0, 150.0);
  ipm.read("resolution_x", p.ipm.resolution_x, 0.01, 0.5);
  ipm.read("resolution_z", p.ipm.resolution_z, 0.01, 1.0);
  ConfigReader filter = section.section("filter");
  filter.read("sigma_px", p.filter.sigma_px, 0.5, 10.0);
  filter.read("min_ridge_response", p.filter.min_ridge_response, 0.1, 255.0);
  filter.read("max_marking_slope", p.filter.max_marking_slope, 0.05, 2.0);
  filter.read("min_side_contrast", p.filter.min_side_contrast, 0.0, 255.0);
  ConfigReader fit = section.section("fit");
  fit.read("ransac_iterations", p.fit.ransac_iterations, 1, 10000);
  fit.read("inlier_tolerance", p.fit.inlier_tolerance, 0.01, 1.0);
  fit.read("min_inliers", p.fit.min_inliers, 3, 10000);
  fit.read("min_length", p.fit.min_length, 0.0, 100.0);
  fit.read("search_gate", p.fit.search_gate, 0.1, 3.0);
  fit.read("seed", p.fit.seed, 0, 2147483647);
  fit.read("initial_max_curvature", p.fit.initial_max_curvature, 1e-5, 0.1);
  fit.read("complete_lane", p.fit.complete_lane);
  fit.read("initial_heading_sigma", p.fit.initial_heading_sigma, 0.0, 1.0);
  fit.read("lead_vehicle_centring", p.fit.lead_vehicle_centring);
  fit.read("lead_vehicle_max_offset", p.fit.lead_vehicle_max_offset, 0.0, 5.0);
  fit.read("lead_vehicle_min_width", p.fit.lead_vehicle_min_width, 0.0, 10.0);
  fit.read("lead_vehicle_max_range", p.fit.lead_vehicle_max_range, 1.0, 200.0);
  fit.read("lead_vehicle_refit_kept_side", p.fit.lead_vehicle_refit_kept_side);
  fit.read("lead_vehicle_refit_gate", p.fit.lead_vehicle_refit_gate, 0.05, 3.0);
  fit.read("initial_search_length", p.fit.initial_search_length, 1.0, 150.0);
  ConfigReader track = section.section("track");
  track.read("sigma_phi", p.track.sigma_phi, 1e-4, 10.0);
  track.read("sigma_phi_rate", p.track.sigma_phi_rate, 1e-6, 1.0);
  track.read("sigma_slope", p.track.sigma_slope, 1e-6, 1.0);
  track.read("sigma_curvature", p.track.sigma_curvature, 1e-8, 0.1);
  track.read("sigma_width", p.track.sigma_width, 1e-5, 5.0);
  track.read("meas_sigma_offset", p.track.meas_sigma_offset, 1e-3, 5.0);
  track.read("meas_sigma_slope", p.track.meas_sigma_slope, 1e-5, 1.0);
  track.read("meas_sigma_curvature", p.track.meas_sigma_curvature, 1e-7, 0.1);
  track.read("default_speed", p.track.default_speed, 0.0, 100.0);
  track.read("max_coast", p.track.max_coast, 0.0, 60.0);
  track.read("min_lane_width", p.track.min_lane_width, 1.0, 10.0);
  track.read("max_lane_width", p.track.max_lane_width, 1.0, 10.0);
  track.read("min_tracked_lane_width", p.track.min_tracked_lane_width, 0.05, 10.0);
  track.read("max_taper", p.track.max_taper, 0.0, 1.0);
  track.read("prior_lane_width", p.track.prior_lane_width, 1.0, 10.0);
  track.read("lane_change_margin", p.track.lane_change_margin, 0.0, 2.0);
  ConfigReader marking = section.section("marking");
  marking.read("z_max", p.marking.z_max, 5.0, 150.0);
  marking.read("relative_threshold", p.marking.relative_threshold, 0.05, 1.0);
  marking.read("solid_coverage", p.marking.solid_coverage, 0.1, 1.0);
  marking.read("min_coverage", p.marking.min_coverage, 0.0, 1.0);
  marking.read("max_dot_length", p.marking.max_dot_length, 0.05, 5.0);
  marking.read("max_dot_gap", p.marking.max_dot_gap, 0.1, 20.0);
  marking.read("solid_min_run", p.marking.solid_min_run, 0.5, 150.0);
  marking.read("smoothing", p.marking.smoothing, 0.01, 1.0);
  marking.read("min_observed_length", p.marking.min_observed_length, 0.0, 150.0);
  marking.read("min_gap_length", p.marking.min_gap_length, 0.1, 50.0);
  marking.read("unseen_support", p.marking.unseen_support, 0.0, 1.0);
  marking.read("max_hidden_travel", p.marking.max_hidden_travel, 0.0, 1000.0);
  marking.read("accumulate", p.marking.accumulate);
  marking.read("accumulate_length", p.marking.accumulate_length, 1.0, 1000.0);
  marking.read("accumulate_bin", p.marking.accumulate_bin, 0.01, 1.0);
  marking.read("weak_threshold", p.marking.weak_threshold, 0.0, 1.0);
  marking.read("hold_ego_travel", p.marking.hold_ego_travel, 0.0, 1000.0);
  marking.read("hold_hidden_travel", p.marking.hold_hidden_travel, 0.0, 1000.0);
  marking.read("max_dash_gap", p.marking.max_dash_gap, 0.5, 100.0);
  marking.read("far_guard", p.marking.far_guard, 0.0, 5.0);
  ConfigReader cal = section.section("calibration");
  cal.read("default_height", p.calibration.default_height, 0.2, 10.0);
  cal.read("default_focal_ratio", p.calibration.default_focal_ratio, 0.1, 10.0);
  cal.read("horizon_smoothing", p.calibration.horizon_smoothing, 0.001, 1.0);
  cal.read("rebuild_threshold_px", p.calibration.rebuild_threshold_px, 0.0, 100.0);
  cal.read("refine_with_calibration", p.calibration.refine_with_calibration);
  ConfigReader output = section.section("output");
  output.read("min_confidence", p.output.min_confidence, 0.0, 1.0);
  output.read("polyline_z_max", p.output.polyline_z_max, 5.0, 500.0);
  output.read("polyline_step", p.output.polyline_step, 0.05, 20.0);
  output.read("inferred_confidence", p.output.inferred_confidence, 0.0, 1.0);
  ConfigReader mask = section.section("vehicle_mask");
  mask.read("marking_size_px", p.vehicle_mask.marking_size_px, 1.0, 100.0);
  mask.read("box_margin_px", p.vehicle_mask.box_margin_px, 0.0, 200.0);
  mask.read("mask_ridge", p.vehicle_mask.mask_ridge);
  mask.read("ground_contact", p.vehicle_mask.ground_contact);
  mask.read("vehicle_width", p.vehicle_mask.vehicle_width, 0.0, 5.0);
  mask.read("fringe_px", p.vehicle_mask.fringe_px, 0.0, 50.0);
  mask.read("fringe_side_contrast", p.vehicle_mask.fringe_side_contrast, 0.0, 255.0);
  mask.read("fringe_relative_contrast", p.vehicle_mask.fringe_relative_contrast, 0.0, 2.0);
  mask.read("fringe_reference_quantile", p.vehicle_mask.fringe_reference_quantile, 0.0, 1.0);
  if (section.status().ok()) {
    if (p.ipm.z_max <= p.ipm.z_min) section.fail("ipm.z_max", "must exceed ipm.z_min");
    if (p.track.max_lane_width <= p.track.min_lane_width) {
      section.fail("track.max_lane_width", "must exceed track.min_lane_width");
    }
    if (p.track.min_tracked_lane_width > p.track.min_lane_width) {
      section.fail("track.min_tracked_lane_width", "must not exceed track.min_lane_width");
    }
    if (p.track.prior_lane_width < p.track.min_lane_width || p.track.prior_lane_width > p.track.max_lane_width) {
      section.fail("track.prior_lane_width", "must lie within [track.min_lane_width, track.max_lane_width]");
    }
    if (p.marking.accumulate_length < p.marking.z_max - p.ipm.z_min) {
      section.fail("marking.accumulate_length", "must be at least marking.z_max - ipm.z_min (one frame's view)");
    }
    if (p.marking.weak_threshold > p.marking.relative_threshold) {
      section.fail("marking.weak_threshold", "must not exceed marking.relative_threshold");
    }
    if (p.marking.min_coverage >= p.marking.solid_coverage) {
      section.fail("marking.min_coverage", "must be below marking.solid_coverage");
    }
  }
  SURROUND_RETURN_IF_ERROR(section.status());
  return p;
}

}  // namespace surround::lane
