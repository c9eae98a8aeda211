#include "surround/lane/lane_kalman.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

namespace surround::lane {
namespace {

LaneMeasurement measurement(double phi, double W, double b, double C) {
  LaneMeasurement y;
  y << phi - W / 2, phi + W / 2, b, b, C;
  return y;
}

bool positive_definite(const LaneCovariance& P) {
  Eigen::SelfAdjointEigenSolver<LaneCovariance> es(P);
  return es.eigenvalues().minCoeff() > 0;
}

TEST(LaneKalman, StateStaysBoundedThroughAOneSecondDropout) {
  LaneKalmanFilter kf{TrackParams{}};
  const double dt = 0.04, v = 30.0;  // 25 Hz at 108 km/h
  kf.initialise(measurement(0.1, 3.6, 0.0, 0.0), true, true);
  // The car drifts right at 0.2 m/s relative to its lane: phi falls by 0.2 m/s / v per metre.
  double phi = 0.1;
  for (int k = 0; k < 50; ++k) {
    phi -= 0.2 * dt;
    kf.predict(dt, v, 0.0);
    kf.update(measurement(phi, 3.6, -0.2 / v, 1e-4), true, true);
  }
  const LaneState before = kf.state();
  // 1 s without any measurement.
  for (int k = 0; k < 25; ++k) {
    kf.predict(dt, v, 0.0);
    phi -= 0.2 * dt;
    ASSERT_TRUE(kf.state().allFinite());
    ASSERT_TRUE(positive_definite(kf.covariance()));
  }
  const LaneState& s = kf.state();
  EXPECT_NEAR(s(kPhi), phi, 0.1) << "the drift is carried on through the dropout";
  EXPECT_NEAR(s(kWidth), before(kWidth), 1e-9) << "the width has no dynamics";
  EXPECT_LT(std::sqrt(kf.covariance()(kPhi, kPhi)), 0.5) << "1 s of coasting keeps phi within half a metre";
  EXPECT_GT(kf.covariance()(kPhi, kPhi), 0.0);
  // Measurements again: back on track.
  for (int k = 0; k < 10; ++k) {
    phi -= 0.2 * dt;
    kf.predict(dt, v, 0.0);
    kf.update(measurement(phi, 3.6, -0.2 / v, 1e-4), true, true);
  }
  EXPECT_NEAR(kf.state()(kPhi), phi, 0.03);
}

TEST(LaneKalman, LongDropoutWithoutSpeedStaysBounded) {
  LaneKalmanFilter kf{TrackParams{}};
  kf.initialise(measurement(0.0, 3.5, 0.01, 2e-4), true, true);
  for (int k = 0; k < 10000; ++k) kf.predict(0.04, 0.0, 0.02);
  const LaneState& s = kf.state();
  EXPECT_TRUE(s.allFinite());
  EXPECT_LE(std::abs(s(kSlopeLeft)), 0.5);
  EXPECT_GE(s(kWidth), TrackParams{}.min_lane_width);
  EXPECT_LE(kf.covariance()(kPhi, kPhi), 4.0 + 1e-9);
  EXPECT_TRUE(positive_definite(kf.covariance()));
}

TEST(LaneKalman, OneSidedMeasurementUsesThePriorWidth) {
  TrackParams p;
  LaneKalmanFilter kf{p};
  LaneMeasurement y = measurement(0.0, 3.6, 0.0, 0.0);
  y(kOffsetLeft) = -1.5;
  kf.initialise(y, true, false);
  EXPECT_NEAR(kf.left_x(0.0), -1.5, 1e-9);
  EXPECT_NEAR(kf.state()(kWidth), p.prior_lane_width, 1e-9);
  // Updating the right side alone tightens the width.
  const double var_before = kf.covariance()(kWidth, kWidth);
  y(kOffsetRight) = 1.9;  // the lane is 3.4 m wide
  kf.update(y, false, true);
  EXPECT_LT(kf.covariance()(kWidth, kWidth), var_before);
  EXPECT_NEAR(kf.state()(kWidth), 3.4, 0.1);
  EXPECT_NEAR(kf.left_x(0.0), -1.5, 0.1) << "the left side, seen before, stays put";
}

TEST(LaneKalman, OneSidedMeasurementUsesAGivenPriorWidthOverTheConfiguredOne) {
  TrackParams p;
  LaneKalmanFilter kf{p};
  LaneMeasurement y = measurement(0.0, 3.6, 0.0, 0.0);
  y(kOffsetRight) = 1.4;
  kf.initialise(y, false, true, 3.1);
  EXPECT_NEAR(kf.state()(kWidth), 3.1, 1e-9);
  EXPECT_NEAR(kf.right_x(0.0), 1.4, 1e-9);
  EXPECT_NEAR(kf.left_x(0.0), 1.4 - 3.1, 1e-9);
  // Both sides seen: the given prior plays no part.
  LaneKalmanFilter both{p};
  y(kOffsetLeft) = -2.0;
  both.initialise(y, true, true, 3.1);
  EXPECT_NEAR(both.state()(kWidth), 3.4, 1e-9);
}

TEST(LaneKalman, YawRateRotatesBothSlopes) {
  LaneKalmanFilter kf{TrackParams{}};
  kf.initialise(measurement(0.0, 3.6, 0.0, 0.0), true, true);
  kf.predict(0.1, 20.0, 0.2);  // turning left at 0.2 rad/s for 0.1 s
  EXPECT_NEAR(kf.state()(kSlopeLeft), 0.02, 1e-12);
  EXPECT_NEAR(kf.state()(kSlopeRight), 0.02, 1e-12);
}

}  // namespace
}  // namespace surround::lane
