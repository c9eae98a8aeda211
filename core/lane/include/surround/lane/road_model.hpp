// The parabolic road model of Eq. 5.5 and its RANSAC fit.
//
//   X_l(Z) = phi - W/2 + b_l Z + C Z^2
//   X_r(Z) = phi + W/2 + b_r Z + C Z^2                                              (Eq. 5.5)
// Generalised to n boundaries sharing the curvature C: X_k(Z) = a_k + b_k Z + C Z^2.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

namespace surround::lane {

// A marking candidate on the ground.
struct MarkingPoint {
  double x = 0;       // [m] lateral
  double z = 0;       // [m] longitudinal
  double weight = 1;  // filter response (grey levels), > 0
  int boundary = 0;   // which boundary of the fit it was gated to, 0..n-1
};

struct BoundaryFit {
  double a = 0;           // [m] X(0)
  double b = 0;           // [-] slope dX/dZ
  int inliers = 0;
  double inlier_weight = 0;
  double z_min = 0, z_max = 0;  // [m] extent of the inliers
  bool valid = false;      // enough inliers over enough length
  double x(double z, double C) const { return a + b * z + C * z * z; }
};

struct RoadFit {
  std::vector<BoundaryFit> boundaries;
  double C = 0;  // [1/m] shared curvature term of Eq. 5.5 (C0 / 2 of Eq. 7.1)
  bool valid = false;  // at least one boundary valid
};

struct RansacOptions {
  int iterations = 100;     // [-]
  double tolerance = 0.15;  // [m] lateral residual of an inlier
  int min_inliers = 12;     // [-] per boundary
  double min_length = 3.0;  // [m] z extent of the inliers per boundary
  double max_curvature = 0.01;  // [1/m] |C| of a hypothesis, else rejected
  double max_slope = 0.5;   // [-] |b| of a hypothesis, else rejected
};

// RANSAC over points gated to `boundary_count` boundaries: each hypothesis samples 2 points per
// boundary that has any (plus one more when C is free) and solves the linear model exactly;
// the hypothesis with the largest inlier weight is refitted by weighted least squares on its
// inliers. With `fixed_curvature` the curvature is not estimated. Deterministic given `rng`.
RoadFit fit_road_model(const std::vector<MarkingPoint>& points, int boundary_count, const RansacOptions& options,
                       std::mt19937& rng, std::optional<double> fixed_curvature = std::nullopt);

// Weighted least squares of the same model on the given points (all treated as inliers).
RoadFit least_squares_road_model(const std::vector<MarkingPoint>& points, int boundary_count,
                                 std::optional<double> fixed_curvature = std::nullopt);

}  // namespace surround::lane
