// Longitudinal accelerations of tracked vehicles, estimated from their velocity history, for the
// recommender's RSS prediction (LcmParams::rss_track_acceleration). The tracker's constant-velocity
// filter gives no acceleration, and its velocity lags an accelerating vehicle; the recommender is a
// function of one map update, so the history is kept here, fed every update.
//
//   TrackAccelerations accelerations;
//   accelerations.update(t, tracks);            // every map update, the same tracks
//   context.track_accelerations = &accelerations;
#pragma once

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "surround/common/status.hpp"
#include "surround/common/types.hpp"

namespace surround::lcm {

class TrackAccelerations {
 public:
  // window [s]: the least-squares slope of each track's velocity over the samples of the last
  // `window` seconds; at least min_samples of them, spanning half the window, give an estimate.
  // window in (0, 10], min_samples >= 2 (else INVALID_ARGUMENT naming the argument).
  static Result<TrackAccelerations> create(double window = 1.0, int min_samples = 5);
  TrackAccelerations() = default;

  // Adds each track's along-z velocity [m/s] at t [ns] (over ground, TrackedObject::velocity.y());
  // forgets tracks absent from `tracks` and samples older than the window. Times must not go back
  // (an earlier t resets the history).
  void update(TimestampNs t, const std::vector<TrackedObject>& tracks);
  // [m/s^2] along z, or nullopt while the track's history is too short.
  std::optional<double> acceleration(std::uint32_t track_id) const;

 private:
  struct Sample {
    double t = 0.0;  // [s]
    double v = 0.0;  // [m/s]
  };
  double window_ = 1.0;   // [s]
  int min_samples_ = 5;
  TimestampNs last_ = 0;
  bool started_ = false;
  std::unordered_map<std::uint32_t, std::vector<Sample>> history_;
};

}  // namespace surround::lcm
