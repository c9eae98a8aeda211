#include "surround/lcm/lcm_params.hpp"

#include "surround/common/param_check.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace surround::lcm {

namespace {

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

void visit(LcmParams& p, ParamCheck& c) {
  c.real("spatial_cost_gain", p.spatial_cost_gain, 0.0, 1e4);
  c.whole("search_cells", p.search_cells, 0, 50);
  c.real("preparation_time", p.preparation_time, 0.5, 20.0);
  c.real("preparation_time_step", p.preparation_time_step, 0.0, 20.0);
  c.real("min_preparation_time", p.min_preparation_time, 0.5, 20.0);
  c.real("ttc_threshold", p.ttc_threshold, 0.0, 60.0);
  c.real("safe_time_gap", p.safe_time_gap, 0.0, 5.0);
  c.real("min_gap", p.min_gap, 0.0, 50.0);
  c.real("safe_acceleration_gain", p.safe_acceleration_gain, 0.5, 10.0);
  c.real("max_acceleration", p.max_acceleration, 0.1, 10.0);
  c.real("min_closing_speed", p.min_closing_speed, 0.001, 5.0);
  c.real("infeasible_cost", p.infeasible_cost, 1.0, 1e9);
  c.real("max_valid_cost", p.max_valid_cost, 0.0, 1e9);
  c.real("wait_step", p.wait_step, 0.0, 10.0);
  c.real("max_wait_time", p.max_wait_time, 0.0, 20.0);
  c.real("wait_cost", p.wait_cost, 0.0, 1e4);
  c.flag("rss_enabled", p.rss_enabled);
  c.real("rss_response_time", p.rss_response_time, 0.0, 5.0);
  c.real("rss_max_accel", p.rss_max_accel, 0.0, 10.0);
  c.real("rss_min_brake", p.rss_min_brake, 0.5, 15.0);
  c.real("rss_max_brake", p.rss_max_brake, 0.5, 15.0);
  c.real("rss_lane_change_duration", p.rss_lane_change_duration, 0.0, 20.0);
  c.real("rss_check_period", p.rss_check_period, 0.01, 2.0);
  c.real("rss_distance_margin", p.rss_distance_margin, 0.0, 50.0);
  c.real("rss_other_accel", p.rss_other_accel, 0.0, 5.0);
  c.real("rss_ego_change_accel", p.rss_ego_change_accel, 0.0, 5.0);
  c.real("rss_ego_return_decel", p.rss_ego_return_decel, 0.0, 10.0);
  c.flag("rss_follower_may_pass", p.rss_follower_may_pass);
  c.real("rss_follower_pass_below", p.rss_follower_pass_below, -10.0, 10.0);
  c.flag("rss_leader_may_change", p.rss_leader_may_change);
  c.real("rss_leader_change_above", p.rss_leader_change_above, -10.0, 10.0);
  c.flag("rss_beyond_lane_may_enter", p.rss_beyond_lane_may_enter);
  c.real("rss_passed_accel", p.rss_passed_accel, 0.0, 10.0);
  c.real("rss_track_sigmas", p.rss_track_sigmas, 0.0, 10.0);
  c.flag("rss_track_acceleration", p.rss_track_acceleration);
  c.real("rss_ego_speed_margin", p.rss_ego_speed_margin, 0.0, 50.0);
  c.flag("rss_ego_idm", p.rss_ego_idm);
  c.real("rss_ego_model_error", p.rss_ego_model_error, 0.0, 5.0);
  c.real("ego_idm_max_accel", p.ego_idm_max_accel, 0.1, 10.0);
  c.real("ego_idm_comfortable_decel", p.ego_idm_comfortable_decel, 0.1, 10.0);
  c.real("ego_idm_time_headway", p.ego_idm_time_headway, 0.0, 5.0);
  c.real("ego_idm_min_gap", p.ego_idm_min_gap, 0.0, 50.0);
  c.real("ego_idm_max_decel", p.ego_idm_max_decel, 0.1, 15.0);
  c.real("observed_range_ahead", p.observed_range_ahead, 0.0, 1000.0);
  c.real("observed_range_behind", p.observed_range_behind, 0.0, 1000.0);
  c.real("lane_order_margin", p.lane_order_margin, 0.0, 1000.0);
  c.real("unseen_closing_speed", p.unseen_closing_speed, 0.0, 30.0);
  c.real("lane_entry_speed", p.lane_entry_speed, 0.0, 5.0);
  c.real("lane_entry_margin", p.lane_entry_margin, 0.0, 3.0);
  c.real("lane_entry_time", p.lane_entry_time, 0.0, 30.0);
  c.real("lane_entry_time_min_speed", p.lane_entry_time_min_speed, 0.01, 5.0);
  c.real("ego_length", p.ego_length, 1.0, 30.0);
  c.real("ego_centre_z", p.ego_centre_z, -10.0, 10.0);
  if (!c.status().ok()) return;
  if (p.max_valid_cost >= p.infeasible_cost) {
    c.fail("max_valid_cost", "= " + fmt(p.max_valid_cost) + " must be below infeasible_cost = " +
                                 fmt(p.infeasible_cost) + " (else an infeasible manoeuvre could be valid)");
  }
}

}  // namespace

Status validate(const LcmParams& params) { return validate_with_visit(params, "lcm", visit); }

Result<LcmParams> load_lcm_params(ConfigReader section) { return load_with_visit<LcmParams>(section, visit); }

}  // namespace surround::lcm
