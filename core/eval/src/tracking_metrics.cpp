#include "surround/eval/tracking_metrics.hpp"

#include <cmath>
#include <limits>

namespace surround::eval {

namespace {

bool in_region(const EvalParams& params, const Eigen::Vector2d& p) {
  if (p.norm() > params.max_range) return false;
  return !params.in_coverage || params.in_coverage(p);
}

}  // namespace

std::vector<DistanceFrame> distance_frames(const std::vector<EvalFrame>& frames, const EvalParams& params) {
  std::vector<DistanceFrame> out;
  out.reserve(frames.size());
  for (const EvalFrame& frame : frames) {
    DistanceFrame& d = out.emplace_back();
    std::vector<const EvalObject*> truth;
    for (const EvalObject& o : frame.truth) {
      if (in_region(params, o.position)) {
        truth.push_back(&o);
        d.truth_ids.push_back(o.id);
      }
    }
    d.distance = Eigen::MatrixXd::Constant(static_cast<int>(truth.size()), static_cast<int>(frame.tracks.size()),
                                           std::numeric_limits<double>::quiet_NaN());
    for (std::size_t j = 0; j < frame.tracks.size(); ++j) {
      d.track_ids.push_back(frame.tracks[j].id);
      d.track_ignored_if_unmatched.push_back(!in_region(params, frame.tracks[j].position));
      for (std::size_t i = 0; i < truth.size(); ++i) {
        const double dist = (frame.tracks[j].position - truth[i]->position).norm();
        if (dist <= params.match_gate) d.distance(static_cast<int>(i), static_cast<int>(j)) = dist;
      }
    }
  }
  return out;
}

TrackingMetrics evaluate_tracking(const std::vector<EvalFrame>& frames, const EvalParams& params) {
  const std::vector<DistanceFrame> distances = distance_frames(frames, params);
  const MotSummary s = evaluate_distances(distances);
  TrackingMetrics m;
  double sum_squared = 0.0;  // [m^2]
  for (std::size_t k = 0; k < distances.size(); ++k) {
    for (const auto& [i, j] : s.matched_pairs[k]) sum_squared += std::pow(distances[k].distance(i, j), 2);
  }
  m.position_rmse = s.matches > 0 ? std::sqrt(sum_squared / s.matches) : std::numeric_limits<double>::quiet_NaN();
  m.identity_switches = s.identity_switches;
  m.fragmentations = s.fragmentations;
  m.mota = s.mota;
  m.motp = s.motp;
  m.recall = s.recall;
  m.precision = s.precision;
  m.matches = s.matches;
  m.misses = s.misses;
  m.false_positives = s.false_positives;
  m.ground_truth_count = s.ground_truth_count;
  m.identity = s.identity;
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
