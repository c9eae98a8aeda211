// surround-calibrate: intrinsic calibration from chessboard photos (OpenCV's calibrateCamera),
// written as the PinholeCamera YAML that every Surround tool reads.
//
//   surround-calibrate --images ../shared/data/lane-videos/camera_cal --out calibration.yaml
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "surround/camera/pinhole_camera.hpp"

namespace fs = std::filesystem;

namespace {

constexpr const char* kUsage =
    "usage: surround-calibrate --images DIR --out FILE.yaml [options]\n"
    "\n"
    "Finds the chessboard in every *.jpg / *.png under DIR, calibrates the pinhole + plumb-bob\n"
    "model with OpenCV and writes the PinholeCamera YAML (intrinsics; extrinsics from the options).\n"
    "Prints the RMS reprojection error [px] and the images used.\n"
    "  --images DIR     chessboard photos, all of one camera and one size\n"
    "  --out FILE       calibration YAML to write\n"
    "  --cols N         inner corners per row, default 9\n"
    "  --rows N         inner corners per column, default 6\n"
    "  --square M       square size [m], default 0.025 (only scales the board; intrinsics do not depend on it)\n"
    "  --height M       camera height above the road [m] written to the extrinsics, default 1.3\n"
    "  --pitch RAD      camera pitch [rad] (positive down), default 0.02\n"
    "  --help\n";

int fail(const std::string& m) {
  std::cerr << "surround-calibrate: " << m << "\n";
  return 2;
}

bool parse(const std::string& s, double& out) {
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size() && std::isfinite(out);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  std::string dir, out;
  double cols = 9, rows = 6, square = 0.025, height = 1.3, pitch = 0.02;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto next = [&](std::string& v) {
      if (i + 1 >= args.size()) return false;
      v = args[++i];
      return true;
    };
    std::string v;
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (a == "--images") {
      if (!next(dir)) return fail("--images needs a directory (see --help)");
    } else if (a == "--out") {
      if (!next(out)) return fail("--out needs a file (see --help)");
    } else if (a == "--cols" || a == "--rows") {
      double& t = a == "--cols" ? cols : rows;
      if (!next(v) || !parse(v, t) || t < 2 || t > 100 || t != std::floor(t)) return fail(a + " needs an integer in [2, 100]");
    } else if (a == "--square") {
      if (!next(v) || !parse(v, square) || square <= 0 || square > 10) return fail("--square needs a size in (0, 10] m");
    } else if (a == "--height") {
      if (!next(v) || !parse(v, height) || height <= 0 || height > 100) return fail("--height needs a height in (0, 100] m");
    } else if (a == "--pitch") {
      if (!next(v) || !parse(v, pitch) || std::abs(pitch) >= 1.5) return fail("--pitch needs an angle in (-1.5, 1.5) rad");
    } else {
      return fail("unknown flag '" + a + "' (see --help)");
    }
  }
  if (dir.empty() || out.empty()) return fail("--images DIR and --out FILE are required (see --help)");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return fail("--images '" + dir + "' is not a readable directory");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".jpg" || ext == ".png")) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) return fail("no *.jpg or *.png under '" + dir + "'");

  const cv::Size pattern(static_cast<int>(cols), static_cast<int>(rows));
  std::vector<cv::Point3f> board;
  for (int r = 0; r < pattern.height; ++r)
    for (int c = 0; c < pattern.width; ++c) board.emplace_back(c * square, r * square, 0.0f);
  std::vector<std::vector<cv::Point2f>> image_points;
  std::vector<std::vector<cv::Point3f>> object_points;
  cv::Size size;
  int skipped = 0;
  for (const auto& f : files) {
    cv::Mat grey = cv::imread(f.string(), cv::IMREAD_GRAYSCALE);
    if (grey.empty()) return fail("cannot read image '" + f.string() + "'");
    if (size.area() == 0) size = grey.size();
    if (grey.size() != size) {
      // A few photos of such sets are a pixel off; they are another crop, so leave them out.
      std::printf("  %s: %dx%d differs from %dx%d, skipped\n", f.filename().c_str(), grey.cols, grey.rows, size.width,
                  size.height);
      ++skipped;
      continue;
    }
    std::vector<cv::Point2f> corners;
    if (!cv::findChessboardCorners(grey, pattern, corners,
                                   cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
      std::printf("  %s: no %dx%d chessboard found, skipped\n", f.filename().c_str(), pattern.width, pattern.height);
      ++skipped;
      continue;
    }
    cv::cornerSubPix(grey, corners, cv::Size(11, 11), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 1e-3));
    image_points.push_back(corners);
    object_points.push_back(board);
  }
  if (image_points.size() < 3) {
    return fail("only " + std::to_string(image_points.size()) + " photos show the chessboard; need at least 3");
  }
  cv::Mat K, dist;
  std::vector<cv::Mat> rvecs, tvecs;
  const double rms = cv::calibrateCamera(object_points, image_points, size, K, dist, rvecs, tvecs);
  surround::camera::Intrinsics in;
  in.width_px = size.width;
  in.height_px = size.height;
  in.fx_px = K.at<double>(0, 0);
  in.fy_px = K.at<double>(1, 1);
  in.cx_px = K.at<double>(0, 2);
  in.cy_px = K.at<double>(1, 2);
  in.k1 = dist.at<double>(0);
  in.k2 = dist.at<double>(1);
  in.p1 = dist.at<double>(2);
  in.p2 = dist.at<double>(3);
  in.k3 = dist.at<double>(4);
  surround::camera::Extrinsics ex;
  ex.height = height;
  ex.pitch = pitch;
  auto cam = surround::camera::PinholeCamera::create(in, ex);
  if (!cam.ok()) return fail("calibration result is invalid: " + cam.status().message());
  surround::Status s = cam->save(out);
  if (!s.ok()) return fail(s.message());
  std::printf("surround-calibrate: %zu of %zu photos used (%d skipped), %dx%d inner corners, image %dx%d\n",
              image_points.size(), files.size(), skipped, pattern.width, pattern.height, size.width, size.height);
  std::printf("RMS reprojection error: %.4f px\n", rms);
  std::printf("fx %.2f fy %.2f cx %.2f cy %.2f  k1 %.5f k2 %.5f p1 %.5f p2 %.5f k3 %.5f\n", in.fx_px, in.fy_px,
              in.cx_px, in.cy_px, in.k1, in.k2, in.p1, in.p2, in.k3);
  std::printf("wrote %s\n", out.c_str());
  return 0;
}
