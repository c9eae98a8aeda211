#include "surround/dpdm/markov_chain.hpp"

#include <gtest/gtest.h>

#include <random>

namespace surround::dpdm {
namespace {

TEST(DrivabilityMarkovChain, ZeroStepKeepsAndLongStepsReachTheStationaryValue) {
  const DrivabilityMarkovChain chain(0.9, 0.2, 0.1);
  EXPECT_NEAR(chain.stationary(), 0.2 / (1.0 - 0.7), 1e-15);
  EXPECT_EQ(chain.predict(0.3, 0.0), 0.3);
  EXPECT_NEAR(chain.predict(0.0, 100.0), chain.stationary(), 1e-12);
  EXPECT_NEAR(chain.predict(1.0, 100.0), chain.stationary(), 1e-12);
  // One period is one step of Pi: P(D') = a P(D) + b (1 - P(D)).
  EXPECT_NEAR(chain.predict(0.4, 0.1), 0.9 * 0.4 + 0.2 * 0.6, 1e-12);
}

TEST(DrivabilityMarkovChain, PredictionComposesOverSplitIntervals) {
  const DrivabilityMarkovChain chain(0.95, 0.1, 0.05);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 200; ++n) {
    const double p = u(rng), dt1 = 0.3 * u(rng), dt2 = 0.3 * u(rng);
    EXPECT_NEAR(chain.predict(chain.predict(p, dt1), dt2), chain.predict(p, dt1 + dt2), 1e-12);
  }
}

TEST(BayesUpdate, StaysInTheUnitIntervalAndMovesTowardTheObservation) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 1000; ++n) {
    const double drivable = 0.5 + 0.499 * u(rng);
    const BinaryObservationModel model{drivable, (1.0 - drivable) * u(rng)};
    const double prior = u(rng);
    const double free = bayes_update(prior, model, true);
    const double blocked = bayes_update(prior, model, false);
    EXPECT_GE(free, 0.0);
    EXPECT_LE(free, 1.0);
    EXPECT_GE(blocked, 0.0);
    EXPECT_LE(blocked, 1.0);
    EXPECT_GE(free, prior - 1e-12);
    EXPECT_LE(blocked, prior + 1e-12);
  }
}

TEST(StationaryProbability, TheFilterConvergesToIt) {
  const BinaryObservationModel model{0.95, 0.05};
  for (const double dt : {0.04, 0.1, 0.25}) {
    const DrivabilityMarkovChain chain(0.9, 0.2, 0.1);
    for (const bool y : {true, false}) {
      for (const double start : {0.0, 0.5, 1.0}) {
        double p = start;
        for (int k = 0; k < 500; ++k) p = bayes_update(chain.predict(p, dt), model, y);
        const double expected = stationary_probability(chain, dt, model, y);
        EXPECT_NEAR(p, expected, 1e-9) << "dt " << dt << " y " << y << " start " << start;
        // It is a fixed point.
        EXPECT_NEAR(bayes_update(chain.predict(expected, dt), model, y), expected, 1e-12);
      }
    }
  }
}

TEST(StationaryProbability, FreeIsHighAndBlockedIsLow) {
  const DrivabilityMarkovChain chain(0.9, 0.2, 0.1);
  const BinaryObservationModel model{0.95, 0.05};
  EXPECT_GT(stationary_probability(chain, 0.1, model, true), 0.95);
  EXPECT_LT(stationary_probability(chain, 0.1, model, false), 0.05);
}

}  // namespace
}  // namespace surround::dpdm
