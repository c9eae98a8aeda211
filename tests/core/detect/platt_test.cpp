// Platt's sigmoid (Eq. 4.4): the maximum-likelihood fit recovers a known A, B from labels drawn from
// that sigmoid, the probability is monotone and bounded, and bad inputs are errors.
#include "surround/detect/platt.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace surround::detect {
namespace {

// Decision values uniform in [-4, 4], labels drawn with P(y = 1 | f) = 1 / (1 + exp(a f + b)).
void draw(double a, double b, int n, unsigned seed, std::vector<double>* f, std::vector<int>* y) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-4.0, 4.0), u(0.0, 1.0);
  const PlattSigmoid truth{a, b};
  for (int i = 0; i < n; ++i) {
    const double v = value(rng);
    f->push_back(v);
    y->push_back(u(rng) < truth.probability(v) ? 1 : -1);
  }
}

TEST(FitPlatt, RecoversKnownSlopeAndOffset) {
  for (const auto& [a, b] : std::vector<std::pair<double, double>>{{-2.0, 0.5}, {-0.7, -1.0}, {-4.0, 2.0}}) {
    std::vector<double> f;
    std::vector<int> y;
    draw(a, b, 20000, 7, &f, &y);
    auto fit = fit_platt(f, y);
    ASSERT_TRUE(fit.ok()) << fit.status().message();
    // At n = 20000 the slope is known to a few percent (less well when steep: few samples fall in
    // the transition); the 50 % point -B/A much better.
    EXPECT_NEAR(fit->a, a, 0.12 * std::fabs(a)) << "true A " << a;
    EXPECT_NEAR(fit->b, b, 0.05 + 0.1 * std::fabs(b)) << "true B " << b;
    EXPECT_NEAR(fit->decision_value_at(0.5), -b / a, 0.05) << "true A " << a;
  }
}

TEST(FitPlatt, IsAMinimumOfTheLikelihood) {
  std::vector<double> f;
  std::vector<int> y;
  draw(-1.5, 0.3, 3000, 11, &f, &y);
  auto fit = fit_platt(f, y);
  ASSERT_TRUE(fit.ok());
  const double best = platt_negative_log_likelihood(*fit, f, y);
  for (double da : {-0.05, 0.05}) {
    for (double db : {-0.05, 0.05}) {
      EXPECT_LT(best, platt_negative_log_likelihood({fit->a + da, fit->b + db}, f, y));
    }
  }
}

TEST(FitPlatt, SeparableDataGivesASteepFiniteSigmoid) {
  std::vector<double> f = {-3, -2, -1, 1, 2, 3};
  std::vector<int> y = {-1, -1, -1, 1, 1, 1};
  auto fit = fit_platt(f, y);
  ASSERT_TRUE(fit.ok());
  EXPECT_TRUE(std::isfinite(fit->a) && std::isfinite(fit->b));
  EXPECT_LT(fit->a, 0.0);
  // The smoothed targets (N+ + 1)/(N+ + 2) keep the probabilities off 0 and 1.
  EXPECT_LT(fit->probability(3.0), 0.99);
  EXPECT_GT(fit->probability(-3.0), 0.01);
  EXPECT_GT(fit->probability(1.0), 0.5);
  EXPECT_LT(fit->probability(-1.0), 0.5);
}

TEST(PlattSigmoid, IsMonotoneBoundedAndInvertible) {
  const PlattSigmoid s{-1.7, 0.4};
  double previous = -1;
  for (double f = -50; f <= 50; f += 0.5) {
    const double p = s.probability(f);
    EXPECT_GE(p, 0.0);
    EXPECT_LE(p, 1.0);
    EXPECT_GE(p, previous);
    previous = p;
  }
  EXPECT_GT(s.probability(1.0), s.probability(0.0));
  EXPECT_EQ(s.probability(1e6), 1.0);
  EXPECT_EQ(s.probability(-1e6), 0.0);
  for (double p : {0.01, 0.3, 0.5, 0.9}) EXPECT_NEAR(s.probability(s.decision_value_at(p)), p, 1e-12);
}

TEST(FitPlatt, RejectsBadInput) {
  EXPECT_EQ(fit_platt({1, 2}, {1}).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(fit_platt({1, 2}, {1, 1}).status().code(), StatusCode::kInvalidArgument);       // one class
  EXPECT_EQ(fit_platt({1, NAN}, {1, -1}).status().code(), StatusCode::kInvalidArgument);    // NaN
  EXPECT_EQ(fit_platt({1, 2}, {1, 2}).status().code(), StatusCode::kInvalidArgument);       // label 2
  EXPECT_TRUE(fit_platt({1, 2}, {1, 0}).ok());  // 0 means "not a vehicle"
}

}  // namespace
}  // namespace surround::detect
