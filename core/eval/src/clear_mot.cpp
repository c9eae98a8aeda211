#include "surround/eval/clear_mot.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>

#include "surround/tracking/assignment.hpp"

namespace surround::eval {

namespace {

bool allowed(double d) { return std::isfinite(d); }

bool ignored_if_unmatched(const DistanceFrame& f, std::size_t j) {
  return j < f.track_ignored_if_unmatched.size() && f.track_ignored_if_unmatched[j];
}

double ratio(double numerator, double denominator) {
  return denominator > 0 ? numerator / denominator : std::numeric_limits<double>::quiet_NaN();
}

// What the evaluation remembers about one truth object between frames.
struct TruthHistory {
  std::optional<std::int64_t> last_matched_track;  // over all earlier frames
  bool matched_in_previous_frame = false;          // in its previous frame present
  bool ever_matched = false;
  int frames_present = 0;
  int frames_matched = 0;
};

// The frame's truth -> track index (-1 = none), CLEAR-MOT rule first, then the optimal assignment.
std::vector<int> match_frame(const DistanceFrame& f,
                             const std::unordered_map<std::int64_t, std::int64_t>& previous_matches) {
  const std::size_t n = f.truth_ids.size(), m = f.track_ids.size();
  std::vector<int> truth_to_track(n, -1);
  std::vector<char> track_used(m, false);
  for (std::size_t i = 0; i < n; ++i) {
    const auto prev = previous_matches.find(f.truth_ids[i]);
    if (prev == previous_matches.end()) continue;
    for (std::size_t j = 0; j < m; ++j) {
      if (track_used[j] || f.track_ids[j] != prev->second) continue;
      if (allowed(f.distance(static_cast<int>(i), static_cast<int>(j)))) {
        truth_to_track[i] = static_cast<int>(j);
        track_used[j] = true;
      }
      break;
    }
  }
  std::vector<int> free_truth, free_tracks;
  for (std::size_t i = 0; i < n; ++i) {
    if (truth_to_track[i] < 0) free_truth.push_back(static_cast<int>(i));
  }
  for (std::size_t j = 0; j < m; ++j) {
    if (!track_used[j]) free_tracks.push_back(static_cast<int>(j));
  }
  Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(static_cast<int>(free_truth.size()),
                                                   static_cast<int>(free_tracks.size()), tracking::kForbiddenCost);
  for (std::size_t a = 0; a < free_truth.size(); ++a) {
    for (std::size_t b = 0; b < free_tracks.size(); ++b) {
      const double d = f.distance(free_truth[a], free_tracks[b]);
      if (allowed(d)) cost(static_cast<int>(a), static_cast<int>(b)) = d;
    }
  }
  const std::vector<int> assigned = tracking::solve_assignment(cost);
  for (std::size_t a = 0; a < free_truth.size(); ++a) {
    if (assigned[a] >= 0) truth_to_track[free_truth[a]] = free_tracks[assigned[a]];
  }
  return truth_to_track;
}

}  // namespace

Status validate(const std::vector<DistanceFrame>& frames) {
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const DistanceFrame& f = frames[k];
    const std::string at = "distance frame " + std::to_string(k) + ": ";
    if (f.distance.rows() != static_cast<Eigen::Index>(f.truth_ids.size()) ||
        f.distance.cols() != static_cast<Eigen::Index>(f.track_ids.size())) {
      return invalid_argument(at + "distance is " + std::to_string(f.distance.rows()) + " x " +
                              std::to_string(f.distance.cols()) + ", expected truth x tracks = " +
                              std::to_string(f.truth_ids.size()) + " x " + std::to_string(f.track_ids.size()));
    }
    if (!f.track_ignored_if_unmatched.empty() && f.track_ignored_if_unmatched.size() != f.track_ids.size()) {
      return invalid_argument(at + "track_ignored_if_unmatched has " + std::to_string(f.track_ignored_if_unmatched.size()) +
                              " entries for " + std::to_string(f.track_ids.size()) + " tracks");
    }
    std::set<std::int64_t> seen;
    for (std::int64_t id : f.truth_ids) {
      if (!seen.insert(id).second) return invalid_argument(at + "truth id " + std::to_string(id) + " appears twice");
    }
  }
  return Status::ok_status();
}

