#include "surround/lane/road_model.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace surround::lane {
namespace {

// Unknowns: (a_0, b_0, ..., a_{n-1}, b_{n-1}[, C]).
struct Solution {
  Eigen::VectorXd theta;
  bool ok = false;
};

Solution solve(const std::vector<const MarkingPoint*>& pts, int n, std::optional<double> fixed_c, bool weighted) {
  const int unknowns = 2 * n + (fixed_c ? 0 : 1);
  const int m = static_cast<int>(pts.size());
  Solution s;
  if (m < unknowns) return s;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, unknowns);
  Eigen::VectorXd y(m);
  for (int r = 0; r < m; ++r) {
    const MarkingPoint& p = *pts[r];
    const double w = weighted ? std::sqrt(p.weight) : 1.0;
    const double zn = p.z / 10.0;  // scaled for conditioning
    A(r, 2 * p.boundary) = w;
    A(r, 2 * p.boundary + 1) = w * zn;
    y(r) = w * p.x;
    if (fixed_c) y(r) -= w * *fixed_c * p.z * p.z;
    else A(r, 2 * n) = w * zn * zn;
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  if (qr.rank() < unknowns) return s;
  s.theta = qr.solve(y);
  for (int k = 0; k < n; ++k) s.theta(2 * k + 1) /= 10.0;
  if (!fixed_c) s.theta(2 * n) /= 100.0;
  s.ok = s.theta.allFinite();
  return s;
}

double curvature_of(const Solution& s, int n, std::optional<double> fixed_c) {
  return fixed_c ? *fixed_c : s.theta(2 * n);
}

// Boundaries that have at least one point; unused ones get no unknowns' support and are skipped.
RoadFit evaluate(const std::vector<MarkingPoint>& points, int n, const Solution& s, std::optional<double> fixed_c,
                 const RansacOptions& o, std::vector<char>* inlier_mask) {
  RoadFit fit;
  fit.C = curvature_of(s, n, fixed_c);
  fit.boundaries.resize(n);
  for (int k = 0; k < n; ++k) {
    fit.boundaries[k].a = s.theta(2 * k);
    fit.boundaries[k].b = s.theta(2 * k + 1);
    fit.boundaries[k].z_min = 1e9;
    fit.boundaries[k].z_max = -1e9;
  }
  if (inlier_mask) inlier_mask->assign(points.size(), 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const MarkingPoint& p = points[i];
    BoundaryFit& bf = fit.boundaries[p.boundary];
    if (std::abs(bf.x(p.z, fit.C) - p.x) > o.tolerance) continue;
    bf.inliers++;
    bf.inlier_weight += p.weight;
    bf.z_min = std::min(bf.z_min, p.z);
    bf.z_max = std::max(bf.z_max, p.z);
    if (inlier_mask) (*inlier_mask)[i] = 1;
  }
  for (auto& bf : fit.boundaries) {
    bf.valid = bf.inliers >= o.min_inliers && bf.z_max - bf.z_min >= o.min_length;
    fit.valid = fit.valid || bf.valid;
  }
  return fit;
}

double score(const RoadFit& f) {
  double s = 0;
  for (const auto& b : f.boundaries) s += b.inlier_weight;
  return s;
}

}  // namespace

RoadFit least_squares_road_model(const std::vector<MarkingPoint>& points, int n, std::optional<double> fixed_c) {
  std::vector<const MarkingPoint*> all;
  for (const auto& p : points) all.push_back(&p);
  const Solution s = solve(all, n, fixed_c, true);
  RoadFit fit;
  if (!s.ok) return fit;
  RansacOptions loose;
  loose.tolerance = 1e9;
  loose.min_inliers = 1;
  loose.min_length = 0;
  return evaluate(points, n, s, fixed_c, loose, nullptr);
}

