#include "surround/sim/sensors.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace surround::sim {
namespace {

constexpr double kDegree = M_PI / 180.0;  // [rad]

Status check(const std::string& prefix, const char* name, double value, double lo, double hi) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    return invalid_argument(prefix + "." + name + " = " + std::to_string(value) + " is out of range: allowed [" +
                            std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return Status::ok_status();
}

double wrap_angle(double a) { return std::remainder(a, 2.0 * M_PI); }

// Bearing of an ego-frame direction, CCW from ego forward: rotation by theta maps (0, 1) to
// (-sin theta, cos theta).
double bearing_of(const Eigen::Vector2d& q) { return std::atan2(-q.x(), q.y()); }

TimestampNs period_ns(double rate_hz) { return seconds_to_ns(1.0 / rate_hz); }

}  // namespace

ObjectSensorParams default_radar_rear_left() {
  ObjectSensorParams p;
  p.sensor_id = "radar_rear_left";
  p.kind = SensorKind::kRadar;
  p.mount_position = {-0.85, -0.9};
  p.boresight = 135.0 * kDegree;  // backward-left
  p.field_of_view = 150.0 * kDegree;
  p.max_range = 80.0;
  p.rate_hz = 20.0;
  p.lateral_noise = 0.5;
  p.longitudinal_noise = 0.25;
  p.velocity_noise = 0.2;
  p.detection_probability = 0.9;
  p.clutter_rate = 0.3;
  p.reports_velocity = true;
  p.reports_shape = false;
  p.models_occlusion = false;
  return p;
}

ObjectSensorParams default_radar_rear_right() {
  ObjectSensorParams p = default_radar_rear_left();
  p.sensor_id = "radar_rear_right";
  p.mount_position = {0.85, -0.9};
  p.boresight = -135.0 * kDegree;
  return p;
}

ObjectSensorParams default_lidar_front() {
  ObjectSensorParams p;
  p.sensor_id = "lidar_front";
  p.kind = SensorKind::kLidar;
  p.mount_position = {0.0, 3.7};
  p.boresight = 0.0;
  p.field_of_view = 145.0 * kDegree;
  p.max_range = 100.0;
  p.rate_hz = 10.0;
  p.lateral_noise = 0.1;
  p.longitudinal_noise = 0.1;
  p.velocity_noise = 0.3;
  p.detection_probability = 0.95;
  p.clutter_rate = 0.0;
  p.reports_velocity = true;
  p.reports_shape = true;
  p.models_occlusion = true;
  return p;
}

ObjectSensorParams default_lidar_rear() {
  ObjectSensorParams p = default_lidar_front();
  p.sensor_id = "lidar_rear";
  p.mount_position = {0.0, -1.0};
  p.boresight = M_PI;
  p.field_of_view = 110.0 * kDegree;
  p.max_range = 60.0;
  return p;
}

Status validate(const CanParams& p) {
  const std::string k = "sensors.can";
  SURROUND_RETURN_IF_ERROR(check(k, "rate_hz", p.rate_hz, 1.0, 1000.0));
  SURROUND_RETURN_IF_ERROR(check(k, "speed_noise", p.speed_noise, 0.0, 10.0));
  SURROUND_RETURN_IF_ERROR(check(k, "yaw_rate_noise", p.yaw_rate_noise, 0.0, 1.0));
  SURROUND_RETURN_IF_ERROR(check(k, "acceleration_noise", p.acceleration_noise, 0.0, 10.0));
  SURROUND_RETURN_IF_ERROR(check(k, "steering_noise", p.steering_noise, 0.0, 1.0));
  return Status::ok_status();
}

Status validate(const ObjectSensorParams& p) {
  if (p.sensor_id.empty()) return invalid_argument("sensors: an object sensor needs a non-empty sensor_id");
  const std::string k = "sensors." + p.sensor_id;
  SURROUND_RETURN_IF_ERROR(check(k, "boresight", p.boresight, -2.0 * M_PI, 2.0 * M_PI));
  SURROUND_RETURN_IF_ERROR(check(k, "field_of_view", p.field_of_view, 1.0 * kDegree, 2.0 * M_PI));
  SURROUND_RETURN_IF_ERROR(check(k, "max_range", p.max_range, 1.0, 500.0));
  SURROUND_RETURN_IF_ERROR(check(k, "rate_hz", p.rate_hz, 0.1, 1000.0));
  SURROUND_RETURN_IF_ERROR(check(k, "lateral_noise", p.lateral_noise, 0.0, 10.0));
  SURROUND_RETURN_IF_ERROR(check(k, "longitudinal_noise", p.longitudinal_noise, 0.0, 10.0));
  SURROUND_RETURN_IF_ERROR(check(k, "velocity_noise", p.velocity_noise, 0.0, 10.0));
  SURROUND_RETURN_IF_ERROR(check(k, "size_noise", p.size_noise, 0.0, 5.0));
  SURROUND_RETURN_IF_ERROR(check(k, "heading_noise", p.heading_noise, 0.0, 1.0));
  SURROUND_RETURN_IF_ERROR(check(k, "detection_probability", p.detection_probability, 0.0, 1.0));
  SURROUND_RETURN_IF_ERROR(check(k, "clutter_rate", p.clutter_rate, 0.0, 100.0));
  SURROUND_RETURN_IF_ERROR(check(k, "min_visible_fraction", p.min_visible_fraction, 0.0, 1.0));
  SURROUND_RETURN_IF_ERROR(check(k, "id_timeout", p.id_timeout, 0.0, 60.0));
  return Status::ok_status();
}

