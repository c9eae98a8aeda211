// Ego motion from the vehicle bus (the seed's Eq. 7.4) and the frame change it causes.
//
// Sign mapping. The seed writes Eq. 7.4 as
//   [X, Z](dt) = v / psi_dot * [1 - cos(psi_dot dt), sin(psi_dot dt)]
// with psi_dot positive turning RIGHT (the ego then moves to +x). Surround's yaw rate omega is
// positive turning LEFT (types.hpp), i.e. omega = -psi_dot, so here
//   x = -(v / omega) (1 - cos(omega dt)),  z = (v / omega) sin(omega dt),  rotation = +omega dt.
// For |omega dt| -> 0 the series x = -v dt (theta/2 - theta^3/24 + theta^5/720),
// z = v dt (1 - theta^2/6 + theta^4/120), theta = omega dt, is used instead of dividing by omega.
#pragma once

#include <Eigen/Core>

#include "surround/common/types.hpp"

namespace surround::ego {

// The motion of the ego frame over an interval, expressed in the frame at the interval's start.
struct EgoDelta {
  Eigen::Vector2d translation{0, 0};  // [m] ego displacement (x, z) in the frame at the start
  double rotation = 0.0;              // [rad] heading change, CCW positive
};

// Eq. 7.4 (sign mapped as above): the arc driven at constant speed [m/s] and yaw rate [rad/s,
// left positive] for dt [s]. A negative dt gives the inverse motion.
EgoDelta ego_motion_arc(double speed, double yaw_rate, double dt);

// The motion `first` followed by `second` (second expressed in the frame where first ends).
EgoDelta compose(const EgoDelta& first, const EgoDelta& second);
// The motion that undoes `delta`: compose(delta, inverse(delta)) is the identity.
EgoDelta inverse(const EgoDelta& delta);

// R(angle): rotates a vector CCW by angle [rad]; R(a) (0, 1) = (-sin a, cos a).
Eigen::Matrix2d rotation_matrix(double angle);

// A point fixed on the ground, from the ego frame at the start of `delta` into the frame at its end:
//   p' = R(-rotation) (p - translation).
Eigen::Vector2d transform_point(const EgoDelta& delta, const Eigen::Vector2d& point);
// A free vector (e.g. an over-ground velocity) from the old ego frame into the new: v' = R(-rotation) v.
Eigen::Vector2d transform_vector(const EgoDelta& delta, const Eigen::Vector2d& vector);

// Converts a velocity measured relative to the moving ego vehicle (as radars report it), at
// `position` [m] in the ego frame, into the over-ground velocity expressed in the ego frame.
// A stationary point at p has relative velocity (omega p_z, -v - omega p_x), hence
//   v_abs = v_rel + (-omega p_z, v + omega p_x).
Eigen::Vector2d over_ground_velocity(const Eigen::Vector2d& relative_velocity, const Eigen::Vector2d& position,
                                     double ego_speed, double ego_yaw_rate);
// The inverse of over_ground_velocity().
Eigen::Vector2d relative_velocity(const Eigen::Vector2d& over_ground_velocity, const Eigen::Vector2d& position,
                                  double ego_speed, double ego_yaw_rate);

}  // namespace surround::ego
