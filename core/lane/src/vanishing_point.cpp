#include "surround/lane/vanishing_point.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

namespace surround::lane {
namespace {

struct Segment {
  Eigen::Vector3d line;  // homogeneous line, normalised so (a, b) is a unit normal
  Eigen::Vector2d mid;
  double length;
};

}  // namespace

std::optional<VanishingPoint> estimate_vanishing_point(const cv::Mat& image) {
  cv::Mat grey;
  if (image.channels() == 3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else grey = image;
  // Work at about 480 px width: enough for a vanishing point, and fast.
  const double scale = std::min(1.0, 480.0 / grey.cols);
  cv::Mat small;
  cv::resize(grey, small, cv::Size(), scale, scale, cv::INTER_AREA);
  cv::Mat edges;
  cv::Canny(small, edges, 60, 150);
  // The top fifth is sky or buildings in every road camera we know.
  edges.rowRange(0, small.rows / 5).setTo(0);
  std::vector<cv::Vec4i> raw;
  cv::HoughLinesP(edges, raw, 1, CV_PI / 180, 25, small.cols / 20.0, 4);
  std::vector<Segment> segs;
  for (const auto& l : raw) {
    const Eigen::Vector2d p(l[0], l[1]), q(l[2], l[3]);
    const Eigen::Vector2d d = q - p;
    const double len = d.norm();
    const double angle = std::atan2(std::abs(d.y()), std::abs(d.x()));  // from horizontal
    if (len < 1 || angle < 0.2 || angle > 1.4) continue;                  // lanes lean, neither flat nor vertical
    Segment s;
    s.line = p.homogeneous().cross(q.homogeneous());
    s.line /= s.line.head<2>().norm();
    s.mid = 0.5 * (p + q);
    s.length = len;
    segs.push_back(s);
  }
  if (segs.size() < 2) return std::nullopt;
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(segs.size()) - 1);
  const double tol = 2.5;  // [px] at the working scale
  auto support_of = [&](const Eigen::Vector2d& vp, std::vector<int>* inliers) {
    double s = 0;
    for (int i = 0; i < static_cast<int>(segs.size()); ++i) {
      const Segment& g = segs[i];
      if (g.mid.y() <= vp.y() + 3) continue;  // a road line lies below its vanishing point
      if (std::abs(g.line.dot(vp.homogeneous())) < tol) {
        s += g.length;
        if (inliers) inliers->push_back(i);
      }
    }
    return s;
  };
  Eigen::Vector2d best(0, 0);
  double best_support = 0;
  for (int it = 0; it < 300; ++it) {
    const Segment& a = segs[pick(rng)];
    const Segment& b = segs[pick(rng)];
    // Opposite lean: one left of the vanishing point, one right.
    if (a.line.x() * a.line.y() * b.line.x() * b.line.y() >= 0) continue;
    const Eigen::Vector3d x = a.line.cross(b.line);
    if (std::abs(x.z()) < 1e-9) continue;
    const Eigen::Vector2d vp = x.hnormalized();
    // A forward camera sees the road's vanishing point near the middle columns, below the top fifth.
    if (std::abs(vp.x() - 0.5 * small.cols) > 0.25 * small.cols || vp.y() < 0.2 * small.rows ||
        vp.y() > 0.8 * small.rows) {
      continue;
    }
    const double s = support_of(vp, nullptr);
    if (s > best_support) {
      best_support = s;
      best = vp;
    }
  }
  if (best_support <= 0) return std::nullopt;
  // Least squares on the inliers: minimise sum len * (n . vp + c)^2.
  std::vector<int> inl;
  support_of(best, &inl);
  Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
  for (int i : inl) {
    const Eigen::Vector2d n = segs[i].line.head<2>();
    A += segs[i].length * n * n.transpose();
    rhs -= segs[i].length * segs[i].line.z() * n;
  }
  if (std::abs(A.determinant()) > 1e-9) best = A.inverse() * rhs;
  VanishingPoint out;
  out.point_px = best / scale;
  out.support = best_support / scale;
  return out;
}

camera::PinholeCamera camera_from_vanishing_point(const camera::Intrinsics& in, double height,
                                                  const Eigen::Vector2d& vp) {
  camera::Extrinsics ex;
  ex.height = height;
  ex.lateral_offset = 0.0;
  ex.roll = 0.0;
  // The forward direction projects to u = cx + fx tan(yaw) / cos(pitch), v = cy - fy tan(pitch).
  ex.pitch = std::atan((in.cy_px - vp.y()) / in.fy_px);
  ex.yaw = std::atan((vp.x() - in.cx_px) * std::cos(ex.pitch) / in.fx_px);
  return camera::PinholeCamera(in, ex);
}

Eigen::Vector2d forward_vanishing_point(const camera::PinholeCamera& camera) {
  const auto& ex = camera.extrinsics();
  const double far = 1e5;  // [m]
  auto p = camera.project(ex.lateral_offset, ex.forward_offset + far, ex.height);
  return p ? *p : Eigen::Vector2d(camera.intrinsics().cx_px, camera.horizon_row_px());
}

}  // namespace surround::lane
