// The pipeline's output for one input frame, in core types (the server converts it to
// surround.v1.PerceptionResult at its edge). Later stages fill the fields that are empty now.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "surround/common/types.hpp"

namespace surround {

// A detection in the camera image (camera detection stage; issue 5+).
struct ImageDetection {
  double left_px = 0, top_px = 0, width_px = 0, height_px = 0;  // [px]
  double score = 0;                                              // detector confidence
  ObjectClass object_class = ObjectClass::kCar;
  std::string detector;                                          // e.g. "haar", "hog-svm", "parts"
  std::int32_t track_id = -1;                                    // image track, -1 if none
};

// A vehicle tracked in the camera image and placed on the road (issue 6: image_tracking and
// integration stages, seed sections 5.4.2-5.4.3). Only confirmed image tracks (seen in
// confirm_frames consecutive frames) that stand on the ground are reported.
struct ImageVehicle {
  std::int32_t track_id = -1;  // image track id, stable for the track's life, never reused in a session
  double left_px = 0, top_px = 0, width_px = 0, height_px = 0;  // [px] tracked box (i, j, w, h of Eq. 5.9)
  double score = 0;            // track score in [0, 1]: exponentially weighted detector scores of its matched detections (core/track)
  int missed_frames = 0;       // [frames] 0 = detected in this frame, > 0 = coasting on the prediction
  bool has_ground_position = false;       // the bottom-edge centre (Eq. 5.10) hits the ground
  Eigen::Vector2d ground_position{0, 0};  // [m] (x, z) in the ego frame of that point
  int lane_index = kLaneUnknown;          // xi of Eq. 5.9 extended to -2..2 (0 ego lane, -1 left), or kLaneUnknown
  std::int64_t fused_track_id = -1;       // id of the radar/lidar track in PerceptionResult::tracks it was fused with, -1 none
};

// A lane boundary with its image polyline, as the lane stage reports it.
struct LaneEstimate {
  LaneBoundary boundary;                       // clothoid in the ego frame
  std::vector<Eigen::Vector2d> image_polyline; // [px] (u, v), top to bottom
};

// One cell of the Dynamic Probabilistic Drivability Map (Table 7.1).
struct DrivabilityCell {
  int row = 0;                               // longitudinal index, 0 = rearmost
  int lane = 0;                              // lane relative to ego: -2..2
  std::array<Eigen::Vector2d, 4> corners{};  // [m] (x, z), counter-clockwise
  double probability_drivable = 1.0;         // P(D) in [0, 1]
  std::vector<std::uint32_t> occupant_track_ids;
};

enum class ManeuverKind { kLaneChange = 0, kMerge = 1 };
enum class Side { kLeft = 0, kRight = 1 };

// A lane-change or merge recommendation for one side (Algorithm 2).
struct Recommendation {
  Side side = Side::kLeft;
  ManeuverKind kind = ManeuverKind::kLaneChange;
  bool valid = false;
  double cost = 0.0;          // dimensionless, Eq. 7.9-7.12
  double acceleration = 0.0;  // [m/s^2] to apply before the manoeuvre
  double timing = 0.0;        // [s] from now until the lane change starts
  int target_row = -1;        // target cell row
};

struct StageTiming {
  std::string stage;   // e.g. "ego_motion", "tracking"
  double duration = 0; // [s]
};

struct PerceptionResult {
  std::uint64_t frame_index = 0;       // index of the input frame in its session, from 0
  TimestampNs timestamp_ns = 0;        // [ns] of the input frame
  bool dropped = false;                // live mode: the frame was dropped unprocessed
  std::vector<TrackedObject> tracks;
  std::vector<LaneEstimate> lanes;
  std::vector<ImageDetection> detections;
  std::vector<ImageVehicle> vehicles;  // camera-tracked vehicles (issue 6)
  std::vector<DrivabilityCell> cells;
  std::vector<Recommendation> recommendations;
  std::vector<StageTiming> timings;
  // Validity of each part (a stage that did not run or had no input says false).
  bool ego_motion_valid = false;
  bool tracks_valid = false;
  bool lanes_valid = false;
  bool detections_valid = false;
  bool vehicles_valid = false;
  double horizon_row_px = -1;  // [px] horizon used to gate detections (from the lanes' vanishing point), -1 unknown
  bool map_valid = false;
  bool recommendations_valid = false;
  double ego_speed = 0.0;     // [m/s] used for this frame
  double ego_yaw_rate = 0.0;  // [rad/s] used for this frame
  std::uint64_t dropped_frames_total = 0;  // frames dropped so far in this session
};

}  // namespace surround
