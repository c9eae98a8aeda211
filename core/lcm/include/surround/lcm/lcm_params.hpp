// Parameters of the lane change / merge recommender, loaded from deploy/config/lcm.yaml.
#pragma once

#include "surround/common/config.hpp"
#include "surround/common/status.hpp"

namespace surround::lcm {

struct LcmParams {
  // Cost function (Sec. 7.4.1).
  double spatial_cost_gain = 100.0;    // K of Eq. 7.9 (dimensionless)
  int search_cells = 5;                // cells probed ahead and behind the ego: 5 x 5 m = 25 m
  double preparation_time = 5.0;       // [s] t of Eq. 7.10: the 4-6 s a driver takes to change lanes
  // A target-lane cell infeasible in preparation_time is tried in preparation_time - step, - 2 step,
  // ... down to min_preparation_time: 5, 3.5 and 2 s, the timing grid from 2 s on (a quicker
  // manoeuvre leaves the other vehicles' drift less time). 0 = off. On by default since session 7:
  // more recommendations, no added unsafe one, on development, held-out and 440-459 seeds
  // (docs/lcm_eval.md, "Session 7").
  double preparation_time_step = 1.5;  // [s]
  double min_preparation_time = 2.0;   // [s]
  double ttc_threshold = 5.0;          // [s] tau of Eq. 7.12: only vehicles closing faster matter
  double safe_time_gap = 1.0;          // [s] t_s of Eq. 7.12: headway kept after matching speeds
  double min_gap = 2.0;                // [m] bumper-to-bumper gap below which a cell is infeasible
  double safe_acceleration_gain = 1.5; // the 3/2 of Eq. 7.12 (3x the kinematic minimum 1/2)
  double max_acceleration = 3.0;       // [m/s^2] |a| beyond this is infeasible (distance or safe)
  double min_closing_speed = 0.1;      // [m/s] below this a vehicle is not closing (TTC infinite)
  double infeasible_cost = 1000.0;     // cost of a cell no bounded acceleration makes safe
  double max_valid_cost = 60.0;        // a recommendation costing more is invalid (Sec. 7.4.2)
  // Waiting at constant speed before changing into the cell beside the ego, when changing now is
  // infeasible: waits of wait_step, 2 wait_step, ... up to max_wait_time; 0 = no waiting.
  double wait_step = 1.0;              // [s]
  double max_wait_time = 4.0;          // [s]
  double wait_cost = 2.0;              // cost per second waited (dimensionless per s)

