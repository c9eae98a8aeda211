// The stages of this version, private to the pipeline module.
#pragma once

#include <memory>
#include <vector>

#include <opencv2/core/types.hpp>

#include "surround/detect/vehicle_detector.hpp"
#include "surround/ego/ego_motion_estimator.hpp"
#include "surround/dpdm/drivability_map.hpp"
#include "surround/fusion/vehicle_fusion.hpp"
#include "surround/lane/lane_tracker.hpp"
#include "surround/lcm/recommender.hpp"
#include "surround/pipeline/pipeline.hpp"
#include "surround/tracking/multi_object_tracker.hpp"

namespace surround::pipeline {

// State the stages share across frames.
struct SharedState {
  SharedState(const PipelineParams& p, const std::optional<camera::PinholeCamera>& cam)
      : params(p), camera(cam), tracker(p.tracker) {}
  PipelineParams params;
  std::optional<camera::PinholeCamera> camera;
  ego::EgoMotionEstimator ego;
  tracking::MultiObjectTracker tracker;
  std::unique_ptr<lane::LaneTracker> lanes;  // null when lanes are disabled
  std::optional<dpdm::DrivabilityMap> map;   // empty when the map is disabled
  std::unique_ptr<detect::VehicleDetector> detector;  // null when detection is disabled
  std::optional<double> horizon_row_px;      // [px] from the lane tracker's last vanishing point
  std::unique_ptr<track::ImageTracker> image_tracker;  // null when image tracking is disabled
  // The pipeline built image_tracker from params.image_tracker without an image size: the image
  // tracking stage rebuilds it with the first decoded frame's size before its first update (the
  // tracker clips boxes moved by part observations to the image and exempts boxes at its border).
  bool image_tracker_wants_image_size = false;
  std::optional<TimestampNs> last_image_track_ns;      // [ns] the image tracker's last update
  std::vector<track::ImageTrack> image_tracks;         // every live image track of that update
  int lane_change = 0;  // this frame's LaneFrameOutput::lane_change (-1 ego entered the left lane, +1 right)
  std::unique_ptr<fusion::VehicleFusion> fusion;       // null when image tracking is disabled

  // A confirmed vehicle of the last integration, with its image-plane motion.
  struct VehicleBox {
    cv::Rect2d box;                  // [px] in the frame's image
    double velocity_u_px_per_s = 0;  // [px/s] of the box centre
    double velocity_v_px_per_s = 0;  // [px/s]
  };
  std::vector<VehicleBox> last_vehicle_boxes;
  std::optional<TimestampNs> last_vehicle_boxes_ns;  // [ns] the frame they belong to

  // The last frame's confirmed vehicle boxes moved to time t (box + velocity (t - t_last)), for the
  // lane stage to drop markings under vehicles (seed 5.4.1); empty before any integration, and
  // when t is before the boxes or more than 0.5 s after them.
  std::vector<cv::Rect2d> predicted_vehicle_boxes(TimestampNs t) const;

  // The camera the image stages project with: the calibrated one, else the lane tracker's estimate
  // (seed 5.4.2); none without either.
  std::optional<camera::PinholeCamera> active_camera() const;

  // The confirmed radar/lidar object tracks predicted to time t (the tracker's state is not
  // changed), each as the image box of its 3-D box (object_image_box) in an image of image_size,
  // with the calibrated camera, else the lane tracker's estimate; empty without either. Objects
  // with no part in front of the camera and in the image give none.
  std::vector<cv::Rect2d> object_track_boxes(TimestampNs t, const cv::Size& image_size) const;

  LaneMaskReport lane_mask;  // the lane stage's mask of its last frame
};

std::unique_ptr<Stage> make_camera_decode_stage();
std::unique_ptr<Stage> make_ego_motion_stage(std::shared_ptr<SharedState> shared);
std::unique_ptr<Stage> make_tracking_stage(std::shared_ptr<SharedState> shared);
std::unique_ptr<Stage> make_lane_stage(std::shared_ptr<SharedState> shared);
std::unique_ptr<Stage> make_detection_stage(std::shared_ptr<SharedState> shared);
std::unique_ptr<Stage> make_image_tracking_stage(std::shared_ptr<SharedState> shared);
std::unique_ptr<Stage> make_integration_stage(std::shared_ptr<SharedState> shared);
std::unique_ptr<Stage> make_map_stage(std::shared_ptr<SharedState> shared);
std::unique_ptr<Stage> make_recommender_stage(std::shared_ptr<SharedState> shared);

// Lane index of a point from lane boundaries when known, else from a nominal lane width
// centred on the ego vehicle: 0 ego lane, -1 left, +1 right, ...
int lane_index_of(const Eigen::Vector2d& position, const std::vector<LaneEstimate>& lanes, double nominal_lane_width);

}  // namespace surround::pipeline
