#include "surround/lcm/cost_terms.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace surround::lcm {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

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

namespace {

// Speed [m/s] and travel [m] after `dt` [s] from speed v at constant acceleration a, stopping at 0.
void advance(double& v, double& travel, double a, double dt) {
  const double v_next = v + a * dt;
  if (v_next < 0.0) {
    travel += a < 0.0 ? v * v / (-2.0 * a) : 0.0;
    v = 0.0;
    return;
  }
  travel += v * dt + 0.5 * a * dt * dt;
  v = v_next;
}

// The same, but the speed does not cross `v_limit` [m/s] in the direction of a: it holds there.
void advance_to(double& v, double& travel, double a, double dt, double v_limit) {
  if (a == 0.0) {
    travel += v * dt;
    return;
  }
  const double t_hit = (v_limit - v) / a;  // [s] when v reaches v_limit (negative: already past)
  if (t_hit <= 0.0) {
    travel += v * dt;
  } else if (t_hit >= dt) {
    advance(v, travel, a, dt);
  } else {
    advance(v, travel, a, t_hit);
    v = v_limit;
    travel += v * (dt - t_hit);
  }
}

}  // namespace

double ego_idm_acceleration(double v, double v0, double gap, double leader_speed, const LcmParams& p) {
  const double speed = std::max(v, 0.0);
  const double ratio = speed / std::max(v0, 0.1);
  const double ratio2 = ratio * ratio;
  double a = 1.0 - ratio2 * ratio2;  // delta = 4
  if (std::isfinite(gap)) {
    const double approach = speed * (speed - leader_speed) / (2.0 * std::sqrt(p.ego_idm_max_accel * p.ego_idm_comfortable_decel));
    const double desired_gap = p.ego_idm_min_gap + std::max(0.0, speed * p.ego_idm_time_headway + approach);  // [m]
    const double q = desired_gap / std::max(gap, 0.1);
    a -= q * q;
  }
  return std::max(p.ego_idm_max_accel * a, -p.ego_idm_max_decel);
}

bool keeps_rss_distance(double x_o, double v_o, double other_length, double v_ego, double acceleration, double time,
                        const LcmParams& params) {
  return keeps_rss_distance(x_o, v_o, other_length, v_ego, acceleration, time, params, nullptr);
}

bool keeps_rss_distance(double x_o, double v_o, double other_length, double v_ego, double acceleration, double time,
                        const LcmParams& params, const EgoDriver* driver) {
  return keeps_rss_distance(x_o, v_o, other_length, v_ego, acceleration, time, params, driver, 0.0);
}

bool keeps_rss_distance(double x_o, double v_o, double other_length, double v_ego, double acceleration, double time,
                        const LcmParams& params, const EgoDriver* driver, double other_accel) {
  const bool idm = params.rss_ego_idm && driver != nullptr;
  const double half_lengths = 0.5 * (params.ego_length + other_length);  // [m]
  // Preparation: the ego holds `acceleration` for `time`. Passing the other vehicle meanwhile (in
  // its own lane) is fine; what counts is which of the two leads when the change starts, judged
  // at nominal speeds.
  double ego_speed = v_ego, ego_travel = 0.0, other_speed = std::max(v_o, 0.0), other_travel = 0.0;
  advance(ego_speed, ego_travel, acceleration, time);
  advance(other_speed, other_travel, other_accel, time);
  const bool ahead = x_o + other_travel - ego_travel >= 0.0;
  // The other vehicle brakes (ahead) or speeds up (behind) at rss_other_accel from now on.
  const double a_other = other_accel + (ahead ? -params.rss_other_accel : params.rss_other_accel);  // [m/s^2]
  other_speed = std::max(v_o, 0.0);
  other_travel = 0.0;
  advance(other_speed, other_travel, a_other, time);
  const double cruise_cap = std::max(v_ego, ego_speed) + params.rss_ego_speed_margin;  // [m/s]
  // The change, checked every rss_check_period. The driver drifts toward the other vehicle at
  // rss_ego_change_accel; one who sped up beyond the speed held before the manoeuvre first falls
  // back to it at rss_ego_return_decel (a car-following driver braking toward its cruise speed).
  const double duration = params.rss_lane_change_duration;
  const int steps = std::max(1, static_cast<int>(std::ceil(duration / params.rss_check_period)));
  const double dt = duration / steps;
  for (int k = 0;; ++k) {
    const double offset = x_o + other_travel - ego_travel;  // [m] centre to centre, ahead positive
    if ((offset >= 0.0) != ahead) return false;             // one passes the other
    const double gap = std::abs(offset) - half_lengths;
    const double d_min = ahead ? rss_min_safe_distance(ego_speed, other_speed, params)
                               : rss_min_safe_distance(other_speed, ego_speed, params);
    if (gap < d_min + params.rss_distance_margin) return false;
    if (k == steps) return true;
    if (idm) {
      // The ego's IDM behind the vehicle checked (when ahead) and the given leaders, off by the
      // model error toward the vehicle checked.
      double a = ego_idm_acceleration(ego_speed, driver->cruise_speed, ahead ? gap : kInfinity, other_speed, params);
      const double elapsed = time + k * dt;  // [s] since now
      for (int i = 0; i < driver->leader_count; ++i) {
        const FollowedVehicle& l = driver->leaders[i];
        const double leader_offset = l.offset + std::max(l.speed, 0.0) * elapsed - ego_travel;  // [m]
        if (leader_offset <= 0.0) continue;  // passed: no longer ahead
        const double leader_gap = leader_offset - 0.5 * (params.ego_length + l.length);
        a = std::min(a, ego_idm_acceleration(ego_speed, driver->cruise_speed, leader_gap, l.speed, params));
      }
      a += ahead ? params.rss_ego_model_error : -params.rss_ego_model_error;
      advance(ego_speed, ego_travel, a, dt);
    } else if (ahead) {
      advance_to(ego_speed, ego_travel, params.rss_ego_change_accel, dt, cruise_cap);
    } else if (ego_speed > v_ego && params.rss_ego_return_decel > 0.0) {
      advance_to(ego_speed, ego_travel, -params.rss_ego_return_decel, dt, v_ego);
    } else {
      advance(ego_speed, ego_travel, -params.rss_ego_change_accel, dt);
    }
    advance(other_speed, other_travel, a_other, dt);
  }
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
