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

Result<VehicleMask> VehicleMask::create(const std::vector<VehicleBox>& boxes, const VehicleMaskParams& params) {
  if (!(params.marking_size_px >= 1.0 && params.marking_size_px <= 100.0)) {
    return invalid_argument("lane.vehicle_mask.marking_size_px must lie in [1, 100] px");
  }
  if (!(params.box_margin_px >= 0.0 && params.box_margin_px <= 200.0)) {
    return invalid_argument("lane.vehicle_mask.box_margin_px must lie in [0, 200] px");
  }
  VehicleMask mask;
  mask.half_marking_px_ = 0.5 * params.marking_size_px;
  mask.boxes_.reserve(boxes.size());
  const double m = params.box_margin_px;
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    const VehicleBox& b = boxes[k];
    SURROUND_RETURN_IF_ERROR(check_box(b, k));
    mask.boxes_.push_back({b.left_px - m, b.top_px - m, b.left_px + b.width_px + m, b.top_px + b.height_px + m});
  }
  return mask;
}

bool VehicleMask::covers_marking(const Eigen::Vector2d& p) const {
  // Two axis-aligned rectangles share a positive area when their open intervals overlap on both axes.
  const double h = half_marking_px_;
  for (const Rect& r : boxes_) {
    if (p.x() + h > r.left && p.x() - h < r.right && p.y() + h > r.top && p.y() - h < r.bottom) return true;
  }
  return false;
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
