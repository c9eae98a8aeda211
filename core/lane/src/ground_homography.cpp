#include "surround/lane/ground_homography.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace surround::lane {
namespace {

// Hartley normalisation: centroid to the origin, mean distance sqrt(2).
Eigen::Matrix3d normalising_transform(const std::vector<Eigen::Vector2d>& pts) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  double d = 0;
  for (const auto& p : pts) d += (p - mean).norm();
  d /= static_cast<double>(pts.size());
  const double s = d > 1e-12 ? std::sqrt(2.0) / d : 1.0;
  Eigen::Matrix3d T;
  T << s, 0, -s * mean.x(), 0, s, -s * mean.y(), 0, 0, 1;
  return T;
}

Eigen::Vector2d apply(const Eigen::Matrix3d& T, const Eigen::Vector2d& p) {
  const Eigen::Vector3d q = T * p.homogeneous();
  return q.hnormalized();
}

}  // namespace

GroundHomography::GroundHomography(const Eigen::Matrix3d& H, const Eigen::Vector2d& image_ahead)
    : H_(H / H.norm()), H_inv_(H.inverse()) {
  H_inv_ /= H_inv_.norm();
  const Eigen::Vector3d g = H_ * image_ahead.homogeneous();
  ground_w_sign_ = g.z() > 0 ? 1.0 : -1.0;
  image_w_sign_ = (H_inv_ * g.hnormalized().homogeneous()).z() > 0 ? 1.0 : -1.0;
}

Result<GroundHomography> GroundHomography::from_points(const std::vector<Eigen::Vector2d>& image_px,
                                                       const std::vector<Eigen::Vector2d>& ground) {
  if (image_px.size() != ground.size()) {
    return invalid_argument("homography: " + std::to_string(image_px.size()) + " image points but " +
                            std::to_string(ground.size()) + " ground points; pass one ground point per image point");
  }
  if (image_px.size() < 4) {
    return invalid_argument("homography: DLT needs at least 4 point pairs, got " + std::to_string(image_px.size()));
  }
  const Eigen::Matrix3d Ti = normalising_transform(image_px);
  const Eigen::Matrix3d Tg = normalising_transform(ground);
  const int n = static_cast<int>(image_px.size());
  Eigen::MatrixXd A(2 * n, 9);
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d p = apply(Ti, image_px[k]);
    const Eigen::Vector2d q = apply(Tg, ground[k]);
    // q x (H p) = 0, two independent rows per pair (Hartley & Zisserman, Alg. 4.2).
    A.row(2 * k) << 0, 0, 0, -p.x(), -p.y(), -1, q.y() * p.x(), q.y() * p.y(), q.y();
    A.row(2 * k + 1) << p.x(), p.y(), 1, 0, 0, 0, -q.x() * p.x(), -q.x() * p.y(), -q.x();
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  const Eigen::VectorXd& sv = svd.singularValues();
  // A unique solution needs rank 8: the second smallest singular value must not vanish.
  if (sv(7) < 1e-9 * sv(0)) {
    return invalid_argument("homography: the points are degenerate (collinear or repeated); spread them over the road");
  }
  const Eigen::VectorXd h = svd.matrixV().col(8);
  Eigen::Matrix3d Hn;
  Hn << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), h(8);
  const Eigen::Matrix3d H = Tg.inverse() * Hn * Ti;
  if (!H.allFinite() || std::abs(H.determinant()) < 1e-300) {
    return invalid_argument("homography: the DLT solution is singular");
  }
  return GroundHomography(H, image_px[0]);
}

Result<GroundHomography> GroundHomography::from_camera(const camera::PinholeCamera& camera, const IpmParams& region) {
  camera::Intrinsics ideal = camera.intrinsics();
  ideal.k1 = ideal.k2 = ideal.p1 = ideal.p2 = ideal.k3 = 0.0;
  const camera::PinholeCamera pinhole(ideal, camera.extrinsics());
  std::vector<Eigen::Vector2d> image, ground;
  const double xs[] = {region.x_min, 0.5 * (region.x_min + region.x_max), region.x_max};
  const double zs[] = {region.z_min, 0.5 * (region.z_min + region.z_max), region.z_max};
  for (double x : xs) {
    for (double z : zs) {
      if (auto uv = pinhole.project(x, z, 0.0)) {
        image.push_back(*uv);
        ground.emplace_back(x, z);
      }
    }
  }
  if (image.size() < 4) {
    return invalid_argument("homography: fewer than 4 points of the IPM region are in front of the camera; "
                            "check the camera extrinsics and lane.ipm");
  }
  return from_points(image, ground);
}

