// Pure geometry of the lane/vehicle integration (seed 5.4.2-5.4.3): where an image box stands on
// the road, whether it is below the horizon, how wide it is there, and which lane it is in.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "surround/camera/pinhole_camera.hpp"
#include "surround/common/perception_result.hpp"
#include "surround/common/types.hpp"
#include "surround/fusion/fusion_params.hpp"

namespace surround::fusion {

// An image box (i, j, w, h of Eq. 5.9).
struct BoxPx {
  double left_px = 0, top_px = 0, width_px = 0, height_px = 0;  // [px]
};

// Eq. 5.10: p_bottom = (i + w/2, j + h) [px], the centre of the bottom edge.
Eigen::Vector2d bottom_centre_px(const BoxPx& box);

// The ground point (x, z) [m] in the ego frame under the bottom-edge centre; nullopt when that
// pixel is at or above the camera's horizon (its ray does not hit the ground ahead).
std::optional<Eigen::Vector2d> place_on_ground(const camera::PinholeCamera& camera, const BoxPx& box);

// Seed 5.4.2: the bottom edge sits at least margin_px below the horizon row (image rows grow down).
bool below_horizon(const BoxPx& box, double horizon_row_px, double margin_px);

// Width [m] of the box's bottom edge on the ground (distance between the ground points under its
// two bottom corners); nullopt when either corner is above the horizon.
std::optional<double> ground_width(const camera::PinholeCamera& camera, const BoxPx& box);

// Where a ground point lies relative to the tracked lanes.
struct LanePosition {
  int lane = kLaneUnknown;  // 0 ego lane, -1 left, +1 right, -2 / +2 beyond; kLaneUnknown
  double depth = 0;         // [m] lateral distance from the point to the nearer boundary of that lane
};

// Seed 5.4.3: the lane of ground point (x, z) from the tracked boundaries (marking detected) at z
// (lane_boundary_x, Eq. 7.1/7.2). Lanes between two tracked boundaries are exact; beyond the
// outermost tracked boundary on a side, up to params.max_extrapolated_lanes lanes of the width of
// the nearest tracked lane (never past -2 / +2). With a single tracked boundary the lane width is
// params.nominal_lane_width. kLaneUnknown: no boundary, z beyond params.max_lane_range (or behind
// the ego origin), a tracked lane width outside [min_lane_width, max_lane_width], or x beyond the
// extrapolated lanes.
LanePosition lane_position(const Eigen::Vector2d& point, const std::vector<LaneEstimate>& lanes,
                           const FusionParams& params);

// Per-vehicle lane hysteresis: the held lane changes only when a new lane is observed in
// hold_frames consecutive frames, or at once when the point is at least switch_margin [m] inside
// the new lane. The first known observation is taken at once. An unknown observation keeps the
// held lane but resets a pending change.
class LaneHysteresis {
 public:
  LaneHysteresis(int hold_frames, double switch_margin) : hold_frames_(hold_frames), switch_margin_(switch_margin) {}

  // Returns the held lane after this observation.
  int update(const LanePosition& observed);
  // The ego vehicle changed lane: lane_change = -1 (it entered its left lane) renumbers every lane
  // +1 (a vehicle that was in the left lane is now in the ego lane), +1 renumbers -1.
  void on_ego_lane_change(int lane_change);
  int lane() const { return held_; }

 private:
  int hold_frames_;
  double switch_margin_;
  int held_ = kLaneUnknown;
  int pending_ = kLaneUnknown;
  int pending_frames_ = 0;
};

}  // namespace surround::fusion
