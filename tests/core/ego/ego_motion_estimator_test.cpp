#include "surround/ego/ego_motion_estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace surround::ego {
namespace {

CanSample sample(double t, double speed, double yaw_rate) {
  CanSample s;
  s.timestamp_ns = seconds_to_ns(t);
  s.speed = speed;
  s.yaw_rate = yaw_rate;
  return s;
}

TEST(EgoMotionEstimator, RejectsImplausibleSamplesNamingTheField) {
  EgoMotionEstimator ego;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    CanSample s;
    std::string field;
  };
  for (const Case& c : {Case{sample(1, nan, 0), "speed"}, Case{sample(1, 10, inf), "yaw_rate"},
                        Case{sample(1, -1, 0), "speed = -1"}, Case{sample(1, 150, 0), "speed = 150"},
                        Case{sample(1, 10, 3.5), "yaw_rate = 3.5"}}) {
    Status s = ego.add(c.s);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.message().find(c.field), std::string::npos) << s.message();
  }
  EXPECT_TRUE(ego.empty());
  ASSERT_TRUE(ego.add(sample(2, 10, 0)).ok());
  Status back = ego.add(sample(1.5, 10, 0));
  ASSERT_FALSE(back.ok());
  EXPECT_EQ(back.code(), StatusCode::kOutOfRange);
  EXPECT_NE(back.message().find("timestamp_ns"), std::string::npos) << back.message();
  EXPECT_EQ(ego.size(), 1u);
}

TEST(EgoMotionEstimator, StateAtIsEmptyBeforeAnySampleThenPiecewiseConstant) {
  EgoMotionEstimator ego;
  EXPECT_FALSE(ego.state_at(0).has_value());
  ASSERT_TRUE(ego.add(sample(1.0, 10, 0.1)).ok());
  ASSERT_TRUE(ego.add(sample(2.0, 12, 0.2)).ok());
  EXPECT_DOUBLE_EQ(ego.state_at(seconds_to_ns(0.5))->speed, 10);  // first held before it
  EXPECT_DOUBLE_EQ(ego.state_at(seconds_to_ns(1.5))->speed, 10);
  EXPECT_DOUBLE_EQ(ego.state_at(seconds_to_ns(2.0))->speed, 12);
  EXPECT_DOUBLE_EQ(ego.state_at(seconds_to_ns(9.0))->yaw_rate, 0.2);  // last extrapolated
}

TEST(EgoMotionEstimator, DeltaIntegratesPiecewiseConstantArcs) {
  EgoMotionEstimator ego;
  ASSERT_TRUE(ego.add(sample(1.0, 10, 0.0)).ok());
  ASSERT_TRUE(ego.add(sample(2.0, 20, 0.3)).ok());
  // 0.5 s before the first sample (held), 1 s of the first, 0.5 s of the second (extrapolated).
  const EgoDelta d = ego.delta(seconds_to_ns(0.5), seconds_to_ns(2.5));
  const EgoDelta expected = compose(ego_motion_arc(10, 0, 1.5), ego_motion_arc(20, 0.3, 0.5));
  EXPECT_NEAR((d.translation - expected.translation).norm(), 0.0, 1e-12);
  EXPECT_NEAR(d.rotation, 0.15, 1e-12);
  // Splitting the interval anywhere gives the same motion.
  const TimestampNs mid = seconds_to_ns(1.7);
  const EgoDelta split = compose(ego.delta(seconds_to_ns(0.5), mid), ego.delta(mid, seconds_to_ns(2.5)));
  EXPECT_NEAR((split.translation - d.translation).norm(), 0.0, 1e-12);
  // Backwards in time is the inverse.
  const EgoDelta back = ego.delta(seconds_to_ns(2.5), seconds_to_ns(0.5));
  const EgoDelta identity = compose(d, back);
  EXPECT_NEAR(identity.translation.norm(), 0.0, 1e-12);
  EXPECT_NEAR(identity.rotation, 0.0, 1e-15);
}

TEST(EgoMotionEstimator, WithoutSamplesTheEgoIsAtRest) {
  EgoMotionEstimator ego;
  const EgoDelta d = ego.delta(0, seconds_to_ns(1.0));
  EXPECT_EQ(d.translation.norm(), 0.0);
  EXPECT_EQ(d.rotation, 0.0);
}

TEST(EgoMotionEstimator, KeepsABoundedHistoryWithOneSampleBeforeTheHorizon) {
  EgoMotionEstimator ego(2.0);
  for (int i = 0; i <= 1000; ++i) ASSERT_TRUE(ego.add(sample(i * 0.01, 10, 0)).ok());  // 10 s at 100 Hz
  // Samples from 8.0 s (the one at the horizon) to 10.0 s.
  EXPECT_EQ(ego.size(), 201u);
  const EgoDelta d = ego.delta(seconds_to_ns(8.0), seconds_to_ns(10.0));
  EXPECT_NEAR(d.translation.y(), 20.0, 1e-9);
}

TEST(EgoMotionEstimator, SameTimestampReplacesTheNewestSample) {
  EgoMotionEstimator ego;
  ASSERT_TRUE(ego.add(sample(1.0, 10, 0)).ok());
  ASSERT_TRUE(ego.add(sample(1.0, 11, 0)).ok());
  EXPECT_EQ(ego.size(), 1u);
  EXPECT_DOUBLE_EQ(ego.state_at(seconds_to_ns(1.0))->speed, 11);
}

}  // namespace
}  // namespace surround::ego
