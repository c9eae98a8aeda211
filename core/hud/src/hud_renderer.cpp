#include "surround/hud/hud_renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "drawing.hpp"
#include "surround/fusion/vehicle_fusion.hpp"

namespace surround::hud {
namespace {

constexpr double kMetresPerSecondToKmh = 3.6;
constexpr double kDashLengthM = 3.0;         // [m] of a drawn dash in the panel (a display pattern, not the road's)
constexpr double kDashPeriodM = 12.0;        // [m] dash plus gap
constexpr double kDotSpacingM = 2.0;         // [m] between Botts' dots in the panel
constexpr double kImageDashPx = 18.0;        // [px] dash and gap along an image polyline
constexpr double kImageDotSpacingPx = 14.0;  // [px]
constexpr double kLaneSampleStep = 1.0;      // [m] between sampled points of a clothoid
constexpr double kRecommendationLaneOffset = 3.6;  // [m] length of the recommendation arrow: about one lane

const cv::Scalar kPlaceholderColor(32, 32, 32);
const cv::Scalar kPanelBackground(28, 28, 28);
const cv::Scalar kGridColor(70, 70, 70);
const cv::Scalar kGridTextColor(140, 140, 140);
const cv::Scalar kEgoColor(235, 235, 235);
const cv::Scalar kLaneMarkingColor(230, 230, 230);
const cv::Scalar kTruthColor(255, 255, 255);
const cv::Scalar kTextColor(240, 240, 240);
const cv::Scalar kWarningColor(60, 60, 255);
const cv::Scalar kValidRecommendationColor(80, 230, 80);
const cv::Scalar kDetectionColor(0, 215, 255);  // amber: raw camera detections, before any tracking

// The four ground corners of an oriented rectangle centred at (x, z) with heading h (CCW):
// forward = (-sin h, cos h), right = (cos h, sin h).
std::array<Eigen::Vector2d, 4> footprint(const Eigen::Vector2d& centre, double heading, double width, double length) {
  const Eigen::Vector2d forward(-std::sin(heading), std::cos(heading));
  const Eigen::Vector2d right(std::cos(heading), std::sin(heading));
  const Eigen::Vector2d f = forward * (length / 2.0), r = right * (width / 2.0);
  return {centre - f - r, centre - f + r, centre + f + r,
          centre + f - r};  // rear-left, rear-right, front-right, front-left
}

// Overlays the drawing `draw` at opacity alpha: blending a copy keeps the code simple and is
// cheap at HUD sizes.
template <typename Draw>
void draw_translucent(cv::Mat& image, double alpha, Draw draw) {
  cv::Mat overlay = image.clone();
  draw(overlay);
  cv::addWeighted(overlay, alpha, image, 1.0 - alpha, 0.0, image);
}

std::string format(const char* fmt, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, a);
  return buf;
}

const char* side_name(Side s) { return s == Side::kLeft ? "L" : "R"; }

constexpr int kVehicleBoxThicknessPx = 3;  // [px] camera vehicles (thick) over raw detections (1 px)

bool is_vehicle_track(const PerceptionResult& r, std::int32_t image_track_id) {
  if (image_track_id < 0) return false;
  for (const ImageVehicle& v : r.vehicles) {
    if (v.track_id == image_track_id) return true;
  }
  return false;
}

// Camera-tracked vehicles (seed Fig. 5.2): thick boxes in their lane's colour, with the image track
// id, the lane and, when fused, the radar/lidar track id. Boxes are in the image's pixels.
void draw_vehicles(cv::Mat& view, const PerceptionResult& r) {
  for (const ImageVehicle& v : r.vehicles) {
    const cv::Scalar color = lane_color(v.lane_index);
    const cv::Rect box(cvRound(v.left_px), cvRound(v.top_px), cvRound(v.width_px), cvRound(v.height_px));
    cv::rectangle(view, box, color, kVehicleBoxThicknessPx, cv::LINE_8);
    std::string lane = v.lane_index == kLaneUnknown ? "?" : std::to_string(v.lane_index);
    if (v.lane_index > 0 && v.lane_index != kLaneUnknown) lane = "+" + lane;
    std::string label = "#" + std::to_string(v.track_id) + " lane " + lane;
    if (v.fused_track_id >= 0) label += " r" + std::to_string(v.fused_track_id);
    detail::draw_label(view, label, {box.x, box.y - 4}, 0.4, color);
  }
}

// The panel and 3D-box label of a track: camera-only tracks say so instead of their large id.
std::string track_name(const TrackedObject& t) {
  if (t.track_id >= fusion::kCameraTrackIdBase) return "cam#" + std::to_string(t.track_id - fusion::kCameraTrackIdBase);
  return "#" + std::to_string(t.track_id);
}

}  // namespace

