#include "surround/datasets/kitti_convert.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <random>

namespace surround::datasets {

namespace {

Eigen::Matrix4d homogeneous(const Eigen::Matrix<double, 3, 4>& rt) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topRows<3>() = rt;
  return m;
}

Eigen::Matrix4d rigid_inverse(const Eigen::Matrix4d& m) {
  Eigen::Matrix4d inv = Eigen::Matrix4d::Identity();
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  inv.topLeftCorner<3, 3>() = r.transpose();
  inv.topRightCorner<3, 1>() = -r.transpose() * m.topRightCorner<3, 1>();
  return inv;
}

constexpr double kEarthRadius = 6378137.0;  // [m] WGS84, as in the KITTI devkit's Mercator projection
constexpr double kPi = 3.14159265358979323846;

double wrap(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

// KITTI devkit (convertOxtsToPose): Mercator with the first frame's latitude as scale [m].
Eigen::Vector2d mercator(double lat_deg, double lon_deg, double scale) {
  const double mx = scale * lon_deg * kPi * kEarthRadius / 180.0;
  const double my = scale * kEarthRadius * std::log(std::tan((90.0 + lat_deg) * kPi / 360.0));
  return {mx, my};
}

}  // namespace

KittiEgoTransform KittiEgoTransform::from_calib(const KittiCalib& calib) {
  Eigen::Matrix4d r_rect = Eigen::Matrix4d::Identity();
  r_rect.topLeftCorner<3, 3>() = calib.r_rect;
  // p_rect = R_rect * Tr_velo_cam * Tr_imu_velo * p_imu
  const Eigen::Matrix4d imu_to_rect = r_rect * homogeneous(calib.tr_velo_cam) * homogeneous(calib.tr_imu_velo);
  return KittiEgoTransform(rigid_inverse(imu_to_rect), calib.p2);
}

KittiEgoTransform::KittiEgoTransform(const Eigen::Matrix4d& rect_to_imu, const Eigen::Matrix<double, 3, 4>& p2)
    : rect_to_imu_(rect_to_imu), imu_to_rect_(rect_to_imu.inverse()), p2_(p2) {}

Eigen::Vector2d KittiEgoTransform::position(const Eigen::Vector3d& camera_point) const {
  const Eigen::Vector4d imu = rect_to_imu_ * camera_point.homogeneous();
  return {-imu.y(), imu.x()};
}

double KittiEgoTransform::heading(double rotation_y) const {
  const Eigen::Vector3d forward_camera(std::cos(rotation_y), 0.0, -std::sin(rotation_y));
  const Eigen::Vector3d forward_imu = rect_to_imu_.topLeftCorner<3, 3>() * forward_camera;
  return wrap(std::atan2(forward_imu.y(), forward_imu.x()));
}

Eigen::Vector3d KittiEgoTransform::camera_point(const Eigen::Vector2d& ego_xz, double camera_y) const {
  // p_rect = A (x_imu, y_imu, u) + b with x_imu = z_ego, y_imu = -x_ego; solve row 1 for u.
  const Eigen::Matrix3d a = imu_to_rect_.topLeftCorner<3, 3>();
  const Eigen::Vector3d b = imu_to_rect_.topRightCorner<3, 1>();
  const double xi = ego_xz.y(), yi = -ego_xz.x();
  const double u = (camera_y - b.y() - a(1, 0) * xi - a(1, 1) * yi) / a(1, 2);
  return a * Eigen::Vector3d(xi, yi, u) + b;
}

std::optional<Eigen::Vector2d> KittiEgoTransform::project(const Eigen::Vector3d& camera_point) const {
  const Eigen::Vector3d h = p2_ * camera_point.homogeneous();
  if (camera_point.z() < 0.1 || h.z() <= 0) return std::nullopt;
  return Eigen::Vector2d(h.x() / h.z(), h.y() / h.z());
}

Status KittiImportParams::validate() const {
  for (auto [key, value] : {std::pair{"noise_sigma_x", noise_sigma_x}, std::pair{"noise_sigma_z", noise_sigma_z}}) {
    if (!std::isfinite(value) || value < 0.0 || value > 5.0) {
      return invalid_argument(std::string("kitti import: ") + key + " = " + std::to_string(value) +
                              " m is out of range: allowed [0, 5]");
    }
  }
  if (sensor_id.empty()) return invalid_argument("kitti import: sensor_id must not be empty");
  return Status::ok_status();
}

bool is_kitti_vehicle(const KittiLabel& label) {
  return label.type == "Car" || label.type == "Van" || label.type == "Truck";
}

ObjectClass kitti_object_class(const std::string& type) {
  if (type == "Car" || type == "Van") return ObjectClass::kCar;
  if (type == "Truck") return ObjectClass::kTruck;
  return ObjectClass::kUnknown;
}

TimestampNs kitti_frame_time(int frame) { return static_cast<TimestampNs>(frame) * 100'000'000; }

Result<KittiDrive> convert_kitti_sequence(const KittiSequence& seq, const KittiImportParams& params) {
  SURROUND_RETURN_IF_ERROR(params.validate());
  KittiDrive out{drive::Drive{}, {}, KittiEgoTransform::from_calib(seq.calib)};
  const KittiEgoTransform& tf = out.transform;
  drive::Drive& d = out.drive;
  const int n = seq.frame_count();
  d.info.name = "kitti-tracking " + seq.name;
  d.info.source = "recorded";
  d.info.duration = (n - 1) * kKittiFramePeriod;

  // Ego poses in a local Mercator frame (east, north) from the OXTS fixes, and the station.
  const double scale = std::cos(seq.oxts.front().lat * kPi / 180.0);
  const Eigen::Vector2d origin = mercator(seq.oxts.front().lat, seq.oxts.front().lon, scale);
  std::vector<Eigen::Vector2d> ego_world(n);
  for (int k = 0; k < n; ++k) ego_world[k] = mercator(seq.oxts[k].lat, seq.oxts[k].lon, scale) - origin;
  auto forward_of = [&](int k) { return Eigen::Vector2d(std::cos(seq.oxts[k].yaw), std::sin(seq.oxts[k].yaw)); };
  auto left_of = [&](int k) { return Eigen::Vector2d(-std::sin(seq.oxts[k].yaw), std::cos(seq.oxts[k].yaw)); };
  auto to_world = [&](int k, const Eigen::Vector2d& ego_xz) {
    return Eigen::Vector2d(ego_world[k] + ego_xz.y() * forward_of(k) - ego_xz.x() * left_of(k));
  };

  // Vehicle labels per frame and, per track, the world position per frame (for velocities).
  std::vector<std::vector<const KittiLabel*>> vehicles(n);
  out.frames.resize(n);
  std::map<int, std::map<int, Eigen::Vector2d>> track_world;  // track id -> frame -> world [m]
  auto centre_of = [&](const KittiLabel& l) {
    return tf.position(l.location - Eigen::Vector3d(0.0, l.height / 2.0, 0.0));  // bottom face -> box centre
  };
  for (const KittiLabel& l : seq.labels) {
    if (l.dont_care()) {
      out.frames[l.frame].dont_care.push_back(l.bbox);
    } else if (is_kitti_vehicle(l)) {
      vehicles[l.frame].push_back(&l);
      track_world[l.track_id][l.frame] = to_world(l.frame, centre_of(l));
    }
  }

  std::mt19937_64 rng(params.seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  double station = 0.0;
  for (int k = 0; k < n; ++k) {
    const KittiOxts& o = seq.oxts[k];
    const TimestampNs t = kitti_frame_time(k);
    out.frames[k].timestamp_ns = t;

    CanSample can;
    can.timestamp_ns = t;
    can.speed = std::max(o.vf, 0.0);
    can.yaw_rate = o.wu;
    can.longitudinal_acceleration = o.af;
    d.can.push_back(can);

    ObjectScan scan;
    scan.timestamp_ns = t;
    scan.kind = SensorKind::kLidar;
    scan.sensor_id = params.sensor_id;
    drive::GroundTruthFrame truth;
    truth.timestamp_ns = t;
    if (k > 0) station += (ego_world[k] - ego_world[k - 1]).norm();
    truth.ego.world_position = ego_world[k];
    truth.ego.world_heading = o.yaw;
    truth.ego.speed = can.speed;
    truth.ego.acceleration = o.af;
    truth.ego.yaw_rate = o.wu;
    truth.ego.station = station;

    for (const KittiLabel* l : vehicles[k]) {
      const Eigen::Vector2d centre = centre_of(*l);
      const double heading = tf.heading(l->rotation_y);
      ObjectMeasurement m;
      m.object_id = l->track_id;
      m.position = centre + Eigen::Vector2d(params.noise_sigma_x * unit(rng), params.noise_sigma_z * unit(rng));
      m.width = l->width;
      m.length = l->length;
      m.heading = heading;
      m.object_class = kitti_object_class(l->type);
      if (params.report_covariance && params.noise_sigma_x > 0 && params.noise_sigma_z > 0) {
        Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
        cov(0, 0) = params.noise_sigma_x * params.noise_sigma_x;
        cov(1, 1) = params.noise_sigma_z * params.noise_sigma_z;
        m.position_covariance = cov;
      }
      scan.objects.push_back(m);

      drive::VehicleTruth v;
      v.id = l->track_id;
      v.position = centre;
      v.width = l->width;
      v.length = l->length;
      v.heading = heading;
      v.object_class = m.object_class;
      v.lane_index = static_cast<int>(std::lround(centre.x() / 3.7));
      // Velocity over ground: central (else one-sided) difference of the world positions, in the ego frame.
      const auto& positions = track_world[l->track_id];
      auto prev = positions.find(k - 1), next = positions.find(k + 1), now = positions.find(k);
      Eigen::Vector2d world_velocity = Eigen::Vector2d::Zero();
      if (prev != positions.end() && next != positions.end()) {
        world_velocity = (next->second - prev->second) / (2.0 * kKittiFramePeriod);
      } else if (next != positions.end()) {
        world_velocity = (next->second - now->second) / kKittiFramePeriod;
      } else if (prev != positions.end()) {
        world_velocity = (now->second - prev->second) / kKittiFramePeriod;
      }
      v.velocity = {-world_velocity.dot(left_of(k)), world_velocity.dot(forward_of(k))};
      truth.vehicles.push_back(v);
    }
    d.scans.push_back(std::move(scan));
    d.ground_truth.push_back(std::move(truth));
  }
  return out;
}

}  // namespace surround::datasets