Result<CanSensor> CanSensor::create(const CanParams& params, std::uint64_t seed) {
  SURROUND_RETURN_IF_ERROR(validate(params));
  return CanSensor(params, seed);
}

CanSample CanSensor::sample(const World& world) {
  const EgoMotion& m = world.ego_motion;
  CanSample s;
  s.timestamp_ns = world.time_ns;
  s.speed = std::max(0.0, m.speed + rng_.normal(0.0, params_.speed_noise));
  s.yaw_rate = m.yaw_rate + rng_.normal(0.0, params_.yaw_rate_noise);
  s.steering_angle = m.steering_angle + rng_.normal(0.0, params_.steering_noise);
  s.longitudinal_acceleration = m.acceleration + rng_.normal(0.0, params_.acceleration_noise);
  s.turn_signal = m.turn_signal;
  return s;
}

Result<ObjectSensor> ObjectSensor::create(const ObjectSensorParams& params, std::uint64_t seed) {
  SURROUND_RETURN_IF_ERROR(validate(params));
  return ObjectSensor(params, seed);
}

bool ObjectSensor::covers(const Eigen::Vector2d& ego_point) const {
  const Eigen::Vector2d q = ego_point - params_.mount_position;
  const double range = q.norm();
  if (range > params_.max_range || range < 1e-6) return false;
  return std::abs(wrap_angle(bearing_of(q) - params_.boresight)) <= 0.5 * params_.field_of_view;
}

std::int32_t ObjectSensor::object_id_for(std::int32_t vehicle_id, TimestampNs now) {
  auto it = ids_.find(vehicle_id);
  if (it == ids_.end()) it = ids_.emplace(vehicle_id, IdEntry{next_object_id_++, now}).first;
  it->second.last_seen_ns = now;
  return it->second.object_id;
}

