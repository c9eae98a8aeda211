// CLEAR-MOT tracking metrics (Bernardin & Stiefelhagen 2008, "Evaluating Multiple Object Tracking
// Performance: The CLEAR MOT Metrics") on object positions in the ego (ground) plane.
//
//   std::vector<eval::EvalFrame> frames = ...;   // per frame: tracks and ground truth, ids + positions
//   eval::TrackingMetrics m = eval::evaluate_tracking(frames, eval::EvalParams{});
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "surround/common/types.hpp"
#include "surround/eval/clear_mot.hpp"

namespace surround::eval {

// A track or a ground-truth object in one frame.
struct EvalObject {
  std::int64_t id = 0;             // track id or truth id, stable over the sequence
  Eigen::Vector2d position{0, 0};  // [m] (x, z) in the ego frame
};

struct EvalFrame {
  TimestampNs timestamp_ns = 0;    // [ns]
  std::vector<EvalObject> tracks;  // the tracker's output
  std::vector<EvalObject> truth;   // the ground truth
};

struct EvalParams {
  double match_gate = 2.0;  // [m] a track farther than this from a truth object cannot match it
  double max_range = std::numeric_limits<double>::infinity();  // [m] truth farther from the ego is not evaluated
  // Optional sensor coverage: truth at positions where it returns false is not evaluated.
  std::function<bool(const Eigen::Vector2d&)> in_coverage;
};

struct TrackingMetrics {
  double position_rmse = 0.0;  // [m] root mean square distance of the matches
  int identity_switches = 0;   // a truth object matched to another track id than its last matched one
  int fragmentations = 0;      // a truth object tracked again after being missed while in the region
  double mota = 0.0;           // 1 - (misses + false positives + identity switches) / ground truth
  double motp = 0.0;           // [m] mean distance of the matches
  double recall = 0.0;         // matches / ground truth
  double precision = 0.0;      // matches / (matches + false positives)
  int matches = 0;
  int misses = 0;              // truth objects without a match
  int false_positives = 0;     // tracks without a match (unmatched tracks outside the region are ignored)
  int ground_truth_count = 0;  // truth objects in the region of interest, summed over frames
  IdentityMetrics identity;    // IDF1 / IDP / IDR: a pair may match when within match_gate
};

// CLEAR-MOT per frame: a truth object keeps its match of the previous frame while that track is
// still within the gate; the remaining objects are matched by an optimal assignment on Euclidean
// distance with the gate. Ratios with a zero denominator are NaN (e.g. MOTA without ground truth).
TrackingMetrics evaluate_tracking(const std::vector<EvalFrame>& frames, const EvalParams& params);

// The frames as pairwise distances [m] (NaN beyond the gate; truth outside the region left out,
// tracks outside it ignored when unmatched), the input of evaluate_distances.
std::vector<DistanceFrame> distance_frames(const std::vector<EvalFrame>& frames, const EvalParams& params);

// An EvalFrame from the tracker's output (ids and positions) and the truth.
EvalFrame make_eval_frame(TimestampNs timestamp_ns, const std::vector<TrackedObject>& tracks,
                          std::vector<EvalObject> truth);

}  // namespace surround::eval
