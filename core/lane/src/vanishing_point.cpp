#include "surround/lane/vanishing_point.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace surround::lane {
namespace {

struct Segment {
  Eigen::Vector3d line;  // homogeneous line, normalised so (a, b) is a unit normal
  Eigen::Vector2d mid;
  double length;
};

}  // namespace

// Painted markings are thin bright stripes, so the segments come from a white top-hat (bright structure
// narrower than the kernel) rather than from every edge: a car's or building's outline is a step, which the
// top-hat suppresses. Each segment then votes, with its length, for the grid points its direction points at
// (within kTolerance), above it; the best grid point is refined by weighted least squares.
std::optional<VanishingPoint> estimate_vanishing_point(const cv::Mat& image) {
  constexpr double kWorkWidth = 640.0;      // [px] working width
  constexpr double kTolerance = 3.0;        // [px] at the working scale: distance of the point from a segment's line
  constexpr double kGridStep = 2.0;         // [px] at the working scale, final
  constexpr double kCoarseStep = 4.0;       // [px] at the working scale, first pass; the fine pass searches
                                            // +-kCoarseStep around its best point
  cv::Mat grey;
  if (image.channels() == 3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else grey = image;
  const double scale = std::min(1.0, kWorkWidth / grey.cols);
  cv::Mat small;
  cv::resize(grey, small, cv::Size(), scale, scale, cv::INTER_AREA);
  // Stripes up to ~1/40 of the width wide (a marking near the camera is ~1/50 of a 90 deg field of view).
  const int k = std::max(5, static_cast<int>(small.cols / 40) | 1);
  cv::GaussianBlur(small, small, cv::Size(3, 3), 0);  // leaves, gravel: texture finer than a marking
  cv::Mat tophat;
  cv::morphologyEx(small, tophat, cv::MORPH_TOPHAT, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, 1)));
  cv::Mat stripes;
  cv::threshold(tophat, stripes, 12, 255, cv::THRESH_BINARY);
  // The top fifth is sky or buildings in every road camera we know.
  stripes.rowRange(0, small.rows / 5).setTo(0);
  std::vector<cv::Vec4i> raw;
  cv::HoughLinesP(stripes, raw, 1, CV_PI / 180, 20, small.cols / 25.0, 3);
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
    // Road markings fill the lower image; clutter (trees, buildings) sits near the horizon and above.
    const double low = s.mid.y() / small.rows;
    s.length = len * low * low;
    segs.push_back(s);
  }
  if (segs.size() < 2) return std::nullopt;
  // Votes over a grid in the middle half of the columns and rows 0.2-0.8 of the height.
  const double u0 = 0.25 * small.cols, u1 = 0.75 * small.cols, v0 = 0.2 * small.rows, v1 = 0.8 * small.rows;
  auto support_of = [&](const Eigen::Vector2d& vp, std::vector<int>* inliers, bool* both_sides) {
    double s = 0;
    bool left = false, right = false;
    for (int i = 0; i < static_cast<int>(segs.size()); ++i) {
      const Segment& g = segs[i];
      const Eigen::Vector2d to = vp - g.mid;
      if (to.y() >= -3) continue;  // a road line lies below its vanishing point
      if (std::abs(g.line.dot(vp.homogeneous())) > kTolerance) continue;
      s += g.length;
      (g.mid.x() < vp.x() ? left : right) = true;
      if (inliers) inliers->push_back(i);
    }
    if (both_sides) *both_sides = left && right;
    return s;
  };
  // Coarse to fine: a grid of kCoarseStep, then kGridStep around the best coarse point.
  Eigen::Vector2d best(0, 0);
  double best_support = 0;
  auto search = [&](double ua, double ub, double va, double vb, double step) {
    for (double v = va; v <= vb + 1e-9; v += step) {
      for (double u = ua; u <= ub + 1e-9; u += step) {
        const Eigen::Vector2d vp(u, v);
        bool both = false;
        const double s = support_of(vp, nullptr, &both);
        if (both && s > best_support) {
          best_support = s;
          best = vp;
        }
      }
    }
  };
  search(u0, u1, v0, v1, kCoarseStep);
  if (best_support > 0) {
    const Eigen::Vector2d c = best;
    search(std::max(u0, c.x() - kCoarseStep), std::min(u1, c.x() + kCoarseStep), std::max(v0, c.y() - kCoarseStep),
           std::min(v1, c.y() + kCoarseStep), kGridStep);
  }
  if (best_support <= 0) return std::nullopt;
  // Least squares on the inliers: minimise sum len * (n . vp + c)^2.
  std::vector<int> inl;
  support_of(best, &inl, nullptr);
  Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
  for (int i : inl) {
    const Eigen::Vector2d n = segs[i].line.head<2>();
    A += segs[i].length * n * n.transpose();
    rhs -= segs[i].length * segs[i].line.z() * n;
  }
  if (std::abs(A.determinant()) > 1e-9) {
    const Eigen::Vector2d refined = A.inverse() * rhs;
    if ((refined - best).norm() < 3 * kGridStep) best = refined;
  }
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
