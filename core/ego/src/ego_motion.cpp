#include "surround/ego/ego_motion.hpp"

#include <cmath>

namespace surround::ego {

namespace {
// Below this |omega dt| [rad] the closed form of Eq. 7.4 loses digits; the series is exact there
// to double precision (next terms theta^7/40320 and theta^6/5040).
constexpr double kSeriesThreshold = 1e-3;  // [rad]
}  // namespace

EgoDelta ego_motion_arc(double speed, double yaw_rate, double dt) {
  const double distance = speed * dt;  // [m] arc length
  const double theta = yaw_rate * dt;  // [rad] heading change
  double lateral_per_distance = 0.0;   // (1 - cos theta) / theta
  double forward_per_distance = 1.0;   // sin theta / theta
  if (std::abs(theta) < kSeriesThreshold) {
    const double t2 = theta * theta;
    lateral_per_distance = theta * (0.5 - t2 / 24.0 + t2 * t2 / 720.0);
    forward_per_distance = 1.0 - t2 / 6.0 + t2 * t2 / 120.0;
  } else {
    const double half_sin = std::sin(0.5 * theta);
    lateral_per_distance = 2.0 * half_sin * half_sin / theta;  // 1 - cos = 2 sin^2(theta/2), no cancellation
    forward_per_distance = std::sin(theta) / theta;
  }
  // Eq. 7.4 with omega = -psi_dot: x = -(v/omega)(1 - cos(omega dt)), z = (v/omega) sin(omega dt).
  EgoDelta d;
  d.translation = Eigen::Vector2d(-distance * lateral_per_distance, distance * forward_per_distance);
  d.rotation = theta;
  return d;
}

Eigen::Matrix2d rotation_matrix(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

EgoDelta compose(const EgoDelta& first, const EgoDelta& second) {
  EgoDelta d;
  d.translation = first.translation + rotation_matrix(first.rotation) * second.translation;
  d.rotation = first.rotation + second.rotation;
  return d;
}

EgoDelta inverse(const EgoDelta& delta) {
  EgoDelta d;
  d.translation = -(rotation_matrix(-delta.rotation) * delta.translation);
  d.rotation = -delta.rotation;
  return d;
}

Eigen::Vector2d transform_point(const EgoDelta& delta, const Eigen::Vector2d& point) {
  return rotation_matrix(-delta.rotation) * (point - delta.translation);
}

Eigen::Vector2d transform_vector(const EgoDelta& delta, const Eigen::Vector2d& vector) {
  return rotation_matrix(-delta.rotation) * vector;
}

Eigen::Vector2d over_ground_velocity(const Eigen::Vector2d& relative_velocity, const Eigen::Vector2d& position,
                                     double ego_speed, double ego_yaw_rate) {
  return relative_velocity +
         Eigen::Vector2d(-ego_yaw_rate * position.y(), ego_speed + ego_yaw_rate * position.x());
}

Eigen::Vector2d relative_velocity(const Eigen::Vector2d& over_ground_velocity, const Eigen::Vector2d& position,
                                  double ego_speed, double ego_yaw_rate) {
  return over_ground_velocity -
         Eigen::Vector2d(-ego_yaw_rate * position.y(), ego_speed + ego_yaw_rate * position.x());
}

}  // namespace surround::ego
