// Scores the camera path with its lane/vehicle integration (issue 6, seed section 5.5) on a drive
// with ground truth (a synthetic drive from surround-sim, whose ground truth holds every vehicle's
// image box and lane): the server's pipeline runs over every camera frame with the drive's CAN and
// radar/lidar scans, and each frame's PerceptionResult is compared with the truth:
//   - tracking quality of the camera vehicles (CLEAR MOT: MOTA, MOTP; IDF1) on image boxes,
//   - lane-level localization: the confusion matrix of lane indices (like the seed's Table 5.6),
//   - lane positions: the lateral error of each reported boundary at 10, 20 and 40 m (Table 5.2),
//   - processing time per pipeline stage (Table 5.7).
//
//   auto drive = surround::drive::read_drive("/tmp/dense-100");
//   fusion_eval::EvalOptions options;  options.pipeline = ...;  // detection enabled, a model
//   auto report = fusion_eval::evaluate_drive(*drive, options);
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "surround/common/perception_result.hpp"
#include "surround/common/status.hpp"
#include "surround/drive/drive.hpp"
#include "surround/eval/box_tracking_metrics.hpp"
#include "surround/pipeline/pipeline.hpp"

namespace surround::fusion_eval {

// Lane indices scored: -2..2 relative to the ego lane.
constexpr int kMinLane = -2;
constexpr int kMaxLane = 2;
constexpr int kLaneCount = kMaxLane - kMinLane + 1;
// The look-ahead distances of the seed's Table 5.2.
constexpr std::array<double, 3> kLaneErrorDistances = {10.0, 20.0, 40.0};  // [m]

struct EvalOptions {
  pipeline::PipelineParams pipeline;  // as the server runs it; the map and recommender are switched off
  double max_truth_skew = 0.02;       // [s] a camera frame is scored against truth this close in time
  double warm_up = 1.0;               // [s] from the first frame: processed, not scored
  // A truth box must be detected when at least this visible and this tall (MOTChallenge flag 1,
  // the rule of surround-sim --mot-gt); others are "don't care".
  double min_visible_fraction = 0.5;  // [-] in [0, 1]
  double min_height_px = 20.0;        // [px]
  double min_iou = 0.5;               // a vehicle matches a truth box at IoU >= this (Eq. 2.2)
};

// Ok, or INVALID_ARGUMENT naming the field.
Status validate(const EvalOptions& options);

struct ErrorStats {
  int samples = 0;
  double sum_abs = 0.0;  // [m]
  double mean_abs() const { return samples ? sum_abs / samples : 0.0; }
};

// One boundary position (ego left, ego right, ...): reported and scored frames and the error of
// its lateral position at kLaneErrorDistances, both boundaries evaluated with lane_boundary_x.
struct BoundaryErrors {
  int frames_with_truth = 0;
  int frames_reported = 0;
  std::array<ErrorStats, kLaneErrorDistances.size()> at{};
};

struct LaneAssignment {
  // counts[truth lane + 2][estimated lane + 2]; column kLaneCount = the estimate was unknown.
  std::array<std::array<int, kLaneCount + 1>, kLaneCount> counts{};
  int matched = 0;   // matched must-detect vehicles whose truth lane is in -2..2
  int correct = 0;   // ... whose estimated lane equals the truth
  int unknown = 0;   // ... whose estimate was kLaneUnknown
  double accuracy() const { return matched ? double(correct) / matched : 0.0; }
  // Accuracy among the matches with a known estimate.
  double accuracy_when_known() const { return matched - unknown > 0 ? double(correct) / (matched - unknown) : 0.0; }
};

// The lane stage's vehicle mask (seed 5.4.1) summed over the scored frames, and how well it covers
// the truth's vehicles: every truth box with any visible part (the boxes surround-eval-lanes
// --mask-vehicles truth gives the lane tracker), counted in pixels below `region_top_px` (the
// calibrated camera's horizon: lane markings lie below it).
struct LaneMaskStats {
  int frames = 0;                      // scored frames the lane stage ran on
  long camera_boxes = 0;               // boxes from the camera vehicles (summed over frames)
  long object_boxes = 0;               // boxes from the radar/lidar object tracks
  long candidates = 0;                 // marking candidates before the mask
  long candidates_on_vehicles = 0;     // ... removed by it
  long truth_pixels = 0;               // [px] in the union of the truth boxes
  long truth_pixels_masked = 0;        // [px] ... also in the union of the mask boxes
  long mask_pixels = 0;                // [px] in the union of the mask boxes
  long mask_pixels_off_truth = 0;      // [px] ... outside every truth box (road or paint removed needlessly)
};

// One scored frame's lateral error at kLaneErrorDistances per boundary, nullopt when the boundary
// was not reported (or the truth has none).
struct FrameLaneErrors {
  int frame = 0;  // 1-based camera frame index
  std::map<BoundaryPosition, std::array<double, kLaneErrorDistances.size()>> error;  // [m] |x_est - x_true|
};

struct Report {
  int frames = 0;         // camera frames processed
  int frames_scored = 0;  // ... with truth within max_truth_skew after the warm-up
  eval::BoxTrackingMetrics tracking;
  LaneAssignment lanes;
  std::map<BoundaryPosition, BoundaryErrors> boundaries;
  std::map<std::string, double> mean_stage_ms;  // [ms] mean per frame of each pipeline stage
  double mean_total_ms = 0.0;                   // [ms] sum of the stages, mean per frame
  int vehicles_reported = 0;                    // ImageVehicles over the scored frames
  int detections_reported = 0;                  // ImageDetections over the scored frames
  LaneMaskStats lane_mask;
  std::vector<FrameLaneErrors> lane_frames;     // every scored frame, in order
};

// Accumulates one frame's result against its truth (the pure scoring step of evaluate_drive).
class FrameScorer {
 public:
  explicit FrameScorer(const EvalOptions& options) : options_(options) {}
  // `mask`: the pipeline's lane mask of this frame (Pipeline::last_lane_mask), when the lane stage ran.
  void add(int frame_1based, const PerceptionResult& result, const drive::GroundTruthFrame& truth,
           const pipeline::LaneMaskReport* mask = nullptr);
  // Mask coverage counts only image rows at or below this one [px] (default 0: the whole image).
  void set_mask_region_top(double row_px) { mask_region_top_px_ = row_px; }
  // Tracking metrics over every frame added, and the report's counts.
  Report finish() const;

