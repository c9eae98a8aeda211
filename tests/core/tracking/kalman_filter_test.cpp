#include "surround/tracking/kalman_filter.hpp"

#include <gtest/gtest.h>

#include <random>

namespace surround::tracking {
namespace {

template <int M>
MeasurementCovariance<M> random_spd(std::mt19937& rng, double min_sigma, double max_sigma) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> log_sigma(std::log(min_sigma), std::log(max_sigma));
  Eigen::Matrix<double, M, M> A;
  for (int i = 0; i < A.size(); ++i) A(i) = u(rng);
  // A random rotation-ish basis with random scales, plus a floor: SPD by construction.
  Eigen::Matrix<double, M, 1> s;
  for (int i = 0; i < M; ++i) s(i) = std::exp(2.0 * log_sigma(rng));
  MeasurementCovariance<M> R = A * s.asDiagonal() * A.transpose();
  R += MeasurementCovariance<M>::Identity() * min_sigma * min_sigma;
  return 0.5 * (R + R.transpose());
}

TEST(ConstantVelocityModel, TransitionAndNoiseFollowEq73) {
  const ConstantVelocityModel model{1.5};
  const StateCovariance F = model.transition(0.2);
  StateVector x;
  x << 1.0, 2.0, 10.0, -3.0;
  const StateVector y = F * x;
  EXPECT_DOUBLE_EQ(y(kX), 1.0 + 2.0 * 0.2);
  EXPECT_DOUBLE_EQ(y(kZ), 10.0 - 3.0 * 0.2);
  EXPECT_DOUBLE_EQ(y(kVx), 2.0);
  const StateCovariance Q = model.process_noise(0.2);
  EXPECT_TRUE(Q.isApprox(Q.transpose()));
  EXPECT_DOUBLE_EQ(Q(kVx, kVx), 1.5 * 1.5 * 0.04);          // sigma_a^2 dt^2
  EXPECT_DOUBLE_EQ(Q(kX, kX), 1.5 * 1.5 * 0.0016 / 4.0);    // sigma_a^2 dt^4 / 4
  EXPECT_DOUBLE_EQ(Q(kX, kZ), 0.0);                         // axes independent
  EXPECT_TRUE(model.process_noise(-0.2).isApprox(Q));      // PSD backwards too
}

TEST(KalmanFilter, CovarianceStaysSymmetricPositiveDefiniteOver1000RandomSteps) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> dt_log(std::log(1e-6), std::log(5.0)), u(-1.0, 1.0), coin(0.0, 1.0);
  const ConstantVelocityModel model{3.0};
  StateVector x = StateVector::Zero();
  StateCovariance P = StateCovariance::Identity() * 100.0;
  for (int step = 0; step < 1000; ++step) {
    const double dt = std::exp(dt_log(rng));
    predict(model, dt, x, P);
    compensate_ego_motion(ego::ego_motion_arc(30.0 * (u(rng) + 1.0), u(rng), dt), x, P);
    ASSERT_TRUE(is_symmetric_positive_definite(P)) << "after predict, step " << step << "\n" << P;
    if (coin(rng) < 0.5) {
      // Very precise (1e-4 m) to coarse (10 m) measurements stress the update's conditioning.
      MeasurementVector<2> z(x(kX) + u(rng), x(kZ) + u(rng));
      update<2>(x, P, z, position_measurement_matrix(), random_spd<2>(rng, 1e-4, 10.0));
    } else {
      MeasurementVector<4> z(x(kX) + u(rng), x(kZ) + u(rng), x(kVx) + u(rng), x(kVz) + u(rng));
      update<4>(x, P, z, position_velocity_measurement_matrix(), random_spd<4>(rng, 1e-4, 10.0));
    }
    ASSERT_TRUE(x.allFinite());
    ASSERT_TRUE(is_symmetric_positive_definite(P)) << "after update, step " << step << "\n" << P;
    ASSERT_EQ(P, P.transpose()) << "exactly symmetric after the update, step " << step;
  }
}

TEST(KalmanFilter, UpdateNeverIncreasesUncertaintyAndPullsTowardsTheMeasurement) {
  StateVector x = StateVector::Zero();
  StateCovariance P = StateCovariance::Identity();
  const MeasurementVector<2> z(2.0, -2.0);
  MeasurementCovariance<2> R = MeasurementCovariance<2>::Identity();
  update<2>(x, P, z, position_measurement_matrix(), R);
  // Equal prior and measurement variance: the estimate lands halfway, variance halves.
  EXPECT_NEAR(x(kX), 1.0, 1e-12);
  EXPECT_NEAR(x(kZ), -1.0, 1e-12);
  EXPECT_NEAR(P(kX, kX), 0.5, 1e-12);
  EXPECT_NEAR(P(kVx, kVx), 1.0, 1e-12);  // no correlation yet: velocity untouched
}

TEST(KalmanFilter, EgoCompensationOfAStraightDriveShiftsByMinusVdt) {
  StateVector x;
  x << 3.0, 0.0, 40.0, 0.0;
  StateCovariance P = StateCovariance::Identity();
  compensate_ego_motion(ego::ego_motion_arc(25.0, 0.0, 0.1), x, P);
  EXPECT_NEAR(x(kX), 3.0, 1e-12);
  EXPECT_NEAR(x(kZ), 40.0 - 2.5, 1e-12);
  EXPECT_TRUE(P.isApprox(StateCovariance::Identity()));  // a pure translation keeps P
}

TEST(KalmanFilter, EgoCompensationRotatesCovarianceWithTheFrame) {
  StateVector x = StateVector::Zero();
  StateCovariance P = StateCovariance::Zero();
  P(kX, kX) = 4.0;  // uncertain laterally
  P(kZ, kZ) = 1.0;
  P(kVx, kVx) = P(kVz, kVz) = 1.0;
  ego::EgoDelta quarter_turn;
  quarter_turn.rotation = M_PI / 2;  // ego turns 90 deg left: old x axis becomes the new -z axis
  compensate_ego_motion(quarter_turn, x, P);
  EXPECT_NEAR(P(kX, kX), 1.0, 1e-12);
  EXPECT_NEAR(P(kZ, kZ), 4.0, 1e-12);
  EXPECT_NEAR(P(kX, kZ), 0.0, 1e-12);
}

TEST(KalmanFilter, MakeSymmetricPositiveDefiniteRepairsAnIndefiniteMatrix) {
  StateCovariance P = StateCovariance::Identity();
  P(kX, kZ) = P(kZ, kX) = 2.0;  // eigenvalues -1 and 3
  ASSERT_FALSE(is_symmetric_positive_definite(P));
  ASSERT_TRUE(make_symmetric_positive_definite(P));
  EXPECT_TRUE(is_symmetric_positive_definite(P));
  StateCovariance bad = StateCovariance::Identity();
  bad(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(make_symmetric_positive_definite(bad));
}

}  // namespace
}  // namespace surround::tracking
