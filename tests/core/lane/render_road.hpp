// Test double: renders a flat grey road with white markings through a PinholeCamera.
#pragma once

#include <cmath>
#include <functional>
#include <opencv2/core.hpp>
#include <random>

#include <algorithm>

#include "surround/camera/pinhole_camera.hpp"
#include "surround/common/types.hpp"
#include "surround/lane/lane_tracker.hpp"
#include "surround/lane/vehicle_mask.hpp"

namespace surround::lane::testing {

// One painted boundary at lateral x_offset [m] (straight, parallel to the ego axis).
struct PaintedBoundary {
  double x = 0;                        // [m]
  MarkingType type = MarkingType::kSolid;
  double width = 0.15;                 // [m] line width (dot diameter for Botts' dots)
  double dash_length = 3.0, gap_length = 9.0;  // [m] dashed pattern
  double dot_spacing = 1.2;            // [m] Botts' dots
};

inline bool painted(const PaintedBoundary& b, double x, double z, double travelled) {
  const double s = z + travelled;  // the pattern is fixed to the road
  switch (b.type) {
    case MarkingType::kSolid: return std::abs(x - b.x) < 0.5 * b.width;
    case MarkingType::kDashed: {
      const double period = b.dash_length + b.gap_length;
      const double m = s - period * std::floor(s / period);
      return std::abs(x - b.x) < 0.5 * b.width && m < b.dash_length;
    }
    case MarkingType::kBottsDots: {
      const double m = s - b.dot_spacing * std::floor(s / b.dot_spacing) - 0.5 * b.dot_spacing;
      return m * m + (x - b.x) * (x - b.x) < 0.25 * b.width * b.width;
    }
    default: return false;
  }
}

// What the ground shows at (x, z) [m], a grey level: 220 paint, 100 road, or another grey (e.g. a
// flat "vehicle" patch).
using Ground = std::function<int(double x, double z)>;

// Any ground through the camera, sky (170) above the horizon (and beyond 300 m), seeded noise
// (sigma 4). Each pixel is supersampled 2x2 so thin marks far away keep their average brightness.
inline cv::Mat render_ground(const camera::PinholeCamera& cam, const Ground& ground, std::uint32_t seed) {
  const auto& in = cam.intrinsics();
  cv::Mat img(in.height_px, in.width_px, CV_8UC3);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 4.0);
  for (int v = 0; v < in.height_px; ++v) {
    for (int u = 0; u < in.width_px; ++u) {
      double sum = 0;
      for (int s = 0; s < 4; ++s) {
        const double du = (s % 2) * 0.5 - 0.25, dv = (s / 2) * 0.5 - 0.25;
        auto g = cam.ground_point(u + du, v + dv);
        sum += (!g || g->y() > 300.0) ? 170 : ground(g->x(), g->y());
      }
      const int value = static_cast<int>(std::lround(sum / 4 + noise(rng)));
      const auto c = static_cast<std::uint8_t>(std::clamp(value, 0, 255));
      img.at<cv::Vec3b>(v, u) = cv::Vec3b(c, c, c);
    }
  }
  return img;
}

// Grey road (100) with white paint (220) on the given boundaries, the pattern fixed to the road
// (`travelled` [m] shifts it).
inline cv::Mat render_road(const camera::PinholeCamera& cam, const std::vector<PaintedBoundary>& boundaries,
                           double travelled, std::uint32_t seed) {
  return render_ground(
      cam,
      [&](double x, double z) {
        for (const auto& b : boundaries) {
          if (painted(b, x, z, travelled)) return 220;
        }
        return 100;
      },
      seed);
}

// The camera of the rendered-road tests: default intrinsics, 1.3 m high, pitched 0.03 rad down.
inline camera::PinholeCamera road_camera() {
  camera::Extrinsics ex;
  ex.pitch = 0.03;
  return camera::PinholeCamera(camera::Intrinsics{}, ex);
}

// The image box [px] around the ground region x in [x0, x1], z in [z0, z1] [m], raised by `height` [m]
// (a vehicle standing on that region seen from behind), clipped to the image.
inline VehicleBox box_over_ground(const camera::PinholeCamera& cam, double x0, double x1, double z0, double z1,
                                  double height = 0.0) {
  double u0 = 1e9, v0 = 1e9, u1 = -1e9, v1 = -1e9;
  for (double x : {x0, x1}) {
    for (double z : {z0, z1}) {
      for (double h : {0.0, height}) {
        auto p = cam.project(x, z, h);
        if (!p) continue;
        u0 = std::min(u0, p->x());
        u1 = std::max(u1, p->x());
        v0 = std::min(v0, p->y());
        v1 = std::max(v1, p->y());
      }
    }
  }
  const auto& in = cam.intrinsics();
  u0 = std::max(0.0, u0);
  v0 = std::max(0.0, v0);
  u1 = std::min<double>(in.width_px, u1);
  v1 = std::min<double>(in.height_px, v1);
  return {u0, v0, u1 - u0, v1 - v0};
}

// The boundary at `pos` in a tracker output, or nullptr when it is not reported.
inline const LaneEstimate* find(const LaneFrameOutput& out, BoundaryPosition pos) {
  for (const auto& e : out.lanes) {
    if (e.boundary.position == pos) return &e;
  }
  return nullptr;
}

}  // namespace surround::lane::testing
