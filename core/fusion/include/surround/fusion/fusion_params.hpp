// Parameters of the lane/vehicle integration and the camera/radar fusion (core/fusion),
// loaded from the `fusion` section of deploy/config/server.yaml.
#pragma once

#include "surround/common/config.hpp"
#include "surround/common/status.hpp"

namespace surround::fusion {

struct FusionParams {
  // Horizon gate (seed 5.4.2): a box whose bottom edge (Eq. 5.10) is not at least this far below
  // the horizon row is not a vehicle on the road.
  double horizon_margin_px = 2.0;  // [px] in [0, 200]

  // Size gate (our extension beyond the seed): the box's bottom edge measured on the ground at
  // the placed distance must be a plausible vehicle width. The upper bound leaves room for trucks
  // (2.55 m), mirrors and the margin detector windows keep around a vehicle.
  bool enable_size_gate = true;
  double min_vehicle_width = 1.0;  // [m] in [0.1, 10]
  double max_vehicle_width = 5.0;  // [m] in [0.1, 10], >= min_vehicle_width (a side-and-rear view of a truck beside the ego)

  // Coasting (a confirmed image track without a detection this frame, on its prediction): it is
  // reported as a vehicle for at most this many consecutive missed frames (0 = only tracks
  // detected this frame); the image tracker keeps it alive longer to re-associate it.
  int max_coasting_frames = 1000;  // [frames] in [0, 1000]

  // Duplicate and part suppression (the track analogue of non-maximum suppression; the seed's
  // Condensation mixture has the same failure of several components on one vehicle). Among the
  // confirmed tracks that pass the gates, taken in priority order (older first: more frames of
  // life, ties by higher track score), a track is not reported when its box overlaps an already
  // reported track's box by IoU > duplicate_max_iou, or when more than duplicate_max_inside_fraction
  // of its own area lies inside such a box. Suppressed tracks stay in the image tracker (they may
  // be reported again when the other track ends). 1 disables a rule. Defaults chosen on
  // development data (udacity gt clips, synthetic dense seeds 8-10; docs/image_tracking.md):
  // 0.3 / 0.6 dropped true vehicles at low detection thresholds.
  double duplicate_max_iou = 0.5;              // [-] in [0, 1]; 1 = off
  double duplicate_max_inside_fraction = 0.8;  // [-] in [0, 1]; 1 = off
  // true: the inside rule also works the other way (intersection over the smaller box, as in
  // "IoMin" NMS): a track is not reported either when more than duplicate_max_inside_fraction of an
  // already reported track's box lies inside its own box, provided that reported track was detected
  // this frame (missed_frames 0). Such a box holds a vehicle that is already tracked plus road or a
  // second vehicle (one box over two cars side by side). A coasting track never suppresses a box
  // around it: it may be a vehicle the nearer one now hides.
  bool duplicate_containing = true;
  // true: a track once suppressed by either rule is never reported again while it lives (a part of
  // a vehicle stays a part after the whole-vehicle track ends). Off: measured, see docs/image_tracking.md.
  bool duplicate_sticky = false;

  // Lane-level localization (seed 5.4.3, xi of Eq. 5.9 extended to -2..2).
  double nominal_lane_width = 3.7;  // [m] in [2, 6]; lane width when only one boundary is tracked
  int max_extrapolated_lanes = 1;   // [lanes] in [0, 2]; lanes beyond the outermost tracked boundary
  double max_lane_range = 80.0;     // [m] in [1, 300]; farther vehicles get kLaneUnknown
  double min_lane_width = 2.0;      // [m] in [0.5, 10]; narrower tracked lanes are not trusted
  double max_lane_width = 6.0;      // [m] in [0.5, 20], > min_lane_width
  int lane_hold_frames = 3;         // [frames] in [1, 100]; a new lane must hold this long ...
  double lane_switch_margin = 0.5;  // [m] in [0, 5]; ... unless the point is this far inside it

  // Fusion with the radar/lidar tracks of PerceptionResult::tracks.
  bool enable_fusion = true;
  // Association gate around a camera vehicle at range z [m]:
  //   lateral |dx| <= gate_lateral
  //   longitudinal |dz| <= gate_longitudinal + gate_longitudinal_per_m z
  //                        + bottom_edge_error_px z^2 / (fy height)   (monocular range error)
  double gate_lateral = 1.5;             // [m] in [0.1, 10]
  double gate_longitudinal = 2.0;        // [m] in [0.1, 50]
  double gate_longitudinal_per_m = 0.1;  // [m/m] in [0, 1]
  double bottom_edge_error_px = 1.0;     // [px] in [0, 20]
  bool fused_track_takes_camera_lane = true;  // a fused radar track reports the camera lane index
  // Confirmed camera vehicles with a ground position and no radar/lidar match become camera-only
  // TrackedObjects (ids kCameraTrackIdBase + image track id).
  bool publish_camera_tracks = true;
  double camera_track_length = 4.5;          // [m] in [0.5, 30]; centre = bottom-edge point + length / 2
  double camera_track_width = 1.8;           // [m] in [0.3, 5]; used when the size gate is off
  double camera_track_min_position_sigma = 0.3;  // [m] in [0.01, 10]; floor of the position std
  double camera_track_velocity_sigma = 3.0;  // [m/s] in [0.01, 50]
  double velocity_smoothing = 0.3;           // [-] in (0, 1]; weight of the newest velocity sample
};

// OK, or INVALID_ARGUMENT "fusion.<key> = <value> is out of range: allowed [lo, hi]".
Status validate(const FusionParams& params);

// Reads the keys above from `section` (e.g. cfg.section("fusion")) over the defaults; errors name
// the key. Call finish() on the root reader afterwards to catch unknown keys.
Result<FusionParams> load_fusion_params(ConfigReader section);

}  // namespace surround::fusion