cv::Scalar lane_color(int lane_index) {
  if (lane_index == kLaneUnknown) return {150, 150, 150};          // grey
  if (lane_index == 0) return {0, 0, 255};                         // ego lane: red
  if (lane_index == -1) return {255, 140, 0};                      // left: blue
  if (lane_index == 1) return {0, 210, 0};                         // right: green
  if (lane_index <= -2 && lane_index > -10) return {255, 0, 255};  // farther left: magenta
  if (lane_index >= 2 && lane_index < 10) return {255, 255, 0};    // farther right: cyan (amber is raw detections)
  return {150, 150, 150};
}

std::string recommendation_text(const Recommendation& r) {
  if (!r.valid) return "blocked";
  char buf[64];
  std::snprintf(buf, sizeof buf, "a=%+.1f m/s^2 t=%.1f s", r.acceleration, r.timing);
  return buf;
}

HudRenderer::HudRenderer(HudParams params, std::optional<camera::PinholeCamera> camera)
    : params_(std::move(params)), camera_(std::move(camera)) {}

cv::Size HudRenderer::camera_view_size(const cv::Mat& camera_bgr) const {
  if (!camera_bgr.empty()) return camera_bgr.size();
  if (camera_) return {camera_->intrinsics().width_px, camera_->intrinsics().height_px};
  return {params_.placeholder_width_px, params_.placeholder_height_px};
}

cv::Point2d HudRenderer::panel_pixel(double x, double z, cv::Size camera_view) const {
  const double height = camera_view.height;
  const double px_per_m_z = height / (params_.panel_range_ahead + params_.panel_range_behind);
  const double px_per_m_x = (params_.panel_width_px / 2.0) / params_.panel_half_width;
  const double ego_row = params_.panel_range_ahead * px_per_m_z;
  return {camera_view.width + params_.panel_width_px / 2.0 + x * px_per_m_x, ego_row - z * px_per_m_z};
}

std::optional<cv::Point2d> HudRenderer::camera_pixel(double x, double z, double height, cv::Size camera_view) const {
  if (!camera_) return std::nullopt;
  const auto uv = camera_->project(x, z, height);
  if (!uv) return std::nullopt;
  // An image of another size than the calibration is taken to be a scaled copy of it.
  const double sx = static_cast<double>(camera_view.width) / camera_->intrinsics().width_px;
  const double sy = static_cast<double>(camera_view.height) / camera_->intrinsics().height_px;
  return cv::Point2d(uv->x() * sx, uv->y() * sy);
}

cv::Mat HudRenderer::render(const cv::Mat& camera_bgr, const PerceptionResult& result,
                            const std::vector<drive::VehicleTruth>* truth) const {
  const cv::Size view_size = camera_view_size(camera_bgr);
  cv::Mat out(view_size.height, view_size.width + params_.panel_width_px, CV_8UC3, kPanelBackground);
  cv::Mat view = out(cv::Rect(0, 0, view_size.width, view_size.height));
  if (camera_bgr.empty()) {
    view.setTo(kPlaceholderColor);
    cv::putText(view, "no camera image", {view.cols / 2 - 70, view.rows / 2}, cv::FONT_HERSHEY_SIMPLEX, 0.6,
                kGridTextColor, 1, cv::LINE_AA);
  } else if (camera_bgr.channels() == 1) {
    cv::cvtColor(camera_bgr, view, cv::COLOR_GRAY2BGR);
  } else if (camera_bgr.channels() == 4) {
    cv::cvtColor(camera_bgr, view, cv::COLOR_BGRA2BGR);
  } else {
    camera_bgr.convertTo(view, CV_8UC3);
  }
  draw_camera_view(view, result);
  draw_timings(view, result);
  cv::Mat panel = out(cv::Rect(view_size.width, 0, params_.panel_width_px, view_size.height));
  draw_panel(panel, result, truth);
  draw_header(out, result);
  return out;
}

