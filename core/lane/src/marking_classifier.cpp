#include "surround/lane/marking_classifier.hpp"

#include <algorithm>

namespace surround::lane {

MarkingProfileFeatures marking_features(const std::vector<float>& responses, double step, const MarkingParams& p,
                                        double min_response) {
  return marking_features(responses, {}, step, p, min_response);
}

MarkingProfileFeatures marking_features(const std::vector<float>& responses, const std::vector<std::uint8_t>& observed,
                                        double step, const MarkingParams& p, double min_response,
                                        double weak_share) {
  MarkingProfileFeatures f;
  auto seen = [&](std::size_t i) { return i >= observed.size() || observed[i] != 0; };
  std::vector<float> sorted;
  sorted.reserve(responses.size());
  for (std::size_t i = 0; i < responses.size(); ++i) {
    if (seen(i)) sorted.push_back(responses[i]);
  }
  if (sorted.empty()) return f;
  const std::size_t k = static_cast<std::size_t>(0.9 * static_cast<double>(sorted.size() - 1));
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(k), sorted.end());
  f.peak_response = sorted[k];
  const double threshold = std::max(min_response, p.relative_threshold * f.peak_response);
  // Painted samples: above the threshold, or (hysteresis) above the weak one and joined to such a sample.
  std::vector<std::uint8_t> paint(responses.size(), 0);
  for (std::size_t i = 0; i < responses.size(); ++i) paint[i] = seen(i) && responses[i] > threshold;
  if (weak_share > 0.0) {
    const double weak = std::max(min_response, weak_share * f.peak_response);
    auto weak_at = [&](std::size_t i) { return seen(i) && responses[i] > weak; };
    for (std::size_t i = 1; i < responses.size(); ++i) {
      if (!paint[i] && paint[i - 1] && weak_at(i)) paint[i] = 1;
    }
    for (std::size_t i = responses.size() - 1; i-- > 0;) {
      if (!paint[i] && paint[i + 1] && weak_at(i)) paint[i] = 1;
    }
  }
  // States of a sample: painted, bare (seen, unpainted), unknown.
  int painted = 0, n_seen = 0, run = 0, total_run = 0, gap = 0, total_gap = 0, bare = 0;
  bool gap_clean = false;  // the gap since the last run holds no unknown sample
  bool had_run = false;
  auto end_run = [&](bool censored) {
    ++f.runs;
    total_run += run;
    f.longest_run = std::max(f.longest_run, step * run);
    if (censored) ++f.censored_runs;
    run = 0;
  };
  for (std::size_t i = 0; i < responses.size(); ++i) {
    if (!seen(i)) {
      if (run > 0) end_run(true);
      bare = 0;
      gap_clean = false;
      continue;
    }
    ++n_seen;
    if (paint[i]) {
      if (run == 0 && had_run && gap_clean && gap > 0) {  // a seen gap between two runs
        total_gap += gap;
        ++f.seen_gaps;
      }
      ++painted;
      ++run;
      bare = 0;
    } else {
      if (run > 0) {
        end_run(false);
        had_run = true;
        gap = 0;
        gap_clean = true;
      }
      ++gap;
      ++bare;
      f.longest_bare = std::max(f.longest_bare, step * bare);
    }
    if (run > 0) had_run = true;
  }
  if (run > 0) end_run(false);  // the profile's end: the window, not an occlusion
  f.observed_length = step * n_seen;
  f.coverage = static_cast<double>(painted) / static_cast<double>(n_seen);
  f.mean_run_length = f.runs > 0 ? step * total_run / f.runs : 0.0;
  f.mean_gap_length = f.seen_gaps > 0 ? step * total_gap / f.seen_gaps : 0.0;
  return f;
}

std::optional<MarkingType> vote_marking(const MarkingProfileFeatures& f, const MarkingParams& p, double min_response) {
  if (f.observed_length < p.min_observed_length) return std::nullopt;
  if (f.peak_response < min_response || f.coverage < p.min_coverage) return MarkingType::kNotDetected;
  if (f.coverage >= p.solid_coverage) return MarkingType::kSolid;
  if (f.runs >= 3 && (f.mean_run_length < p.max_dot_length || (f.seen_gaps >= 2 && f.mean_gap_length < p.max_dot_gap))) {
    return MarkingType::kBottsDots;
  }
  // A painted run longer than any dash (censored: at least that long): a solid line partly hidden.
  if (f.longest_run >= p.solid_min_run) return MarkingType::kSolid;
  // Dashes need bare road seen between or beside them; an unseen stretch is no gap.
  if (f.longest_bare >= p.min_gap_length) return MarkingType::kDashed;
  return std::nullopt;
}

MarkingType classify_marking(const MarkingProfileFeatures& f, const MarkingParams& p, double min_response) {
  if (auto v = vote_marking(f, p, min_response)) return *v;
  if (f.peak_response < min_response || f.coverage < p.min_coverage) return MarkingType::kNotDetected;
  if (f.coverage >= p.solid_coverage) return MarkingType::kSolid;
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
