// Image box of a radar/lidar object track, for the lane stage's vehicle mask (seed 5.4.1): the
// bounding rectangle of the track's 3-D box (footprint from width, length and heading, standing on
// the ground to a given height) projected into the camera image. Private to the pipeline module.
#pragma once

#include <optional>

#include <opencv2/core/types.hpp>

#include "surround/camera/pinhole_camera.hpp"
#include "surround/common/types.hpp"

namespace surround::pipeline {

// Polygons nearer than this ahead of the camera are clipped (as the renderer of core/sim does):
// a vehicle beside the camera then covers the image edge it reaches instead of projecting to
// infinity.
constexpr double kObjectBoxNearDistance = 1.0;  // [m] along the ego's forward axis, ahead of the camera

// The rectangle [px] in an image of `image_size` (the camera's calibration size scaled to it)
// covered by the object's box of height `height` [m], clipped to the image; nullopt when no part
// of the box is in front of the camera (beyond kObjectBoxNearDistance) or inside the image.
// Corners are projected with the camera's distortion; a box far outside a strongly distorted
// camera's view may be misplaced (no such camera is used here).
std::optional<cv::Rect2d> object_image_box(const TrackedObject& object, double height,
                                           const camera::PinholeCamera& camera, const cv::Size& image_size);

}  // namespace surround::pipeline
