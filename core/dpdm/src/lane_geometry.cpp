#include "surround/dpdm/lane_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace surround::dpdm {

int boundary_index(BoundaryPosition position) {
  switch (position) {
    case BoundaryPosition::kLeftOfLeftLane: return -1;
    case BoundaryPosition::kEgoLeft: return 0;
    case BoundaryPosition::kEgoRight: return 1;
    case BoundaryPosition::kRightOfRightLane: return 2;
  }
  return 0;
}

namespace {

constexpr double kClothoidRange = 25.0;  // [m] Eq. 7.2: Z0 = +-25 m (as lane_boundary_x)

// Eq. 7.1 with tan(psi) precomputed.
double clothoid_x(const LaneBoundary& b, double tan_psi, double s) {
  return b.curvature_rate * s * s * s / 6.0 + b.curvature * s * s / 2.0 + tan_psi * s + b.lateral_offset;
}
// Eq. 7.2: m_i at z0 = +-kClothoidRange.
double extension_slope(const LaneBoundary& b, double tan_psi, double z0) {
  return tan_psi + b.curvature * z0 + 0.5 * b.curvature_rate * z0 * z0;
}

bool plausible(double width, const DpdmParams& p) { return width >= p.min_lane_width && width <= p.max_lane_width; }

}  // namespace

LaneGeometry LaneGeometry::build(const std::vector<LaneBoundary>& measured, const DpdmParams& params,
                                 double ego_speed, double ego_yaw_rate) {
  LaneGeometry g;
  const int m = (params.lanes - 1) / 2;
  g.lanes_per_side_ = m;
  g.min_lane_width_ = params.min_lane_width;
  g.undetected_blocks_ = params.undetected_marking_blocks;
  const int n = 2 * m + 2;
  std::array<std::optional<LaneBoundary>, kMaxBoundaries> known{};
  for (const LaneBoundary& b : measured) {
    const int k = boundary_index(b.position);
    if (k < -m || k > m + 1) continue;  // outside the lanes this map covers
    known[k + m] = b;
  }
  auto at = [&](int k) -> std::optional<LaneBoundary>& { return known[k + m]; };

  // Gate the ego lane's width, then each outer boundary against its inner measured neighbour.
  if (at(0) && at(1) && !plausible(at(1)->lateral_offset - at(0)->lateral_offset, params)) {
    if (at(0)->confidence >= at(1)->confidence) {
      at(1).reset();
    } else {
      at(0).reset();
    }
  }
  for (int k = -1; k >= -m; --k) {  // leftwards
    if (!at(k)) continue;
    for (int inner = k + 1; inner <= 1; ++inner) {
      if (!at(inner)) continue;
      const int lanes_between = inner - k;
      const double w = (at(inner)->lateral_offset - at(k)->lateral_offset) / lanes_between;
      if (!plausible(w, params)) at(k).reset();
      break;
    }
  }
  for (int k = 2; k <= m + 1; ++k) {  // rightwards
    if (!at(k)) continue;
    for (int inner = k - 1; inner >= 0; --inner) {
      if (!at(inner)) continue;
      const int lanes_between = k - inner;
      const double w = (at(k)->lateral_offset - at(inner)->lateral_offset) / lanes_between;
      if (!plausible(w, params)) at(k).reset();
      break;
    }
  }

  // The lane width for the completion: the ego lane's, else any measured pair's, else the default.
  g.lane_width_ = params.default_lane_width;
  if (at(0) && at(1)) {
    g.lane_width_ = at(1)->lateral_offset - at(0)->lateral_offset;
  } else {
    for (int k = -m; k <= m; ++k) {
      if (at(k) && at(k + 1)) {
        g.lane_width_ = at(k + 1)->lateral_offset - at(k)->lateral_offset;
        break;
      }
    }
  }

  g.measured_.fill(false);
  for (int k = -m; k <= m + 1; ++k) {
    LaneBoundary& out = g.boundaries_[k + m];
    if (at(k)) {
      out = *at(k);
      g.measured_[k + m] = true;
      continue;
    }
    int left = k - 1, right = k + 1;
    while (left >= -m && !at(left)) --left;
    while (right <= m + 1 && !at(right)) ++right;
    const bool has_left = left >= -m, has_right = right <= m + 1;
    if (has_left && has_right) {
      const LaneBoundary& a = *at(left);
      const LaneBoundary& b = *at(right);
      const double s = static_cast<double>(k - left) / (right - left);
      out.lateral_offset = a.lateral_offset + s * (b.lateral_offset - a.lateral_offset);
      out.heading = a.heading + s * (b.heading - a.heading);
      out.curvature = a.curvature + s * (b.curvature - a.curvature);
      out.curvature_rate = a.curvature_rate + s * (b.curvature_rate - a.curvature_rate);
    } else if (has_left || has_right) {
      const int nearest = has_left ? left : right;
      out = *at(nearest);
      out.lateral_offset += (k - nearest) * g.lane_width_;
    } else {
      out.lateral_offset = (k - 0.5) * g.lane_width_;
      out.heading = 0.0;
      // Path curvature kappa = omega / v bends LEFT for omega > 0; boundary curvature is positive
      // to the right (types.hpp), hence the sign.
      out.curvature = ego_speed >= params.min_speed_for_path_curvature ? -ego_yaw_rate / ego_speed : 0.0;
      out.curvature_rate = 0.0;
    }
    out.marking = MarkingType::kNotDetected;
    out.confidence = 0.0;
    // The position field is meaningful only for the four reportable boundaries.
    if (k >= -1 && k <= 2) {
      static constexpr BoundaryPosition kByIndex[] = {BoundaryPosition::kLeftOfLeftLane, BoundaryPosition::kEgoLeft,
                                                      BoundaryPosition::kEgoRight,
                                                      BoundaryPosition::kRightOfRightLane};
      out.position = kByIndex[k + 1];
    }
  }
  for (int i = 0; i < n; ++i) {
    const LaneBoundary& b = g.boundaries_[i];
    const double t = std::tan(b.heading);
    g.tan_heading_[i] = t;
    g.extension_[i] = {clothoid_x(b, t, kClothoidRange), extension_slope(b, t, kClothoidRange),
                       clothoid_x(b, t, -kClothoidRange), extension_slope(b, t, -kClothoidRange)};
  }
  return g;
}