IdentityMetrics evaluate_identity(const std::vector<DistanceFrame>& frames) {
  // Dense indices for the ids, detections per id, and co-occurrence counts (frames where the pair
  // may match).
  std::map<std::int64_t, int> truth_index, track_index;
  std::vector<long> truth_count, track_count;
  std::map<std::pair<int, int>, long> overlap;
  for (const DistanceFrame& f : frames) {
    std::vector<int> ti(f.truth_ids.size()), hi(f.track_ids.size());
    for (std::size_t i = 0; i < f.truth_ids.size(); ++i) {
      auto [it, inserted] = truth_index.emplace(f.truth_ids[i], static_cast<int>(truth_index.size()));
      if (inserted) truth_count.push_back(0);
      ti[i] = it->second;
      ++truth_count[ti[i]];
    }
    for (std::size_t j = 0; j < f.track_ids.size(); ++j) {
      bool may_match = false;
      for (std::size_t i = 0; i < f.truth_ids.size(); ++i) {
        may_match = may_match || allowed(f.distance(static_cast<int>(i), static_cast<int>(j)));
      }
      if (ignored_if_unmatched(f, j) && !may_match) {
        hi[j] = -1;
        continue;
      }
      auto [it, inserted] = track_index.emplace(f.track_ids[j], static_cast<int>(track_index.size()));
      if (inserted) track_count.push_back(0);
      hi[j] = it->second;
      ++track_count[hi[j]];
    }
    for (std::size_t i = 0; i < f.truth_ids.size(); ++i) {
      for (std::size_t j = 0; j < f.track_ids.size(); ++j) {
        if (hi[j] >= 0 && allowed(f.distance(static_cast<int>(i), static_cast<int>(j)))) ++overlap[{ti[i], hi[j]}];
      }
    }
  }
  IdentityMetrics id;
  long total_truth = 0, total_tracks = 0;
  for (long c : truth_count) total_truth += c;
  for (long c : track_count) total_tracks += c;
  if (!overlap.empty()) {
    // Maximise the overlap: cost = max - overlap >= 0 (every pair allowed, so min(n, m) pairs form).
    long max_overlap = 0;
    for (const auto& [pair, c] : overlap) max_overlap = std::max(max_overlap, c);
    Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(static_cast<int>(truth_count.size()),
                                                     static_cast<int>(track_count.size()),
                                                     static_cast<double>(max_overlap));
    for (const auto& [pair, c] : overlap) cost(pair.first, pair.second) = static_cast<double>(max_overlap - c);
    const std::vector<int> assigned = tracking::solve_assignment(cost);
    for (std::size_t r = 0; r < assigned.size(); ++r) {
      if (assigned[r] < 0) continue;
      const auto it = overlap.find({static_cast<int>(r), assigned[r]});
      if (it != overlap.end()) id.true_positives += it->second;
    }
  }
  id.false_negatives = total_truth - id.true_positives;
  id.false_positives = total_tracks - id.true_positives;
  id.idf1 = ratio(2.0 * id.true_positives, 2.0 * id.true_positives + id.false_positives + id.false_negatives);
  id.idp = ratio(id.true_positives, id.true_positives + id.false_positives);
  id.idr = ratio(id.true_positives, id.true_positives + id.false_negatives);
  return id;
}

MotSummary evaluate_distances(const std::vector<DistanceFrame>& frames) {
  MotSummary s;
  std::unordered_map<std::int64_t, TruthHistory> history;
  std::unordered_map<std::int64_t, std::int64_t> previous_matches;  // truth id -> track id, previous frame
  double sum_distance = 0.0;
  for (const DistanceFrame& f : frames) {
    ++s.frames;
    s.ground_truth_count += static_cast<int>(f.truth_ids.size());
    const std::vector<int> truth_to_track = match_frame(f, previous_matches);
    std::vector<char> track_used(f.track_ids.size(), false);
    std::unordered_map<std::int64_t, std::int64_t> matches_now;
    auto& pairs = s.matched_pairs.emplace_back();
    for (std::size_t i = 0; i < f.truth_ids.size(); ++i) {
      TruthHistory& h = history[f.truth_ids[i]];
      ++h.frames_present;
      const int j = truth_to_track[i];
      if (j < 0) {
        ++s.misses;
        h.matched_in_previous_frame = false;
        continue;
      }
      track_used[j] = true;
      const std::int64_t track_id = f.track_ids[j];
      ++s.matches;
      ++h.frames_matched;
      sum_distance += f.distance(static_cast<int>(i), j);
      if (h.last_matched_track && *h.last_matched_track != track_id) ++s.identity_switches;
      if (h.ever_matched && !h.matched_in_previous_frame) ++s.fragmentations;
      h.last_matched_track = track_id;
      h.ever_matched = true;
      h.matched_in_previous_frame = true;
      matches_now[f.truth_ids[i]] = track_id;
      pairs.emplace_back(static_cast<int>(i), j);
    }
    for (std::size_t j = 0; j < f.track_ids.size(); ++j) {
      if (!track_used[j] && !ignored_if_unmatched(f, j)) ++s.false_positives;
    }
    previous_matches = std::move(matches_now);
  }
  for (const auto& [id, h] : history) {
    ++s.unique_truth;
    const double tracked = static_cast<double>(h.frames_matched) / h.frames_present;
    if (tracked >= 0.8) ++s.mostly_tracked;
    else if (tracked >= 0.2) ++s.partially_tracked;
    else ++s.mostly_lost;
  }
  s.motp = ratio(sum_distance, s.matches);
  s.mota = 1.0 - ratio(s.misses + s.false_positives + s.identity_switches, s.ground_truth_count);
  s.recall = ratio(s.matches, s.ground_truth_count);
  s.precision = ratio(s.matches, s.matches + s.false_positives);
  s.identity = evaluate_identity(frames);
  return s;
}

}  // namespace surround::eval
