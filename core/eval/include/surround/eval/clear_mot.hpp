// CLEAR-MOT (Bernardin & Stiefelhagen 2008) and identity (IDF1/IDP/IDR, Ristani et al. 2016)
// metrics on per-frame pairwise distances: the common core of the ground-plane evaluation
// (tracking_metrics.hpp) and the image-box evaluation (box_tracking_metrics.hpp). The input is what
// py-motmetrics' MOTAccumulator takes, so its examples can be reproduced exactly.
//
//   eval::DistanceFrame f;
//   f.truth_ids = {1, 2};
//   f.track_ids = {1, 2, 3};
//   f.distance = ...;                 // truth x track, NaN = this pair may not match
//   eval::MotSummary s = eval::evaluate_distances({f});
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

#include "surround/common/status.hpp"

namespace surround::eval {

// One frame: the truth objects and tracks present and every pair's distance (any unit; NaN or
// +inf = not allowed to match, e.g. outside the gate or IoU below the threshold).
struct DistanceFrame {
  std::vector<std::int64_t> truth_ids;
  std::vector<std::int64_t> track_ids;
  Eigen::MatrixXd distance;  // truth_ids.size() x track_ids.size()
  // Optional, one entry per track (empty = all false): a track marked true is not a false positive
  // when it stays unmatched (e.g. outside the region of interest, or on a don't-care box), and it
  // counts in the identity metrics only in frames where it may match some truth object.
  std::vector<char> track_ignored_if_unmatched;
};

// Identity metrics (Ristani et al. 2016, Eq. 9-11): truth ids and track ids are assigned one to one
// over the whole sequence (Hungarian, tracking::solve_assignment) so that the number of frames in
// which an assigned pair may match (finite distance) is maximal; those frames are the IDTP.
struct IdentityMetrics {
  long true_positives = 0;   // IDTP
  long false_positives = 0;  // IDFP: track detections not on their assigned truth
  long false_negatives = 0;  // IDFN: truth detections not covered by their assigned track
  double idf1 = 0.0;         // 2 IDTP / (2 IDTP + IDFP + IDFN)
  double idp = 0.0;          // IDTP / (IDTP + IDFP)
  double idr = 0.0;          // IDTP / (IDTP + IDFN)
};

struct MotSummary {
  int frames = 0;
  int ground_truth_count = 0;  // truth objects summed over frames
  int matches = 0;
  int misses = 0;              // truth objects without a match (FN)
  int false_positives = 0;     // tracks without a match, except those ignored when unmatched
  int identity_switches = 0;   // a truth object matched to another track id than its last matched one
  int fragmentations = 0;      // a truth object matched again after frames without a match
  double mota = 0.0;           // 1 - (misses + FP + switches) / ground truth
  double motp = 0.0;           // mean distance of the matches (same unit as the distances)
  double recall = 0.0;         // matches / ground truth
  double precision = 0.0;      // matches / (matches + FP)
  int unique_truth = 0;        // distinct truth ids
  int mostly_tracked = 0;      // truth ids matched in >= 80 % of their frames
  int partially_tracked = 0;   // the others with >= 20 %
  int mostly_lost = 0;         // truth ids matched in < 20 % of their frames
  IdentityMetrics identity;
  // Per frame, the matched (truth index, track index) pairs, indices into that frame's id lists.
  std::vector<std::vector<std::pair<int, int>>> matched_pairs;
};

// OK, or INVALID_ARGUMENT naming the first frame (0-based) whose distance matrix is not
// truth_ids.size() x track_ids.size(), whose track_ignored_if_unmatched is neither empty nor one per
// track, or that lists a truth id twice (track ids may repeat: that is a tracker bug to be scored).
Status validate(const std::vector<DistanceFrame>& frames);

// CLEAR-MOT per frame (frames must pass validate): a truth object keeps the track it was matched to in the previous frame while
// their distance is finite (the first unmatched track with that id); the remaining pairs are matched
// by an optimal assignment minimising the total distance. Identity switches count against the last
// matched track id over all earlier frames. Ratios with a zero denominator are NaN.
MotSummary evaluate_distances(const std::vector<DistanceFrame>& frames);

// The identity metrics alone (also filled in by evaluate_distances).
IdentityMetrics evaluate_identity(const std::vector<DistanceFrame>& frames);

}  // namespace surround::eval