void HudRenderer::draw_camera_view(cv::Mat& view, const PerceptionResult& result) const {
  const cv::Size size = view.size();
  // Lanes: the lane stage's own image polyline, else the clothoid projected with the camera.
  for (const LaneEstimate& lane : result.lanes) {
    const MarkingType marking = lane.boundary.marking;
    if (marking == MarkingType::kNotDetected) continue;
    std::vector<cv::Point2d> points;
    if (!lane.image_polyline.empty()) {
      for (const auto& p : lane.image_polyline) points.emplace_back(p.x(), p.y());
    } else {
      for (double z = params_.lane_near; z <= params_.lane_far + 1e-9; z += kLaneSampleStep) {
        if (auto uv = camera_pixel(lane_boundary_x(lane.boundary, z), z, 0.0, size)) points.push_back(*uv);
      }
    }
    const bool ego_boundary = std::abs(static_cast<int>(lane.boundary.position)) == 1;
    detail::draw_marking(view, points, marking, kLaneMarkingColor, ego_boundary ? 2 : 1, kImageDashPx,
                         kImageDotSpacingPx);
  }
  // Camera detections (image pixels of the frame they came from): thin amber boxes with the score;
  // a detection of a reported vehicle keeps its box but not its label (the vehicle's is drawn).
  for (const ImageDetection& d : result.detections) {
    const cv::Rect box(cvRound(d.left_px), cvRound(d.top_px), cvRound(d.width_px), cvRound(d.height_px));
    cv::rectangle(view, box, kDetectionColor, 1, cv::LINE_8);
    if (is_vehicle_track(result, d.track_id)) continue;
    const std::string track = d.track_id >= 0 ? " #" + std::to_string(d.track_id) : "";
    detail::draw_label(view, d.detector + track + format(" %.2f", d.score), {box.x, box.y + box.height + 12}, 0.35,
                       kDetectionColor);
  }
  if (!camera_) {
    draw_vehicles(view, result);
    return;
  }

  // Tracks far to near, so nearer boxes are drawn over farther ones.
  // A camera-only track of a vehicle drawn below is not drawn again as a 3D box (the panel shows it).
  std::vector<const TrackedObject*> tracks;
  for (const auto& t : result.tracks) {
    if (t.track_id >= fusion::kCameraTrackIdBase &&
        is_vehicle_track(result, static_cast<std::int32_t>(t.track_id - fusion::kCameraTrackIdBase)))
      continue;
    tracks.push_back(&t);
  }
  std::sort(tracks.begin(), tracks.end(),
            [](const TrackedObject* a, const TrackedObject* b) { return a->position.y() > b->position.y(); });

  struct Box {
    const TrackedObject* track;
    std::array<std::optional<cv::Point2d>, 8> corners;  // bottom 0..3, top 4..7
  };
  std::vector<Box> boxes;
  for (const TrackedObject* t : tracks) {
    Box box{t, {}};
    const auto ground = footprint(t->position, t->heading, t->width, t->length);
    bool any = false;
    for (int i = 0; i < 4; ++i) {
      box.corners[i] = camera_pixel(ground[i].x(), ground[i].y(), 0.0, size);
      if (params_.draw_boxes_3d)
        box.corners[i + 4] = camera_pixel(ground[i].x(), ground[i].y(), params_.box_height, size);
      any = any || box.corners[i].has_value();
    }
    if (any) boxes.push_back(box);
  }

  draw_translucent(view, params_.box_fill_alpha, [&](cv::Mat& overlay) {
    for (const Box& box : boxes) {
      std::vector<cv::Point2f> visible;
      for (const auto& c : box.corners) {
        if (c) visible.emplace_back(static_cast<float>(c->x), static_cast<float>(c->y));
      }
      if (visible.size() < 3) continue;
      std::vector<cv::Point2f> hull;
      cv::convexHull(visible, hull);
      std::vector<cv::Point> hull_px;
      for (const auto& p : hull) hull_px.emplace_back(cvRound(p.x), cvRound(p.y));
      cv::fillConvexPoly(overlay, hull_px, lane_color(box.track->lane_index), cv::LINE_AA);
    }
  });

  for (const Box& box : boxes) {
    const cv::Scalar color = lane_color(box.track->lane_index);
    const int thickness = box.track->confirmed ? 2 : 1;
    auto edge = [&](int a, int b) {
      if (box.corners[a] && box.corners[b])
        cv::line(view, *box.corners[a], *box.corners[b], color, thickness, cv::LINE_8);
    };
    for (int i = 0; i < 4; ++i) {
      edge(i, (i + 1) % 4);
      if (params_.draw_boxes_3d) {
        edge(i + 4, (i + 1) % 4 + 4);
        edge(i, i + 4);
      }
    }
    // Label above the box's highest projected corner.
    double top = size.height, left = size.width;
    for (const auto& c : box.corners) {
      if (!c) continue;
      top = std::min(top, c->y);
      left = std::min(left, c->x);
    }
    const double speed_kmh = box.track->velocity.norm() * kMetresPerSecondToKmh;
    const std::string label = track_name(*box.track) + " " + format("%.0f km/h", speed_kmh);
    detail::draw_label(view, label, {cvRound(left), cvRound(top) - 4}, 0.4, color);
  }
  draw_vehicles(view, result);  // over the tracks' boxes
}

