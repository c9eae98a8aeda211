// Optimal rectangular assignment (Hungarian / Kuhn-Munkres with potentials, O(n^2 m)).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace surround::tracking {

// Cost at or above this marks a pair that must not be assigned (e.g. outside the gate).
constexpr double kForbiddenCost = 1e12;

// Assigns rows to columns minimising the total cost: the result has one entry per row, the
// column it is assigned to or -1. min(rows, cols) pairs are formed when possible; pairs whose cost
// is >= kForbiddenCost are reported as -1 (so feasible pairs are maximised first, then the cost).
// Costs must be finite.
std::vector<int> solve_assignment(const Eigen::MatrixXd& cost);

// The total cost of an assignment as returned by solve_assignment (unassigned rows add nothing).
double assignment_cost(const Eigen::MatrixXd& cost, const std::vector<int>& row_to_col);

}  // namespace surround::tracking
