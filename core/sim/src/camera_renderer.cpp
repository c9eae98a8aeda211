#include "surround/sim/camera_renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include <opencv2/imgproc.hpp>

namespace surround::sim {
namespace {

constexpr int kShift = 4;                  // fixed-point bits of polygon vertices (1/16 px)
constexpr double kShiftScale = 1 << kShift;
constexpr double kShadowCell = 60.0;       // [m] road stretch that may hold one shadow band
constexpr int kNoiseMargin = 64;           // [px] of the noise bank beyond the image on each axis

using Point3 = Eigen::Vector3d;  // (x right, z forward, height up) in the ego frame [m]

// Sutherland-Hodgman against the plane z >= z_near.
std::vector<Point3> clip_near(const std::vector<Point3>& polygon, double z_near) {
  std::vector<Point3> out;
  out.reserve(polygon.size() + 2);
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point3& a = polygon[i];
    const Point3& b = polygon[(i + 1) % polygon.size()];
    const bool a_in = a.y() >= z_near, b_in = b.y() >= z_near;
    if (a_in) out.push_back(a);
    if (a_in != b_in) {
      const double t = (z_near - a.y()) / (b.y() - a.y());
      out.push_back(a + t * (b - a));
    }
  }
  return out;
}

std::uint64_t mix(std::uint64_t seed, std::int64_t k) { return derive_seed(seed, static_cast<std::uint64_t>(k)); }
double unit(std::uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }

cv::Scalar grey(double level) { return {level, level, level}; }
cv::Scalar scaled(const cv::Scalar& c, double f) { return {c[0] * f, c[1] * f, c[2] * f}; }

// Body colours (BGR) of cars; trucks are white or light grey.
const std::array<cv::Scalar, 8> kCarColours{cv::Scalar(40, 40, 160),  cv::Scalar(150, 150, 150), cv::Scalar(30, 30, 30),
                                            cv::Scalar(200, 200, 205), cv::Scalar(120, 60, 20),  cv::Scalar(60, 100, 40),
                                            cv::Scalar(90, 90, 95),    cv::Scalar(30, 140, 200)};

class Painter {
 public:
  Painter(cv::Mat& image, const camera::PinholeCamera& camera, double z_near)
      : image_(image), camera_(camera), z_near_(z_near) {}

  // Fills a planar convex 3D polygon, clipped in front of the camera.
  void fill(const std::vector<Point3>& polygon, const cv::Scalar& colour, int line_type = cv::LINE_8) {
    const std::vector<Point3> clipped = clip_near(polygon, z_near_);
    if (clipped.size() < 3) return;
    std::vector<cv::Point> pixels;
    pixels.reserve(clipped.size());
    bool any_inside = false;
    for (const Point3& p : clipped) {
      const auto uv = camera_.project(p.x(), p.y(), p.z());
      if (!uv) return;
      const double u = std::clamp(uv->x(), -1e5, 1e5), v = std::clamp(uv->y(), -1e5, 1e5);
      any_inside |= u > -2e4 && u < 2e4 && v > -2e4 && v < 2e4;
      pixels.emplace_back(static_cast<int>(std::lround(u * kShiftScale)), static_cast<int>(std::lround(v * kShiftScale)));
    }
    if (!any_inside) return;
    cv::fillConvexPoly(image_, pixels.data(), static_cast<int>(pixels.size()), colour, line_type, kShift);
  }

  // A disc on the ground of the given diameter [m], foreshortened into an ellipse, at least
  // min_radius_px wide.
  void dot(const Point3& centre, double diameter, const cv::Scalar& colour, double min_radius_px) {
    if (centre.y() < z_near_) return;
    const auto uv = camera_.project(centre.x(), centre.y(), centre.z());
    if (!uv) return;
    const camera::Extrinsics& ex = camera_.extrinsics();
    const double distance = std::max(std::hypot(centre.y() - ex.forward_offset, centre.x() - ex.lateral_offset), 0.5);
    const double radius = std::max(min_radius_px, 0.5 * diameter * camera_.intrinsics().fx_px / distance);
    const double squash = std::clamp(ex.height / distance, 0.05, 1.0);  // ground foreshortening
    cv::ellipse(image_,
                cv::Point(static_cast<int>(std::lround(uv->x() * kShiftScale)), static_cast<int>(std::lround(uv->y() * kShiftScale))),
                cv::Size(static_cast<int>(std::lround(radius * kShiftScale)),
                         static_cast<int>(std::lround(std::max(0.5, radius * squash) * kShiftScale))),
                0.0, 0.0, 360.0, colour, cv::FILLED, cv::LINE_AA, kShift);
  }

