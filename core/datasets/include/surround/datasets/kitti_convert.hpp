// KITTI tracking sequence -> Surround drive: the Car/Van/Truck labels as a lidar's object list
// (with seeded Gaussian noise), the OXTS speed and yaw rate as CAN, the labels as ground truth.
//
//   auto seq = surround::datasets::read_kitti_sequence(root, "0000");
//   auto kd = surround::datasets::convert_kitti_sequence(*seq, surround::datasets::KittiImportParams{});
//   // kd->drive: can, scans (one lidar scan per frame), ground_truth; kd->frames: DontCare boxes
//
// Frames. KITTI's 3D boxes are in the rectified camera-0 frame (x right, y down, z forward).
// Surround's ego frame (core/common/types.hpp) is x right, z forward on the ground, origin at the
// rear-axle centre, headings CCW (left) positive. We put the ego origin below the OXTS GPS/IMU unit,
// the point whose motion the OXTS speed and yaw rate describe (in KITTI's rig it sits 0.81 m behind
// and 0.32 m left of the Velodyne, i.e. about 1.08 m behind and 0.32 m left of camera 0; KITTI
// does not give the rear axle itself). A rectified camera point p goes to the IMU frame (x forward,
// y left, z up) by the inverse of calib's chain p = R_rect Tr_velo_cam Tr_imu_velo p_imu, then
// ego x = -y_imu, ego z = x_imu. Heading: the box's forward axis in the camera, (cos ry, 0, -sin ry),
// rotated the same way; h = atan2(y_imu, x_imu) (so ry = -pi/2, a car driving ahead, gives h = 0).
// CAN: speed = max(vf, 0) [m/s], yaw_rate = wu [rad/s] (OXTS wu is about the UP axis, so positive
// turns left, as in Surround: no sign change), accel = af, steering 0 (not recorded), at each frame's
// time t = frame * 0.1 s.
// Lanes: KITTI has none. The drive carries no lane input, so the map (core/dpdm LaneGeometry) builds
// its default: lanes of dpdm.default_lane_width = 3.7 m centred on the ego, following its path
// curvature -yaw_rate/speed; the pipeline's lane index uses pipeline.nominal_lane_width = 3.7 m.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "surround/common/status.hpp"
#include "surround/common/types.hpp"
#include "surround/datasets/kitti_tracking.hpp"
#include "surround/drive/drive.hpp"

namespace surround::datasets {

// The rigid map between the rectified camera-0 frame and the ego frame, and the image projection.
class KittiEgoTransform {
 public:
  // From a sequence's calibration (see the header comment).
  static KittiEgoTransform from_calib(const KittiCalib& calib);
  // rect_to_imu: 4x4 homogeneous transform from rectified camera 0 to the IMU frame (x fwd, y left, z up).
  KittiEgoTransform(const Eigen::Matrix4d& rect_to_imu, const Eigen::Matrix<double, 3, 4>& p2);

  // Ego (x, z) [m] of a rectified camera point [m].
  Eigen::Vector2d position(const Eigen::Vector3d& camera_point) const;
  // Ego heading [rad, CCW positive, (-pi, pi]] of a box with KITTI rotation_y [rad].
  double heading(double rotation_y) const;
  // The rectified camera point [m] at ego (x, z) [m] whose camera y (down) is camera_y [m].
  Eigen::Vector3d camera_point(const Eigen::Vector2d& ego_xz, double camera_y) const;
  // Pixel (u, v) of a rectified camera point in the left colour image (P2); nullopt when the
  // point is less than 0.1 m in front of the camera.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& camera_point) const;

  const Eigen::Matrix4d& rect_to_imu() const { return rect_to_imu_; }

 private:
  Eigen::Matrix4d rect_to_imu_;
  Eigen::Matrix4d imu_to_rect_;
  Eigen::Matrix<double, 3, 4> p2_;
};

// How a KITTI sequence becomes a drive.
struct KittiImportParams {
  double noise_sigma_x = 0.2;      // [m] std. dev. of the Gaussian noise on each object's ego x (lateral)
  double noise_sigma_z = 0.2;      // [m] ... on its ego z (longitudinal)
  std::uint64_t seed = 1;          // of the noise (std::mt19937_64; same seed and library, same drive)
  bool report_covariance = true;   // each object carries cov = diag(sigma_x^2, sigma_z^2) (when > 0)
  std::string sensor_id = "lidar_kitti";

  // OK, or the first field out of range, named (noise_sigma_x/z in [0, 5] m).
  Status validate() const;
};

// What the drive format cannot carry but a fair evaluation needs, per frame.
struct KittiFrameExtras {
  TimestampNs timestamp_ns = 0;                 // [ns]
  std::vector<Eigen::Vector4d> dont_care;       // [px] DontCare boxes: left, top, right, bottom
};

struct KittiDrive {
  drive::Drive drive;                     // info, can, scans, ground_truth; no directory, no camera
  std::vector<KittiFrameExtras> frames;   // one per frame, same times as drive.ground_truth
  KittiEgoTransform transform;
};

// Whether a label is one of the vehicle classes Surround tracks here: Car, Van, Truck.
bool is_kitti_vehicle(const KittiLabel& label);
ObjectClass kitti_object_class(const std::string& type);  // Car/Van -> car, Truck -> truck, else unknown

// Frame k at t = k * 0.1 s [ns].
TimestampNs kitti_frame_time(int frame);

// Converts every frame (one lidar scan per frame, empty when no vehicle is labelled; one CAN
// sample per frame; one ground-truth frame per frame with the vehicles at their noise-free label
// positions and velocities over ground from the OXTS poses). Fails on invalid params.
Result<KittiDrive> convert_kitti_sequence(const KittiSequence& sequence, const KittiImportParams& params);

}  // namespace surround::datasets
