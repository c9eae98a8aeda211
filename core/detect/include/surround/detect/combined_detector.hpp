// Two detectors run as one (issue 5, session 5): a "big" model for the usual window sizes and a
// "small" model (a smaller HOG window, e.g. 32x24) that searches only windows narrower than the big
// model's window, optionally only in a band of rows (where small, distant vehicles can stand). Their
// detections are merged: union, then greedy NMS (DetectOptions::nms_iou), then the containment rule
// (DetectOptions::max_inside_fraction). Each part applies the score threshold and the ground gate
// itself (before its own NMS), so the merged list at a score threshold is the merged list of a
// lower-threshold run cut at that threshold (NMS commutes with a threshold), as at_score_threshold
// assumes.
#pragma once

#include <memory>
#include <opencv2/core.hpp>

#include "surround/common/status.hpp"
#include "surround/detect/vehicle_detector.hpp"

namespace surround::detect {

struct CombinedDetectorParams {
  // [px] widest window the small model searches; 0 = one pixel less than the big model's window
  // width. Otherwise >= the small model's window width.
  int small_max_width_px = 0;
  // [px] rows the small model searches (intersected with DetectOptions::search_region); an empty
  // rectangle = the whole search region. Only y and height are used (every column is searched).
  cv::Rect small_region;
  // [px] the small model searches only image columns [0, small_max_x_px) (with right-hand traffic
  // the oncoming carriageway, where the small distant vehicles beyond the median barrier are, lies
  // left of the ego lane); 0 = every column. >= 0.
  int small_max_x_px = 0;
  // The small model's detections need score >= max(DetectOptions::score_threshold, this), in [0, 1]:
  // a second threshold for a model whose scores are calibrated differently. 0 = the common one only.
  double small_min_score = 0.0;
  // How DetectOptions::ground_gate (when it is on) applies to the small model's detections. A
  // distant oncoming car beyond a median barrier shows only its upper part: its box's bottom is the
  // barrier's top, a few pixels below the horizon, not its contact with the road, so the gate's
  // width bound for that row rejects it (challenge_video_cut, horizon 448: 2 of 9 validation cars ->
  // 0 of 9 at <= 1 FP/frame). kFull: the whole gate (as before); kHorizonOnly: only "bottom below
  // the horizon" (GroundGateParams::horizon_only; the barrier is lower than the camera); kOff: none.
  enum class SmallGate { kFull, kHorizonOnly, kOff };
  SmallGate small_ground_gate = SmallGate::kFull;
};

// Checks the params against the two window sizes; the message names the field.
Status validate(const CombinedDetectorParams& params, cv::Size big_window_px, cv::Size small_window_px);

// The big detector gets the DetectOptions unchanged except max_inside_fraction (applied after the
// merge). The small one gets max_width_px = min(small_max_width_px, options.max_width_px if set),
// min_width_px unchanged, no upsample_region, search_region restricted to small_region's rows
// and to the columns left of small_max_x_px when set, and the ground gate as small_ground_gate says.
// name() = "<big>+<small>", window_size() = the big model's. Errors: kInvalidArgument (null
// detector or bad params, naming the field).
Result<std::unique_ptr<VehicleDetector>> create_combined_detector(std::unique_ptr<VehicleDetector> big,
                                                                   std::unique_ptr<VehicleDetector> small,
                                                                   const CombinedDetectorParams& params = {});

}  // namespace surround::detect
