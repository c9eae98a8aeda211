// Lane and vehicle integration (seed 5.4.2-5.4.3) and camera / radar-lidar fusion, one frame at a
// time:
//   confirmed image tracks -> horizon gate (5.4.2) -> ground placement (Eq. 5.10) -> size gate
//   (our extension) -> duplicate / part suppression (track NMS) -> lane index xi (Eq. 5.9, -2..2) held per track with hysteresis and
//   renumbered on ego lane changes -> one-to-one association with PerceptionResult::tracks ->
//   unmatched vehicles become camera-only tracks.
//
//   auto fusion = surround::fusion::VehicleFusion::create(params);
//   auto out = (*fusion)->process(input, result.tracks);   // fuses into / appends to the tracks
//   result.vehicles = out->vehicles;
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "surround/camera/pinhole_camera.hpp"
#include "surround/common/perception_result.hpp"
#include "surround/common/status.hpp"
#include "surround/common/types.hpp"
#include "surround/fusion/fusion_params.hpp"
#include "surround/track/image_tracker.hpp"

namespace surround::fusion {

// Camera-only tracks get ids kCameraTrackIdBase + image track id, clear of the radar/lidar
// tracker's ids (counted up from 1 per session).
constexpr std::uint32_t kCameraTrackIdBase = 0x40000000u;

struct FusionInput {
  TimestampNs timestamp_ns = 0;                  // [ns] must not go backwards
  std::vector<track::ImageTrack> image_tracks;  // the image tracker's live tracks; only confirmed ones are used
  std::optional<camera::PinholeCamera> camera;  // calibrated or estimated; without it no ground placement
  std::vector<LaneEstimate> lanes;               // this frame's tracked boundaries (may be empty)
  int ego_lane_change = 0;                       // LaneFrameOutput::lane_change of this frame: -1 left, +1 right
  std::optional<double> lane_horizon_row_px;     // [px] row of the lanes' vanishing point, if known
  double ego_speed = 0;                          // [m/s] for camera-only track velocities over ground
  double ego_yaw_rate = 0;                       // [rad/s] positive left
};

struct FusionOutput {
  std::vector<ImageVehicle> vehicles;  // confirmed image tracks that pass the gates, in input order
  double horizon_row_px = -1;          // [px] the horizon used: lanes' vanishing point, else the camera's; -1 none
  int rejected_coasting = 0;           // confirmed tracks missed more than max_coasting_frames frames in a row
  int rejected_above_horizon = 0;      // confirmed tracks dropped by the horizon gate this frame
  int rejected_by_size = 0;            // ... by the size gate
  int rejected_degenerate = 0;         // ... for a non-positive box size (a coasting prediction that collapsed)
  int rejected_duplicate = 0;          // ... as a duplicate or part of an older reported track (duplicate_max_*)
  int fused = 0;                       // vehicles associated with a radar/lidar track
  int camera_only = 0;                 // camera-only tracks appended
};

class VehicleFusion {
 public:
  virtual ~VehicleFusion() = default;
  // Validates params (INVALID_ARGUMENT naming fusion.<key>).
  static Result<std::unique_ptr<VehicleFusion>> create(const FusionParams& params);

  // One frame. `tracks` are the radar/lidar tracks at input.timestamp_ns: a fused track may take
  // the camera lane index; camera-only tracks are appended. A confirmed track whose box has a
  // non-positive size is skipped (counted in rejected_degenerate). Errors (state unchanged): a
  // confirmed image track with a NaN or infinite box or velocity (INVALID_ARGUMENT naming the
  // track), time going backwards (OUT_OF_RANGE), ego_lane_change outside -1..1 (INVALID_ARGUMENT).
  virtual Result<FusionOutput> process(const FusionInput& input, std::vector<TrackedObject>& tracks) = 0;
};

}  // namespace surround::fusion
