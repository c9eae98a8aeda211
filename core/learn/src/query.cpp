#include "surround/learn/query.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <sstream>

namespace surround::learn {

std::vector<std::size_t> query_random(std::size_t pool_size, std::size_t n, std::uint64_t seed) {
  std::vector<std::size_t> all(pool_size);
  std::iota(all.begin(), all.end(), std::size_t{0});
  std::mt19937_64 rng(seed);
  // Partial Fisher-Yates: the first min(n, pool) entries are a uniform draw without replacement.
  const std::size_t k = std::min(n, pool_size);
  for (std::size_t i = 0; i < k; ++i) {
    std::uniform_int_distribution<std::size_t> pick(i, pool_size - 1);
    std::swap(all[i], all[pick(rng)]);
  }
  all.resize(k);
  return all;
}

bool in_query_region(double confidence, double epsilon) { return std::abs(confidence - 0.5) < epsilon; }

std::vector<std::size_t> query_by_confidence(const std::vector<double>& confidences, double epsilon,
                                             std::size_t max_count) {
  std::vector<std::size_t> picked;
  for (std::size_t i = 0; i < confidences.size(); ++i) {
    if (in_query_region(confidences[i], epsilon)) picked.push_back(i);
  }
  std::stable_sort(picked.begin(), picked.end(), [&](std::size_t a, std::size_t b) {
    return std::abs(confidences[a] - 0.5) < std::abs(confidences[b] - 0.5);
  });
  if (max_count > 0 && picked.size() > max_count) picked.resize(max_count);
  return picked;
}

double overlap(const cv::Rect2d& a, const cv::Rect2d& b) {
  if (a.width <= 0 || a.height <= 0 || b.width <= 0 || b.height <= 0) return 0.0;
  const double inter = (a & b).area();
  if (inter <= 0) return 0.0;
  return inter / (a.area() + b.area() - inter);
}

Status LabelledQueryParams::validate() const {
  auto bad = [](const std::string& key, const std::string& range, double v) {
    std::ostringstream m;
    m << "confidence." << key << " = " << v << " is out of range; it must be " << range;
    return invalid_argument(m.str());
  };
  if (!(epsilon > 0.0 && epsilon <= 0.5)) return bad("epsilon", "in (0, 0.5]", epsilon);
  if (!(tau >= 0.0 && tau < 1.0)) return bad("tau", "in [0, 1)", tau);
  if (!(negative_max_overlap >= 0.0 && negative_max_overlap <= tau)) {
    return bad("negative_max_overlap", "in [0, tau]", negative_max_overlap);
  }
  return {};
}

namespace {
cv::Rect2d truth_rect(const detect::TruthBox& t) { return {t.left_px, t.top_px, t.width_px, t.height_px}; }
cv::Rect2d detection_rect(const ImageDetection& d) { return {d.left_px, d.top_px, d.width_px, d.height_px}; }
}  // namespace

std::vector<LabelledWindow> query_labelled_by_confidence(const std::vector<ScoredWindow>& windows,
                                                         const std::vector<detect::TruthBox>& annotations,
                                                         const LabelledQueryParams& params) {
  std::vector<double> confidences;
  confidences.reserve(windows.size());
  for (const auto& w : windows) confidences.push_back(w.confidence);
  std::vector<LabelledWindow> kept;
  for (const std::size_t i : query_by_confidence(confidences, params.epsilon)) {  // Eq. 4.5
    double best_vehicle = 0.0, best_any = 0.0;
    for (const auto& a : annotations) {
      const double o = overlap(truth_rect(a), windows[i].box);  // Eq. 4.6
      best_any = std::max(best_any, o);
      if (a.must_detect) best_vehicle = std::max(best_vehicle, o);
    }
    if (best_vehicle > params.tau && best_vehicle >= best_any) {  // Eq. 4.7: Q'(x) = Q(x)
      kept.push_back({i, Label::kPositive, best_vehicle});
    } else if (best_any <= params.negative_max_overlap) {
      kept.push_back({i, Label::kNegative, best_any});
    }
  }
  return kept;
}

MisclassificationReview review_detections(const std::vector<ImageDetection>& detections,
                                          const std::vector<detect::TruthBox>& truth, double iou_threshold) {
  MisclassificationReview r;
  r.verdicts.assign(detections.size(), Verdict::kFalsePositive);
  std::vector<std::size_t> order(detections.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return detections[a].score > detections[b].score; });
  std::vector<bool> matched(truth.size(), false);
  for (const std::size_t d : order) {
    const cv::Rect2d box = detection_rect(detections[d]);
    int best = -1;
    double best_iou = iou_threshold;
    bool on_dont_care = false;
    for (std::size_t t = 0; t < truth.size(); ++t) {
      const double iou = overlap(truth_rect(truth[t]), box);
      if (!truth[t].must_detect) {
        on_dont_care = on_dont_care || iou > iou_threshold;
      } else if (!matched[t] && iou > best_iou) {
        best = static_cast<int>(t);
        best_iou = iou;
      }
    }
    if (best >= 0) {
      matched[best] = true;
      r.verdicts[d] = Verdict::kTruePositive;
    } else if (on_dont_care) {
      r.verdicts[d] = Verdict::kIgnored;
    }
  }
  for (std::size_t t = 0; t < truth.size(); ++t) {
    if (truth[t].must_detect && !matched[t]) r.missed.push_back(t);
  }
  return r;
}

}  // namespace surround::learn
