#include "surround/dpdm/dpdm_params.hpp"

#include "surround/common/param_check.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace surround::dpdm {

namespace {

void visit(DpdmParams& p, ParamCheck& c) {
  c.whole("rows", p.rows, 1, 200);
  c.whole("rows_behind", p.rows_behind, 0, 199);
  c.whole("lanes", p.lanes, 1, 9);
  c.real("cell_length", p.cell_length, 1.0, 20.0);
  c.real("default_lane_width", p.default_lane_width, 2.0, 6.0);
  c.real("min_lane_width", p.min_lane_width, 1.0, 6.0);
  c.real("max_lane_width", p.max_lane_width, 2.0, 10.0);
  c.real("min_speed_for_path_curvature", p.min_speed_for_path_curvature, 0.1, 50.0);
  c.real("prediction_horizon", p.prediction_horizon, 0.0, 2.0);
  c.real("prediction_accel_sigma", p.prediction_accel_sigma, 0.0, 20.0);
  c.real("occupancy_sample_spacing", p.occupancy_sample_spacing, 0.1, 20.0);
  c.real("transition_period", p.transition_period, 0.001, 10.0);
  c.real("p_drivable_given_drivable", p.p_drivable_given_drivable, 0.0, 1.0);
  c.real("p_drivable_given_blocked", p.p_drivable_given_blocked, 0.0, 1.0);
  c.real("initial_probability", p.initial_probability, 0.0, 1.0);
  // Strictly inside (0, 1) so that a Bayes update never divides by zero.
  c.real("p_vehicle_free_given_drivable", p.p_vehicle_free_given_drivable, 0.001, 0.999);
  c.real("p_vehicle_free_given_blocked", p.p_vehicle_free_given_blocked, 0.001, 0.999);
  c.real("p_lane_pass_given_drivable", p.p_lane_pass_given_drivable, 0.001, 0.999);
  c.real("p_lane_pass_given_blocked", p.p_lane_pass_given_blocked, 0.001, 0.999);
  c.flag("undetected_marking_blocks", p.undetected_marking_blocks);
  if (!c.status().ok()) return;
  if (p.lanes % 2 == 0) c.fail("lanes", "= " + std::to_string(p.lanes) + " must be odd (the ego lane in the middle)");
  if (p.rows_behind >= p.rows) {
    c.fail("rows_behind", "= " + std::to_string(p.rows_behind) + " must be less than rows = " + std::to_string(p.rows));
  }
  if (!(p.min_lane_width < p.default_lane_width && p.default_lane_width < p.max_lane_width)) {
    c.fail("default_lane_width", "must lie strictly between min_lane_width and max_lane_width");
  }
  if (p.p_drivable_given_blocked > p.p_drivable_given_drivable) {
    c.fail("p_drivable_given_blocked",
           "must not exceed p_drivable_given_drivable (the chain must not oscillate, so that it can be "
           "scaled to any time step)");
  }
  if (p.p_drivable_given_drivable - p.p_drivable_given_blocked >= 1.0) {
    c.fail("p_drivable_given_drivable", "= 1 with p_drivable_given_blocked = 0 never forgets: lower it below 1");
  }
  if (p.p_vehicle_free_given_blocked >= p.p_vehicle_free_given_drivable) {
    c.fail("p_vehicle_free_given_blocked", "must be less than p_vehicle_free_given_drivable");
  }
  if (p.p_lane_pass_given_blocked >= p.p_lane_pass_given_drivable) {
    c.fail("p_lane_pass_given_blocked", "must be less than p_lane_pass_given_drivable");
  }
}

}  // namespace

Status validate(const DpdmParams& params) { return validate_with_visit(params, "dpdm", visit); }

Result<DpdmParams> load_dpdm_params(ConfigReader section) { return load_with_visit<DpdmParams>(section, visit); }

}  // namespace surround::dpdm
