// The three cost terms of the seed's Sec. 7.4.1 as pure functions.
#pragma once

#include <array>

#include "surround/lcm/lcm_params.hpp"

namespace surround::lcm {

// Eq. 7.9: K (1 - P(D)).
inline double spatial_cost(double probability_drivable, double gain) { return gain * (1.0 - probability_drivable); }

// Eq. 7.10 solved for a: the constant acceleration [m/s^2] that puts the ego `distance` [m] ahead
// of where constant speed would after `time` [s] (time > 0): a = 2 D / t^2.
inline double distance_acceleration(double distance, double time) { return 2.0 * distance / (time * time); }

// Eq. 7.11: a D with unit mass, >= 0 since a and D share their sign.
inline double distance_cost(double acceleration, double distance) { return acceleration * distance; }

// Eq. 7.12 for one vehicle in the lane the ego will be in.
struct SafeDynamics {
  bool pertinent = false;     // closing with TTC < tau
  bool feasible = true;       // false: no acceleration within max_acceleration keeps a safe gap
  double ttc = 0.0;           // [s] bumper-to-bumper time to collision; +inf when not closing
  double acceleration = 0.0;  // [m/s^2] a_safe, toward the vehicle's speed
  double time = 0.0;          // [s] t_safe = (v_o - v_ego) / a_safe
  double distance = 0.0;      // [m] D_safe = a_safe t_safe^2 / 2
  double cost = 0.0;          // a_safe D_safe = (v_o - v_ego)^2 / 2
};

// x_o [m]: the vehicle's centre relative to the ego's centre along the lane (ahead positive);
// v_o, v_ego [m/s] over ground; lengths [m] give the bumper-to-bumper gap
// g = |x_o| - (ego_length + other_length) / 2. With the room left beyond the safe headway,
// r = g - min_gap - v_o t_s:
//   - g < min_gap: infeasible (the ego would overlap or touch it);
//   - not closing, i.e. (v_ego - v_o) sign(x_o) <= min_closing_speed (this covers the seed's
//     singular v_ego = v_o, TTC = x_o / 0): not pertinent; still infeasible when r <= 0 unless the
//     gap is opening (a vehicle held inside the safe headway);
//   - TTC = g / closing speed >= tau: not pertinent;
//   - else r <= 0 (the seed's v_o t_s = x_o, where a_safe divides by zero, and beyond it, where
//     a_safe flips sign and would accelerate toward a slower leader): infeasible;
//   - else a_safe = sign(v_o - v_ego) 3/2 (v_o - v_ego)^2 / r, infeasible beyond max_acceleration.
// The seed writes the denominator v_o t_s - x_o, which is -r for a leader (x_o > 0, so a_safe < 0
// behind a slower car); for a follower we use the same room r rather than v_o t_s + |x_o|, so that
// the rule is the mirror image of the leader's.
SafeDynamics safe_dynamics(double x_o, double v_o, double other_length, double v_ego, const LcmParams& params);

// Whether the ego, accelerating at `acceleration` [m/s^2] from speed v_ego [m/s] for `time` [s] in
// its own lane, keeps at least min_gap to a vehicle at relative centre offset x_o [m] with speed v_o
// [m/s] at every instant (and never passes through it).
// RSS Definition 1 (Shalev-Shwartz et al. 2017), speeds [m/s] clamped to >= 0, result [m]:
//   d_min = [v_r rho + a_max rho^2 / 2 + (v_r + rho a_max)^2 / (2 b_min) - v_f^2 / (2 b_max)]_+
// with rho = response_time [s], a_max = max_accel, b_min = min_brake, b_max = max_brake [m/s^2].
// core/lcm_eval judges recommendations with this same function.
double rss_min_safe_distance(double rear_speed, double front_speed, double response_time, double max_accel,
                             double min_brake, double max_brake);
inline double rss_min_safe_distance(double rear_speed, double front_speed, const LcmParams& params) {
  return rss_min_safe_distance(rear_speed, front_speed, params.rss_response_time, params.rss_max_accel,
                               params.rss_min_brake, params.rss_max_brake);
}

// Whether the ego keeps the RSS distance to a target-lane vehicle (x_o, v_o as for safe_dynamics)
// at every instant of the change: the ego accelerates at `acceleration` [m/s^2] for `time` [s]
// (speed floored at 0), then changes lanes over rss_lane_change_duration with its speed drifting
// toward the other vehicle at rss_ego_change_accel, checked
// every rss_check_period. "Ahead" and "behind" are as the change starts (passing it during the
// preparation is fine). From now on the other vehicle brakes (ahead) or speeds up (behind) at
// rss_other_accel, the worst a prediction error can plausibly do; passing it during the change is
// unsafe. The ego is the rear car for a vehicle ahead, the vehicle for one behind.
bool keeps_rss_distance(double x_o, double v_o, double other_length, double v_ego, double acceleration, double time,
                        const LcmParams& params);

// A vehicle the ego follows during the change (rss_ego_idm), at constant speed.
struct FollowedVehicle {
  double offset = 0.0;  // [m] its centre relative to the ego's centre now, ahead positive
  double speed = 0.0;   // [m/s] over ground
  double length = 0.0;  // [m]
};

// The ego's own driver during the change, for rss_ego_idm.
struct EgoDriver {
  double cruise_speed = 0.0;  // [m/s] v0 of its IDM
  // Vehicles it follows besides the one checked (when that one is ahead): they limit its speed.
  std::array<FollowedVehicle, 2> leaders{};
  int leader_count = 0;
};

// IDM (Treiber et al. 2000) with the ego_idm_* params: acceleration [m/s^2] at speed v [m/s] toward
// cruise speed v0 [m/s] behind a leader `gap` [m] ahead (bumper to bumper; +inf: free road) at
// leader_speed [m/s], floored at -ego_idm_max_decel.
double ego_idm_acceleration(double v, double v0, double gap, double leader_speed, const LcmParams& params);

// keeps_rss_distance with, when params.rss_ego_idm and `driver` is given, the ego during the change
// predicted by ego_idm_acceleration (behind the vehicle checked when it is ahead, and behind
// driver->leaders) plus rss_ego_model_error toward the vehicle checked, instead of the fixed drift.
// The other vehicle still brakes (ahead) or speeds up (behind) at rss_other_accel.
bool keeps_rss_distance(double x_o, double v_o, double other_length, double v_ego, double acceleration, double time,
                        const LcmParams& params, const EgoDriver* driver);
// The same with the other vehicle predicted at `other_accel` [m/s^2] (its estimated acceleration,
// LcmParams::rss_track_acceleration) instead of constant speed; rss_other_accel is then the error
// around it (ahead: other_accel - rss_other_accel, behind: + rss_other_accel).
bool keeps_rss_distance(double x_o, double v_o, double other_length, double v_ego, double acceleration, double time,
                        const LcmParams& params, const EgoDriver* driver, double other_accel);

bool keeps_gap_while_preparing(double x_o, double v_o, double other_length, double v_ego, double acceleration,
                               double time, const LcmParams& params);

}  // namespace surround::lcm
