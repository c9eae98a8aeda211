#include "track_evaluation.hpp"

#include <cmath>
#include <cstdlib>

#include <nlohmann/json.hpp>

namespace surround::client {

Result<eval::TrackingMetrics> evaluate_tracks(const std::vector<v1::PerceptionResult>& results,
                                              const drive::Drive& drive, const TrackEvaluationParams& params) {
  if (drive.ground_truth.empty()) {
    return failed_precondition(drive.directory + " has no ground_truth.jsonl: only synthetic drives can be scored");
  }
  constexpr TimestampNs kTolerance = 5'000'000;  // [ns]
  std::vector<eval::EvalFrame> frames;
  std::size_t g = 0;
  const TimestampNs first = results.empty() ? 0 : results.front().timestamp_ns();
  for (const v1::PerceptionResult& r : results) {
    if (r.dropped()) continue;
    if (ns_to_seconds(r.timestamp_ns() - first) < params.settle_time) continue;
    while (g + 1 < drive.ground_truth.size() &&
           std::llabs(drive.ground_truth[g + 1].timestamp_ns - r.timestamp_ns()) <=
               std::llabs(drive.ground_truth[g].timestamp_ns - r.timestamp_ns())) {
      ++g;
    }
    const auto& truth_frame = drive.ground_truth[g];
    if (std::llabs(truth_frame.timestamp_ns - r.timestamp_ns()) > kTolerance) continue;
    eval::EvalFrame f;
    f.timestamp_ns = r.timestamp_ns();
    for (const auto& t : r.tracks()) f.tracks.push_back({t.track_id(), {t.position().x(), t.position().z()}});
    for (const auto& v : truth_frame.vehicles) f.truth.push_back({v.id, v.position});
    frames.push_back(std::move(f));
  }
  if (frames.empty()) return failed_precondition("no result has a ground-truth frame at its timestamp");
  eval::EvalParams ep;
  ep.max_range = params.max_range;
  ep.match_gate = params.match_gate;
  return eval::evaluate_tracking(frames, ep);
}

std::string metrics_to_json(const eval::TrackingMetrics& m, const TrackEvaluationParams& params, std::size_t frames) {
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json j = {
      {"frames", frames},
      {"max_range_m", params.max_range},
      {"match_gate_m", params.match_gate},
      {"position_rmse_m", num(m.position_rmse)},
      {"motp_m", num(m.motp)},
      {"mota", num(m.mota)},
      {"recall", num(m.recall)},
      {"precision", num(m.precision)},
      {"identity_switches", m.identity_switches},
      {"fragmentations", m.fragmentations},
      {"matches", m.matches},
      {"misses", m.misses},
      {"false_positives", m.false_positives},
      {"ground_truth_count", m.ground_truth_count},
  };
  return j.dump(2);
}

}  // namespace surround::client
