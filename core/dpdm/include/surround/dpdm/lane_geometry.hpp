// The lane boundaries the map's cells are built on: the up-to-four measured ones (Eq. 7.1-7.2),
// completed with the lane width where fewer are known.
//
// Boundary index k runs from -m to m + 1 (m = lanes per side); boundary k is the LEFT edge of lane
// k, lane 0 being the ego lane. So k = 0 is BoundaryPosition::kEgoLeft, 1 kEgoRight,
// -1 kLeftOfLeftLane, 2 kRightOfRightLane.
#pragma once

#include <array>
#include <vector>

#include "surround/common/types.hpp"
#include "surround/dpdm/dpdm_params.hpp"

namespace surround::dpdm {

// The boundary index k of a reported position (see above).
int boundary_index(BoundaryPosition position);

// Boundaries of at most 9 lanes.
constexpr int kMaxBoundaries = 10;

class LaneGeometry {
 public:
  LaneGeometry() = default;

  // Completes the boundaries: a measured boundary is kept unless the lane it makes with its inner
  // measured neighbour is narrower than min_lane_width or wider than max_lane_width at z = 0 (then
  // it is dropped; of the ego lane's pair the less confident one). A missing boundary between two
  // measured ones interpolates their coefficients; one outside them copies the nearest measured
  // boundary shifted by the lane width (the ego lane's measured width if plausible, else that of
  // another measured lane, else default_lane_width). With none measured, the ego lane is centred on
  // the ego and the lanes follow its path curvature -yaw_rate / speed. Completed boundaries have
  // marking kNotDetected. `measured` must hold at most one boundary per position.
  static LaneGeometry build(const std::vector<LaneBoundary>& measured, const DpdmParams& params, double ego_speed,
                            double ego_yaw_rate);

  int lanes_per_side() const { return lanes_per_side_; }
  int first_boundary() const { return -lanes_per_side_; }
  int last_boundary() const { return lanes_per_side_ + 1; }
  int boundary_count() const { return 2 * lanes_per_side_ + 2; }
  const LaneBoundary& boundary(int k) const { return boundaries_[k + lanes_per_side_]; }
  bool measured(int k) const { return measured_[k + lanes_per_side_]; }
  double lane_width() const { return lane_width_; }  // [m] used for the completion

  // Eq. 7.6: whether boundary k may be crossed (dashed, Botts' dots; not detected only when
  // undetected_marking_blocks is false).
  bool passable(int k) const;

  // x [m] of every boundary at z [m] (Eq. 7.1 within 25 m, Eq. 7.2 beyond), left to right, into
  // xs[0 .. boundary_count()). Each boundary is kept at least min_lane_width outside its inner
  // neighbour, so that far-away crossings of badly fitted curves still leave convex cells.
  void boundaries_x(double z, double* xs) const;

 private:
  int lanes_per_side_ = 0;
  double lane_width_ = 3.7;     // [m]
  double min_lane_width_ = 2.5; // [m]
  bool undetected_blocks_ = true;
  std::array<LaneBoundary, kMaxBoundaries> boundaries_{};  // index k + lanes_per_side_
  std::array<double, kMaxBoundaries> tan_heading_{};       // tan(psi) of each, cached for Eq. 7.1
  // Eq. 7.2 of each, cached: x [m] and slope dx/dz [m/m] at z0 = +25 m and at z0 = -25 m.
  struct Extension {
    double x_ahead = 0.0;       // [m]
    double slope_ahead = 0.0;   // [m/m]
    double x_behind = 0.0;      // [m]
    double slope_behind = 0.0;  // [m/m]
  };
  std::array<Extension, kMaxBoundaries> extension_{};
  std::array<bool, kMaxBoundaries> measured_{};
};

}  // namespace surround::dpdm
