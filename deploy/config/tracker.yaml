# Multi-object tracker (core/tracking). Every key is optional; the values shown are the defaults.
tracker:
  # Motion model (Eq. 7.3): white acceleration noise per axis [m/s^2], range [0.01, 20];
  # 1 m/s^2 suits highway traffic, raise it for urban manoeuvres
  sigma_a: 1.0
  # Association gate: squared Mahalanobis distance on position (chi-square, 2 dof;
  # 9.21 = 99 %, 11.83 = 99.73 % i.e. 3 sigma), range [1, 100]
  gate_chi2: 11.83
  # Confirmation: M hits ... [1, 50]
  confirm_hits: 3
  # ... within N scans of the sensors that have seen the track [1, 50]; confirm_hits <= confirm_window
  confirm_window: 5
  # Delete a track not updated for longer than this [s], range [0, 10]
  max_coast: 1.0
  # Delete a track whose largest position standard deviation exceeds this [m], range [0.1, 100]
  max_position_sigma: 5.0
  # Tracks kept at most; births beyond are dropped, range [1, 10000]
  max_tracks: 256
  # Duplicate merging after every scan: two tracks of one object (e.g. one fed by a lidar, one by a
  # radar, or a birth from a split detection) become one, keeping the confirmed, else the older,
  # track, when the squared Mahalanobis distance of their (X, vX, Z, vZ) difference over P_a + P_b
  # is at most merge_chi2 (4 dof: 13.28 = 99 %; 40 allows for the over-confident constant-velocity
  # covariance in manoeuvring traffic), range [0, 100], 0 disables merging ...
  merge_chi2: 40.0
  # ... and their positions are at most this far apart [m], range [0, 10]; keep it below the
  # spacing of real neighbours (adjacent lanes 3.5 m, a car length)
  merge_max_distance: 1.0
  # Velocity std. dev. of a new track when the measurement has no velocity [m/s], range [0.1, 100]
  initial_velocity_sigma: 10.0
  # Weight of a new measurement in the low-pass of width, length, heading, yaw rate, range [0.01, 1]
  attribute_smoothing: 0.3
  # Below this speed the heading is not derived from the velocity [m/s], range [0, 50]
  min_speed_for_heading: 1.0
  # A scan may be older than the newest one processed by at most this [s], range [0, 1]
  timestamp_tolerance: 0.005
  # Noise of measurements that carry no covariance, per sensor kind
  radar:
    position_sigma_x: 0.5   # [m] lateral, range [0.01, 10]
    position_sigma_z: 0.25  # [m] longitudinal, range [0.01, 10]
    velocity_sigma: 0.3     # [m/s] per axis, range [0.01, 20]
  lidar:
    position_sigma_x: 0.15  # [m]
    position_sigma_z: 0.15  # [m]
    velocity_sigma: 1.0     # [m/s]
