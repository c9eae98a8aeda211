# surround-server configuration. Every key is optional; the values shown are the defaults.
# Flags given to surround-server override these (see surround-server --help).
server:
  listen: "127.0.0.1:50051"     # HOST:PORT; port 0 picks a free port
  max_message_bytes: 8388608    # [bytes] largest message, fits a raw 1920x1080 BGR frame; [65536, 536870912]
  keepalive_time: 30            # [s] between keepalive pings; [1, 7200]
  keepalive_timeout: 10         # [s] to wait for a ping's answer; [1, 600]
  worker_threads: 2             # pipeline thread pool; [1, 256]
  shutdown_grace: 5             # [s] running streams may finish on SIGINT/SIGTERM; [0, 600]
  replay_max_in_flight: 8       # replay mode: frames read ahead of their results; [1, 1024]
  live_queue_capacity: 4        # live mode: frames that may wait for the pipeline; [1, 1024]
  watcher_queue_capacity: 512   # results a watcher may lag before it is dropped; [1, 100000]
  max_sessions: 64              # concurrent sessions; [1, 10000]

pipeline:
  nominal_lane_width: 3.7       # [m] lane width for track lane indices when no lanes are known; [2, 6]
  decode_camera: true           # decode camera images (camera stages and HUD watchers need them)
  enable_lanes: true            # run the camera lane tracker (core/lane) on frames with an image
  lane_vehicle_mask: true       # lanes ignore markings under last frame's camera vehicles (seed 5.4.1)
  lane_mask_object_tracks: true # ... and under the radar/lidar tracks' projected 3-D boxes
  lane_mask_car_height: 1.5     # [m] box height of a track that is not a truck; [0.5, 5]
  lane_mask_truck_height: 3.5   # [m] box height of a truck track; [0.5, 6]
  tracker_config: tracker.yaml  # tracker parameters, relative to this file (section `tracker`)
  lane_config: lane.yaml        # lane tracker parameters, relative to this file (section `lane`)
  enable_map: true              # the drivability map (core/dpdm) and recommender (core/lcm)
  dpdm_config: dpdm.yaml        # map parameters, relative to this file (section `dpdm`)
  lcm_config: lcm.yaml          # recommender parameters, relative to this file (section `lcm`)
  enable_detection: true        # camera vehicle detection (core/detect) on frames with an image
  detection_model: ../../models/hog_svm_vehicle.yml  # relative to this file; any OpenCV Haar cascade works too
  detection_score_threshold: 0.5   # [0, 1] below this not reported; Platt's even odds, the point where the integrated track-score curve meets its FP target (docs/image_tracking.md, session 7; 0.86, detection alone's operating point, capped the integrated recall at 0.667)
  detection_min_width_px: 48    # [px] narrowest window searched; [8, 4096]
  detection_max_inside_fraction: 1.0  # a box inside a larger one by more than this share of its area is dropped; [0.01, 1], 1 = off
  # Seed 5.4: a raw window must fit a vehicle standing on the road below the horizon the pipeline
  # knows (the lanes' vanishing point, else the calibration): width / (bottom row - horizon) in
  # [min_width_per_row, max_width_per_row] (core/detect/ground_gate.hpp; boxes cut by the image edge
  # are judged by their height). Off by default.
  detection_ground_gate:
    enabled: false
    horizon_tolerance_px: 10    # [px] how far the true horizon may be from the estimate
    min_width_per_row: 0.7      # [1] narrowest vehicle / highest camera: 1.4 m / 2.0 m
    max_width_per_row: 2.8      # [1] widest vehicle front / lowest camera: 2.8 m / 1.0 m
  enable_image_tracking: true   # image-plane tracks of the detections (core/track); ids on the detections

