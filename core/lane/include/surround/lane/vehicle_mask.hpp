// Section 5.4.1 of the seed: lane marking candidates that fall on tracked vehicles are removed
// before the road model is fitted. Each candidate (x, z) [m] on the ground is mapped into the image
// by Eq. 5.7 and represented there as an n x n rectangle centred at that pixel; it is removed when
// the rectangle overlaps a vehicle's image box (Eq. 5.8, Overlap = r1 ∩ r2: any positive area).
//
//   auto mask = surround::lane::VehicleMask::create(boxes, params.vehicle_mask);
//   if (!mask.ok()) return mask.status();      // a NaN or negative-size box
//   if (mask->covers_marking(uv_px)) ...       // drop the candidate
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "surround/common/status.hpp"
#include "surround/lane/lane_params.hpp"

namespace surround::lane {

// A vehicle's box in the camera image (the tracker's i, j, w, h of Eq. 5.9), in the pixels of the
// image given to LaneTracker::process (distorted, as the camera delivers them).
struct VehicleBox {
  double left_px = 0;    // [px] column of the left edge
  double top_px = 0;     // [px] row of the top edge
  double width_px = 0;   // [px] >= 0
  double height_px = 0;  // [px] >= 0
};

class VehicleMask {
 public:
  // Fails (INVALID_ARGUMENT) on a box with a non-finite field or a negative size, naming the box's
  // index and field, or on parameters out of range (naming the lane.vehicle_mask key).
  static Result<VehicleMask> create(const std::vector<VehicleBox>& boxes, const VehicleMaskParams& params);

  bool empty() const { return boxes_.empty(); }
  // Eq. 5.8: the n x n rectangle centred at the candidate's pixel overlaps a (grown) box.
  bool covers_marking(const Eigen::Vector2d& marking_px) const;
  // Whether the pixel itself lies in a (grown) box.
  bool covers_pixel(const Eigen::Vector2d& pixel) const;
  // An image of `size` that is 255 on the pixels of the (grown) boxes, 0 elsewhere (CV_8U).
  cv::Mat image_mask(cv::Size size) const;

 private:
  struct Rect {
    double left, top, right, bottom;  // [px] right = left + width
  };
  std::vector<Rect> boxes_;  // grown by box_margin_px
  double half_marking_px_ = 0;
};

}  // namespace surround::lane
