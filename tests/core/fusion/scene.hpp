// Test doubles for core/fusion: boxes made by projecting known ego-frame points with a camera,
// straight lanes, image tracks and radar tracks.
#pragma once

#include <cassert>
#include <vector>

#include "surround/camera/pinhole_camera.hpp"
#include "surround/common/perception_result.hpp"
#include "surround/fusion/geometry.hpp"
#include "surround/track/image_tracker.hpp"

namespace surround::fusion::testing {

constexpr double kLaneWidth = 3.7;  // [m]

// The image box of a vehicle whose rear face (width w, height h [m]) stands at ego-frame (x, z).
inline BoxPx box_of_vehicle(const camera::PinholeCamera& cam, double x, double z, double w = 1.8, double h = 1.5) {
  const auto left = cam.project(x - w / 2, z, 0.0);
  const auto right = cam.project(x + w / 2, z, 0.0);
  const auto top = cam.project(x, z, h);
  assert(left && right && top);
  return {left->x(), top->y(), right->x() - left->x(), left->y() - top->y()};
}

// Straight boundaries x = offset (right positive), ordered left to right.
inline LaneEstimate boundary(BoundaryPosition p, double offset) {
  LaneEstimate l;
  l.boundary.position = p;
  l.boundary.lateral_offset = offset;
  l.boundary.marking = MarkingType::kDashed;
  l.boundary.confidence = 1.0;
  return l;
}

// The ego lane centred at ego_x (the ego vehicle's lateral position in it, 0 = centred) with
// both ego boundaries, and the outer two when `outer`.
inline std::vector<LaneEstimate> straight_lanes(bool outer = true, double shift = 0.0) {
  std::vector<LaneEstimate> lanes;
  if (outer) lanes.push_back(boundary(BoundaryPosition::kLeftOfLeftLane, -1.5 * kLaneWidth + shift));
  lanes.push_back(boundary(BoundaryPosition::kEgoLeft, -0.5 * kLaneWidth + shift));
  lanes.push_back(boundary(BoundaryPosition::kEgoRight, 0.5 * kLaneWidth + shift));
  if (outer) lanes.push_back(boundary(BoundaryPosition::kRightOfRightLane, 1.5 * kLaneWidth + shift));
  return lanes;
}

inline track::ImageTrack image_track(std::int32_t id, const BoxPx& b, bool confirmed = true) {
  track::ImageTrack t;
  t.id = id;
  t.left_px = b.left_px;
  t.top_px = b.top_px;
  t.width_px = b.width_px;
  t.height_px = b.height_px;
  t.confirmed = confirmed;
  t.age_frames = 5;
  t.score = 0.9;
  return t;
}

// A radar track whose rear face is at (x, z_rear): its centre is half a length farther.
inline TrackedObject radar_track(std::uint32_t id, double x, double z_rear) {
  TrackedObject t;
  t.track_id = id;
  t.position = {x, z_rear + t.length / 2};
  t.confirmed = true;
  t.lane_index = kLaneUnknown;
  return t;
}

}  // namespace surround::fusion::testing
