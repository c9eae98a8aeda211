// Plain data types shared by every core module: sensor inputs and object-level outputs.
//
// Frames and conventions (the seed's Fig. 7.4(b)), used everywhere in Surround:
//   ego frame: origin at the ego vehicle's rear-axle centre on the ground,
//   x lateral, positive to the right [m]; z longitudinal, positive forward [m].
//   Headings and yaw rates are positive counter-clockwise seen from above, i.e. a
//   positive yaw rate turns the ego vehicle LEFT (ISO 8855 and CAN convention). A
//   rotation by +theta maps the forward axis (0, 1) onto (-sin theta, cos theta).
//   Timestamps are integer nanoseconds on one monotonic clock per drive.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace surround {

using TimestampNs = std::int64_t;  // [ns]

inline double ns_to_seconds(TimestampNs ns) { return static_cast<double>(ns) * 1e-9; }
inline TimestampNs seconds_to_ns(double s) { return static_cast<TimestampNs>(s * 1e9 + (s >= 0 ? 0.5 : -0.5)); }

enum class TurnSignal { kOff = 0, kLeft = 1, kRight = 2, kHazard = 3 };

// One sample of the vehicle bus.
struct CanSample {
  TimestampNs timestamp_ns = 0;          // [ns]
  double speed = 0.0;                    // [m/s] over ground, forward positive
  double yaw_rate = 0.0;                 // [rad/s] positive = turning left
  double steering_angle = 0.0;           // [rad] road-wheel angle, positive = left
  double longitudinal_acceleration = 0;  // [m/s^2]
  TurnSignal turn_signal = TurnSignal::kOff;
};

enum class SensorKind { kRadar = 0, kLidar = 1 };

enum class ObjectClass { kUnknown = 0, kCar = 1, kTruck = 2, kMotorcycle = 3, kPedestrian = 4, kBicycle = 5 };

const char* object_class_name(ObjectClass c);

// One object as a radar or lidar reports it, in the ego frame.
struct ObjectMeasurement {
  std::int32_t object_id = -1;         // the sensor's own id, -1 when it has none
  Eigen::Vector2d position{0, 0};      // [m] (x, z) of the object's centre
  std::optional<Eigen::Vector2d> relative_velocity;  // [m/s] (vx, vz) relative to the ego vehicle
  std::optional<double> width;         // [m] extent along the object's lateral axis
  std::optional<double> length;        // [m] extent along the object's heading
  std::optional<double> heading;       // [rad] relative to the ego forward axis, CCW positive
  std::optional<Eigen::Matrix2d> position_covariance;  // [m^2] of (x, z)
  ObjectClass object_class = ObjectClass::kUnknown;
};

// Everything one sensor reported at one instant.
struct ObjectScan {
  TimestampNs timestamp_ns = 0;  // [ns]
  SensorKind kind = SensorKind::kLidar;
  std::string sensor_id;         // e.g. "radar_rear_left", "lidar_front"
  std::vector<ObjectMeasurement> objects;
};

// A tracked object, the tracker's output, in the ego frame at the result's timestamp.
struct TrackedObject {
  std::uint32_t track_id = 0;
  Eigen::Vector2d position{0, 0};  // [m] (x, z)
  Eigen::Vector2d velocity{0, 0};  // [m/s] (vx, vz) over ground, expressed in the ego frame
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Identity();  // of (x, vx, z, vz) [m, m/s]
  double width = 1.8;              // [m]
  double length = 4.5;             // [m]
  double heading = 0.0;            // [rad] relative to the ego forward axis, CCW positive
  double yaw_rate = 0.0;           // [rad/s]
  ObjectClass object_class = ObjectClass::kUnknown;
  int lane_index = 0;              // 0 ego lane, -1 left adjacent, +1 right adjacent, ...; kLaneUnknown
  bool confirmed = false;
  int age_frames = 0;              // updates since the track was born
  double time_since_update = 0.0;  // [s]
};

constexpr int kLaneUnknown = -99;

// The type of a lane marking (Eq. 7.6 decides which may be crossed).
enum class MarkingType { kNotDetected = 0, kSolid = 1, kDashed = 2, kBottsDots = 3 };
const char* marking_type_name(MarkingType m);

// Which boundary of the up-to-four the lane tracker reports (ego lane and both adjacent lanes).
enum class BoundaryPosition { kLeftOfLeftLane = -2, kEgoLeft = -1, kEgoRight = 1, kRightOfRightLane = 2 };

// One lane boundary in the ego frame as the clothoid of Eq. 7.1:
//   x(z) = curvature_rate z^3 / 6 + curvature z^2 / 2 + tan(heading) z + lateral_offset
// valid to |z| <= 25 m; beyond that, Eq. 7.2's linear extension (see lane_boundary_x()).
struct LaneBoundary {
  BoundaryPosition position = BoundaryPosition::kEgoLeft;
  double lateral_offset = 0.0;   // L0 [m], x of the boundary at z = 0 (right positive)
  double heading = 0.0;          // psi [rad], boundary direction relative to ego forward (dx/dz = tan psi)
  double curvature = 0.0;        // C0 [1/m], positive bends toward +x (right)
  double curvature_rate = 0.0;   // C1 [1/m^2]
  MarkingType marking = MarkingType::kNotDetected;
  double confidence = 0.0;       // [0, 1]
};

// x of the boundary at longitudinal distance z [m]: Eq. 7.1 for |z| <= 25 m, Eq. 7.2 beyond.
double lane_boundary_x(const LaneBoundary& b, double z);

}  // namespace surround
