// Parameters of the multi-object tracker, loaded from deploy/config/tracker.yaml.
#pragma once

#include "surround/common/config.hpp"
#include "surround/common/status.hpp"

namespace surround::tracking {

// Measurement noise of one sensor kind, used when a measurement carries no covariance.
struct SensorNoise {
  double position_sigma_x = 0.3;   // [m] lateral position standard deviation
  double position_sigma_z = 0.3;   // [m] longitudinal position standard deviation
  double velocity_sigma = 0.5;     // [m/s] per-axis standard deviation of a reported velocity
};

struct TrackerParams {
  // Motion model (Eq. 7.3).
  double sigma_a = 1.0;                 // [m/s^2] white acceleration noise per axis (highway traffic)

  // Association.
  double gate_chi2 = 11.83;             // squared Mahalanobis gate on position (chi-square, 2 dof, 99.73 % = 3 sigma)

  // Track management.
  int confirm_hits = 3;                 // M: hits needed to confirm a tentative track ...
  int confirm_window = 5;               // N: ... within this many scans that could have seen it
  double max_coast = 1.0;               // [s] a track not updated for longer is deleted
  double max_position_sigma = 5.0;      // [m] a track whose largest position std. dev. exceeds this is deleted
  int max_tracks = 256;                 // tracks kept at most; extra births are dropped

  // Duplicate merging, after every scan: two tracks whose positions are at most merge_max_distance
  // apart and whose state difference x_a - x_b passes merge_chi2 on P_a + P_b are one object; the
  // confirmed, else the older, one is kept. merge_chi2 is the 4-dof 99 % point (13.28) times 3: in
  // manoeuvring traffic the constant-velocity P is over-confident, and two tracks of one car (one
  // fed by a lidar, one by a radar) sit at d^2 = 20-30 on the synthetic drives.
  double merge_chi2 = 40.0;             // squared Mahalanobis gate on (X, vX, Z, vZ); 0 disables merging
  double merge_max_distance = 1.0;      // [m] below the spacing of real neighbours (adjacent lanes: 3.5 m)

  // Initialisation.
  double initial_velocity_sigma = 10.0; // [m/s] per-axis std. dev. of a new track's velocity without a measured one

  // Non-kinematic attributes (width, length, heading, yaw rate), low-pass filtered.
  double attribute_smoothing = 0.3;     // weight of a new measurement in (0, 1]
  double min_speed_for_heading = 1.0;   // [m/s] below this the heading is not taken from the velocity

  // Input sanity.
  double timestamp_tolerance = 0.005;   // [s] a scan may be this much older than the newest one processed
  SensorNoise radar{0.5, 0.25, 0.3};   // [m, m, m/s] radar: coarse lateral, good range and range rate
  SensorNoise lidar{0.15, 0.15, 1.0};  // [m, m, m/s] lidar: precise position, velocity by differencing
};

// Reads the keys of `section` (e.g. cfg.section("tracker")) over the defaults; range errors name
// the key. Call finish() on the root reader afterwards to catch unknown keys as well.
Result<TrackerParams> load_tracker_params(ConfigReader section);

}  // namespace surround::tracking
