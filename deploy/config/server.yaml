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
  tracker_config: tracker.yaml  # tracker parameters, relative to this file (section `tracker`)
  lane_config: lane.yaml        # lane tracker parameters, relative to this file (section `lane`)
  enable_map: true              # the drivability map (core/dpdm) and recommender (core/lcm)
  dpdm_config: dpdm.yaml        # map parameters, relative to this file (section `dpdm`)
  lcm_config: lcm.yaml          # recommender parameters, relative to this file (section `lcm`)
  enable_detection: true        # camera vehicle detection (core/detect) on frames with an image
  detection_model: ../../models/hog_svm_vehicle.yml  # relative to this file; any OpenCV Haar cascade works too
  detection_score_threshold: 0.86  # [0, 1] below this not reported; 0.86 is the HOG-SVM card's operating point
  detection_min_width_px: 48    # [px] narrowest window searched; [8, 4096]
  enable_image_tracking: true   # image-plane tracks of the detections (core/track); ids on the detections
  image_tracker_method: kalman  # kalman (Eq. 6.6-6.7) or particle (Condensation, Eq. 3.2-3.4)
