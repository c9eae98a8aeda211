#include "surround/lane/vehicle_mask.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

namespace surround::lane {
namespace {

Status check_box(const VehicleBox& b, std::size_t index) {
  const std::string where = "lane: vehicle box " + std::to_string(index) + ": ";
  const std::pair<const char*, double> fields[] = {
      {"left_px", b.left_px}, {"top_px", b.top_px}, {"width_px", b.width_px}, {"height_px", b.height_px}};
  for (const auto& [name, value] : fields) {
    if (!std::isfinite(value)) {
      return invalid_argument(where + name + " is " + std::to_string(value) + "; every field must be finite");
    }
  }
  if (b.width_px < 0) {
    return invalid_argument(where + "width_px is " + std::to_string(b.width_px) + "; the size must be >= 0");
  }
  if (b.height_px < 0) {
    return invalid_argument(where + "height_px is " + std::to_string(b.height_px) + "; the size must be >= 0");
  }
  return Status::ok_status();
}

}  // namespace

Result<VehicleMask> VehicleMask::create(const std::vector<VehicleBox>& boxes, const VehicleMaskParams& params,
                                        const std::optional<GroundContact>& contact) {
  if (!(params.marking_size_px >= 1.0 && params.marking_size_px <= 100.0)) {
    return invalid_argument("lane.vehicle_mask.marking_size_px must lie in [1, 100] px");
  }
  if (!(params.box_margin_px >= 0.0 && params.box_margin_px <= 200.0)) {
    return invalid_argument("lane.vehicle_mask.box_margin_px must lie in [0, 200] px");
  }
  if (!(params.vehicle_width >= 0.0 && params.vehicle_width <= 5.0)) {
    return invalid_argument("lane.vehicle_mask.vehicle_width must lie in [0, 5] m");
  }
  if (!(params.fringe_px >= 0.0 && params.fringe_px <= 50.0)) {
    return invalid_argument("lane.vehicle_mask.fringe_px must lie in [0, 50] px");
  }
  if (!(params.fringe_side_contrast >= 0.0 && params.fringe_side_contrast <= 255.0)) {
    return invalid_argument("lane.vehicle_mask.fringe_side_contrast must lie in [0, 255] grey levels");
  }
  if (!(params.fringe_relative_contrast >= 0.0 && params.fringe_relative_contrast <= 2.0)) {
    return invalid_argument("lane.vehicle_mask.fringe_relative_contrast must lie in [0, 2]");
  }
  if (!(params.fringe_reference_quantile >= 0.0 && params.fringe_reference_quantile <= 1.0)) {
    return invalid_argument("lane.vehicle_mask.fringe_reference_quantile must lie in [0, 1]");
  }
  const bool use_contact = params.ground_contact && contact.has_value();
  if (use_contact) {
    if (!(contact->camera_height > 0.0) || !std::isfinite(contact->camera_height)) {
      return invalid_argument("lane: vehicle mask ground contact: camera height " +
                              std::to_string(contact->camera_height) + " m must be finite and > 0");
    }
    if (!contact->vanishing_point_px.allFinite()) {
      return invalid_argument("lane: vehicle mask ground contact: the vanishing point must be finite");
    }
  }
  VehicleMask mask;
  mask.half_marking_px_ = 0.5 * params.marking_size_px;
  if (use_contact) {
    mask.vp_ = contact->vanishing_point_px;
    mask.height_ = contact->camera_height;
  }
  mask.boxes_.reserve(boxes.size());
  const double m = params.box_margin_px;
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    const VehicleBox& b = boxes[k];
    SURROUND_RETURN_IF_ERROR(check_box(b, k));
    Rect r{b.left_px - m, b.top_px - m, b.left_px + b.width_px + m, b.top_px + b.height_px + m};
    const double below_vp = r.bottom - mask.vp_.y();  // [px] the bottom row's distance below the horizon
    if (use_contact && below_vp > 0.0) {
      // The bottom corner away from the vanishing point is the vehicle's outer rear corner on the ground; its
      // lateral offset is height * du / dv. The near side runs vehicle_width towards the image centre.
      if (r.left >= mask.vp_.x()) {
        r.side = 1;
        r.near_x = mask.height_ * (r.right - mask.vp_.x()) / below_vp - params.vehicle_width;
      } else if (r.right <= mask.vp_.x()) {
        r.side = -1;
        r.near_x = mask.height_ * (r.left - mask.vp_.x()) / below_vp + params.vehicle_width;
      }
    }
    mask.boxes_.push_back(r);
  }
  return mask;
}

bool VehicleMask::overlaps(const Rect& r, const Eigen::Vector2d& p) const {
  // Two axis-aligned rectangles share a positive area when their open intervals overlap on both axes.
  const double h = half_marking_px_;
  return p.x() + h > r.left && p.x() - h < r.right && p.y() + h > r.top && p.y() - h < r.bottom;
}

bool VehicleMask::beside_vehicle(const Rect& r, const Eigen::Vector2d& p) const {
  if (r.side == 0) return false;
  const double dv = p.y() - vp_.y();
  if (dv <= 0.0) return false;  // at or above the horizon: not road
  const double x = height_ * (p.x() - vp_.x()) / dv;  // [m] lateral offset of the ground point
  return r.side > 0 ? x < r.near_x : x > r.near_x;
}

bool VehicleMask::covers_marking(const Eigen::Vector2d& p) const {
  for (const Rect& r : boxes_) {
    if (overlaps(r, p) && !beside_vehicle(r, p)) return true;
  }
  return false;
}

bool VehicleMask::in_contact_triangle(const Eigen::Vector2d& p) const {
  bool in_triangle = false;
  for (const Rect& r : boxes_) {
    if (!overlaps(r, p)) continue;
    if (!beside_vehicle(r, p)) return false;  // another box covers it
    in_triangle = true;
  }
  return in_triangle;
}

bool VehicleMask::covers_pixel(const Eigen::Vector2d& p) const {
  for (const Rect& r : boxes_) {
    if (p.x() >= r.left && p.x() < r.right && p.y() >= r.top && p.y() < r.bottom) return true;
  }
  return false;
}

cv::Mat VehicleMask::image_mask(cv::Size size) const {
  cv::Mat mask = cv::Mat::zeros(size, CV_8U);
  for (const Rect& r : boxes_) {
    // Pixel (u, v) covers [u - 0.5, u + 0.5); it is in the mask when its centre is in the box.
    const int u0 = std::max(0, static_cast<int>(std::ceil(r.left - 0.5)));
    const int v0 = std::max(0, static_cast<int>(std::ceil(r.top - 0.5)));
    const int u1 = std::min(size.width, static_cast<int>(std::ceil(r.right - 0.5)));
    const int v1 = std::min(size.height, static_cast<int>(std::ceil(r.bottom - 0.5)));
    if (u1 > u0 && v1 > v0) mask(cv::Rect(u0, v0, u1 - u0, v1 - v0)).setTo(255);
  }
  return mask;
}

}  // namespace surround::lane
