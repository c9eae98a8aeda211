// Integrates CAN speed and yaw rate into the ego motion between two instants.
//
//   ego::EgoMotionEstimator ego;
//   SURROUND_RETURN_IF_ERROR(ego.add(can_sample));      // sanity-gated
//   ego::EgoDelta d = ego.delta(t_previous, t_now);     // arcs of Eq. 7.4, piecewise
#pragma once

#include <deque>
#include <optional>

#include "surround/common/status.hpp"
#include "surround/common/types.hpp"
#include "surround/ego/ego_motion.hpp"

namespace surround::ego {

constexpr double kMaxPlausibleSpeed = 100.0;    // [m/s] above this a CAN speed is rejected
constexpr double kMaxPlausibleYawRate = 3.0;    // [rad/s] above this |yaw rate| is rejected
constexpr double kDefaultHistoryHorizon = 10.0; // [s] CAN history kept behind the newest sample

class EgoMotionEstimator {
 public:
  // history_horizon [s]: samples older than (newest - horizon) are pruned, keeping the one
  // just before the horizon so that delta() stays exact back to it.
  explicit EgoMotionEstimator(double history_horizon = kDefaultHistoryHorizon);

  // Accepts a sample, or says why not (state unchanged): NaN/inf, speed < 0 or > 100 m/s,
  // |yaw rate| > 3 rad/s, timestamp before the newest sample. A sample with the newest sample's
  // timestamp replaces it.
  Status add(const CanSample& sample);

  // The ego motion from time `from` to time `to` [ns], in the ego frame at `from`. Each sample
  // holds from its timestamp until the next; the last is extrapolated, the first held before it.
  // to < from gives the inverse motion. With no samples the ego is taken to be at rest.
  EgoDelta delta(TimestampNs from, TimestampNs to) const;

  // The sample in effect at t (its own timestamp kept): the newest with timestamp <= t, or the
  // first one for t before it. nullopt before any sample was added.
  std::optional<CanSample> state_at(TimestampNs t) const;

  bool empty() const { return samples_.empty(); }
  std::size_t size() const { return samples_.size(); }
  void reset() { samples_.clear(); }

 private:
  EgoDelta forward_delta(TimestampNs from, TimestampNs to) const;  // requires from <= to
  double history_horizon_;  // [s]
  std::deque<CanSample> samples_;  // sorted by timestamp
};

}  // namespace surround::ego