RoadFit fit_road_model(const std::vector<MarkingPoint>& points, int n, const RansacOptions& o, std::mt19937& rng,
                       std::optional<double> fixed_c) {
  RoadFit best;
  best.boundaries.resize(n);
  std::vector<std::vector<int>> by_boundary(n);
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    if (points[i].boundary >= 0 && points[i].boundary < n) by_boundary[points[i].boundary].push_back(i);
  }
  // Only boundaries with enough points take part; the others keep no unknowns.
  std::vector<int> active, remap(n, -1);
  for (int k = 0; k < n; ++k) {
    if (static_cast<int>(by_boundary[k].size()) >= std::max(2, o.min_inliers)) {
      remap[k] = static_cast<int>(active.size());
      active.push_back(k);
    }
  }
  if (active.empty()) return best;
  const int na = static_cast<int>(active.size());
  std::vector<MarkingPoint> local;
  local.reserve(points.size());
  for (int k : active) {
    for (int i : by_boundary[k]) {
      MarkingPoint p = points[i];
      p.boundary = remap[k];
      local.push_back(p);
    }
  }
  std::vector<std::vector<int>> local_by(na);
  for (int i = 0; i < static_cast<int>(local.size()); ++i) local_by[local[i].boundary].push_back(i);

  RoadFit best_local;
  double best_score = -1;
  std::vector<const MarkingPoint*> sample;
  for (int it = 0; it < o.iterations; ++it) {
    sample.clear();
    for (int k = 0; k < na; ++k) {
      const auto& idx = local_by[k];
      std::uniform_int_distribution<int> pick(0, static_cast<int>(idx.size()) - 1);
      const int i0 = pick(rng);
      int i1 = pick(rng);
      if (i1 == i0) i1 = (i0 + 1) % static_cast<int>(idx.size());
      sample.push_back(&local[idx[i0]]);
      sample.push_back(&local[idx[i1]]);
    }
    if (!fixed_c) {
      std::uniform_int_distribution<int> pick(0, static_cast<int>(local.size()) - 1);
      const MarkingPoint* extra = &local[pick(rng)];
      if (std::find(sample.begin(), sample.end(), extra) == sample.end()) sample.push_back(extra);
      else continue;
    }
    const Solution s = solve(sample, na, fixed_c, false);
    if (!s.ok) continue;
    if (std::abs(curvature_of(s, na, fixed_c)) > o.max_curvature) continue;
    bool slopes_ok = true;
    for (int k = 0; k < na; ++k) slopes_ok = slopes_ok && std::abs(s.theta(2 * k + 1)) <= o.max_slope;
    if (!slopes_ok) continue;
    RoadFit f = evaluate(local, na, s, fixed_c, o, nullptr);
    const double sc = score(f);
    if (sc > best_score) {
      best_score = sc;
      best_local = std::move(f);
    }
  }
  if (best_score <= 0) return best;
  // Refit on the inliers of the best hypothesis (twice: the refit can gather a few more).
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<char> mask;
    Solution s;
    s.theta.resize(2 * na + (fixed_c ? 0 : 1));
    for (int k = 0; k < na; ++k) {
      s.theta(2 * k) = best_local.boundaries[k].a;
      s.theta(2 * k + 1) = best_local.boundaries[k].b;
    }
    if (!fixed_c) s.theta(2 * na) = best_local.C;
    evaluate(local, na, s, fixed_c, o, &mask);
    std::vector<const MarkingPoint*> inl;
    for (std::size_t i = 0; i < local.size(); ++i) {
      if (mask[i]) inl.push_back(&local[i]);
    }
    const Solution r = solve(inl, na, fixed_c, true);
    if (!r.ok || std::abs(curvature_of(r, na, fixed_c)) > o.max_curvature) break;
    RoadFit f = evaluate(local, na, r, fixed_c, o, nullptr);
    // A boundary with too few points in the refit would be underdetermined; keep the hypothesis then.
    if (score(f) + 1e-9 < 0.95 * score(best_local)) break;
    best_local = std::move(f);
  }
  best.C = best_local.C;
  for (int k = 0; k < na; ++k) {
    best.boundaries[active[k]] = best_local.boundaries[k];
    best.valid = best.valid || best_local.boundaries[k].valid;
  }
  return best;
}

}  // namespace surround::lane
