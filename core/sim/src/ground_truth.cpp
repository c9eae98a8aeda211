#include "surround/sim/ground_truth.hpp"

#include <cmath>
#include <unordered_map>

#include <Eigen/QR>

namespace surround::sim {

std::vector<Eigen::Vector2d> boundary_points(const World& world, int boundary, double z_min, double z_max, double spacing) {
  const Road& road = *world.road;
  std::vector<Eigen::Vector2d> points;
  const double s0 = world.ego().station - world.ego_rear_axle_to_center;
  // Stations a little wider than the z range: the road may be curved or the ego vehicle turned.
  for (double s = s0 + z_min - 10.0; s <= s0 + z_max + 20.0; s += spacing) {
    if (boundary < 0 || boundary > road.lane_count_at(s)) continue;
    const Eigen::Vector2d p = world.to_ego_frame(road.point(s, road.boundary_offset(boundary, s)));
    if (p.y() >= z_min && p.y() <= z_max) points.push_back(p);
  }
  return points;
}

std::optional<LaneBoundary> fit_clothoid(const std::vector<Eigen::Vector2d>& points) {
  if (points.size() < 6) return std::nullopt;
  Eigen::MatrixXd A(points.size(), 4);
  Eigen::VectorXd x(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double z = points[i].y();
    A.row(static_cast<Eigen::Index>(i)) << 1.0, z, z * z, z * z * z;
    x(static_cast<Eigen::Index>(i)) = points[i].x();
  }
  const Eigen::Vector4d c = A.colPivHouseholderQr().solve(x);
  LaneBoundary b;
  b.lateral_offset = c(0);
  b.heading = std::atan(c(1));
  b.curvature = 2.0 * c(2);
  b.curvature_rate = 6.0 * c(3);
  return b;
}

double clothoid_x(const LaneBoundary& b, double z) {
  return b.curvature_rate * z * z * z / 6.0 + b.curvature * z * z / 2.0 + std::tan(b.heading) * z + b.lateral_offset;
}

drive::EgoTruth ego_truth(const World& world) {
  const Vehicle& ego = world.ego();
  drive::EgoTruth t;
  t.world_position = world.ego_motion.origin;
  t.world_heading = world.ego_motion.heading;
  t.speed = world.ego_motion.speed;
  t.acceleration = world.ego_motion.acceleration;
  t.yaw_rate = world.ego_motion.yaw_rate;
  t.station = ego.station;
  t.lane = world.ego_lane();
  t.lateral_in_lane = ego.lateral - world.road->lane_center(t.lane, ego.station);
  return t;
}

std::vector<LaneBoundary> lane_boundaries(const World& world, const GroundTruthParams& params) {
  const Road& road = *world.road;
  const int lane = world.ego_lane();
  const double marking_station = world.ego().station + params.marking_lookahead;
  std::vector<LaneBoundary> out;
  const std::pair<BoundaryPosition, int> wanted[] = {{BoundaryPosition::kLeftOfLeftLane, lane - 1},
                                                     {BoundaryPosition::kEgoLeft, lane},
                                                     {BoundaryPosition::kEgoRight, lane + 1},
                                                     {BoundaryPosition::kRightOfRightLane, lane + 2}};
  for (const auto& [position, boundary] : wanted) {
    if (boundary < 0 || boundary > road.lane_count_at(world.ego().station)) continue;
    auto fitted = fit_clothoid(boundary_points(world, boundary, params.fit_min_z, params.fit_max_z, params.fit_sample_spacing));
    if (!fitted) continue;
    fitted->position = position;
    fitted->marking = road.marking(boundary, marking_station);
    if (fitted->marking == MarkingType::kNotDetected) fitted->marking = road.marking(boundary, world.ego().station);
    fitted->confidence = 1.0;
    out.push_back(*fitted);
  }
  return out;
}

drive::GroundTruthFrame ground_truth(const World& world, const GroundTruthParams& params) {
  drive::GroundTruthFrame frame;
  frame.timestamp_ns = world.time_ns;
  frame.ego = ego_truth(world);
  for (const EgoFrameVehicle& v : world.vehicles_in_ego_frame(params.max_vehicle_distance)) {
    drive::VehicleTruth t;
    t.id = v.id;
    t.position = v.position;
    t.velocity = v.velocity;
    t.width = v.width;
    t.length = v.length;
    t.heading = v.heading;
    t.acceleration = v.acceleration;
    t.lane_index = v.lane_index;
    t.object_class = v.object_class;
    frame.vehicles.push_back(t);
  }
  frame.boundaries = lane_boundaries(world, params);
  return frame;
}

void attach_image_boxes(const std::vector<RenderedVehicle>& rendered, drive::GroundTruthFrame& frame) {
  std::unordered_map<std::int32_t, const drive::ImageBoxTruth*> by_id;
  for (const RenderedVehicle& r : rendered) by_id.emplace(r.id, &r.box);
  for (drive::VehicleTruth& v : frame.vehicles) {
    const auto it = by_id.find(v.id);
    v.image_box = it == by_id.end() ? std::nullopt : std::optional<drive::ImageBoxTruth>(*it->second);
  }
}

}  // namespace surround::sim
