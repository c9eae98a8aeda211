// A small seeded scenario bench for the tracker tests: an ego vehicle driving at constant speed and
// yaw rate through a world of constant-velocity objects, observed by a lidar or radar with Gaussian
// noise. The world frame is the ego frame at t = 0.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "surround/common/types.hpp"
#include "surround/ego/ego_motion.hpp"
#include "surround/ego/ego_motion_estimator.hpp"

namespace surround::tracking::testing {

struct WorldObject {
  int truth_id = 0;
  Eigen::Vector2d position{0, 0};  // [m] in the world frame at t = 0
  Eigen::Vector2d velocity{0, 0};  // [m/s] over ground, world frame
  double first_seen = 0.0;         // [s]
  double last_seen = 1e9;          // [s]
};

struct SeenObject {
  int truth_id = 0;
  Eigen::Vector2d position;  // [m] ego frame, noise free
  Eigen::Vector2d velocity;  // [m/s] over ground, ego frame, noise free
};

class SyntheticScenario {
 public:
  SyntheticScenario(double ego_speed, double ego_yaw_rate, unsigned seed)
      : ego_speed_(ego_speed), ego_yaw_rate_(ego_yaw_rate), rng_(seed) {}

  void add(const WorldObject& o) { objects_.push_back(o); }

  // The ego pose at time t: the motion from the world frame (ego at 0) to the ego frame at t.
  ego::EgoDelta ego_pose(double t) const { return ego::ego_motion_arc(ego_speed_, ego_yaw_rate_, t); }

  CanSample can_at(double t) const {
    CanSample c;
    c.timestamp_ns = seconds_to_ns(t);
    c.speed = ego_speed_;
    c.yaw_rate = ego_yaw_rate_;
    return c;
  }

  // The objects visible at t in the ego frame at t.
  std::vector<SeenObject> truth_at(double t) const {
    std::vector<SeenObject> out;
    const ego::EgoDelta pose = ego_pose(t);
    for (const WorldObject& o : objects_) {
      if (t < o.first_seen - 1e-9 || t > o.last_seen + 1e-9) continue;
      out.push_back({o.truth_id, ego::transform_point(pose, o.position + o.velocity * t),
                     ego::transform_vector(pose, o.velocity)});
    }
    return out;
  }

  // A scan of the visible objects with position noise sigma [m]; radar scans also report the
  // velocity relative to the ego with noise velocity_sigma [m/s].
  ObjectScan scan_at(double t, SensorKind kind, const std::string& sensor_id, double sigma,
                     double velocity_sigma = 0.0) {
    ObjectScan scan;
    scan.timestamp_ns = seconds_to_ns(t);
    scan.kind = kind;
    scan.sensor_id = sensor_id;
    std::normal_distribution<double> noise(0.0, 1.0);
    for (const SeenObject& s : truth_at(t)) {
      ObjectMeasurement m;
      m.position = s.position + sigma * Eigen::Vector2d(noise(rng_), noise(rng_));
      if (kind == SensorKind::kRadar) {
        m.relative_velocity = ego::relative_velocity(s.velocity, s.position, ego_speed_, ego_yaw_rate_) +
                              velocity_sigma * Eigen::Vector2d(noise(rng_), noise(rng_));
      }
      m.object_class = ObjectClass::kCar;
      scan.objects.push_back(m);
    }
    return scan;
  }

 private:
  double ego_speed_;     // [m/s]
  double ego_yaw_rate_;  // [rad/s]
  std::mt19937 rng_;
  std::vector<WorldObject> objects_;
};

}  // namespace surround::tracking::testing
