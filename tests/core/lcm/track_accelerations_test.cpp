#include "surround/lcm/track_accelerations.hpp"

#include <gtest/gtest.h>

#include "core/dpdm/dpdm_scene.hpp"

namespace surround::lcm {
namespace {

using dpdm::testing::make_car;

constexpr TimestampNs kStep = 100'000'000;  // [ns] 10 Hz

TEST(TrackAccelerations, AConstantAccelerationIsRecoveredAndAConstantSpeedIsZero) {
  auto est = TrackAccelerations::create(1.0, 5);
  ASSERT_TRUE(est.ok());
  for (int k = 0; k <= 20; ++k) {
    const double t = 0.1 * k;  // [s]
    est->update(k * kStep, {make_car(1, 0.0, 30.0, 20.0 + 0.7 * t), make_car(2, 3.7, -40.0, 25.0)});
  }
  ASSERT_TRUE(est->acceleration(1).has_value());
  EXPECT_NEAR(*est->acceleration(1), 0.7, 1e-9);
  EXPECT_NEAR(*est->acceleration(2), 0.0, 1e-9);
  EXPECT_FALSE(est->acceleration(3).has_value());
}

TEST(TrackAccelerations, OnlyTheLastWindowCountsAndShortHistoriesGiveNone) {
  auto est = TrackAccelerations::create(1.0, 5);
  ASSERT_TRUE(est.ok());
  // Braking at 2 m/s^2 for 2 s, then constant speed for 1.5 s: the last second is constant.
  double v = 20.0;
  for (int k = 0; k <= 35; ++k) {
    if (k > 0 && k <= 20) v -= 0.2;
    est->update(k * kStep, {make_car(1, 0.0, 30.0, v)});
    if (k < 4) EXPECT_FALSE(est->acceleration(1).has_value()) << k;  // fewer than 5 samples
    if (k == 15) EXPECT_NEAR(*est->acceleration(1), -2.0, 1e-9);
  }
  EXPECT_NEAR(*est->acceleration(1), 0.0, 1e-9);
}

TEST(TrackAccelerations, AnAbsentTrackIsForgottenAndTimeGoingBackResets) {
  auto est = TrackAccelerations::create(1.0, 3);
  ASSERT_TRUE(est.ok());
  for (int k = 0; k < 10; ++k) est->update(k * kStep, {make_car(1, 0.0, 30.0, 20.0 + 0.1 * k)});
  EXPECT_TRUE(est->acceleration(1).has_value());
  est->update(10 * kStep, {make_car(2, 0.0, 30.0, 20.0)});
  EXPECT_FALSE(est->acceleration(1).has_value());
  for (int k = 11; k < 20; ++k) est->update(k * kStep, {make_car(2, 0.0, 30.0, 20.0)});
  EXPECT_TRUE(est->acceleration(2).has_value());
  est->update(5 * kStep, {make_car(2, 0.0, 30.0, 20.0)});
  EXPECT_FALSE(est->acceleration(2).has_value());
}

TEST(TrackAccelerations, RejectsABadWindowOrSampleCountNamingIt) {
  auto w = TrackAccelerations::create(0.0, 5);
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.status().message().find("window"), std::string::npos);
  auto n = TrackAccelerations::create(1.0, 1);
  ASSERT_FALSE(n.ok());
  EXPECT_NE(n.status().message().find("min_samples"), std::string::npos);
}

}  // namespace
}  // namespace surround::lcm
