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
