# Lane change / merge recommender (core/lcm, the seed's Sec. 7.4). Every key is optional; the
# values shown are the defaults.
lcm:
  spatial_cost_gain: 100.0     # K of Eq. 7.9, [0, 1e4]
  search_cells: 5              # cells probed ahead and behind: 5 x 5 m = 25 m, [0, 50]
  preparation_time: 5.0        # [s] t of Eq. 7.10, the 4-6 s lane-change time, [0.5, 20]
  preparation_time_step: 1.5   # [s] a target cell infeasible in preparation_time is tried this much quicker, repeatedly (5, 3.5, 2 s); 0 = off, [0, 20]
  min_preparation_time: 2.0    # [s] ... down to this, [0.5, 20]
  ttc_threshold: 5.0           # [s] tau of Eq. 7.12: vehicles with a smaller TTC are pertinent, [0, 60]
  safe_time_gap: 1.0           # [s] t_s of Eq. 7.12: headway kept after matching speeds, [0, 5]
  min_gap: 2.0                 # [m] bumper-to-bumper gap below which a cell is infeasible, [0, 50]
  safe_acceleration_gain: 1.5  # the 3/2 of Eq. 7.12, [0.5, 10]
  max_acceleration: 3.0        # [m/s^2] larger |a| (Eq. 7.10 or 7.12) is infeasible, [0.1, 10]
  min_closing_speed: 0.1       # [m/s] below this a vehicle is not closing (TTC infinite), [0.001, 5]
  infeasible_cost: 1000.0      # cost of a cell no bounded acceleration makes safe, [1, 1e9]
  wait_step: 1.0               # [s] waits before changing into the cell beside the ego; 0 = none, [0, 10]
  max_wait_time: 4.0           # [s] the longest wait tried, [0, 20]
  wait_cost: 2.0               # cost per second waited, [0, 1e4]
  max_valid_cost: 60.0         # a recommendation costing more is invalid; below infeasible_cost, [0, 1e9]
  # RSS feasibility (longitudinal, Shalev-Shwartz et al. 2017; same values as core/lcm_eval's judge):
  # a target-lane cell is infeasible when a target-lane gap falls below the RSS distance at any
  # instant of the change, the other vehicles braking (ahead) or speeding up (behind) at
  # rss_other_accel; beyond the sensors' reach an unseen vehicle is assumed at the edge.
  rss_enabled: true            # false: only the Eq. 7.12 headway rule
  rss_response_time: 1.0       # [s] rho, [0, 5]
  rss_max_accel: 3.5           # [m/s^2] the rear car's worst acceleration during rho, [0, 10]
  rss_min_brake: 4.0           # [m/s^2] braking the rear car is sure to manage, [0.5, 15]
  rss_max_brake: 8.0           # [m/s^2] the hardest the front car might brake, [0.5, 15]
  rss_lane_change_duration: 6.0  # [s] change start to end (the simulator's 4-6 s, longest), [0, 20]
  rss_check_period: 0.5        # [s] instants checked during the change, [0.01, 2]
  rss_distance_margin: 1.0     # [m] asked beyond the RSS minimum of every gap checked (track and model errors), [0, 50]
  rss_other_accel: 0.3         # [m/s^2] others' adversarial acceleration toward the ego, [0, 5]
  rss_ego_change_accel: 1.0    # [m/s^2] the ego's own speed change during the change, toward the other, [0, 5]
  rss_ego_speed_margin: 50.0   # [m/s] speeding up, the ego stays below its earlier speed plus this; 50 = uncapped, [0, 50]
  rss_ego_return_decel: 4.0    # [m/s^2] an ego that sped up falls back to its earlier speed this hard, [0, 10]
  rss_follower_may_pass: true  # a braking manoeuvre is checked against the ego-lane follower as if in the target lane (it may pull out to pass)
  rss_follower_pass_below: 0.0 # [m/s^2] ... a manoeuvre with an acceleration below this, [-10, 10]
  rss_leader_may_change: true  # an accelerating manoeuvre is checked against the ego-lane leader as if in the target lane (it may change too)
  rss_leader_change_above: -10.0 # [m/s^2] ... a manoeuvre with an acceleration above this, [-10, 10]
  rss_beyond_lane_may_enter: false  # the lane beyond the target's nearest vehicles checked as if in the target lane too
  rss_passed_accel: 2.0         # [m/s^2] a target-lane car passed while preparing may speed up this hard (0 = rss_other_accel), [0, 10]
  rss_track_acceleration: false # seen vehicles predicted at their estimated acceleration (context's TrackAccelerations), rss_other_accel the error around it
  rss_track_sigmas: 0.0         # seen vehicles checked from their track's state moved toward the ego by this many sigmas (position, speed); 0 = off, [0, 10]
  # The ego during the change as its own IDM driver toward its cruise speed (ACC set speed, else its
  # speed) behind the nearest vehicle ahead; the fixed drift above (rss_ego_change_accel,
  # rss_ego_return_decel, rss_ego_speed_margin) applies only with rss_ego_idm: false. On since session 6
  # with the leader check for every manoeuvre, rss_passed_accel 2 and lane_entry_time 6: more
  # recommendations and fewer unsafe ones on every seed set measured (docs/lcm_eval.md, "Session 6").
  rss_ego_idm: true
  rss_ego_model_error: 0.3     # [m/s^2] the ego's acceleration off its IDM's, toward the vehicle checked, [0, 5]
  ego_idm_max_accel: 1.4       # [m/s^2] a of the ego's IDM, [0.1, 10]
  ego_idm_comfortable_decel: 2.0  # [m/s^2] b, [0.1, 10]
  ego_idm_time_headway: 1.4    # [s] T, [0, 5]
  ego_idm_min_gap: 2.0         # [m] s0, [0, 50]
  ego_idm_max_decel: 8.0       # [m/s^2] the IDM's braking is floored here, [0.1, 15]
  observed_range_ahead: 100.0  # [m] the sensors see the target lane this far ahead (front lidar), [0, 1000]
  observed_range_behind: 80.0  # [m] ... and this far behind (rear radars), [0, 1000]
  lane_order_margin: 20.0      # [m] target-lane vehicles this far beyond the nearest (as the change starts) are checked too, [0, 1000]
  unseen_closing_speed: 2.0    # [m/s] an unseen vehicle at the edge closes on the ego this fast, [0, 30]
  lane_entry_speed: 0.3        # [m/s] a neighbour drifting toward a lane this fast counts in it, [0, 5]
  lane_entry_margin: 0.4       # [m] ... as does one whose side is this close to it, [0, 3]
  lane_entry_time: 6.0         # [s] ... or whose side reaches it this soon at its lateral speed (intent); 0 = off, [0, 30]
  lane_entry_time_min_speed: 0.1  # [m/s] lateral speeds below this are noise for lane_entry_time, [0.01, 5]
  ego_length: 4.8              # [m], [1, 30]
  ego_centre_z: 1.4            # [m] rear axle (ego frame origin) to the ego's centre, forward, [-10, 10]
