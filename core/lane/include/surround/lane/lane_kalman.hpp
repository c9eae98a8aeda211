// Kalman tracking of the ego lane state of Eq. 5.6.
//
//   l = [phi, phi_dot, b_l, b_r, C, W]^T        (Table 5.1)
//   l_k|k-1 = A l_k-1 + w,  A = I except A(phi, phi_dot) = v dt      (phi_dot per metre travelled)
//   y_k = M l_k + v,  y = [X_l(0), X_r(0), b_l, b_r, C],
//   M rows: phi - W/2, phi + W/2, b_l, b_r, C                         (Eq. 5.6)
// plus the ego yaw over dt rotating both slopes (b += yaw_rate dt, small angles).
//   predict: l = A l + B u,  P = A P A^T + Q dt
//   update:  S = M P M^T + R,  K = P M^T S^-1,  l += K (y - M l),  P = (I - K M) P (I - K M)^T + K R K^T
// A side without a measurement drops its rows of M (partial update).
#pragma once

#include <Eigen/Core>
#include <optional>

#include "surround/lane/lane_params.hpp"

namespace surround::lane {

enum LaneStateIndex : int { kPhi = 0, kPhiRate = 1, kSlopeLeft = 2, kSlopeRight = 3, kCurvature = 4, kWidth = 5,
                            kLaneStateSize = 6 };
enum LaneMeasurementIndex : int { kOffsetLeft = 0, kOffsetRight = 1, kMeasSlopeLeft = 2, kMeasSlopeRight = 3,
                                  kMeasCurvature = 4, kLaneMeasurementSize = 5 };

using LaneState = Eigen::Matrix<double, kLaneStateSize, 1>;                     // [m, -, -, -, 1/m, m]
using LaneCovariance = Eigen::Matrix<double, kLaneStateSize, kLaneStateSize>;
using LaneMeasurement = Eigen::Matrix<double, kLaneMeasurementSize, 1>;         // [m, m, -, -, 1/m]
using LaneMeasurementMatrix = Eigen::Matrix<double, kLaneMeasurementSize, kLaneStateSize>;

// The motion model: A(v dt) and Q(dt).
struct LaneMotionModel {
  TrackParams params;
  LaneCovariance transition(double distance) const;  // distance = v dt [m]
  LaneCovariance process_noise(double dt) const;
};

// M of Eq. 5.6.
LaneMeasurementMatrix lane_measurement_matrix();

class LaneKalmanFilter {
 public:
  explicit LaneKalmanFilter(const TrackParams& params) : model_{params} {}

  // Starts from a measurement; a missing side takes the prior lane width (TrackParams::prior_lane_width,
  // or `prior_width` [m] when given, e.g. the width recently measured on this road) with a large variance.
  void initialise(const LaneMeasurement& y, bool has_left, bool has_right,
                  std::optional<double> prior_width = std::nullopt);
  // dt [s], speed [m/s], yaw_rate [rad/s] (positive left).
  void predict(double dt, double speed, double yaw_rate);
  // Partial update with the sides present; `noise_scale` >= 1 inflates R for a weak fit.
  void update(const LaneMeasurement& y, bool has_left, bool has_right, double noise_scale = 1.0);
  // Squared Mahalanobis distance of a measurement (same rows as update).
  double mahalanobis_squared(const LaneMeasurement& y, bool has_left, bool has_right) const;

  const LaneState& state() const { return l_; }
  const LaneCovariance& covariance() const { return P_; }
  LaneState& mutable_state() { return l_; }
  LaneCovariance& mutable_covariance() { return P_; }
  bool initialised() const { return initialised_; }
  void reset() { initialised_ = false; }

  // X_l(Z), X_r(Z) of Eq. 5.5 [m].
  double left_x(double z) const { return l_(kPhi) - 0.5 * l_(kWidth) + l_(kSlopeLeft) * z + l_(kCurvature) * z * z; }
  double right_x(double z) const { return l_(kPhi) + 0.5 * l_(kWidth) + l_(kSlopeRight) * z + l_(kCurvature) * z * z; }

 private:
  LaneMotionModel model_;
  LaneState l_ = LaneState::Zero();
  LaneCovariance P_ = LaneCovariance::Identity();
  bool initialised_ = false;
  Eigen::Matrix<double, kLaneMeasurementSize, kLaneMeasurementSize> measurement_noise() const;
  void clamp();
};

}  // namespace surround::lane
