#include "surround/tracking/assignment.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace surround::tracking {
namespace {

// Brute force over all injective maps of the smaller side: most feasible pairs first, then least cost.
struct Best {
  int pairs = -1;
  double cost = 0.0;
};
Best brute_force(const Eigen::MatrixXd& c) {
  const bool transpose = c.rows() > c.cols();
  const Eigen::MatrixXd a = transpose ? Eigen::MatrixXd(c.transpose()) : c;
  std::vector<int> cols(a.cols());
  std::iota(cols.begin(), cols.end(), 0);
  Best best;
  do {
    int pairs = 0;
    double cost = 0.0;
    for (int r = 0; r < a.rows(); ++r) {
      if (a(r, cols[r]) < kForbiddenCost) {
        ++pairs;
        cost += a(r, cols[r]);
      }
    }
    if (pairs > best.pairs || (pairs == best.pairs && cost < best.cost)) best = {pairs, cost};
  } while (std::next_permutation(cols.begin(), cols.end()));
  return best;
}

void expect_valid(const Eigen::MatrixXd& c, const std::vector<int>& a) {
  ASSERT_EQ(a.size(), static_cast<std::size_t>(c.rows()));
  std::vector<int> used;
  for (int col : a) {
    if (col < 0) continue;
    ASSERT_LT(col, c.cols());
    used.push_back(col);
  }
  std::sort(used.begin(), used.end());
  EXPECT_TRUE(std::adjacent_find(used.begin(), used.end()) == used.end()) << "a column assigned twice";
}

TEST(SolveAssignment, IsOptimalOnRandomSmallMatricesComparedWithBruteForce) {
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> size(1, 6);
  std::uniform_real_distribution<double> value(0.0, 10.0);
  for (int trial = 0; trial < 500; ++trial) {
    Eigen::MatrixXd c(size(rng), size(rng));
    for (int i = 0; i < c.size(); ++i) c(i) = value(rng);
    const std::vector<int> a = solve_assignment(c);
    expect_valid(c, a);
    const Best best = brute_force(c);
    EXPECT_EQ(std::count_if(a.begin(), a.end(), [](int x) { return x >= 0; }), best.pairs);
    EXPECT_NEAR(assignment_cost(c, a), best.cost, 1e-9) << c;
  }
}

TEST(SolveAssignment, MaximisesFeasiblePairsThenCostWithForbiddenEntries) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> size(1, 6);
  std::uniform_real_distribution<double> value(0.0, 10.0), coin(0.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    Eigen::MatrixXd c(size(rng), size(rng));
    for (int i = 0; i < c.size(); ++i) c(i) = coin(rng) < 0.4 ? kForbiddenCost : value(rng);
    const std::vector<int> a = solve_assignment(c);
    expect_valid(c, a);
    for (int r = 0; r < c.rows(); ++r) {
      if (a[r] >= 0) {
        EXPECT_LT(c(r, a[r]), kForbiddenCost);
      }
    }
    const Best best = brute_force(c);
    EXPECT_EQ(std::count_if(a.begin(), a.end(), [](int x) { return x >= 0; }), best.pairs) << c;
    // The forbidden entries' magnitude costs the potentials some digits.
    EXPECT_NEAR(assignment_cost(c, a), best.cost, 1e-3) << c;
  }
}

TEST(SolveAssignment, KnownAnswerAndEmptyInputs) {
  Eigen::MatrixXd c(3, 3);
  c << 4, 1, 3,  //
      2, 0, 5,   //
      3, 2, 2;
  EXPECT_EQ(solve_assignment(c), (std::vector<int>{1, 0, 2}));  // 1 + 2 + 2 = 5
  EXPECT_TRUE(solve_assignment(Eigen::MatrixXd(0, 3)).empty());
  EXPECT_EQ(solve_assignment(Eigen::MatrixXd(2, 0)), (std::vector<int>{-1, -1}));
}

}  // namespace
}  // namespace surround::tracking
