#include "surround/fusion_eval/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "surround/datasets/pipeline_frames.hpp"

namespace surround::fusion_eval {
namespace {

double abs_seconds(TimestampNs a, TimestampNs b) { return std::abs(ns_to_seconds(a - b)); }

// The ground-truth frame nearest t, or nullptr when none is within max_skew [s].
const drive::GroundTruthFrame* nearest_truth(const std::vector<drive::GroundTruthFrame>& truth, TimestampNs t,
                                             double max_skew) {
  auto it = std::lower_bound(truth.begin(), truth.end(), t,
                             [](const drive::GroundTruthFrame& f, TimestampNs v) { return f.timestamp_ns < v; });
  const drive::GroundTruthFrame* best = nullptr;
  if (it != truth.end()) best = &*it;
  if (it != truth.begin()) {
    const auto& before = *std::prev(it);
    if (!best || abs_seconds(before.timestamp_ns, t) < abs_seconds(best->timestamp_ns, t)) best = &before;
  }
  if (best && abs_seconds(best->timestamp_ns, t) > max_skew) return nullptr;
  return best;
}

eval::EvalBox box_of(const ImageVehicle& v) {
  eval::EvalBox b;
  b.id = v.track_id;
  b.left_px = v.left_px;
  b.top_px = v.top_px;
  b.width_px = v.width_px;
  b.height_px = v.height_px;
  return b;
}

const char* position_name(BoundaryPosition p) {
  switch (p) {
    case BoundaryPosition::kLeftOfLeftLane: return "left_of_left_lane";
    case BoundaryPosition::kEgoLeft: return "ego_left";
    case BoundaryPosition::kEgoRight: return "ego_right";
    case BoundaryPosition::kRightOfRightLane: return "right_of_right_lane";
  }
  return "unknown";
}

}  // namespace

Status validate(const EvalOptions& o) {
  auto bad = [](const std::string& key, double v, const std::string& range) {
    return invalid_argument("fusion_eval." + key + " = " + std::to_string(v) + " is out of range: allowed " + range);
  };
  if (!(o.max_truth_skew >= 0.0 && o.max_truth_skew <= 1.0)) return bad("max_truth_skew", o.max_truth_skew, "[0, 1] s");
  if (!(o.warm_up >= 0.0 && o.warm_up <= 3600.0)) return bad("warm_up", o.warm_up, "[0, 3600] s");
  if (!(o.min_visible_fraction >= 0.0 && o.min_visible_fraction <= 1.0)) {
    return bad("min_visible_fraction", o.min_visible_fraction, "[0, 1]");
  }
  if (!(o.min_height_px >= 0.0 && o.min_height_px <= 10000.0)) return bad("min_height_px", o.min_height_px, "[0, 10000] px");
  if (!(o.min_iou > 0.0 && o.min_iou <= 1.0)) return bad("min_iou", o.min_iou, "(0, 1]");
  return Status::ok_status();
}

void FrameScorer::add(int frame_1based, const PerceptionResult& result, const drive::GroundTruthFrame& truth,
                      const pipeline::LaneMaskReport* mask) {
  ++partial_.frames_scored;
  partial_.vehicles_reported += static_cast<int>(result.vehicles.size());
  partial_.detections_reported += static_cast<int>(result.detections.size());

  // Tracking: the camera vehicles against every truth box (small or hidden ones are don't care).
  eval::BoxFrame frame;
  frame.frame = frame_1based;
  for (const ImageVehicle& v : result.vehicles) frame.tracks.push_back(box_of(v));
  std::vector<const drive::VehicleTruth*> must;  // must-detect truth, index-aligned with frame.truth
  for (const drive::VehicleTruth& v : truth.vehicles) {
    if (!v.image_box) continue;
    eval::EvalBox b;
    b.id = v.id;
    b.left_px = v.image_box->left_px;
    b.top_px = v.image_box->top_px;
    b.width_px = v.image_box->width_px;
    b.height_px = v.image_box->height_px;
    b.must_detect = v.image_box->visible_fraction >= options_.min_visible_fraction &&
                    v.image_box->height_px >= options_.min_height_px;
    frame.truth.push_back(b);
    must.push_back(&v);
  }

  // Lane assignment: each must-detect truth box and the vehicle overlapping it most (IoU >=
  // min_iou), one to one, greedily by IoU.
  struct Pair {
    double iou;
    std::size_t truth, vehicle;
  };
  std::vector<Pair> pairs;
  for (std::size_t t = 0; t < frame.truth.size(); ++t) {
    if (!frame.truth[t].must_detect) continue;
    for (std::size_t k = 0; k < frame.tracks.size(); ++k) {
      const double iou = eval::box_iou(frame.truth[t], frame.tracks[k]);
      if (iou >= options_.min_iou) pairs.push_back({iou, t, k});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.iou > b.iou; });
  std::vector<bool> truth_used(frame.truth.size(), false), vehicle_used(frame.tracks.size(), false);
  for (const Pair& p : pairs) {
    if (truth_used[p.truth] || vehicle_used[p.vehicle]) continue;
    truth_used[p.truth] = vehicle_used[p.vehicle] = true;
    const int truth_lane = must[p.truth]->lane_index;
    if (truth_lane < kMinLane || truth_lane > kMaxLane) continue;
    const int estimate = result.vehicles[p.vehicle].lane_index;
    const bool known = estimate >= kMinLane && estimate <= kMaxLane;
    LaneAssignment& la = partial_.lanes;
    ++la.counts[truth_lane - kMinLane][known ? estimate - kMinLane : kLaneCount];
    ++la.matched;
    if (!known) ++la.unknown;
    if (known && estimate == truth_lane) ++la.correct;
  }
  box_frames_.push_back(std::move(frame));

  // Lane positions, per boundary the truth holds.
  FrameLaneErrors frame_errors;
  frame_errors.frame = frame_1based;
  for (const LaneBoundary& gt : truth.boundaries) {
    BoundaryErrors& b = partial_.boundaries[gt.position];
    ++b.frames_with_truth;
    const LaneEstimate* est = nullptr;
    for (const LaneEstimate& e : result.lanes) {
      if (e.boundary.position == gt.position) est = &e;
    }
    if (!est) continue;
    ++b.frames_reported;
    auto& errors = frame_errors.error[gt.position];
    for (std::size_t i = 0; i < kLaneErrorDistances.size(); ++i) {
      const double z = kLaneErrorDistances[i];
      errors[i] = std::abs(lane_boundary_x(est->boundary, z) - lane_boundary_x(gt, z));
      ++b.at[i].samples;
      b.at[i].sum_abs += errors[i];
    }
  }
  partial_.lane_frames.push_back(std::move(frame_errors));

  if (mask) add_mask(*mask, truth);
}

void FrameScorer::add_mask(const pipeline::LaneMaskReport& mask, const drive::GroundTruthFrame& truth) {
  LaneMaskStats& m = partial_.lane_mask;
  ++m.frames;
  m.camera_boxes += static_cast<long>(mask.camera_boxes.size());
  m.object_boxes += static_cast<long>(mask.object_boxes.size());
  m.candidates += mask.candidates;
  m.candidates_on_vehicles += mask.candidates_on_vehicles;
  // Rasterise both unions on the region below mask_region_top_px_ of an image that holds every box.
  std::vector<cv::Rect2d> truth_boxes;
  for (const drive::VehicleTruth& v : truth.vehicles) {
    if (v.image_box && v.image_box->visible_fraction > 0.0) {
      truth_boxes.emplace_back(v.image_box->left_px, v.image_box->top_px, v.image_box->width_px, v.image_box->height_px);
    }
  }
  double right = 0.0, bottom = 0.0;  // [px]
  for (const std::vector<cv::Rect2d>* list : {&std::as_const(truth_boxes), &mask.camera_boxes, &mask.object_boxes}) {
    for (const cv::Rect2d& b : *list) {
      right = std::max(right, b.x + b.width);
      bottom = std::max(bottom, b.y + b.height);
    }
  }
  const int top = std::max(0, static_cast<int>(std::ceil(mask_region_top_px_)));
  const int rows = static_cast<int>(std::ceil(bottom)) - top, cols = static_cast<int>(std::ceil(right));
  if (rows <= 0 || cols <= 0) return;
  cv::Mat truth_mask = cv::Mat::zeros(rows, cols, CV_8UC1), lane_mask = cv::Mat::zeros(rows, cols, CV_8UC1);
  auto fill = [&](cv::Mat& image, const cv::Rect2d& b) {
    // A pixel is in a box when its centre is.
    const cv::Rect r(cv::Point(static_cast<int>(std::lround(b.x)), static_cast<int>(std::lround(b.y)) - top),
                     cv::Point(static_cast<int>(std::lround(b.x + b.width)), static_cast<int>(std::lround(b.y + b.height)) - top));
    const cv::Rect clipped = r & cv::Rect(0, 0, cols, rows);
    if (clipped.area() > 0) image(clipped).setTo(255);
  };
  for (const cv::Rect2d& b : truth_boxes) fill(truth_mask, b);
  for (const auto* list : {&mask.camera_boxes, &mask.object_boxes}) {
    for (const cv::Rect2d& b : *list) fill(lane_mask, b);
  }
  cv::Mat both, off;
  cv::bitwise_and(truth_mask, lane_mask, both);
  cv::bitwise_and(lane_mask, ~truth_mask, off);
  m.truth_pixels += cv::countNonZero(truth_mask);
  m.truth_pixels_masked += cv::countNonZero(both);
  m.mask_pixels += cv::countNonZero(lane_mask);
  m.mask_pixels_off_truth += cv::countNonZero(off);
}

Report FrameScorer::finish() const {
  Report r = partial_;
  eval::BoxEvalParams params;
  params.min_iou = options_.min_iou;
  r.tracking = eval::evaluate_box_tracking(box_frames_, params);
  return r;
}

Result<Report> evaluate_drive(const drive::Drive& drive, const EvalOptions& options) {
  SURROUND_RETURN_IF_ERROR(validate(options));
  if (drive.camera_frames.empty()) return invalid_argument("drive '" + drive.directory + "' has no camera frames");
  if (drive.ground_truth.empty()) return invalid_argument("drive '" + drive.directory + "' has no ground truth");
  const bool has_boxes = std::any_of(drive.ground_truth.begin(), drive.ground_truth.end(), [](const auto& f) {
    return std::any_of(f.vehicles.begin(), f.vehicles.end(), [](const auto& v) { return v.image_box.has_value(); });
  });
  if (!has_boxes) {
    return invalid_argument("drive '" + drive.directory +
                            "': its ground truth has no image boxes (write it again with this surround-sim)");
  }
  pipeline::PipelineParams params = options.pipeline;
  params.enable_map = false;  // not scored here; the map has its own evaluation (surround-eval-lcm)
  params.decode_camera = true;
  auto pipe = pipeline::Pipeline::create(params, drive.camera);
  if (!pipe.ok()) return pipe.status();

  std::vector<TimestampNs> times;
  times.reserve(drive.camera_frames.size());
  for (const drive::CameraFrame& f : drive.camera_frames) times.push_back(f.timestamp_ns);
  std::vector<pipeline::FrameInput> inputs = datasets::pipeline_frames(drive, times);

  FrameScorer scorer(options);
  if (drive.camera) scorer.set_mask_region_top(std::max(0.0, drive.camera->horizon_row_px()));
  std::map<std::string, double> stage_sum;  // [s]
  int frames = 0;
  const TimestampNs t0 = times.front();
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const drive::CameraFrame& cf = drive.camera_frames[i];
    const std::string name = "camera frame " + std::to_string(i) + " (" + cf.image_path + ")";
    auto image = drive::load_camera_image(cf);
    if (!image.ok()) return image.status().with_context(name);
    pipeline::FrameInput& in = inputs[i];
    in.camera = pipeline::CameraInput{cf.camera_id, {}, *image};
    auto result = (*pipe)->process(in);
    if (!result.ok()) return result.status().with_context(name);
    ++frames;
    for (const StageTiming& t : result->timings) stage_sum[t.stage] += t.duration;
    if (abs_seconds(cf.timestamp_ns, t0) < options.warm_up) continue;
    const drive::GroundTruthFrame* truth = nearest_truth(drive.ground_truth, cf.timestamp_ns, options.max_truth_skew);
    if (!truth) continue;
    const pipeline::LaneMaskReport mask = (*pipe)->last_lane_mask();
    scorer.add(static_cast<int>(i) + 1, *result, *truth, params.enable_lanes ? &mask : nullptr);
  }
  Report report = scorer.finish();
  report.frames = frames;
  for (const auto& [stage, sum] : stage_sum) {
    report.mean_stage_ms[stage] = 1e3 * sum / frames;
    report.mean_total_ms += 1e3 * sum / frames;
  }
  return report;
}

