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
#include <optional>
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

// The camera geometry the ground-contact mask (VehicleMaskParams::ground_contact) needs: the image of the
// road direction and the camera's height. A ground line at lateral offset x [m] runs in the image through
// the vanishing point with (u - u_vp) / (v - v_vp) = x / height (flat road, small pitch).
struct GroundContact {
  Eigen::Vector2d vanishing_point_px{0, 0};  // [px] of the road direction (the lane model's / the camera's)
  double camera_height = 1.3;                // [m] above the road, > 0
};

class VehicleMask {
 public:
  // Fails (INVALID_ARGUMENT) on a box with a non-finite field or a negative size, naming the box's
  // index and field, or on parameters out of range (naming the lane.vehicle_mask key).
  static Result<VehicleMask> create(const std::vector<VehicleBox>& boxes, const VehicleMaskParams& params) {
    return create(boxes, params, std::nullopt);
  }
  // With params.ground_contact and a `contact`, a box wholly on one side of the vanishing point's column
  // removes only what lies on the vehicle's side of its ground-contact line (the ground line along the road
  // at params.vehicle_width from the box's bottom corner away from the vanishing point, towards the image
  // centre); the corner triangle below that line, road beside the vehicle's side face, is kept. Without a
  // contact (or with ground_contact false) every box is a full rectangle. Also fails on a non-positive
  // camera height or a non-finite vanishing point.
  static Result<VehicleMask> create(const std::vector<VehicleBox>& boxes, const VehicleMaskParams& params,
                                    const std::optional<GroundContact>& contact);

  bool empty() const { return boxes_.empty(); }
  // Eq. 5.8: the n x n rectangle centred at the candidate's pixel overlaps a (grown) box, and (ground
  // contact) the pixel is on the vehicle's side of that box's contact line.
  bool covers_marking(const Eigen::Vector2d& marking_px) const;
  // Whether the pixel lies in a (grown) box's corner triangle kept by the ground-contact line (the
  // n x n rectangle overlaps the box, but the pixel is road beside the vehicle). False without ground contact.
  bool in_contact_triangle(const Eigen::Vector2d& marking_px) const;
  // Whether the pixel itself lies in a (grown) box.
  bool covers_pixel(const Eigen::Vector2d& pixel) const;
  // An image of `size` that is 255 on the pixels of the (grown) boxes, 0 elsewhere (CV_8U).
  cv::Mat image_mask(cv::Size size) const;

 private:
  struct Rect {
    double left, top, right, bottom;  // [px] right = left + width
    int side = 0;                     // ground contact: +1 the box is right of the vanishing point, -1 left, 0 none
    double near_x = 0;                // [m] lateral offset of the vehicle's near side (ground contact)
  };
  bool overlaps(const Rect& r, const Eigen::Vector2d& p) const;
  bool beside_vehicle(const Rect& r, const Eigen::Vector2d& p) const;  // in r's kept corner triangle
  std::vector<Rect> boxes_;  // grown by box_margin_px
  double half_marking_px_ = 0;
  Eigen::Vector2d vp_{0, 0};  // [px]
  double height_ = 0;         // [m]
};

}  // namespace surround::lane
