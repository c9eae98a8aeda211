// CLEAR-MOT and identity metrics on image boxes (MOTChallenge 2D): a track may match a truth box
// when their intersection over union is >= min_iou (0.5). MOTP is the mean distance 1 - IoU of the
// matches, as py-motmetrics reports it with its `iou_matrix` distance (mean_iou = 1 - MOTP).
//
//   auto frames = eval::box_frames_from_motchallenge(*results, *gt, {});   // all frames of either file
//   eval::BoxTrackingMetrics m = eval::evaluate_box_tracking(frames, {});
#pragma once

#include <cstdint>
#include <set>
#include <vector>

#include "surround/common/status.hpp"
#include "surround/eval/clear_mot.hpp"
#include "surround/eval/motchallenge.hpp"

namespace surround::eval {

struct EvalBox {
  std::int64_t id = 0;   // track or truth id, stable over the sequence
  double left_px = 0, top_px = 0, width_px = 0, height_px = 0;  // [px]
  bool must_detect = true;  // truth only: false = don't care (MOTChallenge flag 0)
};

struct BoxFrame {
  int frame = 1;                // 1-based frame number
  std::vector<EvalBox> tracks;  // the tracker's output
  std::vector<EvalBox> truth;   // the ground truth, don't-care boxes included
};

struct BoxEvalParams {
  double min_iou = 0.5;  // [0, 1] a track overlapping a truth box less than this cannot match it
};

// Checks the params; the message names the key and its range.
Status validate(const BoxEvalParams& params);

struct BoxTrackingMetrics {
  MotSummary clear;        // CLEAR-MOT counts, MOTA, MOTP (= mean 1 - IoU), MT/PT/ML, IDF1 / IDP / IDR
  double mean_iou = 0.0;   // mean IoU of the matches, 1 - clear.motp
  int ignored_tracks = 0;  // unmatched track boxes on don't-care boxes (neither match nor FP), over all frames
};

// Intersection over union of two boxes (0 when either is empty).
double box_iou(const EvalBox& a, const EvalBox& b);

// Per frame, tracks are matched against the must-detect boxes (CLEAR-MOT rule, then the optimal
// assignment on 1 - IoU); a track left unmatched that overlaps a don't-care box by >= min_iou is
// ignored: not a false positive, and not in the identity metrics unless it may match a must-detect box.
BoxTrackingMetrics evaluate_box_tracking(const std::vector<BoxFrame>& frames, const BoxEvalParams& params);

// The frames as pairwise distances 1 - IoU (NaN below min_iou), the input of evaluate_distances.
std::vector<DistanceFrame> distance_frames(const std::vector<BoxFrame>& frames, const BoxEvalParams& params);

// Box frames from MOTChallenge records (boxes from bb_*; truth confidence 0 = don't care). With
// `frames` empty: frames 1 .. the last frame of either file; else exactly the listed 1-based frames
// (results and truth on other frames are left out).
std::vector<BoxFrame> box_frames_from_motchallenge(const std::vector<MotRecord>& results,
                                                   const std::vector<MotRecord>& ground_truth,
                                                   const std::set<int>& frames);

}  // namespace surround::eval