 private:
  cv::Mat& image_;
  const camera::PinholeCamera& camera_;
  double z_near_;
};

}  // namespace

CameraRenderer::CameraRenderer(const camera::PinholeCamera& camera, const CameraRenderParams& params, std::uint64_t seed)
    : camera_(camera), params_(params), shadow_seed_(derive_seed(seed, 1)), noise_rng_(derive_seed(seed, 2)) {
  const camera::Intrinsics& in = camera_.intrinsics();
  background_.create(in.height_px, in.width_px, CV_8UC3);
  const double horizon = camera_.horizon_row_px();
  for (int row = 0; row < in.height_px; ++row) {
    cv::Scalar colour;
    if (row < horizon) {
      // Sky: deeper blue at the top, paler at the horizon.
      const double t = std::clamp(row / std::max(horizon, 1.0), 0.0, 1.0);
      colour = cv::Scalar(200 + 40 * t, 150 + 60 * t, 95 + 90 * t);
    } else {
      // Grass: darker toward the horizon (haze aside).
      const double t = std::clamp((row - horizon) / std::max(in.height_px - horizon, 1.0), 0.0, 1.0);
      colour = cv::Scalar(60 + 15 * t, 105 + 30 * t, 85 + 10 * t);
    }
    background_.row(row).setTo(colour);
  }
  // Fixed grain (asphalt / grass texture) and a bank of pixel noise cropped at random per frame.
  cv::RNG texture_rng(derive_seed(seed, 3));
  texture_.create(in.height_px, in.width_px, CV_16SC3);
  texture_rng.fill(texture_, cv::RNG::NORMAL, 0.0, 4.0);
  noise_bank_.create(in.height_px + kNoiseMargin, in.width_px + kNoiseMargin, CV_16SC3);
  noise_rng_.fill(noise_bank_, cv::RNG::NORMAL, 0.0, params_.pixel_noise);
}

Result<CameraRenderer> CameraRenderer::create(const camera::PinholeCamera& camera, const CameraRenderParams& params,
                                              std::uint64_t seed) {
  SURROUND_RETURN_IF_ERROR(validate(params));
  return CameraRenderer(camera, params, seed);
}

cv::Mat CameraRenderer::render(const World& world) { return render(world, nullptr); }

