#include "surround/tracking/assignment.hpp"

#include <limits>

namespace surround::tracking {

namespace {
// Shortest augmenting path Hungarian method for n <= m (rows <= columns); returns row -> column.
// u, v are the row and column potentials; p[j] the row assigned to column j (1-based, 0 = free).
std::vector<int> hungarian_rows_le_cols(const Eigen::MatrixXd& a) {
  const int n = static_cast<int>(a.rows()), m = static_cast<int>(a.cols());
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
  std::vector<int> p(m + 1, 0), way(m + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(m + 1, inf);
    std::vector<char> used(m + 1, false);
    do {
      used[j0] = true;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = a(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> row_to_col(n, -1);
  for (int j = 1; j <= m; ++j) {
    if (p[j] != 0) row_to_col[p[j] - 1] = j - 1;
  }
  return row_to_col;
}
}  // namespace

std::vector<int> solve_assignment(const Eigen::MatrixXd& cost) {
  const int rows = static_cast<int>(cost.rows()), cols = static_cast<int>(cost.cols());
  if (rows == 0) return {};
  if (cols == 0) return std::vector<int>(rows, -1);
  std::vector<int> row_to_col;
  if (rows <= cols) {
    row_to_col = hungarian_rows_le_cols(cost);
  } else {
    const std::vector<int> col_to_row = hungarian_rows_le_cols(cost.transpose());
    row_to_col.assign(rows, -1);
    for (int c = 0; c < cols; ++c) {
      if (col_to_row[c] >= 0) row_to_col[col_to_row[c]] = c;
    }
  }
  for (int r = 0; r < rows; ++r) {
    if (row_to_col[r] >= 0 && cost(r, row_to_col[r]) >= kForbiddenCost) row_to_col[r] = -1;
  }
  return row_to_col;
}

double assignment_cost(const Eigen::MatrixXd& cost, const std::vector<int>& row_to_col) {
  double total = 0.0;
  for (std::size_t r = 0; r < row_to_col.size(); ++r) {
    if (row_to_col[r] >= 0) total += cost(static_cast<int>(r), row_to_col[r]);
  }
  return total;
}

}  // namespace surround::tracking
