// Small builders of synthetic map inputs (boundaries, objects) and their mirror images, shared by
// the dpdm and lcm tests.
#pragma once

#include <cstdint>
#include <vector>

#include "surround/common/types.hpp"

namespace surround::dpdm::testing {

inline LaneBoundary make_boundary(BoundaryPosition position, double lateral_offset, MarkingType marking,
                                  double heading = 0.0, double curvature = 0.0, double curvature_rate = 0.0) {
  LaneBoundary b;
  b.position = position;
  b.lateral_offset = lateral_offset;
  b.heading = heading;
  b.curvature = curvature;
  b.curvature_rate = curvature_rate;
  b.marking = marking;
  b.confidence = 0.9;
  return b;
}

// Four boundaries of three lanes `width` wide centred on the ego lane; the ego lane's markings as
// given, the outer ones solid (road edges).
inline std::vector<LaneBoundary> three_lanes(MarkingType ego_left, MarkingType ego_right, double width = 3.7,
                                             double heading = 0.0, double curvature = 0.0,
                                             double curvature_rate = 0.0) {
  return {make_boundary(BoundaryPosition::kLeftOfLeftLane, -1.5 * width, MarkingType::kSolid, heading, curvature,
                        curvature_rate),
          make_boundary(BoundaryPosition::kEgoLeft, -0.5 * width, ego_left, heading, curvature, curvature_rate),
          make_boundary(BoundaryPosition::kEgoRight, 0.5 * width, ego_right, heading, curvature, curvature_rate),
          make_boundary(BoundaryPosition::kRightOfRightLane, 1.5 * width, MarkingType::kSolid, heading, curvature,
                        curvature_rate)};
}

// A car centred at (x, z) [m] driving straight ahead at speed vz [m/s] over ground.
inline TrackedObject make_car(std::uint32_t id, double x, double z, double vz, double length = 4.5,
                              double width = 1.8) {
  TrackedObject o;
  o.track_id = id;
  o.position = {x, z};
  o.velocity = {0.0, vz};
  o.length = length;
  o.width = width;
  o.confirmed = true;
  return o;
}

// x -> -x: left and right swap, headings and yaw rates change sign.
inline LaneBoundary mirrored(const LaneBoundary& b) {
  LaneBoundary m = b;
  m.position = static_cast<BoundaryPosition>(-static_cast<int>(b.position));
  m.lateral_offset = -b.lateral_offset;
  m.heading = -b.heading;
  m.curvature = -b.curvature;
  m.curvature_rate = -b.curvature_rate;
  return m;
}
inline TrackedObject mirrored(const TrackedObject& o) {
  TrackedObject m = o;
  m.position.x() = -o.position.x();
  m.velocity.x() = -o.velocity.x();
  m.heading = -o.heading;
  m.yaw_rate = -o.yaw_rate;
  return m;
}
template <typename T>
std::vector<T> mirrored(const std::vector<T>& v) {
  std::vector<T> out;
  for (const T& e : v) out.push_back(mirrored(e));
  return out;
}

}  // namespace surround::dpdm::testing
