# Dynamic Probabilistic Drivability Map (core/dpdm, the seed's Sec. 7.3). Every key is optional;
# the values shown are the defaults.
dpdm:
  # Cell geometry. rows x lanes cells of cell_length [m] along the lanes.
  rows: 20                    # [1, 200]
  rows_behind: 10             # rows behind the ego's row, [0, rows - 1]; 10 of 20 covers -50 .. +50 m
  lanes: 5                    # odd, [1, 9]: the ego lane and 2 on each side
  cell_length: 5.0            # [m] one car length, [1, 20]
  default_lane_width: 3.7     # [m] when no pair of adjacent boundaries gives a width, [2, 6]
  min_lane_width: 2.5         # [m] narrower measured lanes are dropped; kept as a floor everywhere, [1, 6]
  max_lane_width: 5.5         # [m] wider measured lanes are dropped, [2, 10]
  # Below this speed [m/s] lanes without any boundary are straight; above, they follow the ego's
  # path curvature -yaw_rate / speed, [0.1, 50]
  min_speed_for_path_curvature: 2.0

  # Objects (Eq. 7.3, Algorithm 1)
  prediction_horizon: 0.1         # [s] delta-t; the footprint now and this far ahead both occupy, [0, 2]
  prediction_accel_sigma: 1.0     # [m/s^2] process noise of the predicted covariance, [0, 20]
  # [m] points along each side longer than this besides the corners; at most cell_length so that a
  # long vehicle marks every row it spans, [0.1, 20]
  occupancy_sample_spacing: 5.0

  # Two-state Markov chain per cell (Eq. 7.8), for one step of transition_period [s], [0.001, 10]
  transition_period: 0.1
  p_drivable_given_drivable: 0.9  # P(D' | D), [0, 1]
  p_drivable_given_blocked: 0.2   # P(D' | not D), [0, 1], at most p_drivable_given_drivable
  initial_probability: 0.5        # P(D) before the first observation, [0, 1]

  # Observation likelihoods (Eq. 7.5-7.7), each in [0.001, 0.999]; "free"/"pass" is observation 1
  p_vehicle_free_given_drivable: 0.95
  p_vehicle_free_given_blocked: 0.05
  p_lane_pass_given_drivable: 0.95
  p_lane_pass_given_blocked: 0.05
  undetected_marking_blocks: true  # Eq. 7.6: a boundary not detected may not be crossed
