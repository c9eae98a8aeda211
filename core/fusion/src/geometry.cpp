#include "surround/fusion/geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace surround::fusion {

Eigen::Vector2d bottom_centre_px(const BoxPx& b) { return {b.left_px + 0.5 * b.width_px, b.top_px + b.height_px}; }

std::optional<Eigen::Vector2d> place_on_ground(const camera::PinholeCamera& camera, const BoxPx& box) {
  const Eigen::Vector2d p = bottom_centre_px(box);
  return camera.ground_point(p.x(), p.y());
}

bool below_horizon(const BoxPx& box, double horizon_row_px, double margin_px) {
  return box.top_px + box.height_px >= horizon_row_px + margin_px;
}

std::optional<double> ground_width(const camera::PinholeCamera& camera, const BoxPx& box) {
  const double bottom = box.top_px + box.height_px;
  const auto left = camera.ground_point(box.left_px, bottom);
  const auto right = camera.ground_point(box.left_px + box.width_px, bottom);
  if (!left || !right) return std::nullopt;
  return (*right - *left).norm();
}

namespace {

constexpr int kMaxLane = 2;  // lanes -2..2 are reported (the drivability map's five lanes)

// Boundary edges are numbered so that lane j lies between edge j (left) and edge j + 1 (right):
// left-of-left-lane -> -1, ego left -> 0, ego right -> 1, right-of-right-lane -> 2.
int edge_of(BoundaryPosition p) {
  switch (p) {
    case BoundaryPosition::kLeftOfLeftLane: return -1;
    case BoundaryPosition::kEgoLeft: return 0;
    case BoundaryPosition::kEgoRight: return 1;
    case BoundaryPosition::kRightOfRightLane: return 2;
  }
  return 0;
}

constexpr int kFirstEdge = -kMaxLane;     // left edge of lane -2
constexpr int kLastEdge = kMaxLane + 1;   // right edge of lane 2
constexpr int kEdgeCount = kLastEdge - kFirstEdge + 1;

}  // namespace

LanePosition lane_position(const Eigen::Vector2d& point, const std::vector<LaneEstimate>& lanes,
                           const FusionParams& params) {
  const double x = point.x(), z = point.y();
  if (!std::isfinite(x) || !std::isfinite(z) || z < 0.0 || z > params.max_lane_range) return {};
  std::array<std::optional<double>, kEdgeCount> edge{};  // x [m] of each edge at z
  for (const LaneEstimate& l : lanes) {
    if (l.boundary.marking == MarkingType::kNotDetected) continue;
    const double bx = lane_boundary_x(l.boundary, z);
    if (std::isfinite(bx)) edge[edge_of(l.boundary.position) - kFirstEdge] = bx;
  }
  int lo = kEdgeCount, hi = -1;  // outermost tracked edges (array indices)
  for (int i = 0; i < kEdgeCount; ++i) {
    if (!edge[i]) continue;
    lo = std::min(lo, i);
    hi = std::max(hi, i);
  }
  if (hi < 0) return {};
  // Interior edges that are missing (an untracked boundary between two tracked ones): evenly spaced.
  for (int i = lo + 1; i < hi; ++i) {
    if (edge[i]) continue;
    int next = i + 1;
    while (!edge[next]) ++next;
    edge[i] = *edge[i - 1] + (*edge[next] - *edge[i - 1]) / (next - i + 1);
  }
  for (int i = lo; i < hi; ++i) {
    const double w = *edge[i + 1] - *edge[i];
    if (w < params.min_lane_width || w > params.max_lane_width) return {};
  }
  // Outer lanes: the width of the nearest tracked lane, or the nominal width with one boundary.
  const double left_width = hi > lo ? *edge[lo + 1] - *edge[lo] : params.nominal_lane_width;
  const double right_width = hi > lo ? *edge[hi] - *edge[hi - 1] : params.nominal_lane_width;
  const int first = std::max(0, lo - params.max_extrapolated_lanes);
  const int last = std::min(kEdgeCount - 1, hi + params.max_extrapolated_lanes);
  for (int i = lo - 1; i >= first; --i) edge[i] = *edge[i + 1] - left_width;
  for (int i = hi + 1; i <= last; ++i) edge[i] = *edge[i - 1] + right_width;
  for (int i = first; i < last; ++i) {
    if (x >= *edge[i] && x < *edge[i + 1]) {
      return {i + kFirstEdge, std::min(x - *edge[i], *edge[i + 1] - x)};
    }
  }
  return {};
}

int LaneHysteresis::update(const LanePosition& observed) {
  if (observed.lane == kLaneUnknown) {
    pending_frames_ = 0;
    pending_ = kLaneUnknown;
    return held_;
  }
  if (held_ == kLaneUnknown || observed.lane == held_) {
    held_ = observed.lane;
    pending_frames_ = 0;
    pending_ = kLaneUnknown;
    return held_;
  }
  if (observed.lane == pending_) {
    ++pending_frames_;
  } else {
    pending_ = observed.lane;
    pending_frames_ = 1;
  }
  if (pending_frames_ >= hold_frames_ || observed.depth >= switch_margin_) {
    held_ = observed.lane;
    pending_ = kLaneUnknown;
    pending_frames_ = 0;
  }
  return held_;
}

void LaneHysteresis::on_ego_lane_change(int lane_change) {
  if (lane_change == 0) return;
  const int shift = lane_change < 0 ? 1 : -1;
  auto renumber = [&](int& lane) {
    if (lane == kLaneUnknown) return;
    lane += shift;
    if (std::abs(lane) > kMaxLane) lane = kLaneUnknown;  // off the modelled road; re-acquired when seen
  };
  renumber(held_);
  renumber(pending_);
  if (pending_ == kLaneUnknown) pending_frames_ = 0;
}

}  // namespace surround::fusion
