#include "surround/detect/detection_metrics.hpp"

#include <algorithm>

#include "surround/detect/vehicle_detector.hpp"

namespace surround::detect {
namespace {

double ratio(double num, double den) { return den > 0 ? num / den : 0.0; }

ImageDetection as_box(const TruthBox& t) {
  ImageDetection d;
  d.left_px = t.left_px;
  d.top_px = t.top_px;
  d.width_px = t.width_px;
  d.height_px = t.height_px;
  return d;
}

}  // namespace

double DetectionCounts::tpr() const { return ratio(true_positives, vehicles); }
double DetectionCounts::fdr() const { return ratio(false_positives, true_positives + false_positives); }
double DetectionCounts::fp_per_frame() const { return ratio(false_positives, frames); }
double DetectionCounts::fp_per_object() const { return ratio(false_positives, vehicles); }
double DetectionCounts::tp_per_frame() const { return ratio(true_positives, frames); }

DetectionCounts& DetectionCounts::operator+=(const DetectionCounts& o) {
  frames += o.frames;
  vehicles += o.vehicles;
  true_positives += o.true_positives;
  false_positives += o.false_positives;
  ignored += o.ignored;
  return *this;
}

DetectionCounts count_frame(const EvalFrame& frame, double score_threshold, double iou_threshold) {
  DetectionCounts c;
  c.frames = 1;
  std::vector<ImageDetection> truth_boxes;
  std::vector<bool> matched;
  for (const auto& t : frame.truth) {
    truth_boxes.push_back(as_box(t));
    matched.push_back(false);
    if (t.must_detect) ++c.vehicles;
  }
  std::vector<const ImageDetection*> order;
  for (const auto& d : frame.detections) {
    if (d.score >= score_threshold) order.push_back(&d);
  }
  std::stable_sort(order.begin(), order.end(), [](const auto* a, const auto* b) { return a->score > b->score; });
  for (const ImageDetection* d : order) {
    int best = -1;
    double best_iou = iou_threshold;
    bool on_dont_care = false;
    for (std::size_t i = 0; i < truth_boxes.size(); ++i) {
      const double iou = box_iou(*d, truth_boxes[i]);
      if (iou <= iou_threshold) continue;
      if (!frame.truth[i].must_detect) {
        on_dont_care = true;
      } else if (!matched[i] && iou > best_iou) {
        best = static_cast<int>(i);
        best_iou = iou;
      }
    }
    if (best >= 0) {
      matched[best] = true;
      ++c.true_positives;
    } else if (on_dont_care) {
      ++c.ignored;
    } else {
      ++c.false_positives;
    }
  }
  return c;
}

DetectionCounts count_frames(const std::vector<EvalFrame>& frames, double score_threshold, double iou_threshold) {
  DetectionCounts total;
  for (const auto& f : frames) total += count_frame(f, score_threshold, iou_threshold);
  return total;
}

std::vector<CurvePoint> detection_curve(const std::vector<EvalFrame>& frames, double iou_threshold,
                                        double max_inside_fraction) {
  std::vector<double> thresholds{0.0};
  for (const auto& f : frames) {
    for (const auto& d : f.detections) thresholds.push_back(d.score);
  }
  std::sort(thresholds.begin(), thresholds.end());
  thresholds.erase(std::unique(thresholds.begin(), thresholds.end()), thresholds.end());
  std::vector<CurvePoint> curve;
  curve.reserve(thresholds.size());
  if (max_inside_fraction >= 1.0) {
    for (double t : thresholds) curve.push_back({t, count_frames(frames, t, iou_threshold)});
    return curve;
  }
  std::vector<EvalFrame> reduced(frames.size());
  for (double t : thresholds) {
    for (std::size_t i = 0; i < frames.size(); ++i) {
      reduced[i].detections = at_score_threshold(frames[i].detections, t, max_inside_fraction);
      reduced[i].truth = frames[i].truth;
    }
    curve.push_back({t, count_frames(reduced, t, iou_threshold)});
  }
  return curve;
}

}  // namespace surround::detect
