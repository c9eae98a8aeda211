#include "surround/lcm/cost_terms.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace surround::lcm {

SafeDynamics safe_dynamics(double x_o, double v_o, double other_length, double v_ego, const LcmParams& params) {
  SafeDynamics s;
  s.ttc = std::numeric_limits<double>::infinity();
  const double gap = std::abs(x_o) - 0.5 * (params.ego_length + other_length);  // [m] bumper to bumper
  if (gap < params.min_gap) {
    s.feasible = false;
    return s;
  }
  const double dv = v_o - v_ego;                             // [m/s] the seed's v_o - v_ego
  const double closing = x_o >= 0.0 ? -dv : dv;              // [m/s] > 0: the gap shrinks
  const double room = gap - params.min_gap - std::max(v_o, 0.0) * params.safe_time_gap;  // [m]
  if (closing <= params.min_closing_speed) {
    // TTC singular or negative: not pertinent; inside the headway it stays unsafe unless opening.
    if (room <= 0.0 && closing > -params.min_closing_speed) s.feasible = false;
    return s;
  }
  s.ttc = gap / closing;
  if (s.ttc >= params.ttc_threshold) return s;
  s.pertinent = true;
  if (room <= 0.0) {  // v_o t_s >= x_o: a_safe unbounded or of the wrong sign
    s.feasible = false;
    return s;
  }
  const double magnitude = params.safe_acceleration_gain * dv * dv / room;  // Eq. 7.12: a_safe
  if (magnitude > params.max_acceleration) {
    s.feasible = false;
    return s;
  }
  s.acceleration = dv > 0.0 ? magnitude : -magnitude;
  s.time = dv / s.acceleration;                           // Eq. 7.12: t_safe > 0
  s.distance = 0.5 * s.acceleration * s.time * s.time;    // Eq. 7.12: D_safe
  s.cost = s.acceleration * s.distance;                   // Dyn. cost = a_safe D_safe = dv^2 / 2
  return s;
}

double rss_min_safe_distance(double rear_speed, double front_speed, double response_time, double max_accel,
                             double min_brake, double max_brake) {
  const double vr = std::max(rear_speed, 0.0);
  const double vf = std::max(front_speed, 0.0);
  const double rho = response_time;
  const double v_after = vr + rho * max_accel;  // [m/s] the rear car's speed when it starts braking
  const double d = vr * rho + 0.5 * max_accel * rho * rho + v_after * v_after / (2.0 * min_brake) -
                   vf * vf / (2.0 * max_brake);
  return std::max(d, 0.0);
}

bool keeps_rss_distance(double x_o, double v_o, double other_length, double v_ego, double acceleration, double time,
                        const LcmParams& params) {
  const bool ahead = x_o >= 0.0;
  // The ego's speed and travel at t: `acceleration` until `time`; during the change its driver may
  // speed up (toward a vehicle ahead) or slow down (toward one behind) by rss_ego_change_accel.
  // Never reversing.
  auto ego_at = [&](double t, double& speed, double& travel) {
    const double t_prep = std::min(t, time);
    double v_end = v_ego + acceleration * t_prep;
    double prep_travel = v_ego * t_prep + 0.5 * acceleration * t_prep * t_prep;
    if (v_end < 0.0) {
      v_end = 0.0;
      prep_travel = acceleration < 0.0 ? v_ego * v_ego / (-2.0 * acceleration) : 0.0;
    }
    const double t_change = t - t_prep;
    const double a_change = ahead ? params.rss_ego_change_accel : -params.rss_ego_change_accel;  // [m/s^2]
    speed = v_end + a_change * t_change;
    travel = prep_travel + v_end * t_change + 0.5 * a_change * t_change * t_change;
    if (speed < 0.0) {
      speed = 0.0;
      travel = prep_travel + (params.rss_ego_change_accel > 0.0 ? v_end * v_end / (2.0 * params.rss_ego_change_accel) : 0.0);
    }
  };
  // The other vehicle's speed and travel at t under its adversarial acceleration (floored at 0).
  const double a_other = x_o >= 0.0 ? -params.rss_other_accel : params.rss_other_accel;  // [m/s^2]
  auto other_at = [&](double t, double& speed, double& travel) {
    speed = v_o + a_other * t;
    travel = v_o * t + 0.5 * a_other * t * t;
    if (speed < 0.0) {
      speed = 0.0;
      travel = v_o > 0.0 ? v_o * v_o / (2.0 * params.rss_other_accel) : 0.0;
    }
  };
  const double half_lengths = 0.5 * (params.ego_length + other_length);  // [m]
  const double duration = params.rss_lane_change_duration;
  const int steps = std::max(1, static_cast<int>(std::ceil(duration / params.rss_check_period)));
  for (int k = 0; k <= steps; ++k) {
    const double t = time + duration * k / steps;  // [s] from now
    double ego_speed = 0.0, ego_travel = 0.0, other_speed = 0.0, other_travel = 0.0;
    ego_at(t, ego_speed, ego_travel);
    other_at(t, other_speed, other_travel);
    const double offset = x_o + other_travel - ego_travel;  // [m] centre to centre, ahead positive
    if ((offset >= 0.0) != ahead) return false;             // one passes the other
    const double gap = std::abs(offset) - half_lengths;
    const double d_min = ahead ? rss_min_safe_distance(ego_speed, other_speed, params)
                               : rss_min_safe_distance(other_speed, ego_speed, params);
    if (gap < d_min) return false;
  }
  return true;
}

bool keeps_gap_while_preparing(double x_o, double v_o, double other_length, double v_ego, double acceleration,
                               double time, const LcmParams& params) {
  // Relative offset r(t) = x_o + (v_o - v_ego) t - a t^2 / 2 on [0, time]: its extremes are at the
  // ends and at the vertex t* = (v_o - v_ego) / a.
  const double dv = v_o - v_ego;
  auto offset = [&](double t) { return x_o + dv * t - 0.5 * acceleration * t * t; };
  const double half_lengths = 0.5 * (params.ego_length + other_length);
  double lo = std::min(offset(0.0), offset(time));
  double hi = std::max(offset(0.0), offset(time));
  if (acceleration != 0.0) {
    const double t_star = dv / acceleration;
    if (t_star > 0.0 && t_star < time) {
      lo = std::min(lo, offset(t_star));
      hi = std::max(hi, offset(t_star));
    }
  }
  if (lo < 0.0 && hi > 0.0) return false;  // it would pass through the vehicle
  const double closest = std::min(std::abs(lo), std::abs(hi));
  return closest - half_lengths >= params.min_gap;
}

}  // namespace surround::lcm
