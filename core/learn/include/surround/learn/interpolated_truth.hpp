// Conservative ground truth for the unannotated frames of an annotated clip (issue 5, session 6):
// the hand-boxed udacity-clips frames are the evaluation frames, so the ground-truth oracle may only
// answer on frames far enough from every one of them, from boxes interpolated between the two
// annotated neighbours (detect::boxes_at). Those boxes are estimates, so every rule leans towards
// "uncertain" (not archived) rather than a wrong label:
//
//   frames    only a frame strictly between two annotated frames and at least `min_gap_frames` from
//             each of them (so from every annotated frame); an annotated (evaluation) frame, a frame
//             closer than that, or one before the first / after the last annotated frame (one
//             neighbour only) is refused with kFailedPrecondition, the message saying which rule.
//   boxes     every track id of either neighbour, interpolated by boxes_at. A box is *firm* when its
//             id is a must-detect box (flag 1) in BOTH neighbours; every other box (one neighbour
//             only, don't care in either) is *soft*.
//   zones     every box is grown by `margin_px` on each side; a soft box seen in one neighbour only
//             is grown further by `one_sided_growth` times its own width / height (a vehicle that
//             enters, leaves or changes lane between the neighbours can be anywhere near there).
//   detection FP when it intersects no zone; TP when its IoU with a firm interpolated box exceeds
//             `iou_threshold` (best unmatched firm box, detections best score first, Eq. 2.2);
//             anything else (a second detection of a firm box, a detection on a soft box, a loose
//             detection near a box) is uncertain: not archived (unless part_negative_max_iou is
//             set: then a window overlapping every box by less than it, away from one-sided boxes,
//             is a false positive).
//   missed    a firm box no detection matched is a missed vehicle (archived as a positive) only
//             when it is *defensible*: the two neighbours' boxes overlap by IoU >= `min_neighbour_iou`
//             (the vehicle hardly moved or changed size, so linear interpolation is close), the box
//             lies inside the image and inside the search region the detector was given. Other
//             unmatched firm boxes are skipped (not archived).
//   window    (query by confidence, a crop page) a window is a negative when it intersects no zone,
//             a positive when its IoU with a firm box exceeds `iou_threshold`, else uncertain.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "surround/common/perception_result.hpp"
#include "surround/common/status.hpp"
#include "surround/detect/training_samples.hpp"
#include "surround/learn/query.hpp"

namespace surround::learn {

struct InterpolationRules {
  int min_gap_frames = 3;          // [frames] distance to every annotated frame at least this, >= 1
  double margin_px = 16.0;         // [px] every interpolated box grown by this on each side (as train_hog), >= 0
  double one_sided_growth = 1.0;   // [box sizes] extra growth of a box seen in one neighbour only, >= 0
  double iou_threshold = 0.5;      // [-] Eq. 2.2 match of a detection with a firm box, in (0, 1)
  double min_neighbour_iou = 0.6;  // [-] IoU of the two neighbours' boxes for a defensible missed box, in [0, 1]
  // [-] Less conservative option, in [0, 1): when > 0, a detection (or window) inside a zone that is
  // not the TP of a firm box is a false positive when its IoU with every interpolated box is below
  // this and it touches no zone of a box seen in one neighbour only (a part or shifted window of a
  // vehicle whose position both neighbours agree on, as train_hog's hard-negative mining with 0.3).
  // 0 (the default) = such detections are uncertain.
  double part_negative_max_iou = 0.0;
  Status validate() const;         // names the bad field and its range
};

struct InterpolatedBox {
  int id = -1;
  cv::Rect2d box;          // [px] interpolated between the neighbours (boxes_at)
  cv::Rect2d zone;         // [px] box grown by the margin (and the one-sided growth)
  bool firm = false;       // must-detect in both neighbours
  bool defensible = false; // firm and the neighbours' boxes overlap by >= min_neighbour_iou
  bool one_sided = false;  // seen in one neighbour only
};

struct InterpolatedFrame {
  int frame = -1;   // 1-based
  int before = -1;  // the annotated neighbours (1-based frames)
  int after = -1;
  std::vector<InterpolatedBox> boxes;
};

// The interpolated truth of one frame, or kFailedPrecondition naming the rule that refuses it
// (annotated frame, too close to one, outside the annotated range), kInvalidArgument for bad rules.
Result<InterpolatedFrame> interpolate_frame(const detect::Annotations& annotations, int frame,
                                            const InterpolationRules& rules);

// The frames of [1, last_frame] the rules accept (ascending).
std::vector<int> answerable_frames(const detect::Annotations& annotations, int last_frame,
                                   const InterpolationRules& rules);

struct InterpolatedReview {
  std::vector<Verdict> verdicts;      // per detection: kTruePositive, kFalsePositive, or kIgnored (= uncertain)
  std::vector<cv::Rect2d> missed;     // [px] defensible unmatched firm boxes (archived as positives)
  std::size_t skipped_missed = 0;     // unmatched firm boxes not defensible (not archived)
};

// Query by misclassification on an interpolated frame by the rules above. `image_size` and
// `search_region` (empty = whole image) bound the defensible missed boxes (an empty image size: no
// image bound).
InterpolatedReview review_interpolated(const std::vector<ImageDetection>& detections, const InterpolatedFrame& truth,
                                       const InterpolationRules& rules, cv::Size image_size,
                                       const cv::Rect& search_region = {});

// One window: kTruePositive (a vehicle), kFalsePositive (no vehicle) or kIgnored (uncertain).
Verdict label_interpolated_window(const cv::Rect2d& window, const InterpolatedFrame& truth,
                                  const InterpolationRules& rules);

}  // namespace surround::learn