void HudRenderer::draw_panel(cv::Mat& panel, const PerceptionResult& result,
                             const std::vector<drive::VehicleTruth>* truth) const {
  const cv::Size view_size(0, panel.rows);  // local coordinates: the panel starts at column 0
  auto to_px = [&](double x, double z) { return panel_pixel(x, z, view_size); };
  auto to_points = [&](const auto& corners) {
    std::vector<cv::Point> pts;
    for (const auto& c : corners) pts.emplace_back(cvRound(to_px(c.x(), c.y()).x), cvRound(to_px(c.x(), c.y()).y));
    return pts;
  };
  panel.setTo(kPanelBackground);

  // Drivability cells, green (P(D) = 1) to red (P(D) = 0), under everything else.
  if (!result.cells.empty()) {
    draw_translucent(panel, params_.cell_alpha, [&](cv::Mat& overlay) {
      for (const DrivabilityCell& cell : result.cells) {
        const double p = std::clamp(cell.probability_drivable, 0.0, 1.0);
        cv::fillConvexPoly(overlay, to_points(cell.corners), cv::Scalar(0, 255.0 * p, 255.0 * (1.0 - p)), cv::LINE_AA);
      }
    });
  }

  // Metric grid every grid_spacing metres, labelled by distance.
  const double g = params_.grid_spacing;
  for (double z = -std::floor(params_.panel_range_behind / g) * g; z <= params_.panel_range_ahead; z += g) {
    const int row = cvRound(to_px(0, z).y);
    cv::line(panel, {0, row}, {panel.cols - 1, row}, kGridColor, 1);
    cv::putText(panel, format("%.0f m", z), {3, row - 3}, cv::FONT_HERSHEY_SIMPLEX, 0.35, kGridTextColor, 1,
                cv::LINE_AA);
  }
  for (double x = -std::floor(params_.panel_half_width / g) * g; x <= params_.panel_half_width; x += g) {
    const int col = cvRound(to_px(x, 0).x);
    cv::line(panel, {col, 0}, {col, panel.rows - 1}, kGridColor, 1);
  }

  // Lane boundaries from behind to ahead.
  for (const LaneEstimate& lane : result.lanes) {
    if (lane.boundary.marking == MarkingType::kNotDetected) continue;
    const MarkingType marking = lane.boundary.marking;
    const bool ego_boundary = std::abs(static_cast<int>(lane.boundary.position)) == 1;
    const int thickness = ego_boundary ? 2 : 1;
    if (marking == MarkingType::kDashed) {
      // Dashes fixed to the road's metres, not the pixels, so they read as painted dashes.
      const double start = std::floor(-params_.panel_range_behind / kDashPeriodM) * kDashPeriodM;
      for (double z0 = start; z0 < params_.panel_range_ahead; z0 += kDashPeriodM) {
        std::vector<cv::Point2d> dash;
        for (double z = z0; z <= z0 + kDashLengthM + 1e-9; z += kDashLengthM / 3.0) {
          dash.push_back(to_px(lane_boundary_x(lane.boundary, z), z));
        }
        detail::draw_marking(panel, dash, MarkingType::kSolid, kLaneMarkingColor, thickness, 0, 0);
      }
    } else if (marking == MarkingType::kBottsDots) {
      for (double z = -params_.panel_range_behind; z <= params_.panel_range_ahead; z += kDotSpacingM) {
        cv::circle(panel, to_px(lane_boundary_x(lane.boundary, z), z), thickness, kLaneMarkingColor, cv::FILLED,
                   cv::LINE_AA);
      }
    } else {
      std::vector<cv::Point2d> line;
      for (double z = -params_.panel_range_behind; z <= params_.panel_range_ahead + 1e-9; z += kLaneSampleStep) {
        line.push_back(to_px(lane_boundary_x(lane.boundary, z), z));
      }
      detail::draw_marking(panel, line, MarkingType::kSolid, kLaneMarkingColor, thickness, 0, 0);
    }
  }

  // The ego car: rear axle at the origin.
  const double ego_rear = -params_.ego_rear_overhang;
  const Eigen::Vector2d ego_centre(0.0, ego_rear + params_.ego_length / 2.0);
  cv::fillConvexPoly(panel, to_points(footprint(ego_centre, 0.0, params_.ego_width, params_.ego_length)), kEgoColor,
                     cv::LINE_AA);

  // Tracks: oriented rectangles in their lane colour with a velocity arrow.
  for (const TrackedObject& t : result.tracks) {
    const cv::Scalar color = lane_color(t.lane_index);
    const auto corners = to_points(footprint(t.position, t.heading, t.width, t.length));
    cv::fillConvexPoly(panel, corners, color, cv::LINE_8);
    cv::polylines(panel, corners, true, kTextColor, 1, cv::LINE_AA);
    const cv::Point2d from = to_px(t.position.x(), t.position.y());
    const Eigen::Vector2d tip = t.position + t.velocity * params_.velocity_arrow_time;
    const cv::Point2d to = to_px(tip.x(), tip.y());
    if (cv::norm(to - from) >= 2.0) cv::arrowedLine(panel, from, to, kTextColor, 1, cv::LINE_AA, 0, 0.2);
    const std::string name =
        t.track_id >= fusion::kCameraTrackIdBase ? "c" + std::to_string(t.track_id - fusion::kCameraTrackIdBase)
                                                 : std::to_string(t.track_id);
    cv::putText(panel, name, corners[2] + cv::Point(3, 0), cv::FONT_HERSHEY_SIMPLEX, 0.35,
                kTextColor, 1, cv::LINE_AA);
  }

  if (truth) {
    for (const drive::VehicleTruth& v : *truth) {
      cv::polylines(panel, to_points(footprint(v.position, v.heading, v.width, v.length)), true, kTruthColor, 1,
                    cv::LINE_AA);
    }
  }

  // Recommendations: per side an arrow from the ego car toward the target lane, with the advice.
  int text_row = panel.rows - 10;
  for (const Recommendation& r : result.recommendations) {
    const double direction = r.side == Side::kLeft ? -1.0 : 1.0;
    const cv::Scalar color = r.valid ? kValidRecommendationColor : kWarningColor;
    const cv::Point2d from = to_px(direction * params_.ego_width / 2.0, ego_centre.y());
    const cv::Point2d to = to_px(direction * kRecommendationLaneOffset, ego_centre.y() + params_.ego_length);
    cv::arrowedLine(panel, from, to, color, 2, cv::LINE_AA, 0, 0.3);
    const std::string kind = r.kind == ManeuverKind::kMerge ? "merge" : "change";
    detail::draw_label(panel, std::string(side_name(r.side)) + " " + kind + ": " + recommendation_text(r),
                       {6, text_row}, 0.4, color);
    text_row -= 18;
  }
}

