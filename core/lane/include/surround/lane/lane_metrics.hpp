// Lane detection benchmarks' file formats and metrics: CULane (IoU of 30 px wide lanes) and
// TuSimple (point accuracy with a 20 px threshold).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "surround/common/status.hpp"

namespace surround::lane {

using ImageLane = std::vector<Eigen::Vector2d>;  // [px] (x, y) points along one lane

// --- CULane ------------------------------------------------------------------------------------
// One lane a line, "x1 y1 x2 y2 ..." in pixels. An empty file means no lanes.
Result<std::vector<ImageLane>> read_culane_lines(const std::string& path);
Status write_culane_lines(const std::string& path, const std::vector<ImageLane>& lanes);

// IoU of two lanes drawn as polylines `width_px` wide on a width x height canvas.
double culane_iou(const ImageLane& a, const ImageLane& b, int width, int height, int width_px = 30);

struct DetectionCounts {
  int true_positives = 0, false_positives = 0, false_negatives = 0;
  double precision() const;
  double recall() const;
  double f1() const;
  DetectionCounts& operator+=(const DetectionCounts& o);
};

// One-to-one matching maximising the number of pairs with IoU > threshold (then their summed IoU).
DetectionCounts culane_match(const std::vector<ImageLane>& predicted, const std::vector<ImageLane>& truth, int width,
                             int height, int width_px = 30, double iou_threshold = 0.5);

// The x of a lane at image row y, extrapolated linearly from its two nearest points.
double lane_x_at_row(const ImageLane& lane, double y);
// The two ego boundaries: the lanes whose x at the bottom row is nearest to the image centre on
// either side (at most two lanes, left first).
std::vector<ImageLane> ego_lanes(const std::vector<ImageLane>& lanes, int width, int height);

// Why a ground-truth ego lane was (not) matched: the CULane ego metric above, per truth lane.
enum class EgoLossCause {
  kMatched,          // a predicted ego lane on its side has IoU > threshold
  kNoPrediction,     // no predicted ego lane on its side (and none elsewhere matches it)
  kWrongSide,        // some predicted lane matches it (IoU > threshold) but is not the ego lane of its side
  kExtent,           // the side's prediction matches once resampled over the truth's rows (too short/long in y)
  kLateralOffset,    // ... matches once also shifted sideways by its median offset, which is <= width_px
  kFarShape,         // near half within `near_tolerance_px`, the far half off: curvature / far-end bend
  kWrongMarking,     // none of the above: the prediction follows another marking or a non-marking edge
  kSpurious,         // (predicted side only) a predicted ego lane on a side without a truth ego lane
};
const char* ego_loss_cause_name(EgoLossCause c);

struct EgoLaneDiagnosis {
  int side = 0;                       // 0 left, 1 right of the image centre at the bottom row
  bool has_truth = false, has_prediction = false;
  EgoLossCause cause = EgoLossCause::kNoPrediction;
  double iou = 0;                     // IoU of the side's predicted ego lane with the side's truth
  double best_iou_any = 0;            // best IoU of any predicted lane (ego or not) with the side's truth
  double pred_top_y = NAN, pred_bottom_y = NAN;    // [px] row range of the prediction
  double truth_top_y = NAN, truth_bottom_y = NAN;  // [px] row range of the truth
  double median_dx = NAN;             // [px] median of x_pred - x_truth over the common rows
  double near_dx = NAN, far_dx = NAN; // [px] mean |x_pred - x_truth| over the lower / upper half of the common rows
  double iou_resampled = NAN;         // IoU of the prediction resampled (extrapolated) over the truth's rows
  double iou_shifted = NAN;           // ... and then shifted by -median_dx
};

// One entry per side where a truth or a predicted ego lane exists (left first). Counterfactual
// tests in the order of the enum: resampling the prediction over the truth's rows (extent), then
// shifting it by its median offset (lateral), then the near/far split (far shape).
std::vector<EgoLaneDiagnosis> diagnose_ego_lanes(const std::vector<ImageLane>& predicted,
                                                 const std::vector<ImageLane>& truth, int width, int height,
                                                 int width_px = 30, double iou_threshold = 0.5,
                                                 double near_tolerance_px = 15.0);

// --- TuSimple ----------------------------------------------------------------------------------
struct TusimpleFrame {
  std::string raw_file;
  std::vector<double> h_samples;             // [px] rows
  std::vector<std::vector<double>> lanes;    // [px] x per h_sample, negative (-2) where absent
  double run_time_ms = 0;
};

Result<std::vector<TusimpleFrame>> read_tusimple_json_lines(const std::string& path);
std::string tusimple_json_line(const TusimpleFrame& frame);

struct TusimpleScore {
  double accuracy = 0;  // mean of the matched point accuracies
  double fp = 0;        // false positive rate
  double fn = 0;        // false negative rate
};

// TuSimple's LaneEval.bench for one image: a lane matches when at least 85 % of its points are
// within 20 px / cos(angle of the ground-truth lane).
TusimpleScore tusimple_frame_score(const std::vector<std::vector<double>>& predicted,
                                   const std::vector<std::vector<double>>& truth, const std::vector<double>& h_samples,
                                   double pixel_threshold = 20.0, double point_threshold = 0.85);

// Means over frames matched by raw_file. Errors name a predicted frame missing from the truth
// or a mismatched h_samples.
Result<TusimpleScore> tusimple_score(const std::vector<TusimpleFrame>& predicted,
                                     const std::vector<TusimpleFrame>& truth);

// x values of an image polyline at the given rows (linear interpolation; -2 outside its rows).
std::vector<double> sample_lane_at_rows(const ImageLane& lane, const std::vector<double>& rows);

}  // namespace surround::lane