cv::Mat CameraRenderer::render(const World& world, std::vector<RenderedVehicle>* rendered) {
  const Road& road = *world.road;
  const Vehicle& ego = world.ego();
  const camera::Extrinsics& ex = camera_.extrinsics();
  const double z_near = ex.forward_offset + params_.near_distance;
  cv::Mat image = background_.clone();
  Painter painter(image, camera_, z_near);

  auto ego_point = [&](double station, double lateral, double height = 0.0) {
    const Eigen::Vector2d p = world.to_ego_frame(road.point(station, lateral));
    return Point3(p.x(), p.y(), height);
  };
  // Stations from just behind the ego vehicle to the far distance, finer near the camera.
  const double s_begin = ego.station - world.ego_rear_axle_to_center - 2.0;
  const double s_end = ego.station + params_.max_distance;
  std::vector<double> stations;
  for (double s = s_begin; s < s_end;) {
    stations.push_back(s);
    s += std::clamp(0.04 * (s - ego.station), 1.0, 8.0);
  }
  stations.push_back(s_end);

  // Shoulders and asphalt, far to near.
  const cv::Scalar asphalt = grey(params_.asphalt_grey);
  const cv::Scalar shoulder = grey(params_.asphalt_grey + 25.0);
  const double shoulder_width = road.params().shoulder_width;
  for (std::size_t i = stations.size() - 1; i-- > 0;) {
    const double a = stations[i], b = stations[i + 1];
    const double right_a = road.boundary_offset(road.lane_count_at(a), a);
    const double right_b = road.boundary_offset(road.lane_count_at(b), b);
    painter.fill({ego_point(a, -shoulder_width), ego_point(a, 0.0), ego_point(b, 0.0), ego_point(b, -shoulder_width)}, shoulder);
    painter.fill({ego_point(a, right_a), ego_point(a, right_a + shoulder_width), ego_point(b, right_b + shoulder_width),
                  ego_point(b, right_b)},
                 shoulder);
    painter.fill({ego_point(a, 0.0), ego_point(a, right_a), ego_point(b, right_b), ego_point(b, 0.0)}, asphalt);
  }

  // Diagnostics: the road without its markings (occluder vehicles show it) and where the paint is
  // (drawn again over the vehicles).
  const bool occluders = params_.diagnostic_occluder_vehicles;
  const bool paint_over = params_.diagnostic_paint_over_vehicles;
  cv::Mat bare_road, paint_alpha, painted_road;
  if (occluders) bare_road = image.clone();

  // Markings.
  const cv::Scalar paint = grey(params_.marking_grey);
  const cv::Scalar dots(params_.marking_grey - 15.0, params_.marking_grey, params_.marking_grey);
  const double half_width = 0.5 * road.params().marking_width;
  const int boundaries = road.lane_count() + (road.has_on_ramp() ? 1 : 0);
  auto draw_markings = [&](Painter& on, const cv::Scalar& paint_colour, const cv::Scalar& dot_colour) {
    for (int boundary = 0; boundary <= boundaries; ++boundary) {
      for (const PaintPiece& piece : road.paint(boundary, s_begin, s_end)) {
        if (!road.lane_exists(std::max(boundary - 1, 0), piece.start) && boundary > 0) continue;
        if (piece.type == MarkingType::kBottsDots) {
          const double s = 0.5 * (piece.start + piece.end);
          on.dot(ego_point(s, road.boundary_offset(boundary, s)), road.params().botts_dot_diameter, dot_colour, 0.7);
          continue;
        }
        // Long solid pieces follow the curve in steps of at most 4 m.
        const int parts = std::max(1, static_cast<int>(std::ceil((piece.end - piece.start) / 4.0)));
        for (int k = 0; k < parts; ++k) {
          const double a = piece.start + (piece.end - piece.start) * k / parts;
          const double b = piece.start + (piece.end - piece.start) * (k + 1) / parts;
          const double da = road.boundary_offset(boundary, a), db = road.boundary_offset(boundary, b);
          on.fill({ego_point(a, da - half_width), ego_point(a, da + half_width), ego_point(b, db + half_width),
                   ego_point(b, db - half_width)},
                  paint_colour, cv::LINE_AA);
        }
      }
    }
  };
  draw_markings(painter, paint, dots);
  if (paint_over) {
    paint_alpha = cv::Mat::zeros(image.size(), CV_8UC1);
    Painter alpha_painter(paint_alpha, camera_, z_near);
    draw_markings(alpha_painter, cv::Scalar(255), cv::Scalar(255));
  }

  // Shadow bands across the road (e.g. overpasses, trees): darken what lies inside.
  cv::Mat shadow_mask;
  const double left = -shoulder_width, right_extra = shoulder_width;
  for (std::int64_t cell = static_cast<std::int64_t>(std::floor(s_begin / kShadowCell));
       cell <= static_cast<std::int64_t>(std::floor(s_end / kShadowCell)); ++cell) {
    const std::uint64_t h = mix(shadow_seed_, cell);
    if (unit(h) >= params_.shadow_probability) continue;
    const double a = cell * kShadowCell + unit(mix(h, 1)) * 0.7 * kShadowCell;
    const double b = a + 4.0 + unit(mix(h, 2)) * 12.0;
    if (shadow_mask.empty()) shadow_mask = cv::Mat::zeros(image.size(), CV_8UC1);
    Painter mask_painter(shadow_mask, camera_, z_near);
    const double right_a = road.boundary_offset(road.lane_count_at(a), a) + right_extra;
    const double right_b = road.boundary_offset(road.lane_count_at(b), b) + right_extra;
    for (double s = a; s < b; s += 4.0) {
      const double e = std::min(b, s + 4.0);
      mask_painter.fill({ego_point(s, left), ego_point(s, right_a), ego_point(e, right_b), ego_point(e, left)},
                        cv::Scalar(255));
    }
  }
  if (!shadow_mask.empty()) {
    cv::Mat darker;
    image.convertTo(darker, -1, params_.shadow_strength);
    darker.copyTo(image, shadow_mask);
    if (occluders) {
      bare_road.convertTo(darker, -1, params_.shadow_strength);
      darker.copyTo(bare_road, shadow_mask);
    }
  }
  if (paint_over) painted_road = image.clone();

  // Vehicles: shadow patch, then the visible faces of a box, far to near.
  std::vector<EgoFrameVehicle> vehicles = world.vehicles_in_ego_frame(params_.max_distance);
  std::erase_if(vehicles, [&](const EgoFrameVehicle& v) { return v.position.y() + 0.5 * v.length < z_near; });
  const Eigen::Vector2d camera_xz(ex.lateral_offset, ex.forward_offset);
  std::sort(vehicles.begin(), vehicles.end(), [&](const EgoFrameVehicle& a, const EgoFrameVehicle& b) {
    const double da = (a.position - camera_xz).norm(), db = (b.position - camera_xz).norm();
    return da != db ? da > db : a.id < b.id;
  });
  const Point3 camera_position(ex.lateral_offset, ex.forward_offset, ex.height);
  // Image boxes: label mask (0 = no vehicle, k + 1 = vehicles[k]) and a scratch silhouette mask.
  cv::Mat labels, silhouette;
  std::optional<Painter> label_painter, silhouette_painter;
  std::vector<std::optional<RenderedVehicle>> boxes;
  if (rendered) {
    rendered->clear();
    labels = cv::Mat::zeros(image.size(), CV_16UC1);
    silhouette = cv::Mat::zeros(image.size(), CV_8UC1);
    label_painter.emplace(labels, camera_, z_near);
    silhouette_painter.emplace(silhouette, camera_, z_near);
    boxes.resize(vehicles.size());
  }
  cv::Mat occluder_mask;
  std::optional<Painter> occluder_painter;
  if (occluders) {
    occluder_mask = cv::Mat::zeros(image.size(), CV_8UC1);
    occluder_painter.emplace(occluder_mask, camera_, z_near);
  }
  const cv::Rect image_rect(0, 0, image.cols, image.rows);
  for (std::size_t index = 0; index < vehicles.size(); ++index) {
    const EgoFrameVehicle& v = vehicles[index];
    const Eigen::Vector2d f(-std::sin(v.heading), std::cos(v.heading));  // forward in (x, z)
    const Eigen::Vector2d r(std::cos(v.heading), std::sin(v.heading));   // right in (x, z)
    auto corner = [&](double along, double across, double height) {
      const Eigen::Vector2d p = v.position + along * f + across * r;
      return Point3(p.x(), p.y(), height);
    };
    const double hl = 0.5 * v.length, hw = 0.5 * v.width, h = v.height;
    const std::vector<Point3> shadow_patch{corner(-hl - 0.3, -hw - 0.2, 0), corner(-hl - 0.3, hw + 0.2, 0),
                                           corner(hl + 0.3, hw + 0.2, 0), corner(hl + 0.3, -hw - 0.2, 0)};
    if (params_.diagnostic_vehicle_shadow && !occluders) painter.fill(shadow_patch, grey(35));
    if (rendered) label_painter->fill(shadow_patch, cv::Scalar(0));
    const bool truck = v.object_class == ObjectClass::kTruck;
    const cv::Scalar body = truck ? grey(unit(mix(v.id, 9)) < 0.5 ? 225 : 185)
                                  : kCarColours[static_cast<std::size_t>(mix(v.id, 8) % kCarColours.size())];
    struct Face {
      std::vector<Point3> corners;
      Eigen::Vector3d normal;
      double shade;
    };
    const Eigen::Vector3d fn(f.x(), f.y(), 0), rn(r.x(), r.y(), 0);
    const std::array<Face, 5> faces{
        Face{{corner(-hl, -hw, 0), corner(-hl, hw, 0), corner(-hl, hw, h), corner(-hl, -hw, h)}, -fn, 0.85},  // rear
        Face{{corner(hl, -hw, 0), corner(hl, hw, 0), corner(hl, hw, h), corner(hl, -hw, h)}, fn, 0.9},       // front
        Face{{corner(-hl, -hw, 0), corner(hl, -hw, 0), corner(hl, -hw, h), corner(-hl, -hw, h)}, -rn, 0.62},  // left
        Face{{corner(-hl, hw, 0), corner(hl, hw, 0), corner(hl, hw, h), corner(-hl, hw, h)}, rn, 0.62},       // right
        Face{{corner(-hl, -hw, h), corner(-hl, hw, h), corner(hl, hw, h), corner(hl, -hw, h)}, Eigen::Vector3d(0, 0, 1), 1.05},
    };
    for (std::size_t k = 0; k < faces.size(); ++k) {
      const Face& face = faces[k];
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for (const Point3& c : face.corners) centre += c;
      centre /= 4.0;
      if (face.normal.dot(camera_position - centre) <= 0.0) continue;  // faces away from the camera
      if (occluders) {
        occluder_painter->fill(face.corners, cv::Scalar(255));
      } else {
        painter.fill(face.corners, scaled(body, face.shade));
      }
      if (rendered) {
        label_painter->fill(face.corners, cv::Scalar(static_cast<double>(index + 1)));
        silhouette_painter->fill(face.corners, cv::Scalar(255));
      }
      if (k != 0 || occluders) continue;
      // Rear details: bumper, rear window (cars), tail lights.
      auto on_rear = [&](double u0, double u1, double t0, double t1) {
        // u across (0 = left, 1 = right), t up (0 = ground, 1 = roof).
        return std::vector<Point3>{corner(-hl - 0.01, -hw + 2 * hw * u0, t0 * h), corner(-hl - 0.01, -hw + 2 * hw * u1, t0 * h),
                                   corner(-hl - 0.01, -hw + 2 * hw * u1, t1 * h), corner(-hl - 0.01, -hw + 2 * hw * u0, t1 * h)};
      };
      painter.fill(on_rear(0.0, 1.0, 0.0, 0.22), grey(30));
      if (!truck) painter.fill(on_rear(0.12, 0.88, 0.58, 0.9), cv::Scalar(45, 35, 30));
      const cv::Scalar light(40, 30, 210);
      painter.fill(on_rear(0.04, 0.2, truck ? 0.12 : 0.42, truck ? 0.2 : 0.54), light);
      painter.fill(on_rear(0.8, 0.96, truck ? 0.12 : 0.42, truck ? 0.2 : 0.54), light);
    }
    if (!rendered) continue;
    // The box: every vertex of the six faces clipped in front of the camera, projected.
    double u_min = 1e9, u_max = -1e9, v_min = 1e9, v_max = -1e9;
    bool any = false;
    std::vector<cv::Point2f> outline;  // every projected vertex; their hull is the silhouette
    const std::array<std::vector<Point3>, 2> caps{
        std::vector<Point3>{corner(-hl, -hw, 0), corner(-hl, hw, 0), corner(hl, hw, 0), corner(hl, -hw, 0)},
        std::vector<Point3>{corner(-hl, -hw, h), corner(-hl, hw, h), corner(hl, hw, h), corner(hl, -hw, h)}};
    auto extend = [&](const std::vector<Point3>& polygon) {
      for (const Point3& p : clip_near(polygon, z_near)) {
        const auto uv = camera_.project(p.x(), p.y(), p.z());
        if (!uv) continue;
        any = true;
        outline.emplace_back(static_cast<float>(std::clamp(uv->x(), -1e5, 1e5)),
                             static_cast<float>(std::clamp(uv->y(), -1e5, 1e5)));
        u_min = std::min(u_min, uv->x());
        u_max = std::max(u_max, uv->x());
        v_min = std::min(v_min, uv->y());
        v_max = std::max(v_max, uv->y());
      }
    };
    for (const Face& face : faces) extend(face.corners);
    for (const auto& cap : caps) extend(cap);
    if (!any) continue;
    const double box_left = std::max(u_min, 0.0), box_right = std::min(u_max, static_cast<double>(image.cols));
    const double box_top = std::max(v_min, 0.0), box_bottom = std::min(v_max, static_cast<double>(image.rows));
    if (box_right <= box_left || box_bottom <= box_top) continue;
    RenderedVehicle out;
    out.id = v.id;
    out.box.left_px = box_left;
    out.box.top_px = box_top;
    out.box.width_px = box_right - box_left;
    out.box.height_px = box_bottom - box_top;
    // Rasterised pixels may reach one pixel past the exact outline; count a slightly wider window.
    const cv::Rect window = cv::Rect(cv::Point(static_cast<int>(std::floor(box_left)) - 2, static_cast<int>(std::floor(box_top)) - 2),
                                     cv::Point(static_cast<int>(std::ceil(box_right)) + 2, static_cast<int>(std::ceil(box_bottom)) + 2)) &
                            image_rect;
    cv::Mat area = silhouette(window);
    out.silhouette_pixels = cv::countNonZero(area);
    area.setTo(0);
    // Share of the whole silhouette inside the image (a vehicle cut by the image edge is partly
    // invisible, as in the hand-made boxes of udacity-clips/gt).
    std::vector<cv::Point2f> hull, inside;
    cv::convexHull(outline, hull);
    const std::vector<cv::Point2f> frame{{0.0f, 0.0f}, {static_cast<float>(image.cols), 0.0f},
                                         {static_cast<float>(image.cols), static_cast<float>(image.rows)},
                                         {0.0f, static_cast<float>(image.rows)}};
    const double hull_area = cv::contourArea(hull);
    const double inside_area = hull.size() >= 3 ? cv::intersectConvexConvex(hull, frame, inside, true) : 0.0;
    out.in_image_fraction = hull_area > 0.0 ? std::clamp(inside_area / hull_area, 0.0, 1.0) : 0.0;
    boxes[index] = out;
  }

  if (occluders) bare_road.copyTo(image, occluder_mask);
  if (paint_over) {
    // The painted road over whatever was drawn, weighted by the paint's (anti-aliased) coverage.
    for (int row = 0; row < image.rows; ++row) {
      const std::uint8_t* a = paint_alpha.ptr<std::uint8_t>(row);
      const cv::Vec3b* road_px = painted_road.ptr<cv::Vec3b>(row);
      cv::Vec3b* px = image.ptr<cv::Vec3b>(row);
      for (int col = 0; col < image.cols; ++col) {
        if (a[col] == 0) continue;
        const double w = a[col] / 255.0;
        for (int c = 0; c < 3; ++c) px[col][c] = cv::saturate_cast<std::uint8_t>(w * road_px[col][c] + (1.0 - w) * px[col][c]);
      }
    }
  }

  if (rendered) {
    std::vector<int> visible(vehicles.size() + 1, 0);
    for (int row = 0; row < labels.rows; ++row) {
      const std::uint16_t* p = labels.ptr<std::uint16_t>(row);
      for (int col = 0; col < labels.cols; ++col) ++visible[p[col]];
    }
    for (std::size_t index = 0; index < boxes.size(); ++index) {
      if (!boxes[index]) continue;
      RenderedVehicle& r = *boxes[index];
      const double uncovered =
          r.silhouette_pixels > 0 ? std::min(1.0, static_cast<double>(visible[index + 1]) / r.silhouette_pixels) : 0.0;
      r.box.visible_fraction = uncovered * r.in_image_fraction;
      rendered->push_back(r);
    }
  }

  // Lighting: per-frame gain and offset, fixed grain and fresh pixel noise, in one saturating pass.
  const double gain = 1.0 + noise_rng_.gaussian(params_.contrast_jitter);
  const double offset = noise_rng_.gaussian(params_.brightness_jitter);
  const int dx = noise_rng_.uniform(0, kNoiseMargin), dy = noise_rng_.uniform(0, kNoiseMargin);
  cv::Mat work;
  image.convertTo(work, CV_16SC3);
  work += texture_;
  if (params_.pixel_noise > 0.0) work += noise_bank_(cv::Rect(dx, dy, image.cols, image.rows));
  work.convertTo(image, CV_8UC3, gain, offset);
  return image;
}

}  // namespace surround::sim
