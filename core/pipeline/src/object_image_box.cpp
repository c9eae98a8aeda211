#include "object_image_box.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Core>

namespace surround::pipeline {

std::optional<cv::Rect2d> object_image_box(const TrackedObject& o, double height, const camera::PinholeCamera& camera,
                                           const cv::Size& image_size) {
  if (image_size.width <= 0 || image_size.height <= 0) return std::nullopt;
  // Ego frame (x right, z forward); heading is CCW from the forward axis, as in core/sim.
  const Eigen::Vector2d forward(-std::sin(o.heading), std::cos(o.heading));
  const Eigen::Vector2d right(std::cos(o.heading), std::sin(o.heading));
  const double hl = 0.5 * o.length, hw = 0.5 * o.width;  // [m]
  std::array<Eigen::Vector3d, 8> corners;  // (x, z, height) [m]
  for (int i = 0; i < 8; ++i) {
    const double along = (i & 1) ? hl : -hl, across = (i & 2) ? hw : -hw;
    const Eigen::Vector2d p = o.position + along * forward + across * right;
    corners[static_cast<std::size_t>(i)] = Eigen::Vector3d(p.x(), p.y(), (i & 4) ? height : 0.0);
  }
  const double z_near = camera.extrinsics().forward_offset + kObjectBoxNearDistance;  // [m]
  // The box's points in front of z_near: its corners there and where its 12 edges cross z_near.
  std::vector<Eigen::Vector3d> points;
  for (const Eigen::Vector3d& c : corners) {
    if (c.y() >= z_near) points.push_back(c);
  }
  for (int a = 0; a < 8; ++a) {
    for (int bit : {1, 2, 4}) {
      const int b = a | bit;
      if (b == a) continue;
      const Eigen::Vector3d& pa = corners[static_cast<std::size_t>(a)];
      const Eigen::Vector3d& pb = corners[static_cast<std::size_t>(b)];
      if ((pa.y() >= z_near) == (pb.y() >= z_near)) continue;
      const double s = (z_near - pa.y()) / (pb.y() - pa.y());
      points.push_back(pa + s * (pb - pa));
    }
  }
  const auto& in = camera.intrinsics();
  const double sx = static_cast<double>(image_size.width) / in.width_px;    // image px per camera px
  const double sy = static_cast<double>(image_size.height) / in.height_px;  // [-]
  double u_min = 1e18, u_max = -1e18, v_min = 1e18, v_max = -1e18;
  bool any = false;
  for (const Eigen::Vector3d& p : points) {
    const auto uv = camera.project(p.x(), p.y(), p.z());
    if (!uv || !std::isfinite(uv->x()) || !std::isfinite(uv->y())) continue;
    any = true;
    u_min = std::min(u_min, uv->x() * sx);
    u_max = std::max(u_max, uv->x() * sx);
    v_min = std::min(v_min, uv->y() * sy);
    v_max = std::max(v_max, uv->y() * sy);
  }
  if (!any) return std::nullopt;
  const double left = std::max(u_min, 0.0), right_px = std::min(u_max, static_cast<double>(image_size.width));
  const double top = std::max(v_min, 0.0), bottom = std::min(v_max, static_cast<double>(image_size.height));
  if (!(right_px > left && bottom > top)) return std::nullopt;
  return cv::Rect2d(left, top, right_px - left, bottom - top);
}

}  // namespace surround::pipeline
