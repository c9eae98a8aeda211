// The ground-plane homography of Section 5.3.1 and the inverse perspective mapped (IPM) image.
//
//   x_ground = H x_image      (Eq. 5.3), H from >= 4 ground points by DLT
//   x_image  = H^-1 x_ground  (Eq. 5.7)
// Image points are undistorted pixels (the pinhole of Eq. 5.2); ground points are (x, z) [m] in the
// ego frame on the plane height = 0.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "surround/camera/pinhole_camera.hpp"
#include "surround/common/status.hpp"
#include "surround/lane/lane_params.hpp"

namespace surround::lane {

class GroundHomography {
 public:
  // DLT with Hartley normalisation from image points (u, v) [px] and their ground points (x, z) [m].
  // Fails on fewer than 4 pairs, mismatched sizes or a degenerate (e.g. collinear) configuration.
  static Result<GroundHomography> from_points(const std::vector<Eigen::Vector2d>& image_px,
                                              const std::vector<Eigen::Vector2d>& ground);
  // Eq. 5.1-5.2: projects a grid of ground points through the camera (without its distortion) and
  // solves the DLT. Fails when too few of them are in front of the camera.
  static Result<GroundHomography> from_camera(const camera::PinholeCamera& camera, const IpmParams& region);

  // Eq. 5.3; nullopt for image points on or above the horizon.
  std::optional<Eigen::Vector2d> image_to_ground(const Eigen::Vector2d& image_px) const;
  // Eq. 5.7; nullopt for ground points behind the camera.
  std::optional<Eigen::Vector2d> ground_to_image(const Eigen::Vector2d& ground) const;

  const Eigen::Matrix3d& image_to_ground_matrix() const { return H_; }
  const Eigen::Matrix3d& ground_to_image_matrix() const { return H_inv_; }

 private:
  GroundHomography(const Eigen::Matrix3d& H, const Eigen::Vector2d& image_ahead);
  Eigen::Matrix3d H_;
  Eigen::Matrix3d H_inv_;
  // Signs of w for points in front of the camera (the projective sign flips at the horizon).
  double ground_w_sign_ = 1.0, image_w_sign_ = 1.0;
};

// Lookup maps from the IPM grid into a camera image. IPM column i, row j is the ground point
//   x = x_min + (i + 0.5) resolution_x,  z = z_max - (j + 0.5) resolution_z   (row 0 = farthest).
class IpmMapper {
 public:
  // The homography gives the undistorted pixel of each cell; the camera's distortion is applied on top.
  static Result<IpmMapper> create(const camera::PinholeCamera& camera, const IpmParams& region);

  // The IPM image of `image` (any type remap accepts; the image must have the camera's size).
  void warp(const cv::Mat& image, cv::Mat& ipm) const;

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  const IpmParams& region() const { return region_; }
  const GroundHomography& homography() const { return homography_; }
  // Eq. 5.7 and the camera's distortion: the pixel (u, v) [px] where the ground point (x, z) [m]
  // appears; nullopt behind the camera.
  std::optional<Eigen::Vector2d> image_of_ground(double x, double z) const;
  // 255 where the cell's pixel is inside the image.
  const cv::Mat& valid_mask() const { return valid_; }

  double x_of_col(double col) const { return region_.x_min + (col + 0.5) * region_.resolution_x; }
  double z_of_row(double row) const { return region_.z_max - (row + 0.5) * region_.resolution_z; }
  double col_of_x(double x) const { return (x - region_.x_min) / region_.resolution_x - 0.5; }
  double row_of_z(double z) const { return (region_.z_max - z) / region_.resolution_z - 0.5; }

 private:
  IpmMapper(GroundHomography h) : homography_(std::move(h)) {}
  GroundHomography homography_;
  IpmParams region_;
  camera::Intrinsics intrinsics_;
  int cols_ = 0, rows_ = 0;
  int image_width_ = 0, image_height_ = 0;
  cv::Mat map_fixed_, map_interp_;  // cv::remap fixed-point maps
  cv::Mat valid_;
};

}  // namespace surround::lane