std::optional<Eigen::Vector2d> GroundHomography::image_to_ground(const Eigen::Vector2d& image_px) const {
  const Eigen::Vector3d g = H_ * image_px.homogeneous();
  // Points above the horizon map to the ground behind the camera: the sign of w flips.
  if (!(g.z() * ground_w_sign_ > 1e-12)) return std::nullopt;
  return g.hnormalized();
}

std::optional<Eigen::Vector2d> GroundHomography::ground_to_image(const Eigen::Vector2d& ground) const {
  const Eigen::Vector3d p = H_inv_ * ground.homogeneous();
  if (!(p.z() * image_w_sign_ > 1e-12)) return std::nullopt;
  return p.hnormalized();
}

namespace {

// Undistorted pixel -> normalised -> plumb-bob distortion -> pixel.
Eigen::Vector2d distort(const camera::Intrinsics& in, const Eigen::Vector2d& undistorted_px) {
  const double xn = (undistorted_px.x() - in.cx_px) / in.fx_px;
  const double yn = (undistorted_px.y() - in.cy_px) / in.fy_px;
  const double r2 = xn * xn + yn * yn;
  const double radial = 1.0 + in.k1 * r2 + in.k2 * r2 * r2 + in.k3 * r2 * r2 * r2;
  const double xd = xn * radial + 2.0 * in.p1 * xn * yn + in.p2 * (r2 + 2.0 * xn * xn);
  const double yd = yn * radial + in.p1 * (r2 + 2.0 * yn * yn) + 2.0 * in.p2 * xn * yn;
  return {in.fx_px * xd + in.cx_px, in.fy_px * yd + in.cy_px};
}

}  // namespace

Result<IpmMapper> IpmMapper::create(const camera::PinholeCamera& camera, const IpmParams& region) {
  if (!(region.x_max > region.x_min) || !(region.z_max > region.z_min) || !(region.resolution_x > 0) ||
      !(region.resolution_z > 0)) {
    return invalid_argument("lane.ipm: the region must have x_max > x_min, z_max > z_min and positive resolutions");
  }
  auto h = GroundHomography::from_camera(camera, region);
  if (!h.ok()) return h.status();
  IpmMapper m(std::move(*h));
  m.region_ = region;
  m.cols_ = static_cast<int>(std::lround((region.x_max - region.x_min) / region.resolution_x));
  m.rows_ = static_cast<int>(std::lround((region.z_max - region.z_min) / region.resolution_z));
  const camera::Intrinsics& in = camera.intrinsics();
  m.intrinsics_ = in;
  m.image_width_ = in.width_px;
  m.image_height_ = in.height_px;
  cv::Mat map(m.rows_, m.cols_, CV_32FC2);
  m.valid_ = cv::Mat::zeros(m.rows_, m.cols_, CV_8U);
  for (int j = 0; j < m.rows_; ++j) {
    const double z = m.z_of_row(j);
    auto* row = map.ptr<cv::Vec2f>(j);
    for (int i = 0; i < m.cols_; ++i) {
      const std::optional<Eigen::Vector2d> p = m.homography_.ground_to_image({m.x_of_col(i), z});
      double u = -1, v = -1;
      if (p) {
        const Eigen::Vector2d d = distort(in, *p);
        u = d.x();
        v = d.y();
      }
      row[i] = cv::Vec2f(static_cast<float>(u), static_cast<float>(v));
      if (u >= 0 && v >= 0 && u <= in.width_px - 1 && v <= in.height_px - 1) m.valid_.at<std::uint8_t>(j, i) = 255;
    }
  }
  cv::convertMaps(map, cv::Mat(), m.map_fixed_, m.map_interp_, CV_16SC2);
  return m;
}

std::optional<Eigen::Vector2d> IpmMapper::image_of_ground(double x, double z) const {
  const std::optional<Eigen::Vector2d> p = homography_.ground_to_image({x, z});
  if (!p) return std::nullopt;
  return distort(intrinsics_, *p);
}

void IpmMapper::warp(const cv::Mat& image, cv::Mat& ipm) const {
  cv::remap(image, ipm, map_fixed_, map_interp_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
}

}  // namespace surround::lane
