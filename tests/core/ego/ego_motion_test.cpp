#include "surround/ego/ego_motion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace surround::ego {
namespace {

// Integrates the ego pose with many small Euler-midpoint steps: heading psi(t) = omega t,
// velocity v (-sin psi, cos psi) (types.hpp: R(psi) maps forward (0,1) onto (-sin, cos)).
Eigen::Vector2d integrate_numerically(double speed, double yaw_rate, double dt, int steps) {
  Eigen::Vector2d p(0, 0);
  const double h = dt / steps;
  for (int i = 0; i < steps; ++i) {
    const double psi = yaw_rate * (i + 0.5) * h;
    p += speed * h * Eigen::Vector2d(-std::sin(psi), std::cos(psi));
  }
  return p;
}

TEST(EgoMotionArc, StraightDriveMovesForwardBySpeedTimesDt) {
  const EgoDelta d = ego_motion_arc(25.0, 0.0, 0.1);
  EXPECT_DOUBLE_EQ(d.translation.x(), 0.0);
  EXPECT_DOUBLE_EQ(d.translation.y(), 2.5);
  EXPECT_DOUBLE_EQ(d.rotation, 0.0);
}

TEST(EgoMotionArc, MatchesNumericalIntegrationOfConstantYawRate) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> speed(0.0, 40.0), yaw(-1.0, 1.0), dt(0.01, 3.0);
  for (int i = 0; i < 50; ++i) {
    const double v = speed(rng), w = yaw(rng), t = dt(rng);
    const EgoDelta d = ego_motion_arc(v, w, t);
    const Eigen::Vector2d numeric = integrate_numerically(v, w, t, 20000);
    EXPECT_NEAR((d.translation - numeric).norm(), 0.0, 1e-6) << "v=" << v << " w=" << w << " dt=" << t;
    EXPECT_NEAR(d.rotation, w * t, 1e-15);
  }
}

TEST(EgoMotionArc, LeftTurnMovesEgoToNegativeX) {
  const EgoDelta d = ego_motion_arc(10.0, 0.5, 1.0);
  EXPECT_LT(d.translation.x(), 0.0);
  EXPECT_GT(d.rotation, 0.0);
  // Quarter circle of radius r = v / omega: ends at (-r, r) turned by +90 deg.
  const double r = 10.0 / 0.5;
  const EgoDelta q = ego_motion_arc(10.0, 0.5, M_PI / 2 / 0.5);
  EXPECT_NEAR(q.translation.x(), -r, 1e-12);
  EXPECT_NEAR(q.translation.y(), r, 1e-12);
}

TEST(EgoMotionArc, IsContinuousThroughZeroYawRate) {
  for (double w : {1e-2, 1e-3, 1.0001e-3, 9.999e-4, 1e-6, 1e-12, 0.0, -1e-9, -9.999e-4, -1.0001e-3}) {
    const EgoDelta d = ego_motion_arc(20.0, w, 1.0);
    const Eigen::Vector2d numeric = integrate_numerically(20.0, w, 1.0, 2000);
    ASSERT_TRUE(d.translation.allFinite());
    EXPECT_NEAR((d.translation - numeric).norm(), 0.0, 1e-9) << "w=" << w;
  }
}

TEST(EgoMotionArc, NegativeDtIsTheInverseMotion) {
  const EgoDelta forward = ego_motion_arc(15.0, 0.3, 0.7);
  const EgoDelta backward = ego_motion_arc(15.0, 0.3, -0.7);
  const EgoDelta inv = inverse(forward);
  EXPECT_NEAR((backward.translation - inv.translation).norm(), 0.0, 1e-12);
  EXPECT_NEAR(backward.rotation, inv.rotation, 1e-15);
}

TEST(EgoMotionArc, ComposingTwoArcsOfTheSameMotionGivesOneLongerArc) {
  const EgoDelta a = ego_motion_arc(12.0, -0.4, 0.3);
  const EgoDelta b = ego_motion_arc(12.0, -0.4, 0.5);
  const EgoDelta ab = compose(a, b);
  const EgoDelta whole = ego_motion_arc(12.0, -0.4, 0.8);
  EXPECT_NEAR((ab.translation - whole.translation).norm(), 0.0, 1e-12);
  EXPECT_NEAR(ab.rotation, whole.rotation, 1e-15);
  const EgoDelta identity = compose(ab, inverse(ab));
  EXPECT_NEAR(identity.translation.norm(), 0.0, 1e-12);
  EXPECT_NEAR(identity.rotation, 0.0, 1e-15);
}

TEST(FrameTransform, StraightDriveShiftsAStationaryPointByMinusVdt) {
  const double v = 25.0, dt = 0.1;
  const EgoDelta d = ego_motion_arc(v, 0.0, dt);
  const Eigen::Vector2d p = transform_point(d, Eigen::Vector2d(3.5, 40.0));
  EXPECT_NEAR(p.x(), 3.5, 1e-12);
  EXPECT_NEAR(p.y(), 40.0 - v * dt, 1e-12);
}

TEST(FrameTransform, AfterALeftQuarterTurnAPointAheadIsToTheRight) {
  // Ego drives a left quarter circle of radius 20 m; the point that was 20 m to its left (the
  // turn centre) must now be 20 m to its left still, and a point at the start is behind-right.
  const EgoDelta q = ego_motion_arc(10.0, 0.5, M_PI);  // 90 deg
  const Eigen::Vector2d centre = transform_point(q, Eigen::Vector2d(-20.0, 0.0));
  EXPECT_NEAR(centre.x(), -20.0, 1e-9);
  EXPECT_NEAR(centre.y(), 0.0, 1e-9);
  const Eigen::Vector2d start = transform_point(q, Eigen::Vector2d(0.0, 0.0));
  EXPECT_NEAR(start.x(), -20.0, 1e-9);
  EXPECT_NEAR(start.y(), -20.0, 1e-9);
  // A forward-pointing vector in the old frame now points to the right (+x).
  const Eigen::Vector2d v = transform_vector(q, Eigen::Vector2d(0.0, 1.0));
  EXPECT_NEAR(v.x(), 1.0, 1e-12);
  EXPECT_NEAR(v.y(), 0.0, 1e-12);
}

TEST(RelativeVelocity, StationaryPointHasZeroOverGroundVelocity) {
  const double v = 20.0, w = 0.2, dt = 1e-6;
  const Eigen::Vector2d p(4.0, 30.0);
  // Relative velocity by finite difference of the frame change.
  const Eigen::Vector2d moved = transform_point(ego_motion_arc(v, w, dt), p);
  const Eigen::Vector2d v_rel = (moved - p) / dt;
  EXPECT_NEAR(v_rel.x(), w * p.y(), 1e-4);
  EXPECT_NEAR(v_rel.y(), -v - w * p.x(), 1e-4);
  EXPECT_NEAR(over_ground_velocity(v_rel, p, v, w).norm(), 0.0, 1e-4);
  const Eigen::Vector2d u(1.5, -2.0);
  EXPECT_NEAR((over_ground_velocity(relative_velocity(u, p, v, w), p, v, w) - u).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace surround::ego