  // RSS feasibility (Shalev-Shwartz et al. 2017, longitudinal): a target-lane cell is infeasible
  // when the gap to a target-lane vehicle falls below rss_min_safe_distance at any instant of the
  // change (checked every rss_check_period over rss_lane_change_duration), with every other vehicle
  // assumed to accelerate against the ego at rss_other_accel from now on. Where the sensors do not
  // see (beyond observed_range_ahead / _behind), an unseen vehicle is assumed at the edge of the
  // coverage, unseen_closing_speed slower (ahead) or faster (behind) than the ego. Same RSS values
  // as core/lcm_eval's judge.
  bool rss_enabled = true;
  double rss_response_time = 1.0;         // rho [s]
  double rss_max_accel = 3.5;             // a_max,accel [m/s^2] of the rear vehicle during rho
  double rss_min_brake = 4.0;             // a_min,brake [m/s^2] the rear vehicle is sure to manage
  double rss_max_brake = 8.0;             // a_max,brake [m/s^2] the front vehicle might brake with
  double rss_lane_change_duration = 6.0;  // [s] start to end of the change (the simulator's 4-6 s, longest)
  double rss_check_period = 0.5;          // [s] spacing of the instants checked during the change
  // [m] the planner asks this much more than the RSS minimum of every gap it checks: a buffer for what
  // the prediction does not model (track position and length errors of a few decimetres, the ego's
  // real speed profile against the planned one). 0 = the bare RSS distance. Session 7: 1 m cut the
  // unsafe recommendations on new seeds 2000-2099 from 294 to 247 for 4.6 % fewer recommendations.
  double rss_distance_margin = 1.0;
  double rss_other_accel = 0.3;           // [m/s^2] others: ahead brake, behind speed up, by this much
  double rss_ego_change_accel = 1.0;      // [m/s^2] the ego during the change: toward ahead / behind
  double rss_ego_return_decel = 4.0;      // [m/s^2] ... and back to its speed before the manoeuvre
  // A manoeuvre that slows the ego down is checked against the ego lane's follower too, as if it
  // were in the target lane (it may pull out to pass the slowing ego, as the simulator's MOBIL does).
  bool rss_follower_may_pass = true;
  double rss_follower_pass_below = 0.0;  // [m/s^2] ... for manoeuvres with an acceleration below this
  // A manoeuvre that speeds the ego up (acceleration above rss_leader_change_above) is checked
  // against the ego lane's leader too, as if in the target lane (it may change lanes meanwhile).
  // On by default since session 6 with rss_leader_change_above -10 (every manoeuvre), rss_ego_idm,
  // rss_passed_accel 2 and lane_entry_time 6: on every seed set measured, more recommendations and
  // fewer unsafe ones than the session-5 default (docs/lcm_eval.md, "Session 6").
  bool rss_leader_may_change = true;
  double rss_leader_change_above = -10.0;  // [m/s^2]
  // The nearest vehicles ahead and behind in the lane beyond the target lane are checked too, as if
  // in the target lane (they may change into it from the other side during the manoeuvre: the
  // simulator's drivers do so without a lateral precursor, docs/lcm_eval.md).
  bool rss_beyond_lane_may_enter = false;
  // [m/s^2] a target-lane vehicle the ego passes while preparing (ahead now, behind when the change
  // starts) is assumed to speed up at this, not rss_other_accel (a stopped or slow car may drive
  // off: the simulator's stop-and-go slowdowns end). 0 = off (rss_other_accel).
  double rss_passed_accel = 2.0;
  // The tracks' own uncertainty in the RSS check: a seen vehicle is checked from a state moved
  // toward the ego by this many standard deviations of its track (position sigma_z and speed
  // sigma_vz along the lane, from TrackedObject::covariance), then predicted as before. With
  // rss_other_accel it adds to the drift; it is meant to replace it where the drift only stood in
  // for tracking errors (docs/lcm_eval.md, "Session 7"). 0 = off.
  double rss_track_sigmas = 0.0;
  // Seen vehicles predicted at their estimated acceleration (ManeuverContext::track_accelerations,
  // clamped to +-rss_max_accel) instead of constant speed, rss_other_accel then being the error
  // around it; passed vehicles keep rss_passed_accel. Without accelerations in the context: off.
  bool rss_track_acceleration = false;
  // [m/s] speeding up during the change, the ego stays below its speed before or after the
  // preparation (the higher) plus this. The default, 50, leaves it uncapped: 2 m/s made every
  // held-out free-flow recommendation of surround-eval-lcm unsafe (docs/lcm_eval.md).
  double rss_ego_speed_margin = 50.0;
  // The ego during the change as its own car-following driver instead of the fixed drift above
  // (rss_ego_change_accel, rss_ego_return_decel, rss_ego_speed_margin then unused): IDM (Treiber
  // 2000) toward its cruise speed (ManeuverContext::ego_cruise_speed, else its speed before the
  // manoeuvre) behind the nearest vehicle ahead in the target lane and, checking a follower, in the
  // ego lane; its acceleration is assumed off the IDM's by rss_ego_model_error toward the vehicle
  // checked (the driver's parameters are not known exactly).
  bool rss_ego_idm = true;
  double rss_ego_model_error = 0.3;       // [m/s^2]
  double ego_idm_max_accel = 1.4;         // a [m/s^2]
  double ego_idm_comfortable_decel = 2.0; // b [m/s^2]
  double ego_idm_time_headway = 1.4;      // T [s]
  double ego_idm_min_gap = 2.0;           // s0 [m]
  double ego_idm_max_decel = 8.0;         // [m/s^2] the IDM's braking is floored here
  double observed_range_ahead = 100.0;    // [m] from the ego's centre: the target lane is seen this far ahead
  double observed_range_behind = 80.0;    // [m] ... and this far behind (the default sensor suite's reach)
  double lane_order_margin = 20.0;        // [m] target-lane vehicles this much beyond the nearest (at the change start) are checked too
  double unseen_closing_speed = 2.0;      // [m/s] an unseen vehicle's speed relative to the ego (toward it)
  // A vehicle of a neighbouring lane counts in that lane too when it moves toward it faster than
  // lane_entry_speed (relative to the lane's direction) or its side is within lane_entry_margin of it.
  double lane_entry_speed = 0.3;          // [m/s]
  double lane_entry_margin = 0.4;         // [m]
  // Lane-change intent (the seed's Eq. 7.3 uses the tracked heading and yaw rate): a vehicle whose
  // side, at its lateral speed toward a neighbouring lane (relative to the lane's direction, at
  // least lane_entry_time_min_speed), reaches that lane's edge within lane_entry_time counts in
  // that lane too (time-to-line-crossing within the manoeuvre). 0 = off: the two rules above only.
  double lane_entry_time = 6.0;           // [s]
  double lane_entry_time_min_speed = 0.1; // [m/s] below this the lateral speed is taken as noise

  // The ego vehicle.
  double ego_length = 4.8;             // [m]
  double ego_centre_z = 1.4;           // [m] from the rear axle (the ego frame's origin) forward to its centre
};

Status validate(const LcmParams& params);

// Reads the keys of `section` (e.g. cfg.section("lcm")) over the defaults; errors name the key and
// the allowed range. Call finish() on the root reader afterwards to catch unknown keys.
Result<LcmParams> load_lcm_params(ConfigReader section);

}  // namespace surround::lcm
