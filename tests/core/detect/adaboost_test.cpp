// Boosted stumps on toy feature matrices: a separable set, an informative feature among noise,
// training error that falls with more rounds, and bins that agree with thresholds.
#include "surround/detect/adaboost.hpp"

#include <gtest/gtest.h>

#include <random>

namespace surround::detect {
namespace {

// values[f * n + i]
BinnedFeatures bins_of(const std::vector<float>& values, int nf, int n, int threads = 2) {
  return BinnedFeatures::build(
      nf, n,
      [&](int first, int count, float* out) {
        std::copy(values.begin() + static_cast<long>(first) * n, values.begin() + static_cast<long>(first + count) * n,
                  out);
      },
      threads);
}

TEST(BinnedFeatures, BinIsAtMostKExactlyWhenValueIsBelowEdgeK) {
  std::mt19937 rng(5);
  std::normal_distribution<float> g(0.0f, 3.0f);
  const int n = 5000, nf = 3;
  std::vector<float> v(nf * n);
  for (float& x : v) x = std::round(g(rng) * 10.0f) / 10.0f;  // many ties
  const BinnedFeatures b = bins_of(v, nf, n);
  for (int f = 0; f < nf; ++f) {
    const std::vector<float>& e = b.edges(f);
    ASSERT_FALSE(e.empty());
    ASSERT_LE(e.size(), 255u);
    for (std::size_t k = 1; k < e.size(); ++k) ASSERT_LT(e[k - 1], e[k]);
    for (int i = 0; i < n; ++i) {
      for (std::size_t k = 0; k < e.size(); k += 17) {
        ASSERT_EQ(b.bins(f)[i] <= k, v[f * n + i] < e[k]);
      }
    }
  }
}

TEST(AdaBoost, OneStumpSeparatesASeparableToySet) {
  const int n = 40;
  std::vector<float> v(n);
  std::vector<int> y(n);
  for (int i = 0; i < n; ++i) {
    y[i] = i % 2 ? 1 : -1;
    v[i] = y[i] > 0 ? 5.0f + 0.1f * i : 3.0f - 0.1f * i;
  }
  const BinnedFeatures b = bins_of(v, 1, n);
  for (const BoostType type : {BoostType::kGentle, BoostType::kDiscrete}) {
    AdaBoost boost(b, y, BoostParams{type, 1.0, 2});
    const Result<Stump> s = boost.add_stump();
    ASSERT_TRUE(s.ok());
    EXPECT_GT(s->threshold, 3.0f);
    EXPECT_LE(s->threshold, 5.0f);
    EXPECT_LT(s->left, 0.0f);
    EXPECT_GT(s->right, 0.0f);
    EXPECT_EQ(boost.training_error(), 0.0);
    for (int i = 0; i < n; ++i) EXPECT_EQ(s->output(v[i]) > 0, y[i] > 0);
  }
}

TEST(AdaBoost, PicksTheInformativeFeatureAmongNoise) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const int n = 400, nf = 50, informative = 31;
  std::vector<float> v(nf * n);
  std::vector<int> y(n);
  for (int i = 0; i < n; ++i) y[i] = i < n / 2 ? 1 : -1;
  for (int f = 0; f < nf; ++f)
    for (int i = 0; i < n; ++i) v[f * n + i] = u(rng) + (f == informative && y[i] > 0 ? 0.8f : 0.0f);
  const BinnedFeatures b = bins_of(v, nf, n);
  AdaBoost boost(b, y, BoostParams{});
  const Result<Stump> s = boost.add_stump();
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->feature, informative);
}

class AdaBoostTypes : public ::testing::TestWithParam<BoostType> {};

TEST_P(AdaBoostTypes, TrainingErrorFallsWithMoreStumps) {
  // A disc of positives in a square: no single stump separates it, a few dozen nearly do.
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const int n = 1000;
  std::vector<float> v(2 * n);
  std::vector<int> y(n);
  for (int i = 0; i < n; ++i) {
    v[i] = u(rng);
    v[n + i] = u(rng);
    y[i] = v[i] * v[i] + v[n + i] * v[n + i] < 0.5f ? 1 : -1;
  }
  const BinnedFeatures b = bins_of(v, 2, n);
  AdaBoost boost(b, y, BoostParams{GetParam(), 1.0, 2});
  ASSERT_TRUE(boost.add_stump().ok());
  const double after_one = boost.training_error();
  for (int k = 0; k < 4; ++k) ASSERT_TRUE(boost.add_stump().ok());
  const double after_five = boost.training_error();
  for (int k = 0; k < 45; ++k) ASSERT_TRUE(boost.add_stump().ok());
  const double after_fifty = boost.training_error();
  EXPECT_GT(after_one, 0.15);
  EXPECT_LT(after_five, after_one);
  EXPECT_LT(after_fifty, after_five);
  EXPECT_LT(after_fifty, 0.08);
}

INSTANTIATE_TEST_SUITE_P(DiscreteAndGentle, AdaBoostTypes, ::testing::Values(BoostType::kDiscrete, BoostType::kGentle));

TEST(AdaBoost, ResultDoesNotDependOnTheNumberOfThreads) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const int n = 300, nf = 40;
  std::vector<float> v(nf * n);
  std::vector<int> y(n);
  for (int i = 0; i < n; ++i) y[i] = rng() % 2 ? 1 : -1;
  for (float& x : v) x = u(rng);
  const BinnedFeatures b1 = bins_of(v, nf, n, 1), b3 = bins_of(v, nf, n, 3);
  AdaBoost one(b1, y, BoostParams{BoostType::kGentle, 0.95, 1}), three(b3, y, BoostParams{BoostType::kGentle, 0.95, 3});
  for (int k = 0; k < 10; ++k) {
    const Result<Stump> a = one.add_stump(), c = three.add_stump();
    ASSERT_TRUE(a.ok() && c.ok());
    EXPECT_EQ(a->feature, c->feature);
    EXPECT_EQ(a->threshold, c->threshold);
    EXPECT_EQ(a->left, c->left);
  }
}

TEST(BoostParams, BadValuesNameTheKey) {
  BoostParams p;
  p.weight_trim_rate = 0.0;
  EXPECT_NE(validate(p).message().find("boost.weight_trim_rate"), std::string::npos);
  p = BoostParams{};
  p.num_threads = 0;
  EXPECT_NE(validate(p).message().find("boost.num_threads"), std::string::npos);
}

}  // namespace
}  // namespace surround::detect
