#include "surround/lane/lane_kalman.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <vector>

namespace surround::lane {

LaneCovariance LaneMotionModel::transition(double distance) const {
  LaneCovariance A = LaneCovariance::Identity();
  A(kPhi, kPhiRate) = distance;
  return A;
}

LaneCovariance LaneMotionModel::process_noise(double dt) const {
  const double t = std::abs(dt);
  LaneState q;
  q << params.sigma_phi * params.sigma_phi, params.sigma_phi_rate * params.sigma_phi_rate,
      params.sigma_slope * params.sigma_slope, params.sigma_slope * params.sigma_slope,
      params.sigma_curvature * params.sigma_curvature, params.sigma_width * params.sigma_width;
  return (q * t).asDiagonal();
}

LaneMeasurementMatrix lane_measurement_matrix() {
  LaneMeasurementMatrix M = LaneMeasurementMatrix::Zero();
  M(kOffsetLeft, kPhi) = 1;
  M(kOffsetLeft, kWidth) = -0.5;
  M(kOffsetRight, kPhi) = 1;
  M(kOffsetRight, kWidth) = 0.5;
  M(kMeasSlopeLeft, kSlopeLeft) = 1;
  M(kMeasSlopeRight, kSlopeRight) = 1;
  M(kMeasCurvature, kCurvature) = 1;
  return M;
}

Eigen::Matrix<double, kLaneMeasurementSize, kLaneMeasurementSize> LaneKalmanFilter::measurement_noise() const {
  const TrackParams& p = model_.params;
  LaneMeasurement r;
  r << p.meas_sigma_offset, p.meas_sigma_offset, p.meas_sigma_slope, p.meas_sigma_slope, p.meas_sigma_curvature;
  return r.cwiseProduct(r).asDiagonal();
}

void LaneKalmanFilter::initialise(const LaneMeasurement& y, bool has_left, bool has_right,
                                  std::optional<double> prior_width) {
  const TrackParams& p = model_.params;
  l_.setZero();
  P_.setZero();
  const double so = p.meas_sigma_offset, ss = p.meas_sigma_slope;
  if (has_left && has_right) {
    l_(kPhi) = 0.5 * (y(kOffsetLeft) + y(kOffsetRight));
    l_(kWidth) = y(kOffsetRight) - y(kOffsetLeft);
    l_(kSlopeLeft) = y(kMeasSlopeLeft);
    l_(kSlopeRight) = y(kMeasSlopeRight);
    P_(kPhi, kPhi) = 0.5 * so * so;
    P_(kWidth, kWidth) = 2 * so * so;
    P_(kSlopeLeft, kSlopeLeft) = P_(kSlopeRight, kSlopeRight) = ss * ss;
  } else {
    const double w = prior_width.value_or(p.prior_lane_width);
    l_(kWidth) = w;
    l_(kPhi) = has_left ? y(kOffsetLeft) + 0.5 * w : y(kOffsetRight) - 0.5 * w;
    const double b = has_left ? y(kMeasSlopeLeft) : y(kMeasSlopeRight);
    l_(kSlopeLeft) = l_(kSlopeRight) = b;
    const double sw = 0.5;  // [m] prior std. dev. of the lane width
    P_(kWidth, kWidth) = sw * sw;
    P_(kPhi, kPhi) = so * so + 0.25 * sw * sw;
    const double sign = has_left ? 0.5 : -0.5;  // phi = offset +- W/2: correlated with W
    P_(kPhi, kWidth) = P_(kWidth, kPhi) = sign * sw * sw;
    P_(kSlopeLeft, kSlopeLeft) = P_(kSlopeRight, kSlopeRight) = ss * ss + 0.02 * 0.02;
  }
  l_(kCurvature) = y(kMeasCurvature);
  P_(kCurvature, kCurvature) = p.meas_sigma_curvature * p.meas_sigma_curvature;
  P_(kPhiRate, kPhiRate) = 0.02 * 0.02;
  initialised_ = true;
}

void LaneKalmanFilter::predict(double dt, double speed, double yaw_rate) {
  const LaneCovariance A = model_.transition(speed * dt);
  l_ = A * l_;
  // Ego yaw rotates the boundaries the other way in the ego frame: a left turn raises dX/dZ.
  l_(kSlopeLeft) += yaw_rate * dt;
  l_(kSlopeRight) += yaw_rate * dt;
  P_ = A * P_ * A.transpose() + model_.process_noise(dt);
  clamp();
}

namespace {
std::vector<int> rows_for(bool has_left, bool has_right) {
  std::vector<int> rows;
  if (has_left) rows.insert(rows.end(), {kOffsetLeft, kMeasSlopeLeft});
  if (has_right) rows.insert(rows.end(), {kOffsetRight, kMeasSlopeRight});
  rows.push_back(kMeasCurvature);
  return rows;
}
}  // namespace

double LaneKalmanFilter::mahalanobis_squared(const LaneMeasurement& y, bool has_left, bool has_right) const {
  const std::vector<int> rows = rows_for(has_left, has_right);
  const int m = static_cast<int>(rows.size());
  const LaneMeasurementMatrix Mf = lane_measurement_matrix();
  const auto Rf = measurement_noise();
  Eigen::MatrixXd M(m, kLaneStateSize), R = Eigen::MatrixXd::Zero(m, m);
  Eigen::VectorXd innov(m);
  for (int r = 0; r < m; ++r) {
    M.row(r) = Mf.row(rows[r]);
    R(r, r) = Rf(rows[r], rows[r]);
    innov(r) = y(rows[r]) - M.row(r).dot(l_);
  }
  const Eigen::MatrixXd S = M * P_ * M.transpose() + R;
  return innov.dot(S.ldlt().solve(innov));
}

void LaneKalmanFilter::update(const LaneMeasurement& y, bool has_left, bool has_right, double noise_scale) {
  const std::vector<int> rows = rows_for(has_left, has_right);
  const int m = static_cast<int>(rows.size());
  const LaneMeasurementMatrix Mf = lane_measurement_matrix();
  const auto Rf = measurement_noise();
  Eigen::MatrixXd M(m, kLaneStateSize), R = Eigen::MatrixXd::Zero(m, m);
  Eigen::VectorXd innov(m);
  for (int r = 0; r < m; ++r) {
    M.row(r) = Mf.row(rows[r]);
    R(r, r) = Rf(rows[r], rows[r]) * noise_scale * noise_scale;
    innov(r) = y(rows[r]) - M.row(r).dot(l_);
  }
  const Eigen::MatrixXd S = M * P_ * M.transpose() + R;
  const Eigen::MatrixXd K = P_ * M.transpose() * S.inverse();
  l_ += K * innov;
  const Eigen::MatrixXd IKM = Eigen::MatrixXd::Identity(kLaneStateSize, kLaneStateSize) - K * M;
  P_ = IKM * P_ * IKM.transpose() + K * R * K.transpose();
  clamp();
}

void LaneKalmanFilter::clamp() {
  P_ = 0.5 * (P_ + P_.transpose()).eval();
  // Physical bounds keep a long prediction from running away (phi_dot is unobservable at v = 0).
  const TrackParams& p = model_.params;
  l_(kWidth) = std::clamp(l_(kWidth), p.min_lane_width, p.max_lane_width);
  l_(kPhiRate) = std::clamp(l_(kPhiRate), -0.2, 0.2);
  l_(kSlopeLeft) = std::clamp(l_(kSlopeLeft), -0.5, 0.5);
  l_(kSlopeRight) = std::clamp(l_(kSlopeRight), -0.5, 0.5);
  l_(kCurvature) = std::clamp(l_(kCurvature), -0.01, 0.01);
  const double max_var[kLaneStateSize] = {4.0, 0.01, 0.04, 0.04, 1e-5, 1.0};
  for (int i = 0; i < kLaneStateSize; ++i) {
    if (P_(i, i) > max_var[i]) {
      const double s = std::sqrt(max_var[i] / P_(i, i));
      P_.row(i) *= s;
      P_.col(i) *= s;
    }
  }
}

}  // namespace surround::lane