void HudRenderer::draw_header(cv::Mat& image, const PerceptionResult& result) const {
  char header[160];
  std::snprintf(header, sizeof header, "t=%.3f s  frame %llu  ego %.1f km/h  tracks %zu  dropped %llu",
                ns_to_seconds(result.timestamp_ns), static_cast<unsigned long long>(result.frame_index),
                result.ego_speed * kMetresPerSecondToKmh, result.tracks.size(),
                static_cast<unsigned long long>(result.dropped_frames_total));
  draw_translucent(image, 0.6, [](cv::Mat& overlay) {
    cv::rectangle(overlay, cv::Rect(0, 0, overlay.cols, 20), cv::Scalar(0, 0, 0), cv::FILLED);
  });
  cv::putText(image, header, {6, 14}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kTextColor, 1, cv::LINE_AA);
  if (result.dropped) {
    cv::putText(image, "DROPPED", {image.cols - 80, 14}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kWarningColor, 1, cv::LINE_AA);
  }
}

void HudRenderer::draw_timings(cv::Mat& view, const PerceptionResult& result) const {
  // Small, along the bottom of the camera view (drawing into the view clips at its edge).
  std::string timings;
  for (const StageTiming& s : result.timings) {
    timings += (timings.empty() ? "" : "  ") + s.stage + " " + format("%.1f ms", s.duration * 1e3);
  }
  if (!timings.empty()) {
    cv::putText(view, timings, {6, view.rows - 6}, cv::FONT_HERSHEY_SIMPLEX, 0.35, kTextColor, 1, cv::LINE_AA);
  }
}

}  // namespace surround::hud