# Image-plane vehicle tracking (core/track, seed 3.6, 5.3.2, 6.3.3); every key of
# track::ImageTrackerParams may be given here (errors name image_tracker.<key>).
image_tracker:
  method: kalman                # kalman (Eq. 6.6-6.7) or particle (Condensation, Eq. 3.2-3.4)
  confirm_frames: 3             # [frames] consecutive hits to confirm (5.3.2); [1, 100]
  max_missed_frames: 5          # [frames] a track missed this many frames in a row is dropped; [1, 1000]
  instant_confirm_score: 0.0    # [-] > 0: a new track whose first detection scores >= this is confirmed at once (0 = off; docs/image_tracking.md); [0, 1]
  track_score_gain: 0.3         # weight of the newest frame in the track score; (0, 1], 1 = the last detection's score
  # Part observations (Kalman; seed ch. 6, docs/image_tracking.md "Session 6"): a detection mostly inside one
  # confirmed track and much smaller than it is that vehicle's part: no new track, no whole-box match; it keeps
  # the track alive with its box moved by the part's displacement (size held, clipped to the image).
  part_observations: true       # default since session 6 (measured: docs/image_tracking.md)
  part_min_inside_fraction: 0.8 # [-] share of the detection inside the track's predicted box (= fusion's 0.8); (0, 1]
  part_max_area_ratio: 0.5      # [-] detection area / track box area at most this (smaller boxes are never whole matches); (0, 1)
  part_max_frames: 10           # [frames] on parts away from the image border, then the track coasts and ends; [0, 1000]
  part_border_margin_px: 8.0    # [px] a box this close to an image edge touches it (no part limit there); [0, 1000]
  image_width_px: 0             # [px] the camera image; 0 = unknown (no clipping, no border limit exemption); [0, 100000]
  image_height_px: 0            # [px]

# Lane/vehicle integration and camera/radar fusion (core/fusion, seed 5.4.2-5.4.3); the
# `integration` stage runs after `tracking` whenever image tracking runs.
fusion:
  horizon_margin_px: 2.0        # [px] a box's bottom edge must be this far below the horizon (5.4.2); [0, 200]
  enable_size_gate: true        # our extension: the box's bottom edge on the ground must be a vehicle's width
  min_vehicle_width: 1.0        # [m] narrower boxes are dropped (poles, signs); [0.1, 10]
  max_vehicle_width: 5.0        # [m] wider boxes are dropped (two cars in one box); [0.1, 10], >= min
  max_coasting_frames: 1000     # [frames] a confirmed track without a detection is reported this many frames in a row at most (0 = detected ones only); [0, 1000]
  duplicate_max_iou: 0.5        # [-] a confirmed track overlapping an older reported one by IoU above this is not reported (track NMS); [0, 1], 1 = off
  duplicate_max_inside_fraction: 0.8  # [-] ... nor one with more than this share of its area inside an older reported one (parts of a vehicle); [0, 1], 1 = off
  duplicate_sticky: false       # true: a track once suppressed is never reported again while it lives (measured: docs/image_tracking.md)
  duplicate_containing: true    # the inside rule also the other way: nor one whose box holds more than that share of an older reported track detected this frame (a box over a tracked vehicle plus road or a second car)
  nominal_lane_width: 3.7       # [m] lane width when only one boundary is tracked; [2, 6]
  max_extrapolated_lanes: 1     # [lanes] indexed beyond the outermost tracked boundary; [0, 2]
  max_lane_range: 80.0          # [m] farther vehicles get no lane index; [1, 300]
  min_lane_width: 2.0           # [m] a narrower tracked lane is not trusted; [0.5, 10]
  max_lane_width: 6.0           # [m] a wider tracked lane is not trusted; [0.5, 20], > min
  lane_hold_frames: 3           # [frames] a vehicle's new lane must hold this long ...; [1, 100]
  lane_switch_margin: 0.5       # [m] ... unless it is this far inside the new lane; [0, 5]
  enable_fusion: true           # associate camera vehicles with radar/lidar tracks
  gate_lateral: 1.5             # [m] lateral association gate; [0.1, 10]
  gate_longitudinal: 2.0        # [m] longitudinal gate at zero range; [0.1, 50]
  gate_longitudinal_per_m: 0.1  # [m/m] ... plus this per metre of range; [0, 1]
  bottom_edge_error_px: 1.0     # [px] ... plus the range error of this many image rows, z^2/(f h) each; [0, 20]
  fused_track_takes_camera_lane: true  # a fused radar/lidar track reports the camera's lane index
  publish_camera_tracks: true   # unfused camera vehicles become tracks (ids 0x40000000 + image id)
  camera_track_length: 4.5      # [m] of a camera-only track (centre = rear face + half of it); [0.5, 30]
  camera_track_width: 1.8       # [m] of a camera-only track when the size gate is off; [0.3, 5]
  camera_track_min_position_sigma: 0.3  # [m] floor of a camera-only track's position std; [0.01, 10]
  camera_track_velocity_sigma: 3.0      # [m/s] velocity std of a camera-only track; [0.01, 50]
  velocity_smoothing: 0.3       # weight of the newest velocity sample of a camera-only track; [0.001, 1]
