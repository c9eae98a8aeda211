// Query functions of the seed's comparative study (Chapter 4, Table 4.1): random (passive) sampling,
// query by confidence (Eq. 4.5) on labelled data with the overlap rule (Eq. 4.6-4.7) and on
// unlabelled data, and query by misclassification (Section 3.4.2, 4.3.2).
#pragma once

#include <cstddef>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "surround/common/perception_result.hpp"
#include "surround/detect/detection_metrics.hpp"
#include "surround/learn/sample_archive.hpp"

namespace surround::learn {

// Passive learning: n distinct indices of [0, pool_size) drawn uniformly with a seeded generator
// (all of them, shuffled, when n >= pool_size). The same seed gives the same draw.
std::vector<std::size_t> query_random(std::size_t pool_size, std::size_t n, std::uint64_t seed);

// Eq. 4.5: x is queried when |p(y = 1 | x) - 0.5| < epsilon.
bool in_query_region(double confidence, double epsilon);

// Eq. 4.5 over a list of confidences: the indices inside the query region, nearest the decision
// boundary first (ties: lower index first), at most max_count of them (0 = no limit).
std::vector<std::size_t> query_by_confidence(const std::vector<double>& confidences, double epsilon,
                                             std::size_t max_count = 0);

// Eq. 4.6: Overlap(x', x) = Area(x' ∩ x) / Area(x' ∪ x); 0 when either box is empty.
double overlap(const cv::Rect2d& a, const cv::Rect2d& b);

// One image subregion scored by the current model.
struct ScoredWindow {
  cv::Rect2d box;           // [px]
  double confidence = 0.0;  // p(y = 1 | x), Eq. 4.3 / 4.4
};

struct LabelledQueryParams {
  double epsilon = 0.2;               // Eq. 4.5 half-width of the query region, in (0, 0.5]
  double tau = 0.5;                   // Eq. 4.7 overlap a positive needs with a prior annotation, in [0, 1)
  double negative_max_overlap = 0.2;  // a negative overlaps every annotation at most this much, in [0, tau]
  Status validate() const;            // names the bad field and its range
};

struct LabelledWindow {
  std::size_t window = 0;  // index into the windows given
  Label label = Label::kNegative;
  double overlap = 0.0;    // Eq. 4.6 with the best-overlapping annotation
};

// Query by confidence on a labelled image (Eq. 4.5-4.7). A window is a candidate when Eq. 4.5 holds.
// Q'(x) keeps it as a positive when its Overlap with a must-detect annotation exceeds tau (Eq. 4.7);
// as a negative when its Overlap with every annotation, don't-care boxes included, is at most
// negative_max_overlap (the seed queries negatives "whose confidence lies close to the boundary");
// windows in between, or on a don't-care box, are dropped. Result: nearest the boundary first.
std::vector<LabelledWindow> query_labelled_by_confidence(const std::vector<ScoredWindow>& windows,
                                                         const std::vector<detect::TruthBox>& annotations,
                                                         const LabelledQueryParams& params);

// What the oracle says about one detection in query by misclassification.
enum class Verdict {
  kTruePositive,   // a vehicle: archived as a positive
  kFalsePositive,  // not a vehicle: archived as a negative
  kIgnored,        // on a don't-care box: not archived
};

struct MisclassificationReview {
  std::vector<Verdict> verdicts;    // one per detection, in the order given
  std::vector<std::size_t> missed;  // indices of the must-detect truth boxes no detection matched
};

// Query by misclassification against ground truth (Eq. 2.2 matching, as detect::count_frame):
// detections are taken best score first; one is a true positive when its IoU with a not yet matched
// must-detect box exceeds iou_threshold (the best such box), else ignored when its IoU with a
// don't-care box exceeds it, else a false positive (a second detection of a vehicle included). Every
// must-detect box left unmatched is missed.
MisclassificationReview review_detections(const std::vector<ImageDetection>& detections,
                                          const std::vector<detect::TruthBox>& truth, double iou_threshold = 0.5);

}  // namespace surround::learn
