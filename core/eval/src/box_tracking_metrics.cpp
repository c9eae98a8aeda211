#include "surround/eval/box_tracking_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace surround::eval {

Status validate(const BoxEvalParams& params) {
  if (!(params.min_iou > 0.0 && params.min_iou <= 1.0)) {
    return invalid_argument("min_iou must be in (0, 1], got " + std::to_string(params.min_iou));
  }
  return {};
}

double box_iou(const EvalBox& a, const EvalBox& b) {
  if (a.width_px <= 0 || a.height_px <= 0 || b.width_px <= 0 || b.height_px <= 0) return 0.0;
  const double w = std::min(a.left_px + a.width_px, b.left_px + b.width_px) - std::max(a.left_px, b.left_px);
  const double h = std::min(a.top_px + a.height_px, b.top_px + b.height_px) - std::max(a.top_px, b.top_px);
  if (w <= 0 || h <= 0) return 0.0;
  const double inter = w * h;
  return inter / (a.width_px * a.height_px + b.width_px * b.height_px - inter);
}

std::vector<DistanceFrame> distance_frames(const std::vector<BoxFrame>& frames, const BoxEvalParams& params) {
  std::vector<DistanceFrame> out;
  out.reserve(frames.size());
  for (const BoxFrame& frame : frames) {
    DistanceFrame& d = out.emplace_back();
    std::vector<const EvalBox*> truth, dont_care;
    for (const EvalBox& b : frame.truth) {
      (b.must_detect ? truth : dont_care).push_back(&b);
      if (b.must_detect) d.truth_ids.push_back(b.id);
    }
    d.distance = Eigen::MatrixXd::Constant(static_cast<int>(truth.size()), static_cast<int>(frame.tracks.size()),
                                           std::numeric_limits<double>::quiet_NaN());
    for (std::size_t j = 0; j < frame.tracks.size(); ++j) {
      const EvalBox& t = frame.tracks[j];
      d.track_ids.push_back(t.id);
      for (std::size_t i = 0; i < truth.size(); ++i) {
        const double iou = box_iou(*truth[i], t);
        if (iou >= params.min_iou) d.distance(static_cast<int>(i), static_cast<int>(j)) = 1.0 - iou;
      }
      bool on_dont_care = false;
      for (const EvalBox* b : dont_care) on_dont_care = on_dont_care || box_iou(*b, t) >= params.min_iou;
      d.track_ignored_if_unmatched.push_back(on_dont_care);
    }
  }
  return out;
}

BoxTrackingMetrics evaluate_box_tracking(const std::vector<BoxFrame>& frames, const BoxEvalParams& params) {
  const std::vector<DistanceFrame> distances = distance_frames(frames, params);
  BoxTrackingMetrics m;
  m.clear = evaluate_distances(distances);
  m.mean_iou = 1.0 - m.clear.motp;
  for (std::size_t k = 0; k < distances.size(); ++k) {
    std::vector<char> matched(distances[k].track_ids.size(), false);
    for (const auto& [i, j] : m.clear.matched_pairs[k]) matched[j] = true;
    for (std::size_t j = 0; j < matched.size(); ++j) {
      if (!matched[j] && distances[k].track_ignored_if_unmatched[j]) ++m.ignored_tracks;
    }
  }
  return m;
}

std::vector<BoxFrame> box_frames_from_motchallenge(const std::vector<MotRecord>& results,
                                                   const std::vector<MotRecord>& ground_truth,
                                                   const std::set<int>& frames) {
  std::map<int, BoxFrame> by_frame;
  if (!frames.empty()) {
    for (int f : frames) by_frame[f].frame = f;
  } else {
    int last = 0;
    for (const auto& r : results) last = std::max(last, r.frame);
    for (const auto& r : ground_truth) last = std::max(last, r.frame);
    for (int f = 1; f <= last; ++f) by_frame[f].frame = f;
  }
  auto box = [](const MotRecord& r) {
    return EvalBox{r.id, r.bb_left, r.bb_top, r.bb_width, r.bb_height, r.confidence != 0};
  };
  for (const auto& r : results) {
    if (auto it = by_frame.find(r.frame); it != by_frame.end()) it->second.tracks.push_back(box(r));
  }
  for (const auto& r : ground_truth) {
    if (auto it = by_frame.find(r.frame); it != by_frame.end()) it->second.truth.push_back(box(r));
  }
  std::vector<BoxFrame> out;
  out.reserve(by_frame.size());
  for (auto& [f, frame] : by_frame) {
    for (auto& t : frame.tracks) t.must_detect = true;
    out.push_back(std::move(frame));
  }
  return out;
}

}  // namespace surround::eval
