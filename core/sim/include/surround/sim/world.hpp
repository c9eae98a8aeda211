// The simulated world at one instant: the road, every vehicle in road coordinates, and the ego
// vehicle's motion. A World is plain data (copyable); the road is shared read-only between copies.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "surround/common/types.hpp"
#include "surround/sim/road.hpp"
#include "surround/sim/traffic.hpp"

namespace surround::sim {

struct LaneChange {
  int from_lane = 0;
  int to_lane = 0;
  double start_lateral = 0.0;  // [m] lateral offset when the change began
  double elapsed = 0.0;        // [s]
  double duration = 5.0;       // [s]
};

// One vehicle (the ego vehicle included) in road coordinates.
struct Vehicle {
  std::int32_t id = 0;          // stable while the vehicle exists; the ego vehicle is 0
  bool is_ego = false;
  ObjectClass object_class = ObjectClass::kCar;
  double length = 4.5;          // [m]
  double width = 1.8;           // [m]
  double height = 1.5;          // [m]
  IdmParams idm;
  MobilParams mobil;
  double station = 0.0;         // [m] of the vehicle's centre along the road
  double lateral = 0.0;         // [m] of the centre from the road's left edge, right positive
  double speed = 0.0;           // [m/s] station rate
  double acceleration = 0.0;    // [m/s^2] of the last step
  double lateral_speed = 0.0;   // [m/s] d lateral / dt
  int lane = 0;                 // the lane it keeps, the target lane during a lane change
  std::optional<LaneChange> lane_change;
  double time_since_lane_change = 1e9;  // [s]
  double slowdown_remaining = 0.0;      // [s] of a stop-and-go perturbation still to run
  double slowdown_speed = 0.0;          // [m/s] desired speed during the perturbation

  // The lanes whose followers must see this vehicle: its lane, and the origin lane mid-change.
  bool occupies(int lane_index) const {
    return lane_index == lane || (lane_change && lane_change->from_lane == lane_index);
  }
};

// Where a vehicle is in the world frame.
struct VehiclePose {
  Eigen::Vector2d position{0, 0};  // [m] of the centre (east, north)
  double heading = 0.0;            // [rad] CCW from the world x axis
  Eigen::Vector2d velocity{0, 0};  // [m/s] over ground, world frame
};

// The ego vehicle's motion as its inertial sensors see it.
struct EgoMotion {
  Eigen::Vector2d origin{0, 0};  // [m] world position of the ego frame's origin (rear axle centre)
  double heading = 0.0;          // [rad] CCW from the world x axis
  double speed = 0.0;            // [m/s] over ground
  double yaw_rate = 0.0;         // [rad/s] positive = turning left
  double acceleration = 0.0;     // [m/s^2] longitudinal
  double steering_angle = 0.0;   // [rad] road-wheel angle (bicycle model), positive = left
  TurnSignal turn_signal = TurnSignal::kOff;
};

// A vehicle seen from the ego frame (x right, z forward; see types.hpp).
struct EgoFrameVehicle {
  std::int32_t id = 0;
  ObjectClass object_class = ObjectClass::kCar;
  Eigen::Vector2d position{0, 0};  // [m] centre (x, z)
  Eigen::Vector2d velocity{0, 0};  // [m/s] over ground, in ego axes
  double heading = 0.0;            // [rad] relative to ego forward, CCW positive
  double length = 4.5;             // [m]
  double width = 1.8;              // [m]
  double height = 1.5;             // [m]
  double acceleration = 0.0;       // [m/s^2]
  int lane_index = 0;              // relative to the ego lane: 0 same, -1 left, +1 right
};

struct World {
  std::shared_ptr<const Road> road;
  std::vector<Vehicle> vehicles;  // vehicles[0] is the ego vehicle
  TimestampNs time_ns = 0;        // [ns]
  EgoMotion ego_motion;
  double ego_rear_axle_to_center = 1.35;  // [m] from the ego frame origin to the ego vehicle's centre

  const Vehicle& ego() const { return vehicles.front(); }
  // The lane containing the ego vehicle's centre (absolute, 0 = leftmost).
  int ego_lane() const;

  VehiclePose pose_of(const Vehicle& v) const;
  // World point / direction -> ego frame (x right, z forward).
  Eigen::Vector2d to_ego_frame(const Eigen::Vector2d& world_point) const;
  Eigen::Vector2d direction_to_ego_frame(const Eigen::Vector2d& world_vector) const;
  // Every vehicle but the ego one whose centre is within max_distance [m] of the ego origin.
  std::vector<EgoFrameVehicle> vehicles_in_ego_frame(double max_distance) const;
};

}  // namespace surround::sim
