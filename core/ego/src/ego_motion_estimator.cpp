#include "surround/ego/ego_motion_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace surround::ego {

namespace {
std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}
}  // namespace

EgoMotionEstimator::EgoMotionEstimator(double history_horizon)
    : history_horizon_(std::isfinite(history_horizon) && history_horizon > 0 ? history_horizon
                                                                               : kDefaultHistoryHorizon) {}

Status EgoMotionEstimator::add(const CanSample& sample) {
  const std::string where = "CAN sample at t=" + std::to_string(sample.timestamp_ns) + " ns: ";
  if (!std::isfinite(sample.speed)) return invalid_argument(where + "speed = " + num(sample.speed) + " is not finite");
  if (!std::isfinite(sample.yaw_rate)) {
    return invalid_argument(where + "yaw_rate = " + num(sample.yaw_rate) + " is not finite");
  }
  if (sample.speed < 0.0 || sample.speed > kMaxPlausibleSpeed) {
    return invalid_argument(where + "speed = " + num(sample.speed) + " m/s is out of range: allowed [0, " +
                            num(kMaxPlausibleSpeed) + "] (reverse driving is not supported)");
  }
  if (std::abs(sample.yaw_rate) > kMaxPlausibleYawRate) {
    return invalid_argument(where + "yaw_rate = " + num(sample.yaw_rate) + " rad/s is out of range: allowed [-" +
                            num(kMaxPlausibleYawRate) + ", " + num(kMaxPlausibleYawRate) + "]");
  }
  if (!samples_.empty() && sample.timestamp_ns < samples_.back().timestamp_ns) {
    return out_of_range(where + "timestamp_ns = " + std::to_string(sample.timestamp_ns) +
                        " goes backwards: the newest sample is at " + std::to_string(samples_.back().timestamp_ns) +
                        " ns; feed samples in time order");
  }
  if (!samples_.empty() && sample.timestamp_ns == samples_.back().timestamp_ns) {
    samples_.back() = sample;
  } else {
    samples_.push_back(sample);
  }
  // Prune: keep the newest sample at or before the horizon, drop everything older.
  const TimestampNs horizon = sample.timestamp_ns - seconds_to_ns(history_horizon_);
  while (samples_.size() >= 2 && samples_[1].timestamp_ns <= horizon) samples_.pop_front();
  return Status::ok_status();
}

EgoDelta EgoMotionEstimator::forward_delta(TimestampNs from, TimestampNs to) const {
  EgoDelta total;
  if (samples_.empty() || from == to) return total;
  // First sample whose timestamp is after `from`; the one before it (or the first) is in effect.
  auto next = std::upper_bound(samples_.begin(), samples_.end(), from,
                               [](TimestampNs t, const CanSample& s) { return t < s.timestamp_ns; });
  auto current = next == samples_.begin() ? samples_.begin() : std::prev(next);
  TimestampNs t = from;
  while (t < to) {
    const TimestampNs end = next == samples_.end() ? to : std::min(to, next->timestamp_ns);
    total = compose(total, ego_motion_arc(current->speed, current->yaw_rate, ns_to_seconds(end - t)));
    t = end;
    if (next != samples_.end()) {
      current = next;
      ++next;
    }
  }
  return total;
}

EgoDelta EgoMotionEstimator::delta(TimestampNs from, TimestampNs to) const {
  if (to >= from) return forward_delta(from, to);
  return inverse(forward_delta(to, from));
}

std::optional<CanSample> EgoMotionEstimator::state_at(TimestampNs t) const {
  if (samples_.empty()) return std::nullopt;
  auto next = std::upper_bound(samples_.begin(), samples_.end(), t,
                               [](TimestampNs time, const CanSample& s) { return time < s.timestamp_ns; });
  return next == samples_.begin() ? samples_.front() : *std::prev(next);
}

}  // namespace surround::ego
