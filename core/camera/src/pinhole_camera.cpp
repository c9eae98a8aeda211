#include "surround/camera/pinhole_camera.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

#include "surround/common/config.hpp"

namespace surround::camera {
namespace {

constexpr double kMinDepth = 0.1;                   // [m] along the optical axis; nearer points do not project
constexpr double kHalfPi = std::numbers::pi / 2.0;  // [rad]
constexpr int kUndistortIterations = 50;
constexpr double kUndistortTolerance = 1e-15;  // normalized image units

struct Distorted {
  Eigen::Vector2d point;     // distorted normalized coordinates
  Eigen::Matrix2d jacobian;  // d(distorted) / d(undistorted)
};

// Plumb-bob model (OpenCV's): radial k1, k2, k3 and tangential p1, p2 on normalized coordinates.
Distorted distort(const Intrinsics& in, const Eigen::Vector2d& p) {
  const double x = p.x(), y = p.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + in.k1 * r2 + in.k2 * r2 * r2 + in.k3 * r2 * r2 * r2;
  const double d_radial_d_r2 = in.k1 + 2.0 * in.k2 * r2 + 3.0 * in.k3 * r2 * r2;
  Distorted d;
  d.point.x() = x * radial + 2.0 * in.p1 * x * y + in.p2 * (r2 + 2.0 * x * x);
  d.point.y() = y * radial + in.p1 * (r2 + 2.0 * y * y) + 2.0 * in.p2 * x * y;
  d.jacobian(0, 0) = radial + x * d_radial_d_r2 * 2.0 * x + 2.0 * in.p1 * y + in.p2 * 6.0 * x;
  d.jacobian(0, 1) = x * d_radial_d_r2 * 2.0 * y + 2.0 * in.p1 * x + in.p2 * 2.0 * y;
  d.jacobian(1, 0) = y * d_radial_d_r2 * 2.0 * x + in.p1 * 2.0 * x + 2.0 * in.p2 * y;
  d.jacobian(1, 1) = radial + y * d_radial_d_r2 * 2.0 * y + in.p1 * 6.0 * y + 2.0 * in.p2 * x;
  return d;
}

bool has_distortion(const Intrinsics& in) { return in.k1 != 0 || in.k2 != 0 || in.p1 != 0 || in.p2 != 0 || in.k3 != 0; }

// Inverts distort() by Newton's method; tighter than cv::undistortPoints' fixed-point iteration,
// which matters for ground points far ahead (1 px is about 8 m at 80 m).
Eigen::Vector2d undistort(const Intrinsics& in, const Eigen::Vector2d& distorted) {
  if (!has_distortion(in)) return distorted;
  Eigen::Vector2d p = distorted;
  for (int i = 0; i < kUndistortIterations; ++i) {
    const Distorted d = distort(in, p);
    const Eigen::Vector2d residual = d.point - distorted;
    if (residual.norm() < kUndistortTolerance) break;
    p -= d.jacobian.inverse() * residual;
  }
  return p;
}

std::string format_double(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

PinholeCamera::PinholeCamera() { update_pose(); }

PinholeCamera::PinholeCamera(const Intrinsics& intrinsics, const Extrinsics& extrinsics)
    : intrinsics_(intrinsics), extrinsics_(extrinsics) {
  update_pose();
}

Result<PinholeCamera> PinholeCamera::create(const Intrinsics& in, const Extrinsics& ex) {
  auto finite = [](double v) { return std::isfinite(v); };
  if (in.width_px <= 0 || in.height_px <= 0) {
    return invalid_argument("intrinsics.width_px and height_px must be positive, got " + std::to_string(in.width_px) +
                            "x" + std::to_string(in.height_px));
  }
  const std::pair<const char*, double> intrinsic_fields[] = {
      {"fx_px", in.fx_px}, {"fy_px", in.fy_px}, {"cx_px", in.cx_px}, {"cy_px", in.cy_px}, {"k1", in.k1},
      {"k2", in.k2},       {"p1", in.p1},       {"p2", in.p2},       {"k3", in.k3}};
  for (const auto& [name, v] : intrinsic_fields) {
    if (!finite(v)) return invalid_argument(std::string("intrinsics.") + name + " must be finite");
  }
  if (in.fx_px <= 0) return invalid_argument("intrinsics.fx_px = " + format_double(in.fx_px) + " must be positive");
  if (in.fy_px <= 0) return invalid_argument("intrinsics.fy_px = " + format_double(in.fy_px) + " must be positive");
  const std::pair<const char*, double> extrinsic_fields[] = {{"height", ex.height},
                                                             {"forward_offset", ex.forward_offset},
                                                             {"lateral_offset", ex.lateral_offset},
                                                             {"pitch", ex.pitch},
                                                             {"yaw", ex.yaw},
                                                             {"roll", ex.roll}};
  for (const auto& [name, v] : extrinsic_fields) {
    if (!finite(v)) return invalid_argument(std::string("extrinsics.") + name + " must be finite");
  }
  if (ex.height <= 0) {
    return invalid_argument("extrinsics.height = " + format_double(ex.height) +
                            " must be positive (the camera sits above the ground)");
  }
  const std::pair<const char*, double> angles[] = {{"pitch", ex.pitch}, {"yaw", ex.yaw}, {"roll", ex.roll}};
  for (const auto& [name, v] : angles) {
    if (std::abs(v) >= kHalfPi) {
      return invalid_argument(std::string("extrinsics.") + name + " = " + format_double(v) +
                              " rad is out of range: allowed (-pi/2, pi/2)");
    }
  }
  return PinholeCamera(in, ex);
}

void PinholeCamera::update_pose() {
  // Ego axes (x right, up, z forward) -> a level camera (x right, y down, z forward), then the
  // camera's own rotations: yaw about its vertical, pitch about its x axis, roll about its axis.
  Eigen::Matrix3d level = Eigen::Vector3d(1.0, -1.0, 1.0).asDiagonal();
  const Eigen::Matrix3d yaw = Eigen::AngleAxisd(extrinsics_.yaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d pitch = Eigen::AngleAxisd(extrinsics_.pitch, Eigen::Vector3d::UnitX()).toRotationMatrix();
  // Clockwise from behind turns the image x axis toward +y, i.e. -roll about the optical axis.
  const Eigen::Matrix3d roll = Eigen::AngleAxisd(-extrinsics_.roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // Each factor maps the rotated viewing direction back onto the optical axis, e.g. Ry(yaw) takes
  // (-sin yaw, 0, cos yaw) to (0, 0, 1) and Rx(pitch) takes (0, sin pitch, cos pitch) to (0, 0, 1).
  R_cam_from_ego_ = roll * pitch * yaw * level;
  camera_position_ego_ = {extrinsics_.lateral_offset, extrinsics_.height, extrinsics_.forward_offset};
}

std::optional<Eigen::Vector2d> PinholeCamera::project(double x, double z, double height) const {
  const Eigen::Vector3d p_cam = R_cam_from_ego_ * (Eigen::Vector3d(x, height, z) - camera_position_ego_);
  if (!(p_cam.z() >= kMinDepth)) return std::nullopt;
  const Eigen::Vector2d normalized(p_cam.x() / p_cam.z(), p_cam.y() / p_cam.z());
  const Eigen::Vector2d d = distort(intrinsics_, normalized).point;
  return Eigen::Vector2d(intrinsics_.fx_px * d.x() + intrinsics_.cx_px, intrinsics_.fy_px * d.y() + intrinsics_.cy_px);
}

std::optional<Eigen::Vector2d> PinholeCamera::ground_point(double u_px, double v_px) const {
  const Eigen::Vector2d distorted((u_px - intrinsics_.cx_px) / intrinsics_.fx_px,
                                  (v_px - intrinsics_.cy_px) / intrinsics_.fy_px);
  const Eigen::Vector2d normalized = undistort(intrinsics_, distorted);
  const Eigen::Vector3d ray_ego = R_cam_from_ego_.transpose() * Eigen::Vector3d(normalized.x(), normalized.y(), 1.0);
  // The ray must descend; the ground plane is height = 0.
  if (!(ray_ego.y() < -1e-12)) return std::nullopt;
  const double t = -camera_position_ego_.y() / ray_ego.y();
  return Eigen::Vector2d(camera_position_ego_.x() + t * ray_ego.x(), camera_position_ego_.z() + t * ray_ego.z());
}

double PinholeCamera::horizon_row_px() const {
  // Rays with no vertical component: R^T d has y = 0, i.e. column 1 of R dotted with d is 0.
  // At the principal column (normalized x = 0) that gives y_n = -R(2,1) / R(1,1).
  const double r11 = R_cam_from_ego_(1, 1), r21 = R_cam_from_ego_(2, 1);
  const double y_normalized = -r21 / r11;
  const Eigen::Vector2d d = distort(intrinsics_, Eigen::Vector2d(0.0, y_normalized)).point;
  return intrinsics_.fy_px * d.y() + intrinsics_.cy_px;
}

Result<PinholeCamera> PinholeCamera::from_yaml(const std::string& text, const std::string& origin) {
  auto cfg = ConfigReader::from_string(text, origin);
  if (!cfg.ok()) return cfg.status();
  Intrinsics in;
  Extrinsics ex;
  constexpr double kMaxFocal = 1e7;     // [px]
  constexpr double kMaxCentre = 1e6;    // [px]
  constexpr double kMaxCoeff = 1e3;     // dimensionless distortion coefficients
  constexpr double kMaxOffset = 100.0;  // [m]
  ConfigReader i = cfg->section("intrinsics");
  i.read("width_px", in.width_px, 1, 100000);
  i.read("height_px", in.height_px, 1, 100000);
  i.read("fx_px", in.fx_px, 1e-6, kMaxFocal);
  i.read("fy_px", in.fy_px, 1e-6, kMaxFocal);
  i.read("cx_px", in.cx_px, -kMaxCentre, kMaxCentre);
  i.read("cy_px", in.cy_px, -kMaxCentre, kMaxCentre);
  i.read("k1", in.k1, -kMaxCoeff, kMaxCoeff);
  i.read("k2", in.k2, -kMaxCoeff, kMaxCoeff);
  i.read("p1", in.p1, -kMaxCoeff, kMaxCoeff);
  i.read("p2", in.p2, -kMaxCoeff, kMaxCoeff);
  i.read("k3", in.k3, -kMaxCoeff, kMaxCoeff);
  ConfigReader e = cfg->section("extrinsics");
  e.read("height", ex.height, 1e-6, kMaxOffset);
  e.read("forward_offset", ex.forward_offset, -kMaxOffset, kMaxOffset);
  e.read("lateral_offset", ex.lateral_offset, -kMaxOffset, kMaxOffset);
  // Strictly inside (-pi/2, pi/2); the bound below is the largest double short of pi/2.
  const double max_angle = std::nextafter(kHalfPi, 0.0);
  e.read("pitch", ex.pitch, -max_angle, max_angle);
  e.read("yaw", ex.yaw, -max_angle, max_angle);
  e.read("roll", ex.roll, -max_angle, max_angle);
  SURROUND_RETURN_IF_ERROR(cfg->finish());
  auto camera = create(in, ex);
  if (!camera.ok()) return camera.status().with_context(origin);
  return camera;
}

Result<PinholeCamera> PinholeCamera::load(const std::string& path) {
  auto cfg_text = [&]() -> Result<std::string> {
    std::ifstream f(path);
    if (!f) return not_found("cannot open camera calibration '" + path + "'");
    std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    return text;
  }();
  if (!cfg_text.ok()) return cfg_text.status();
  return from_yaml(*cfg_text, path);
}

std::string PinholeCamera::to_yaml() const {
  const Intrinsics& in = intrinsics_;
  const Extrinsics& ex = extrinsics_;
  std::string s;
  s += "# Surround camera calibration: pixels [px], metres [m], radians [rad].\n";
  s += "intrinsics:\n";
  s += "  width_px: " + std::to_string(in.width_px) + "\n";
  s += "  height_px: " + std::to_string(in.height_px) + "\n";
  const std::pair<const char*, double> intrinsic_fields[] = {
      {"fx_px", in.fx_px}, {"fy_px", in.fy_px}, {"cx_px", in.cx_px}, {"cy_px", in.cy_px}, {"k1", in.k1},
      {"k2", in.k2},       {"p1", in.p1},       {"p2", in.p2},       {"k3", in.k3}};
  for (const auto& [name, v] : intrinsic_fields) s += std::string("  ") + name + ": " + format_double(v) + "\n";
  s += "extrinsics:\n";
  const std::pair<const char*, double> extrinsic_fields[] = {{"height", ex.height},
                                                             {"forward_offset", ex.forward_offset},
                                                             {"lateral_offset", ex.lateral_offset},
                                                             {"pitch", ex.pitch},
                                                             {"yaw", ex.yaw},
                                                             {"roll", ex.roll}};
  for (const auto& [name, v] : extrinsic_fields) s += std::string("  ") + name + ": " + format_double(v) + "\n";
  return s;
}

Status PinholeCamera::save(const std::string& path) const {
  std::ofstream f(path, std::ios::trunc);
  if (!f) return not_found("cannot write camera calibration '" + path + "' (does its directory exist?)");
  f << to_yaml();
  f.close();
  if (!f) return data_loss("writing camera calibration '" + path + "' failed");
  return Status::ok_status();
}

}  // namespace surround::camera
