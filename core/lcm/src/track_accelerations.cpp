#include "surround/lcm/track_accelerations.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_set>

namespace surround::lcm {

Result<TrackAccelerations> TrackAccelerations::create(double window, int min_samples) {
  if (!(window > 0.0 && window <= 10.0)) {
    return invalid_argument("TrackAccelerations window = " + std::to_string(window) + " s is outside (0, 10]");
  }
  if (min_samples < 2) {
    return invalid_argument("TrackAccelerations min_samples = " + std::to_string(min_samples) + " must be >= 2");
  }
  TrackAccelerations a;
  a.window_ = window;
  a.min_samples_ = min_samples;
  return a;
}

void TrackAccelerations::update(TimestampNs t, const std::vector<TrackedObject>& tracks) {
  if (started_ && t < last_) history_.clear();
  started_ = true;
  last_ = t;
  const double now = ns_to_seconds(t);
  std::unordered_set<std::uint32_t> seen;
  for (const TrackedObject& o : tracks) {
    if (!std::isfinite(o.velocity.y())) continue;
    seen.insert(o.track_id);
    std::vector<Sample>& h = history_[o.track_id];
    h.push_back({now, o.velocity.y()});
    const auto first_kept = std::find_if(h.begin(), h.end(), [&](const Sample& s) { return s.t >= now - window_ - 1e-9; });
    h.erase(h.begin(), first_kept);
  }
  for (auto it = history_.begin(); it != history_.end();) {
    it = seen.count(it->first) ? std::next(it) : history_.erase(it);
  }
}

std::optional<double> TrackAccelerations::acceleration(std::uint32_t track_id) const {
  const auto it = history_.find(track_id);
  if (it == history_.end()) return std::nullopt;
  const std::vector<Sample>& h = it->second;
  if (static_cast<int>(h.size()) < min_samples_ || h.back().t - h.front().t < 0.5 * window_) return std::nullopt;
  double mean_t = 0.0, mean_v = 0.0;
  for (const Sample& s : h) {
    mean_t += s.t;
    mean_v += s.v;
  }
  mean_t /= h.size();
  mean_v /= h.size();
  double stt = 0.0, stv = 0.0;
  for (const Sample& s : h) {
    stt += (s.t - mean_t) * (s.t - mean_t);
    stv += (s.t - mean_t) * (s.v - mean_v);
  }
  if (stt <= 0.0) return std::nullopt;
  return stv / stt;
}

}  // namespace surround::lcm
