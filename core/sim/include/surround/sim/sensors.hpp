// Sensor models of the testbed (seed, Sec. 7.3: a forward camera, two rear-side radars, a front
// and a rear lidar, the CAN bus). Every output is in the ego frame (types.hpp).
//
// Object sensors see the centre of each vehicle inside their field of view and range, with
// Gaussian position noise (std per ego axis), detection probability < 1, radar clutter, lidar
// shadowing by nearer vehicles, and their own object ids. Relative velocity follows types.hpp:
// for a point at p with over-ground velocity u (ego axes), ego speed v and yaw rate w,
//   relative velocity = u + (w p_z, -v - w p_x).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "surround/common/status.hpp"
#include "surround/common/types.hpp"
#include "surround/sim/random.hpp"
#include "surround/sim/world.hpp"

namespace surround::sim {

struct CanParams {
  double rate_hz = 50.0;             // [Hz] allowed [1, 1000]; samples fall on simulator steps
  double speed_noise = 0.05;         // [m/s] std
  double yaw_rate_noise = 0.002;     // [rad/s] std
  double acceleration_noise = 0.05;  // [m/s^2] std
  double steering_noise = 0.001;     // [rad] std
};

struct ObjectSensorParams {
  std::string sensor_id = "lidar_front";
  SensorKind kind = SensorKind::kLidar;
  Eigen::Vector2d mount_position{0.0, 3.7};  // [m] ego frame (x, z)
  double boresight = 0.0;                    // [rad] CCW from ego forward
  double field_of_view = 145.0 * M_PI / 180; // [rad] full opening angle
  double max_range = 100.0;                  // [m]
  double rate_hz = 10.0;                     // [Hz]
  double lateral_noise = 0.1;                // [m] std of x
  double longitudinal_noise = 0.1;           // [m] std of z
  double velocity_noise = 0.3;               // [m/s] std per axis of the relative velocity
  double size_noise = 0.1;                   // [m] std of width and length (when reported)
  double heading_noise = 0.02;               // [rad] std (when reported)
  double detection_probability = 0.95;       // [-] per object and scan
  double clutter_rate = 0.0;                 // [-] mean false alarms per scan (Poisson)
  bool reports_velocity = false;
  bool reports_shape = false;                // width, length, heading and class
  bool models_occlusion = true;              // angular shadowing by nearer vehicles
  double min_visible_fraction = 0.3;         // [-] of the object's angular extent
  double id_timeout = 1.0;                   // [s] unseen this long -> the object gets a new id
};

ObjectSensorParams default_radar_rear_left();
ObjectSensorParams default_radar_rear_right();
ObjectSensorParams default_lidar_front();
ObjectSensorParams default_lidar_rear();

struct SensorSuiteParams {
  CanParams can;
  std::vector<ObjectSensorParams> object_sensors{default_radar_rear_left(), default_radar_rear_right(),
                                                 default_lidar_front(), default_lidar_rear()};
};

Status validate(const CanParams& params);
Status validate(const ObjectSensorParams& params);

class CanSensor {
 public:
  static Result<CanSensor> create(const CanParams& params, std::uint64_t seed);
  CanSample sample(const World& world);
  const CanParams& params() const { return params_; }

 private:
  friend class SensorSuite;
  CanSensor(const CanParams& params, std::uint64_t seed) : params_(params), rng_(seed) {}
  CanParams params_;
  Rng rng_;
};

class ObjectSensor {
 public:
  static Result<ObjectSensor> create(const ObjectSensorParams& params, std::uint64_t seed);
  // One scan at world.time_ns.
  ObjectScan scan(const World& world);
  // Whether an ego-frame point lies inside the field of view and range.
  bool covers(const Eigen::Vector2d& ego_point) const;
  const ObjectSensorParams& params() const { return params_; }

 private:
  friend class SensorSuite;
  ObjectSensor(const ObjectSensorParams& params, std::uint64_t seed) : params_(params), rng_(seed) {}
  std::int32_t object_id_for(std::int32_t vehicle_id, TimestampNs now);

  struct IdEntry {
    std::int32_t object_id = 0;
    TimestampNs last_seen_ns = 0;  // [ns]
  };
  ObjectSensorParams params_;
  Rng rng_;
  std::map<std::int32_t, IdEntry> ids_;  // vehicle id -> this sensor's object id
  std::int32_t next_object_id_ = 1;
};

// All sensors with their schedules: call sample() after every simulator step.
class SensorSuite {
 public:
  static Result<SensorSuite> create(const SensorSuiteParams& params, std::uint64_t seed, TimestampNs start_ns);
  // Appends the samples and scans that are due at world.time_ns.
  void sample(const World& world, std::vector<CanSample>& can, std::vector<ObjectScan>& scans);

 private:
  SensorSuite() = default;
  CanSensor can_{CanParams{}, 0};
  TimestampNs can_period_ns_ = 0, can_next_ns_ = 0;
  std::vector<ObjectSensor> sensors_;
  std::vector<TimestampNs> periods_ns_, next_ns_;
};

}  // namespace surround::sim