bool LaneGeometry::passable(int k) const {
  switch (boundary(k).marking) {
    case MarkingType::kDashed:
    case MarkingType::kBottsDots: return true;
    case MarkingType::kSolid: return false;
    case MarkingType::kNotDetected: return !undetected_blocks_;
  }
  return false;
}

void LaneGeometry::boundaries_x(double z, double* xs) const {
  const int m = lanes_per_side_;
  const int n = boundary_count();
  // Eq. 7.1 within 25 m; beyond, Eq. 7.2 from the precomputed x and slope at z0 = +-25 m (equal to
  // lane_boundary_x(b, z)).
  if (std::abs(z) <= kClothoidRange) {
    for (int i = 0; i < n; ++i) xs[i] = clothoid_x(boundaries_[i], tan_heading_[i], z);
  } else if (z > 0.0) {
    const double dz = z - kClothoidRange;
    for (int i = 0; i < n; ++i) xs[i] = extension_[i].slope_ahead * dz + extension_[i].x_ahead;
  } else {
    const double dz = z + kClothoidRange;
    for (int i = 0; i < n; ++i) xs[i] = extension_[i].slope_behind * dz + extension_[i].x_behind;
  }
  // Ego lane first (index m is boundary 0, m + 1 boundary 1), then outwards.
  if (xs[m + 1] - xs[m] < min_lane_width_) {
    const double mid = 0.5 * (xs[m] + xs[m + 1]);
    xs[m] = mid - 0.5 * min_lane_width_;
    xs[m + 1] = mid + 0.5 * min_lane_width_;
  }
  for (int i = m + 2; i < n; ++i) xs[i] = std::max(xs[i], xs[i - 1] + min_lane_width_);
  for (int i = m - 1; i >= 0; --i) xs[i] = std::min(xs[i], xs[i + 1] - min_lane_width_);
}

}  // namespace surround::dpdm
