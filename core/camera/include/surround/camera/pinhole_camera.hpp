// A calibrated pinhole camera mounted on the ego vehicle.
//
// Camera frame: x right, y down, z along the optical axis (OpenCV's convention).
// Ego frame: x right, z forward on the ground, plus height above the ground [m] (up positive).
// Extrinsics: the camera sits `height` above the ground at (lateral_offset, forward_offset) in the
// ego frame, pitched down by `pitch`, yawed left by `yaw`, rolled by `roll`.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "surround/common/status.hpp"

namespace surround::camera {

struct Intrinsics {
  int width_px = 704;
  int height_px = 480;
  double fx_px = 600.0;   // [px]
  double fy_px = 600.0;   // [px]
  double cx_px = 352.0;   // [px]
  double cy_px = 240.0;   // [px]
  // OpenCV's plumb-bob model (k1, k2, p1, p2, k3); all zero = no distortion.
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;
};

struct Extrinsics {
  double height = 1.3;          // [m] above the ground
  double forward_offset = 1.5;  // [m] ahead of the ego origin
  double lateral_offset = 0.0;  // [m] to the right of the ego origin
  double pitch = 0.02;          // [rad] positive = optical axis tilted down toward the road
  double yaw = 0.0;             // [rad] positive = looking left
  double roll = 0.0;            // [rad] positive = clockwise as seen from behind the camera
};

class PinholeCamera {
 public:
  // The default intrinsics and extrinsics below.
  PinholeCamera();
  PinholeCamera(const Intrinsics& intrinsics, const Extrinsics& extrinsics);

  // Validates every field (positive focal lengths and size, |angles| < pi/2, finite values);
  // the message names the field.
  static Result<PinholeCamera> create(const Intrinsics& intrinsics, const Extrinsics& extrinsics);

  const Intrinsics& intrinsics() const { return intrinsics_; }
  const Extrinsics& extrinsics() const { return extrinsics_; }

  // Pixel (u, v) of an ego-frame point (x right, z forward, height up) [m], with distortion;
  // nullopt when the point is behind the camera (or closer than 0.1 m along the axis).
  std::optional<Eigen::Vector2d> project(double x, double z, double height) const;
  // The ground point (x, z) [m] seen at pixel (u, v) (undistorted first); nullopt when the ray
  // does not hit the ground ahead of the camera (above the horizon).
  std::optional<Eigen::Vector2d> ground_point(double u_px, double v_px) const;
  // Image row of the horizon [px] (rays parallel to the ground), for a level road.
  double horizon_row_px() const;

  // Reads and writes the calibration as YAML: sections `intrinsics` and `extrinsics` with the
  // field names above (angles in radians). Errors name the key.
  static Result<PinholeCamera> load(const std::string& path);
  static Result<PinholeCamera> from_yaml(const std::string& text, const std::string& origin = "<string>");
  Status save(const std::string& path) const;
  std::string to_yaml() const;

 private:
  Intrinsics intrinsics_;
  Extrinsics extrinsics_;
  Eigen::Matrix3d R_cam_from_ego_ = Eigen::Matrix3d::Identity();  // rotation ego(x,up,z) -> camera
  Eigen::Vector3d camera_position_ego_ = Eigen::Vector3d::Zero();   // (x, height, z) [m]
  void update_pose();
};

}  // namespace surround::camera
