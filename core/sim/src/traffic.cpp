#include "surround/sim/traffic.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace surround::sim {
namespace {

Status check(const char* prefix, const char* name, double value, double lo, double hi) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    return invalid_argument(std::string(prefix) + "." + name + " = " + std::to_string(value) +
                            " is out of range: allowed [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return Status::ok_status();
}

}  // namespace

Status validate(const IdmParams& p, const char* prefix) {
  SURROUND_RETURN_IF_ERROR(check(prefix, "desired_speed", p.desired_speed, 0.5, 70.0));
  SURROUND_RETURN_IF_ERROR(check(prefix, "time_headway", p.time_headway, 0.3, 5.0));
  SURROUND_RETURN_IF_ERROR(check(prefix, "minimum_gap", p.minimum_gap, 0.5, 20.0));
  SURROUND_RETURN_IF_ERROR(check(prefix, "max_acceleration", p.max_acceleration, 0.1, 6.0));
  SURROUND_RETURN_IF_ERROR(check(prefix, "comfortable_deceleration", p.comfortable_deceleration, 0.1, 9.0));
  SURROUND_RETURN_IF_ERROR(check(prefix, "exponent", p.exponent, 1.0, 10.0));
  return Status::ok_status();
}

Status validate(const MobilParams& p, const char* prefix) {
  SURROUND_RETURN_IF_ERROR(check(prefix, "politeness", p.politeness, 0.0, 2.0));
  SURROUND_RETURN_IF_ERROR(check(prefix, "safe_deceleration", p.safe_deceleration, 0.5, 9.0));
  SURROUND_RETURN_IF_ERROR(check(prefix, "threshold", p.threshold, 0.0, 5.0));
  SURROUND_RETURN_IF_ERROR(check(prefix, "keep_right_bias", p.keep_right_bias, -2.0, 2.0));
  SURROUND_RETURN_IF_ERROR(check(prefix, "min_duration", p.min_duration, 1.0, 15.0));
  SURROUND_RETURN_IF_ERROR(check(prefix, "max_duration", p.max_duration, 1.0, 15.0));
  if (p.min_duration > p.max_duration) {
    return invalid_argument(std::string(prefix) + ".min_duration must not exceed " + prefix + ".max_duration");
  }
  SURROUND_RETURN_IF_ERROR(check(prefix, "cooldown", p.cooldown, 0.0, 60.0));
  return Status::ok_status();
}

double idm_acceleration(const IdmParams& p, double speed, double gap, double leader_speed) {
  const double v = std::max(0.0, speed);
  const double free_term = std::pow(v / p.desired_speed, p.exponent);
  if (!std::isfinite(gap)) return p.max_acceleration * (1.0 - free_term);
  const double dv = v - leader_speed;
  const double desired_gap =
      p.minimum_gap + std::max(0.0, v * p.time_headway + v * dv / (2.0 * std::sqrt(p.max_acceleration * p.comfortable_deceleration)));
  const double s = std::max(gap, 0.01);  // a touching or overlapping leader gives the strongest braking
  const double ratio = desired_gap / s;
  return p.max_acceleration * (1.0 - free_term - ratio * ratio);
}

double idm_equilibrium_speed(const IdmParams& p, double gap) {
  if (gap <= p.minimum_gap) return 0.0;
  double lo = 0.0, hi = p.desired_speed;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (idm_acceleration(p, mid, gap, mid) > 0.0 ? lo : hi) = mid;
  }
  return lo;
}

double lane_change_profile(double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  return t * t * t * (10.0 - 15.0 * t + 6.0 * t * t);
}

double lane_change_profile_rate(double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  return 30.0 * t * t * (1.0 - t) * (1.0 - t);
}

}  // namespace surround::sim
