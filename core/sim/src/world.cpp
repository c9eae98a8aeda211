#include "surround/sim/world.hpp"

#include <cmath>

namespace surround::sim {

int World::ego_lane() const { return road->lane_at(ego().station, ego().lateral); }

VehiclePose World::pose_of(const Vehicle& v) const {
  const RoadPose ref = road->pose(v.station);
  const Eigen::Vector2d forward(std::cos(ref.heading), std::sin(ref.heading));
  const Eigen::Vector2d right(std::sin(ref.heading), -std::cos(ref.heading));
  VehiclePose pose;
  pose.position = ref.position + v.lateral * right;
  // d/ds of the offset point is (1 + kappa d) forward (kappa left-positive, d right-positive).
  const double along = v.speed * (1.0 + ref.curvature * v.lateral);
  pose.velocity = along * forward + v.lateral_speed * right;
  // Moving right (positive lateral speed) turns the heading clockwise, i.e. negative.
  pose.heading = ref.heading - std::atan2(v.lateral_speed, std::max(along, 0.1));
  return pose;
}

Eigen::Vector2d World::to_ego_frame(const Eigen::Vector2d& world_point) const {
  return direction_to_ego_frame(world_point - ego_motion.origin);
}

Eigen::Vector2d World::direction_to_ego_frame(const Eigen::Vector2d& w) const {
  const double c = std::cos(ego_motion.heading), s = std::sin(ego_motion.heading);
  // x = w . right, z = w . forward with forward = (c, s), right = (s, -c).
  return {w.x() * s - w.y() * c, w.x() * c + w.y() * s};
}

std::vector<EgoFrameVehicle> World::vehicles_in_ego_frame(double max_distance) const {
  std::vector<EgoFrameVehicle> out;
  const int ego_lane_index = ego_lane();
  for (const Vehicle& v : vehicles) {
    if (v.is_ego) continue;
    if (std::abs(v.station - ego().station) > max_distance + 50.0) continue;
    const VehiclePose pose = pose_of(v);
    const Eigen::Vector2d p = to_ego_frame(pose.position);
    if (p.norm() > max_distance) continue;
    EgoFrameVehicle e;
    e.id = v.id;
    e.object_class = v.object_class;
    e.position = p;
    e.velocity = direction_to_ego_frame(pose.velocity);
    e.heading = std::remainder(pose.heading - ego_motion.heading, 2.0 * M_PI);
    e.length = v.length;
    e.width = v.width;
    e.height = v.height;
    e.acceleration = v.acceleration;
    e.lane_index = road->lane_at(v.station, v.lateral) - ego_lane_index;
    out.push_back(e);
  }
  return out;
}

}  // namespace surround::sim