ObjectScan ObjectSensor::scan(const World& world) {
  const ObjectSensorParams& p = params_;
  const TimestampNs now = world.time_ns;
  const double v = world.ego_motion.speed, w = world.ego_motion.yaw_rate;

  struct Candidate {
    EgoFrameVehicle vehicle;
    double near_range = 0;             // [m] closest corner from the sensor
    double bearing_min = 0, bearing_max = 0;  // [rad] relative to the boresight
  };
  std::vector<Candidate> candidates;
  for (const EgoFrameVehicle& e : world.vehicles_in_ego_frame(p.max_range + p.mount_position.norm() + 10.0)) {
    if (!covers(e.position)) continue;
    Candidate c{e, 1e9, 1e9, -1e9};
    const Eigen::Vector2d forward(-std::sin(e.heading), std::cos(e.heading));
    const Eigen::Vector2d right(std::cos(e.heading), std::sin(e.heading));
    for (double sl : {-0.5, 0.5}) {
      for (double sw : {-0.5, 0.5}) {
        const Eigen::Vector2d q = e.position + sl * e.length * forward + sw * e.width * right - p.mount_position;
        const double b = wrap_angle(bearing_of(q) - p.boresight);
        c.near_range = std::min(c.near_range, q.norm());
        c.bearing_min = std::min(c.bearing_min, b);
        c.bearing_max = std::max(c.bearing_max, b);
      }
    }
    candidates.push_back(c);
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return a.near_range != b.near_range ? a.near_range < b.near_range : a.vehicle.id < b.vehicle.id;
  });

  ObjectScan scan;
  scan.timestamp_ns = now;
  scan.kind = p.kind;
  scan.sensor_id = p.sensor_id;
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  covariance(0, 0) = p.lateral_noise * p.lateral_noise;
  covariance(1, 1) = p.longitudinal_noise * p.longitudinal_noise;

  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const Candidate& c = candidates[i];
    if (p.models_occlusion) {
      // Simple angular shadowing: the share of rays across the object not blocked by nearer ones.
      constexpr int kRays = 9;
      int visible = 0;
      for (int r = 0; r < kRays; ++r) {
        const double b = c.bearing_min + (c.bearing_max - c.bearing_min) * (r + 0.5) / kRays;
        bool blocked = false;
        for (std::size_t j = 0; j < i && !blocked; ++j) {
          blocked = candidates[j].bearing_min <= b && b <= candidates[j].bearing_max;
        }
        visible += blocked ? 0 : 1;
      }
      if (static_cast<double>(visible) / kRays < p.min_visible_fraction) continue;
    }
    if (!rng_.bernoulli(p.detection_probability)) continue;
    const EgoFrameVehicle& e = c.vehicle;
    ObjectMeasurement m;
    m.position = e.position + Eigen::Vector2d(rng_.normal(0.0, p.lateral_noise), rng_.normal(0.0, p.longitudinal_noise));
    if (!covers(m.position)) continue;  // the sensor cannot report what it measures outside its view
    m.object_id = object_id_for(e.id, now);
    m.position_covariance = covariance;
    if (p.reports_velocity) {
      const Eigen::Vector2d relative = e.velocity + Eigen::Vector2d(w * e.position.y(), -v - w * e.position.x());
      m.relative_velocity =
          relative + Eigen::Vector2d(rng_.normal(0.0, p.velocity_noise), rng_.normal(0.0, p.velocity_noise));
    }
    if (p.reports_shape) {
      m.width = std::max(0.3, e.width + rng_.normal(0.0, p.size_noise));
      m.length = std::max(0.3, e.length + rng_.normal(0.0, p.size_noise));
      m.heading = wrap_angle(e.heading + rng_.normal(0.0, p.heading_noise));
      m.object_class = e.object_class;
    }
    scan.objects.push_back(m);
  }

  // Clutter: stationary false alarms spread uniformly over the field of view.
  const int clutter = p.clutter_rate > 0 ? rng_.poisson(p.clutter_rate) : 0;
  for (int k = 0; k < clutter; ++k) {
    const double range = rng_.uniform(1.0, p.max_range);
    const double bearing = p.boresight + rng_.uniform(-0.5, 0.5) * p.field_of_view;
    ObjectMeasurement m;
    m.position = p.mount_position + range * Eigen::Vector2d(-std::sin(bearing), std::cos(bearing));
    if (!covers(m.position)) continue;
    m.object_id = next_object_id_++;
    m.position_covariance = covariance;
    if (p.reports_velocity) {
      m.relative_velocity = Eigen::Vector2d(w * m.position.y() + rng_.normal(0.0, p.velocity_noise),
                                            -v - w * m.position.x() + rng_.normal(0.0, p.velocity_noise));
    }
    scan.objects.push_back(m);
  }

  // Forget objects unseen for longer than the timeout; they come back with a new id.
  const TimestampNs timeout = seconds_to_ns(p.id_timeout);
  for (auto it = ids_.begin(); it != ids_.end();) {
    it = now - it->second.last_seen_ns > timeout ? ids_.erase(it) : std::next(it);
  }
  return scan;
}

Result<SensorSuite> SensorSuite::create(const SensorSuiteParams& params, std::uint64_t seed, TimestampNs start_ns) {
  SensorSuite suite;
  Result<CanSensor> can = CanSensor::create(params.can, derive_seed(seed, 200));
  if (!can.ok()) return can.status();
  suite.can_ = std::move(can).value();
  suite.can_period_ns_ = period_ns(params.can.rate_hz);
  suite.can_next_ns_ = start_ns;
  for (std::size_t i = 0; i < params.object_sensors.size(); ++i) {
    Result<ObjectSensor> sensor = ObjectSensor::create(params.object_sensors[i], derive_seed(seed, 300 + i));
    if (!sensor.ok()) return sensor.status();
    suite.sensors_.push_back(std::move(sensor).value());
    suite.periods_ns_.push_back(period_ns(params.object_sensors[i].rate_hz));
    suite.next_ns_.push_back(start_ns);
  }
  return suite;
}

void SensorSuite::sample(const World& world, std::vector<CanSample>& can, std::vector<ObjectScan>& scans) {
  const TimestampNs now = world.time_ns;
  if (now >= can_next_ns_) {
    can.push_back(can_.sample(world));
    while (can_next_ns_ <= now) can_next_ns_ += can_period_ns_;
  }
  for (std::size_t i = 0; i < sensors_.size(); ++i) {
    if (now < next_ns_[i]) continue;
    scans.push_back(sensors_[i].scan(world));
    while (next_ns_[i] <= now) next_ns_[i] += periods_ns_[i];
  }
}

}  // namespace surround::sim
