// The track state, the constant-velocity motion model (the seed's Eq. 7.3, position/velocity part),
// the measurement models and the Kalman filter steps, kept as separate pieces.
//
//   x = (X, vX, Z, vZ): position [m] and over-ground velocity [m/s] in the ego frame.
//   predict:  x = F x,  P = F P F^T + Q                          (Eq. 7.3)
//   update:   S = H P H^T + R,  K = P H^T S^-1,  x += K (z - H x)
//             P = (I - K H) P (I - K H)^T + K R K^T              (Joseph form)
#pragma once

#include <Eigen/Core>

#include "surround/ego/ego_motion.hpp"

namespace surround::tracking {

// Named indices into the state vector.
enum StateIndex : int { kX = 0, kVx = 1, kZ = 2, kVz = 3, kStateSize = 4 };

using StateVector = Eigen::Matrix<double, kStateSize, 1>;               // [m, m/s, m, m/s]
using StateCovariance = Eigen::Matrix<double, kStateSize, kStateSize>;  // of StateVector

template <int M>
using MeasurementVector = Eigen::Matrix<double, M, 1>;
template <int M>
using MeasurementMatrix = Eigen::Matrix<double, M, kStateSize>;
template <int M>
using MeasurementCovariance = Eigen::Matrix<double, M, M>;

// Constant velocity with white (piecewise constant) acceleration noise of standard deviation
// sigma_a [m/s^2] on each axis, independently.
struct ConstantVelocityModel {
  double sigma_a = 2.0;  // [m/s^2]

  // F(dt): X += vX dt, Z += vZ dt.
  StateCovariance transition(double dt) const;
  // Q(dt) = sigma_a^2 G G^T per axis, G = (dt^2/2, dt); |dt| is used so Q stays PSD backwards.
  StateCovariance process_noise(double dt) const;
};

// Position-only measurement z = (X, Z).
MeasurementMatrix<2> position_measurement_matrix();
// Position and over-ground velocity z = (X, Z, vX, vZ).
MeasurementMatrix<4> position_velocity_measurement_matrix();

// Predicts the mean and covariance dt [s] ahead in the same (old) ego frame.
void predict(const ConstantVelocityModel& model, double dt, StateVector& x, StateCovariance& P);

// Moves the state from the ego frame at the start of `delta` into the frame at its end:
// positions p' = R(-rot)(p - t), velocities v' = R(-rot) v; P' = J P J^T with J the block rotation.
void compensate_ego_motion(const ego::EgoDelta& delta, StateVector& x, StateCovariance& P);

// Squared Mahalanobis distance of a measurement: y^T S^-1 y with y = z - H x, S = H P H^T + R.
template <int M>
double mahalanobis_squared(const StateVector& x, const StateCovariance& P, const MeasurementVector<M>& z,
                           const MeasurementMatrix<M>& H, const MeasurementCovariance<M>& R);

// Kalman update with the Joseph-form covariance, then symmetrised and kept SPD.
template <int M>
void update(StateVector& x, StateCovariance& P, const MeasurementVector<M>& z, const MeasurementMatrix<M>& H,
            const MeasurementCovariance<M>& R);

// Symmetrises P and, when it is not positive definite, clamps its eigenvalues to at least
// min_eigenvalue. Returns false when P had non-finite entries (then it is left unchanged).
bool make_symmetric_positive_definite(StateCovariance& P, double min_eigenvalue = 1e-9);

// True when the matrix is finite, symmetric (to a relative 1e-9) and has a Cholesky factor.
bool is_symmetric_positive_definite(const Eigen::Matrix2d& m);
bool is_symmetric_positive_definite(const StateCovariance& m);

}  // namespace surround::tracking