 private:
  void add_mask(const pipeline::LaneMaskReport& mask, const drive::GroundTruthFrame& truth);
  EvalOptions options_;
  double mask_region_top_px_ = 0.0;  // [px]
  std::vector<eval::BoxFrame> box_frames_;
  Report partial_;
};

// Runs the pipeline over every camera frame of the drive (in time order, with the CAN samples and
// scans up to each frame) and scores it. Errors: no camera frames, no ground truth, no image boxes
// in the ground truth (a drive written before they existed), an unreadable image, a pipeline error
// (each names the frame).
Result<Report> evaluate_drive(const drive::Drive& drive, const EvalOptions& options);

// The report as JSON (a single object; keys documented in docs/results.md).
std::string to_json(const Report& report);

// Lane error of two runs of the same drive (e.g. with and without the lane mask) on only the
// frames in which both report the boundary: per boundary and distance.
struct CommonFrameErrors {
  int frames = 0;      // frames both runs report the boundary in
  ErrorStats a, b;     // [m] errors of the first and second run on those frames
};
std::map<BoundaryPosition, std::array<CommonFrameErrors, kLaneErrorDistances.size()>> common_frame_errors(
    const Report& a, const Report& b);

// Two reports of one drive and their common-frame lane errors as one JSON object:
// {"<name_a>": report, "<name_b>": report, "common_frames": {boundary: {"10m": {frames, mae_<a>, mae_<b>, ratio}}}}.
std::string comparison_to_json(const Report& a, const std::string& name_a, const Report& b, const std::string& name_b);

}  // namespace surround::fusion_eval
