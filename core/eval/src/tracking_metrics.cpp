#include "surround/eval/tracking_metrics.hpp"

#include <cmath>
#include <map>
#include <set>
#include <unordered_map>

#include "surround/tracking/assignment.hpp"

namespace surround::eval {

namespace {

// What the evaluation remembers about one truth object between frames.
struct TruthHistory {
  std::optional<std::int64_t> last_matched_track;  // over all earlier frames
  bool matched_in_previous_frame = false;          // in its previous frame inside the region
  bool ever_matched = false;
};

bool in_region(const EvalParams& params, const Eigen::Vector2d& p) {
  if (p.norm() > params.max_range) return false;
  return !params.in_coverage || params.in_coverage(p);
}

double ratio(double numerator, double denominator) {
  return denominator > 0 ? numerator / denominator : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

TrackingMetrics evaluate_tracking(const std::vector<EvalFrame>& frames, const EvalParams& params) {
  TrackingMetrics m;
  std::unordered_map<std::int64_t, TruthHistory> history;
  std::unordered_map<std::int64_t, std::int64_t> previous_matches;  // truth id -> track id, previous frame
  double sum_distance = 0.0, sum_squared = 0.0;                      // [m], [m^2]

  for (const EvalFrame& frame : frames) {
    std::vector<const EvalObject*> truth;
    for (const EvalObject& o : frame.truth) {
      if (in_region(params, o.position)) truth.push_back(&o);
    }
    m.ground_truth_count += static_cast<int>(truth.size());
    std::vector<int> truth_to_track(truth.size(), -1);
    std::vector<char> track_used(frame.tracks.size(), false);

    // 1. CLEAR-MOT: keep the previous frame's correspondence while it is still within the gate.
    for (std::size_t i = 0; i < truth.size(); ++i) {
      auto prev = previous_matches.find(truth[i]->id);
      if (prev == previous_matches.end()) continue;
      for (std::size_t j = 0; j < frame.tracks.size(); ++j) {
        if (track_used[j] || frame.tracks[j].id != prev->second) continue;
        if ((frame.tracks[j].position - truth[i]->position).norm() <= params.match_gate) {
          truth_to_track[i] = static_cast<int>(j);
          track_used[j] = true;
        }
        break;
      }
    }

    // 2. The rest: optimal assignment on Euclidean distance within the gate.
    std::vector<int> free_truth, free_tracks;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      if (truth_to_track[i] < 0) free_truth.push_back(static_cast<int>(i));
    }
    for (std::size_t j = 0; j < frame.tracks.size(); ++j) {
      if (!track_used[j]) free_tracks.push_back(static_cast<int>(j));
    }
    Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(static_cast<int>(free_truth.size()),
                                                     static_cast<int>(free_tracks.size()), tracking::kForbiddenCost);
    for (std::size_t a = 0; a < free_truth.size(); ++a) {
      for (std::size_t b = 0; b < free_tracks.size(); ++b) {
        const double d = (frame.tracks[free_tracks[b]].position - truth[free_truth[a]]->position).norm();
        if (d <= params.match_gate) cost(static_cast<int>(a), static_cast<int>(b)) = d;
      }
    }
    const std::vector<int> assigned = tracking::solve_assignment(cost);
    for (std::size_t a = 0; a < free_truth.size(); ++a) {
      if (assigned[a] < 0) continue;
      truth_to_track[free_truth[a]] = free_tracks[assigned[a]];
      track_used[free_tracks[assigned[a]]] = true;
    }

    // 3. Count matches, misses, switches, fragmentations.
    std::unordered_map<std::int64_t, std::int64_t> matches_now;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      TruthHistory& h = history[truth[i]->id];
      if (truth_to_track[i] < 0) {
        ++m.misses;
        h.matched_in_previous_frame = false;
        continue;
      }
      const EvalObject& track = frame.tracks[truth_to_track[i]];
      const double d = (track.position - truth[i]->position).norm();
      ++m.matches;
      sum_distance += d;
      sum_squared += d * d;
      if (h.last_matched_track && *h.last_matched_track != track.id) ++m.identity_switches;
      if (h.ever_matched && !h.matched_in_previous_frame) ++m.fragmentations;
      h.last_matched_track = track.id;
      h.ever_matched = true;
      h.matched_in_previous_frame = true;
      matches_now[truth[i]->id] = track.id;
    }
    for (std::size_t j = 0; j < frame.tracks.size(); ++j) {
      if (!track_used[j] && in_region(params, frame.tracks[j].position)) ++m.false_positives;
    }
    previous_matches = std::move(matches_now);
  }

  m.position_rmse = m.matches > 0 ? std::sqrt(sum_squared / m.matches) : std::numeric_limits<double>::quiet_NaN();
  m.motp = ratio(sum_distance, m.matches);
  m.mota = 1.0 - ratio(m.misses + m.false_positives + m.identity_switches, m.ground_truth_count);
  m.recall = ratio(m.matches, m.ground_truth_count);
  m.precision = ratio(m.matches, m.matches + m.false_positives);
  return m;
}

EvalFrame make_eval_frame(TimestampNs timestamp_ns, const std::vector<TrackedObject>& tracks,
                          std::vector<EvalObject> truth) {
  EvalFrame f;
  f.timestamp_ns = timestamp_ns;
  f.truth = std::move(truth);
  for (const TrackedObject& t : tracks) f.tracks.push_back({static_cast<std::int64_t>(t.track_id), t.position});
  return f;
}

}  // namespace surround::eval
