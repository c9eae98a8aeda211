// Multi-object tracker for radar and lidar objects: constant-velocity Kalman filters (Eq. 7.3)
// in the ego frame, ego-motion compensated with CAN data (Eq. 7.4), gated global-nearest-neighbour
// association, M-of-N confirmation and coast-time deletion.
//
//   tracking::MultiObjectTracker tracker(params);
//   for (const ObjectScan& scan : scans) {             // all sensors, in time order
//     // feed ego.add(can) with every CAN sample up to scan.timestamp_ns first
//     SURROUND_RETURN_IF_ERROR(tracker.process_scan(scan, ego));
//   }
//   std::vector<TrackedObject> now = tracker.tracks_at(t, ego);
//
// Track positions are relative to the ego vehicle; track velocities are over ground, expressed in
// the current ego frame. Measured velocities (relative to the ego) are converted to over ground
// with the ego speed and yaw rate at the scan time (ego::over_ground_velocity).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "surround/common/status.hpp"
#include "surround/common/types.hpp"
#include "surround/ego/ego_motion_estimator.hpp"
#include "surround/tracking/tracker_params.hpp"

namespace surround::tracking {

class MultiObjectTracker {
 public:
  explicit MultiObjectTracker(const TrackerParams& params);
  ~MultiObjectTracker();
  MultiObjectTracker(const MultiObjectTracker& other);
  MultiObjectTracker& operator=(const MultiObjectTracker& other);
  MultiObjectTracker(MultiObjectTracker&&) noexcept;
  MultiObjectTracker& operator=(MultiObjectTracker&&) noexcept;

  // Predicts every track to scan.timestamp_ns (ego-compensated with `ego`), associates, updates,
  // manages tracks. Rejects, leaving the tracker unchanged, a scan with a non-finite field, a
  // negative extent, a position covariance that is not symmetric positive definite (the message
  // names the object index and field), or a timestamp older than the newest processed scan by more
  // than params.timestamp_tolerance. Without CAN data the ego is taken to be at rest.
  Status process_scan(const ObjectScan& scan, const ego::EgoMotionEstimator& ego);

  // Tracks predicted (not updated) to time t in the ego frame at t; confirmed only unless asked.
  // lane_index is kLaneUnknown (lane assignment is not the tracker's job).
  std::vector<TrackedObject> tracks_at(TimestampNs t, const ego::EgoMotionEstimator& ego,
                                       bool include_tentative = false) const;

  // Drops every track and the time base. Track ids keep counting: an id is never reused by this
  // tracker instance.
  void reset();

  const TrackerParams& params() const;
  // The time the tracks' state refers to (the last processed scan), nullopt before the first.
  std::optional<TimestampNs> time() const;
  std::size_t track_count() const;  // tentative and confirmed

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace surround::tracking
