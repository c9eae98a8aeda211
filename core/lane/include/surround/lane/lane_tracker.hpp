// Lane detection and tracking from one forward camera (Section 5.3.1 of the seed):
// IPM image -> steerable filters (Eq. 5.4) -> marking candidates -> RANSAC fit of Eq. 5.5 ->
// Kalman tracking of Eq. 5.6 -> up to four boundaries as Eq. 7.1 clothoids with marking types.
//
//   auto tracker = surround::lane::LaneTracker::create(params, camera_or_nullopt);
//   if (!tracker.ok()) return tracker.status();
//   auto out = (*tracker)->process(bgr, t_ns, speed_mps, yaw_rate_rps);
//   for (const LaneEstimate& lane : out->lanes) ...   // left to right
//
// With this frame's vehicle boxes (Section 5.4.1), candidates that fall on a vehicle are removed
// before the fit (Eq. 5.7-5.8, see vehicle_mask.hpp):
//   auto out = (*tracker)->process(bgr, t_ns, speed_mps, yaw_rate_rps, boxes);
#pragma once

#include <Eigen/Core>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "surround/camera/pinhole_camera.hpp"
#include "surround/common/perception_result.hpp"
#include "surround/common/status.hpp"
#include "surround/common/types.hpp"
#include "surround/lane/lane_params.hpp"
#include "surround/lane/vehicle_mask.hpp"

namespace surround::lane {

struct LaneFrameOutput {
  std::vector<LaneEstimate> lanes;   // reported boundaries, ordered left to right
  std::vector<StageTiming> timings;  // [s] per stage: camera, ipm, filter, candidates, vehicle_mask, fit, track,
                                     // marking, output
  bool valid = false;                // at least one boundary is reported
  int lane_change = 0;               // -1: the ego vehicle entered the left lane this frame, +1: the right, 0: none
  bool calibrated = false;           // a calibration was given (else the camera is estimated)
  Eigen::Vector2d vanishing_point_px{0, 0};  // [px] of the camera used for this frame
  int candidates = 0;                        // marking candidates found in the IPM image (before the vehicle mask)
  int candidates_on_vehicles = 0;            // ... of which were removed as falling on a vehicle box (Eq. 5.8)
  // Candidates whose n x n rectangle overlaps a box but that lie below its ground-contact line (road beside the
  // vehicle's side face; vehicle_mask.ground_contact's geometry): kept with ground_contact on, among the removed
  // ones with it off (then counted for the diagnosis). Their ground points [m] (x, z).
  int candidates_beside_vehicles = 0;
  std::vector<Eigen::Vector2d> beside_vehicle_points;
};

class LaneTracker {
 public:
  virtual ~LaneTracker() = default;

  // Validates the parameters. Without a camera, a default one (CalibrationParams) is pitched and
  // yawed to the vanishing point estimated from the first frames and refined from the lanes.
  static Result<std::unique_ptr<LaneTracker>> create(const LaneParams& params,
                                                     std::optional<camera::PinholeCamera> camera);

  // One BGR (or grey) frame. Timestamps must not go backwards. ego_speed [m/s] drives Eq. 5.6's
  // A matrix (TrackParams::default_speed without it); yaw_rate [rad/s], positive left, rotates the
  // boundaries. Errors: empty image, wrong size for the calibration, time going backwards,
  // non-finite or implausible speed/yaw rate.
  Result<LaneFrameOutput> process(const cv::Mat& bgr, TimestampNs t, std::optional<double> ego_speed,
                                  std::optional<double> yaw_rate) {
    return process(bgr, t, ego_speed, yaw_rate, {});
  }
  // The same, with this frame's vehicle boxes in the image (e.g. the image tracker's): marking
  // candidates whose n x n image rectangle overlaps a box are not fitted (Eq. 5.7-5.8); with
  // LaneParams::vehicle_mask.mask_ridge the ridge image under the boxes is zeroed too. An empty list
  // gives the output of the call above. Errors as above, and INVALID_ARGUMENT for a box with a
  // non-finite field or a negative size (naming the box's index and field); the tracker's state is
  // unchanged by a rejected frame.
  virtual Result<LaneFrameOutput> process(const cv::Mat& bgr, TimestampNs t, std::optional<double> ego_speed,
                                          std::optional<double> yaw_rate,
                                          const std::vector<VehicleBox>& vehicle_boxes) = 0;

  // Forgets every boundary (e.g. before an unrelated image); keeps the camera estimate.
  virtual void reset_tracks() = 0;

  // The camera used for the last frame (estimated or given); nullopt before the first frame.
  virtual std::optional<camera::PinholeCamera> camera() const = 0;

  // [m] The ego lane width this tracker has recently measured with both boundaries seen (the consensus of
  // the last 21 such frames, kept over reset_tracks()); it replaces track.prior_lane_width for a lane
  // found with one side only. nullopt until 5 measurements agree.
  virtual std::optional<double> measured_lane_width() const = 0;

  // The last IPM grey image and its ridge strength (CV_8U, CV_32F), for debugging and tools.
  virtual cv::Mat last_ipm() const = 0;
  virtual cv::Mat last_ridge() const = 0;
};

}  // namespace surround::lane
