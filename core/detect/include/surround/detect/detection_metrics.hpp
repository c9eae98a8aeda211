// Detection metrics of the seed, Eq. 3.5-3.9, with the overlap criterion of Eq. 2.2.
#pragma once

#include <vector>

#include "surround/common/perception_result.hpp"

namespace surround::detect {

// A hand-made ground-truth box. must_detect false is a "don't care" box (MOTChallenge flag 0):
// a detection on it is neither a hit nor a false positive, and it is not a vehicle to find.
struct TruthBox {
  double left_px = 0, top_px = 0, width_px = 0, height_px = 0;  // [px]
  bool must_detect = true;
};

// Detections and ground truth of one annotated frame.
struct EvalFrame {
  std::vector<ImageDetection> detections;
  std::vector<TruthBox> truth;
};

struct DetectionCounts {
  long frames = 0;           // frames processed
  long vehicles = 0;         // must-detect truth boxes ("Total Number of Vehicles")
  long true_positives = 0;   // vehicles detected (each at most once)
  long false_positives = 0;  // detections matching no vehicle and no don't-care box
  long ignored = 0;          // detections on don't-care boxes

  double tpr() const;            // Eq. 3.5: detected vehicles / vehicles
  double fdr() const;            // Eq. 3.6: FP / (detected vehicles + FP)
  double fp_per_frame() const;   // Eq. 3.7
  double fp_per_object() const;  // Eq. 3.8: FP / vehicles
  double tp_per_frame() const;   // Eq. 3.9
  DetectionCounts& operator+=(const DetectionCounts& other);
};

// Eq. 2.2 with tau = iou_threshold: detections with score >= score_threshold are taken best score
// first; each is a true positive when its IoU with a not yet matched must-detect box exceeds
// iou_threshold (the best such box), else ignored when its IoU with a don't-care box exceeds it,
// else a false positive (a second detection of a matched vehicle included). Ratios with a zero
// denominator are 0.
DetectionCounts count_frame(const EvalFrame& frame, double score_threshold = 0.0, double iou_threshold = 0.5);
DetectionCounts count_frames(const std::vector<EvalFrame>& frames, double score_threshold = 0.0,
                             double iou_threshold = 0.5);

struct CurvePoint {
  double score_threshold = 0;
  DetectionCounts counts;
};

// The counts at every distinct detection score used as threshold (plus 0), ascending threshold, so
// TPR and FP/frame fall along the curve. With max_inside_fraction < 1 the detections of each
// threshold are first reduced by at_score_threshold (vehicle_detector.hpp), i.e. the curve is
// what the detector with DetectOptions::max_inside_fraction would give at each threshold (the
// frames must then hold the detector's output with max_inside_fraction = 1).
std::vector<CurvePoint> detection_curve(const std::vector<EvalFrame>& frames, double iou_threshold = 0.5,
                                        double max_inside_fraction = 1.0);

}  // namespace surround::detect