namespace {

nlohmann::json report_json(const Report& r) {
  using nlohmann::json;
  auto number = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  const eval::MotSummary& c = r.tracking.clear;
  json tracking = {{"mota", number(c.mota)},
                   {"motp_1_minus_iou", number(c.motp)},
                   {"mean_iou", number(r.tracking.mean_iou)},
                   {"idf1", number(c.identity.idf1)},
                   {"idp", number(c.identity.idp)},
                   {"idr", number(c.identity.idr)},
                   {"recall", number(c.recall)},
                   {"precision", number(c.precision)},
                   {"ground_truth", c.ground_truth_count},
                   {"matches", c.matches},
                   {"misses", c.misses},
                   {"false_positives", c.false_positives},
                   {"identity_switches", c.identity_switches},
                   {"fragmentations", c.fragmentations},
                   {"ignored_tracks", r.tracking.ignored_tracks},
                   {"mostly_tracked", c.mostly_tracked},
                   {"mostly_lost", c.mostly_lost},
                   {"unique_truth", c.unique_truth}};
  json confusion = json::object();
  for (int t = 0; t < kLaneCount; ++t) {
    json row = json::object();
    for (int e = 0; e <= kLaneCount; ++e) {
      row[e == kLaneCount ? std::string("unknown") : std::to_string(e + kMinLane)] = r.lanes.counts[t][e];
    }
    confusion[std::to_string(t + kMinLane)] = row;
  }
  json lanes = {{"matched", r.lanes.matched},
                {"correct", r.lanes.correct},
                {"unknown", r.lanes.unknown},
                {"accuracy", r.lanes.accuracy()},
                {"accuracy_when_known", r.lanes.accuracy_when_known()},
                {"confusion_truth_by_estimate", confusion}};
  json boundaries = json::object();
  for (const auto& [position, b] : r.boundaries) {
    json at = json::object();
    for (std::size_t i = 0; i < kLaneErrorDistances.size(); ++i) {
      at[std::to_string(static_cast<int>(kLaneErrorDistances[i])) + "m"] = {{"mae", number(b.at[i].mean_abs())},
                                                                             {"samples", b.at[i].samples}};
    }
    boundaries[position_name(position)] = {
        {"frames_with_truth", b.frames_with_truth}, {"frames_reported", b.frames_reported}, {"error", at}};
  }
  json timing = json::object();
  for (const auto& [stage, ms] : r.mean_stage_ms) timing[stage] = ms;
  const LaneMaskStats& m = r.lane_mask;
  auto per_frame = [&](long v) { return m.frames ? json(static_cast<double>(v) / m.frames) : json(nullptr); };
  auto share = [&](long part, long whole) { return whole ? json(static_cast<double>(part) / whole) : json(nullptr); };
  json lane_mask = {{"frames", m.frames},
                    {"camera_boxes_per_frame", per_frame(m.camera_boxes)},
                    {"object_boxes_per_frame", per_frame(m.object_boxes)},
                    {"candidates_per_frame", per_frame(m.candidates)},
                    {"candidates_removed_share", share(m.candidates_on_vehicles, m.candidates)},
                    {"truth_area_masked_share", share(m.truth_pixels_masked, m.truth_pixels)},
                    {"mask_area_off_truth_share", share(m.mask_pixels_off_truth, m.mask_pixels)},
                    {"truth_pixels_per_frame", per_frame(m.truth_pixels)},
                    {"mask_pixels_per_frame", per_frame(m.mask_pixels)}};
  json out = {{"frames", r.frames},
              {"frames_scored", r.frames_scored},
              {"vehicles_reported", r.vehicles_reported},
              {"detections_reported", r.detections_reported},
              {"tracking", tracking},
              {"lane_assignment", lanes},
              {"lane_error", boundaries},
              {"mean_stage_ms", timing},
              {"mean_total_ms", r.mean_total_ms},
              {"lane_mask", lane_mask}};
  return out;
}

}  // namespace

