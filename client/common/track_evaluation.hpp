// Scores the tracks of a results stream against a synthetic drive's ground truth (CLEAR-MOT).
#pragma once

#include <string>
#include <vector>

#include "surround/drive/drive.hpp"
#include "surround/eval/tracking_metrics.hpp"
#include "surround/v1/result.pb.h"

namespace surround::client {

struct TrackEvaluationParams {
  double max_range = 50.0;   // [m] ground-truth vehicles farther from the ego are not scored
  double match_gate = 2.0;   // [m] CLEAR-MOT match distance
  double settle_time = 1.0;  // [s] the first seconds (tracks being confirmed) are not scored
};

// Pairs each result with the ground-truth frame of the same timestamp (nearest within 5 ms);
// errors when the drive has no ground truth.
Result<eval::TrackingMetrics> evaluate_tracks(const std::vector<v1::PerceptionResult>& results,
                                              const drive::Drive& drive, const TrackEvaluationParams& params);

std::string metrics_to_json(const eval::TrackingMetrics& m, const TrackEvaluationParams& params, std::size_t frames);

}  // namespace surround::client
