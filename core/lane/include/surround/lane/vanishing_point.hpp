// The road's vanishing point from line segments in the image (Section 5.4.2 of the seed estimates
// the horizon from the lanes too): used to pitch and yaw a default camera when no calibration is given.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>

#include "surround/camera/pinhole_camera.hpp"

namespace surround::lane {

struct VanishingPoint {
  Eigen::Vector2d point_px{0, 0};  // [px] (u, v)
  double support = 0;              // summed length [px] of the segments through it
};

// RANSAC over pairs of Hough segments of opposite lean in the lower part of the image; nullopt when
// no two segments agree. Deterministic.
std::optional<VanishingPoint> estimate_vanishing_point(const cv::Mat& bgr_or_grey);

// A camera with the given intrinsics and height whose pitch and yaw put the vanishing point of the
// ego forward direction at `vp` (no roll).
camera::PinholeCamera camera_from_vanishing_point(const camera::Intrinsics& intrinsics, double height,
                                                  const Eigen::Vector2d& vp);

// The image point of the forward direction (the vanishing point of lanes parallel to the ego axis).
Eigen::Vector2d forward_vanishing_point(const camera::PinholeCamera& camera);

}  // namespace surround::lane