std::string to_json(const Report& r) { return report_json(r).dump(2) + "\n"; }

std::map<BoundaryPosition, std::array<CommonFrameErrors, kLaneErrorDistances.size()>> common_frame_errors(
    const Report& a, const Report& b) {
  std::map<BoundaryPosition, std::array<CommonFrameErrors, kLaneErrorDistances.size()>> out;
  std::map<int, const FrameLaneErrors*> b_frames;
  for (const FrameLaneErrors& f : b.lane_frames) b_frames[f.frame] = &f;
  for (const FrameLaneErrors& fa : a.lane_frames) {
    auto it = b_frames.find(fa.frame);
    if (it == b_frames.end()) continue;
    for (const auto& [position, ea] : fa.error) {
      auto eb = it->second->error.find(position);
      if (eb == it->second->error.end()) continue;
      auto& stats = out[position];
      for (std::size_t i = 0; i < kLaneErrorDistances.size(); ++i) {
        ++stats[i].frames;
        ++stats[i].a.samples;
        stats[i].a.sum_abs += ea[i];
        ++stats[i].b.samples;
        stats[i].b.sum_abs += eb->second[i];
      }
    }
  }
  return out;
}

std::string comparison_to_json(const Report& a, const std::string& name_a, const Report& b, const std::string& name_b) {
  using nlohmann::json;
  json common = json::object();
  for (const auto& [position, at] : common_frame_errors(a, b)) {
    json row = json::object();
    for (std::size_t i = 0; i < kLaneErrorDistances.size(); ++i) {
      const CommonFrameErrors& c = at[i];
      const double mb = c.b.mean_abs();
      row[std::to_string(static_cast<int>(kLaneErrorDistances[i])) + "m"] = {
          {"frames", c.frames},
          {"mae_" + name_a, c.a.mean_abs()},
          {"mae_" + name_b, mb},
          {"ratio", mb > 0.0 ? json(c.a.mean_abs() / mb) : json(nullptr)}};
    }
    common[position_name(position)] = row;
  }
  json out = {{name_a, report_json(a)}, {name_b, report_json(b)}, {"common_frames", common}};
  return out.dump(2) + "\n";
}

}  // namespace surround::fusion_eval
