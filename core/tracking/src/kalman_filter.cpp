#include "surround/tracking/kalman_filter.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>

namespace surround::tracking {

StateCovariance ConstantVelocityModel::transition(double dt) const {
  StateCovariance F = StateCovariance::Identity();
  F(kX, kVx) = dt;  // Eq. 7.3: X_{k+dt} = X_k + dX_k dt
  F(kZ, kVz) = dt;  // Eq. 7.3: Z_{k+dt} = Z_k + dZ_k dt
  return F;
}

StateCovariance ConstantVelocityModel::process_noise(double dt) const {
  const double t = std::abs(dt);
  const double q = sigma_a * sigma_a;  // [m^2/s^4]
  const double pp = q * t * t * t * t / 4.0, pv = q * t * t * t / 2.0, vv = q * t * t;
  StateCovariance Q = StateCovariance::Zero();
  for (const auto& [p, v] : {std::pair{kX, kVx}, std::pair{kZ, kVz}}) {
    Q(p, p) = pp;
    Q(p, v) = Q(v, p) = pv;
    Q(v, v) = vv;
  }
  return Q;
}

MeasurementMatrix<2> position_measurement_matrix() {
  MeasurementMatrix<2> H = MeasurementMatrix<2>::Zero();
  H(0, kX) = 1.0;
  H(1, kZ) = 1.0;
  return H;
}

MeasurementMatrix<4> position_velocity_measurement_matrix() {
  MeasurementMatrix<4> H = MeasurementMatrix<4>::Zero();
  H(0, kX) = 1.0;
  H(1, kZ) = 1.0;
  H(2, kVx) = 1.0;
  H(3, kVz) = 1.0;
  return H;
}

void predict(const ConstantVelocityModel& model, double dt, StateVector& x, StateCovariance& P) {
  const StateCovariance F = model.transition(dt);
  x = F * x;
  P = F * P * F.transpose() + model.process_noise(dt);
  P = (0.5 * (P + P.transpose())).eval();  // eval: P is read transposed while written
}

void compensate_ego_motion(const ego::EgoDelta& delta, StateVector& x, StateCovariance& P) {
  const Eigen::Vector2d p = ego::transform_point(delta, Eigen::Vector2d(x(kX), x(kZ)));
  const Eigen::Vector2d v = ego::transform_vector(delta, Eigen::Vector2d(x(kVx), x(kVz)));
  x << p.x(), v.x(), p.y(), v.y();
  // The frame change is affine in the state; its Jacobian J rotates (X, Z) and (vX, vZ) alike.
  const Eigen::Matrix2d r = ego::rotation_matrix(-delta.rotation);
  StateCovariance J = StateCovariance::Zero();
  J(kX, kX) = r(0, 0);
  J(kX, kZ) = r(0, 1);
  J(kZ, kX) = r(1, 0);
  J(kZ, kZ) = r(1, 1);
  J(kVx, kVx) = r(0, 0);
  J(kVx, kVz) = r(0, 1);
  J(kVz, kVx) = r(1, 0);
  J(kVz, kVz) = r(1, 1);
  P = J * P * J.transpose();
  P = (0.5 * (P + P.transpose())).eval();  // eval: P is read transposed while written
}

template <int M>
double mahalanobis_squared(const StateVector& x, const StateCovariance& P, const MeasurementVector<M>& z,
                           const MeasurementMatrix<M>& H, const MeasurementCovariance<M>& R) {
  const MeasurementVector<M> y = z - H * x;
  const MeasurementCovariance<M> S = H * P * H.transpose() + R;
  return y.dot(S.ldlt().solve(y));
}

template <int M>
void update(StateVector& x, StateCovariance& P, const MeasurementVector<M>& z, const MeasurementMatrix<M>& H,
            const MeasurementCovariance<M>& R) {
  const MeasurementVector<M> y = z - H * x;                   // innovation
  const MeasurementCovariance<M> S = H * P * H.transpose() + R;  // innovation covariance
  // K = P H^T S^-1, computed as (S^-1 H P)^T since S and P are symmetric.
  const Eigen::Matrix<double, kStateSize, M> K = S.ldlt().solve(H * P).transpose();
  x += K * y;
  const StateCovariance I_KH = StateCovariance::Identity() - K * H;
  P = I_KH * P * I_KH.transpose() + K * R * K.transpose();  // Joseph form
  make_symmetric_positive_definite(P);
}

template double mahalanobis_squared<2>(const StateVector&, const StateCovariance&, const MeasurementVector<2>&,
                                       const MeasurementMatrix<2>&, const MeasurementCovariance<2>&);
template double mahalanobis_squared<4>(const StateVector&, const StateCovariance&, const MeasurementVector<4>&,
                                       const MeasurementMatrix<4>&, const MeasurementCovariance<4>&);
template void update<2>(StateVector&, StateCovariance&, const MeasurementVector<2>&, const MeasurementMatrix<2>&,
                        const MeasurementCovariance<2>&);
template void update<4>(StateVector&, StateCovariance&, const MeasurementVector<4>&, const MeasurementMatrix<4>&,
                        const MeasurementCovariance<4>&);

bool make_symmetric_positive_definite(StateCovariance& P, double min_eigenvalue) {
  if (!P.allFinite()) return false;
  P = (0.5 * (P + P.transpose())).eval();  // eval: P is read transposed while written
  Eigen::LLT<StateCovariance> llt(P);
  if (llt.info() == Eigen::Success && P.diagonal().minCoeff() >= min_eigenvalue) return true;
  Eigen::SelfAdjointEigenSolver<StateCovariance> eig(P);
  const StateVector clamped = eig.eigenvalues().cwiseMax(min_eigenvalue);
  P = eig.eigenvectors() * clamped.asDiagonal() * eig.eigenvectors().transpose();
  P = (0.5 * (P + P.transpose())).eval();  // eval: P is read transposed while written
  return true;
}

namespace {
template <typename Matrix>
bool spd(const Matrix& m) {
  if (!m.allFinite()) return false;
  const double scale = m.cwiseAbs().maxCoeff();
  if (!((m - m.transpose()).cwiseAbs().maxCoeff() <= 1e-9 * scale)) return false;
  Eigen::LLT<Matrix> llt(0.5 * (m + m.transpose()));
  return llt.info() == Eigen::Success;
}
}  // namespace

bool is_symmetric_positive_definite(const Eigen::Matrix2d& m) { return spd(m); }
bool is_symmetric_positive_definite(const StateCovariance& m) { return spd(m); }

}  // namespace surround::tracking
