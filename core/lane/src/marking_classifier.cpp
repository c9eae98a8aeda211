#include "surround/lane/marking_classifier.hpp"

#include <algorithm>

namespace surround::lane {

MarkingProfileFeatures marking_features(const std::vector<float>& responses, double step, const MarkingParams& p,
                                        double min_response) {
  MarkingProfileFeatures f;
  if (responses.empty()) return f;
  std::vector<float> sorted = responses;
  const std::size_t k = static_cast<std::size_t>(0.9 * static_cast<double>(sorted.size() - 1));
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(k), sorted.end());
  f.peak_response = sorted[k];
  const double threshold = std::max(min_response, p.relative_threshold * f.peak_response);
  int painted = 0, run = 0, total_run = 0, gap = 0, total_gap = 0;
  for (float r : responses) {
    if (r > threshold) {
      if (run == 0 && f.runs > 0) total_gap += gap;  // a gap between two runs, not before the first
      gap = 0;
      ++painted;
      ++run;
    } else {
      if (run > 0) {
        ++f.runs;
        total_run += run;
        f.longest_run = std::max(f.longest_run, step * run);
        run = 0;
      }
      ++gap;
    }
  }
  if (run > 0) {
    ++f.runs;
    total_run += run;
    f.longest_run = std::max(f.longest_run, step * run);
  }
  f.coverage = static_cast<double>(painted) / static_cast<double>(responses.size());
  f.mean_run_length = f.runs > 0 ? step * total_run / f.runs : 0.0;
  f.mean_gap_length = f.runs > 1 ? step * total_gap / (f.runs - 1) : 0.0;
  return f;
}

MarkingType classify_marking(const MarkingProfileFeatures& f, const MarkingParams& p, double min_response) {
  if (f.peak_response < min_response || f.coverage < p.min_coverage) return MarkingType::kNotDetected;
  if (f.coverage >= p.solid_coverage) return MarkingType::kSolid;
  if (f.runs >= 3 && (f.mean_run_length < p.max_dot_length || f.mean_gap_length < p.max_dot_gap)) {
    return MarkingType::kBottsDots;
  }
  // A painted run longer than any dash: a solid line with a gap where a vehicle hides it.
  if (f.longest_run >= p.solid_min_run) return MarkingType::kSolid;
  return MarkingType::kDashed;
}

MarkingType MarkingTypeFilter::update(MarkingType vote, double smoothing) {
  const int v = static_cast<int>(vote);
  if (!started_) {
    score_.fill(0.0);
    score_[v] = 1.0;
    started_ = true;
    current_ = vote;
    return current_;
  }
  for (int i = 0; i < 4; ++i) score_[i] = (1.0 - smoothing) * score_[i] + (i == v ? smoothing : 0.0);
  const int best = static_cast<int>(std::max_element(score_.begin(), score_.end()) - score_.begin());
  // Hysteresis: switch only when the new type leads the current one clearly.
  if (best != static_cast<int>(current_) && score_[best] > score_[static_cast<int>(current_)] + 0.1) {
    current_ = static_cast<MarkingType>(best);
  }
  return current_;
}

}  // namespace surround::lane
