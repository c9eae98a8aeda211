#include "surround/learn/interpolated_truth.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numeric>
#include <sstream>

namespace surround::learn {

Status InterpolationRules::validate() const {
  auto bad = [](const std::string& key, const std::string& range, double v) {
    std::ostringstream m;
    m << "interpolation." << key << " = " << v << " is out of range; it must be " << range;
    return invalid_argument(m.str());
  };
  if (min_gap_frames < 1) return bad("min_gap_frames", ">= 1 [frames]", min_gap_frames);
  if (!(std::isfinite(margin_px) && margin_px >= 0)) return bad("margin_px", ">= 0 [px]", margin_px);
  if (!(std::isfinite(one_sided_growth) && one_sided_growth >= 0)) return bad("one_sided_growth", ">= 0", one_sided_growth);
  if (!(iou_threshold > 0 && iou_threshold < 1)) return bad("iou_threshold", "in (0, 1)", iou_threshold);
  if (!(min_neighbour_iou >= 0 && min_neighbour_iou <= 1)) return bad("min_neighbour_iou", "in [0, 1]", min_neighbour_iou);
  if (!(part_negative_max_iou >= 0 && part_negative_max_iou < 1)) {
    return bad("part_negative_max_iou", "in [0, 1)", part_negative_max_iou);
  }
  return {};
}

namespace {

const detect::AnnotatedBox* find_id(const std::vector<detect::AnnotatedBox>& boxes, int id) {
  if (id < 0) return nullptr;
  for (const auto& b : boxes) {
    if (b.id == id) return &b;
  }
  return nullptr;
}

cv::Rect2d grow(const cv::Rect2d& b, double dx, double dy) {
  return {b.x - dx, b.y - dy, b.width + 2 * dx, b.height + 2 * dy};
}

bool intersects(const cv::Rect2d& a, const cv::Rect2d& b) { return (a & b).area() > 0; }

// A window near boxes (inside a zone) that still counts as a false positive under
// part_negative_max_iou: below that IoU with every box, and away from every one-sided box's zone.
bool part_negative(const cv::Rect2d& window, const InterpolatedFrame& truth, const InterpolationRules& rules) {
  if (rules.part_negative_max_iou <= 0) return false;
  for (const auto& tb : truth.boxes) {
    if (overlap(window, tb.box) >= rules.part_negative_max_iou) return false;
    if (tb.one_sided && intersects(window, tb.zone)) return false;
  }
  return true;
}

}  // namespace

Result<InterpolatedFrame> interpolate_frame(const detect::Annotations& a, int frame, const InterpolationRules& rules) {
  SURROUND_RETURN_IF_ERROR(rules.validate());
  const std::string f = "frame " + std::to_string(frame);
  if (a.frames.empty()) return failed_precondition(f + ": the clip has no annotated frame to interpolate from");
  if (a.frames.count(frame)) {
    return failed_precondition(f + " is an annotated (evaluation) frame: the interpolating oracle never answers on it");
  }
  const auto next = a.frames.upper_bound(frame);
  if (next == a.frames.begin()) {
    return failed_precondition(f + " is before the first annotated frame " + std::to_string(next->first) +
                               ": an answer needs an annotated frame on each side");
  }
  const auto prev = std::prev(next);
  if (next == a.frames.end()) {
    return failed_precondition(f + " is after the last annotated frame " + std::to_string(prev->first) +
                               ": an answer needs an annotated frame on each side");
  }
  const int gap = std::min(frame - prev->first, next->first - frame);
  if (gap < rules.min_gap_frames) {
    const int near = frame - prev->first <= next->first - frame ? prev->first : next->first;
    return failed_precondition(f + " is " + std::to_string(gap) + " frame(s) from annotated (evaluation) frame " +
                               std::to_string(near) + ", closer than min_gap_frames " +
                               std::to_string(rules.min_gap_frames));
  }
  InterpolatedFrame out;
  out.frame = frame;
  out.before = prev->first;
  out.after = next->first;
  for (const auto& b : detect::boxes_at(a, frame)) {
    InterpolatedBox ib;
    ib.id = b.id;
    ib.box = b.box_px;
    const auto* p = find_id(prev->second, b.id);
    const auto* q = find_id(next->second, b.id);
    const bool both = p && q;
    ib.firm = both && p->must_detect && q->must_detect;
    ib.defensible = ib.firm && overlap(p->box_px, q->box_px) >= rules.min_neighbour_iou;
    const double extra_x = both ? 0.0 : rules.one_sided_growth * b.box_px.width;
    const double extra_y = both ? 0.0 : rules.one_sided_growth * b.box_px.height;
    ib.zone = grow(b.box_px, rules.margin_px + extra_x, rules.margin_px + extra_y);
    ib.one_sided = !both;
    out.boxes.push_back(ib);
  }
  return out;
}

std::vector<int> answerable_frames(const detect::Annotations& a, int last_frame, const InterpolationRules& rules) {
  std::vector<int> frames;
  for (int f = 1; f <= last_frame; ++f) {
    if (interpolate_frame(a, f, rules).ok()) frames.push_back(f);
  }
  return frames;
}

InterpolatedReview review_interpolated(const std::vector<ImageDetection>& detections, const InterpolatedFrame& truth,
                                       const InterpolationRules& rules, cv::Size image_size,
                                       const cv::Rect& search_region) {
  InterpolatedReview r;
  r.verdicts.assign(detections.size(), Verdict::kIgnored);
  std::vector<std::size_t> order(detections.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return detections[x].score > detections[y].score; });
  std::vector<bool> matched(truth.boxes.size(), false);
  for (const std::size_t d : order) {
    const auto& det = detections[d];
    const cv::Rect2d box(det.left_px, det.top_px, det.width_px, det.height_px);
    double best = rules.iou_threshold;
    int best_box = -1;
    bool near_any = false;
    for (std::size_t t = 0; t < truth.boxes.size(); ++t) {
      const auto& tb = truth.boxes[t];
      near_any = near_any || intersects(box, tb.zone);
      if (!tb.firm || matched[t]) continue;
      const double iou = overlap(box, tb.box);
      if (iou > best) {
        best = iou;
        best_box = int(t);
      }
    }
    if (best_box >= 0) {
      matched[std::size_t(best_box)] = true;
      r.verdicts[d] = Verdict::kTruePositive;
    } else if (!near_any || part_negative(box, truth, rules)) {
      r.verdicts[d] = Verdict::kFalsePositive;
    }  // else uncertain (kIgnored)
  }
  // An empty image size (a caller without the image) leaves the image bound out.
  cv::Rect2d bounds = image_size.area() > 0 ? cv::Rect2d(0, 0, image_size.width, image_size.height)
                                            : cv::Rect2d(-1e9, -1e9, 2e9, 2e9);
  if (search_region.area() > 0) bounds = bounds & cv::Rect2d(search_region);
  for (std::size_t t = 0; t < truth.boxes.size(); ++t) {
    const auto& tb = truth.boxes[t];
    if (!tb.firm || matched[t]) continue;
    const bool inside = (tb.box & bounds).area() >= tb.box.area() - 1e-9 && tb.box.area() > 0;
    if (tb.defensible && inside) {
      r.missed.push_back(tb.box);
    } else {
      ++r.skipped_missed;
    }
  }
  return r;
}

Verdict label_interpolated_window(const cv::Rect2d& window, const InterpolatedFrame& truth,
                                  const InterpolationRules& rules) {
  bool near_any = false;
  for (const auto& tb : truth.boxes) {
    if (tb.firm && overlap(window, tb.box) > rules.iou_threshold) return Verdict::kTruePositive;
    near_any = near_any || intersects(window, tb.zone);
  }
  return near_any && !part_negative(window, truth, rules) ? Verdict::kIgnored : Verdict::kFalsePositive;
}

}  // namespace surround::learn
