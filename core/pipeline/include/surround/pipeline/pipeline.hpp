// The per-session perception pipeline: a fixed sequence of stages run on every input frame.
//
// Stages in this version: camera_decode (decodes the frame's image, if any), ego_motion (CAN,
// Eq. 7.4), lanes (camera lane tracker, chapter 5), vehicle_detection (camera, chapters 3-4;
// off unless enabled), image_tracking (the detections' image tracks) and tracking (radar/lidar multi-object tracker,
// Eq. 7.3, plus each track's lane index from the lanes, or from a nominal lane width), integration
// (core/fusion, seed 5.4.2-5.4.3: confirmed image tracks gated by the horizon, placed on the road,
// given a lane index and fused with the radar/lidar tracks; runs with image tracking),
// drivability_map (Eq. 7.5-7.8) and recommender (Algorithm 2).
// Later stages (lanes, camera detection, drivability map, recommendations) plug in as Stage
// implementations without changing callers.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "surround/camera/pinhole_camera.hpp"
#include "surround/common/config.hpp"
#include "surround/common/perception_result.hpp"
#include "surround/common/status.hpp"
#include "surround/common/types.hpp"
#include "surround/detect/ground_gate.hpp"
#include "surround/dpdm/dpdm_params.hpp"
#include "surround/fusion/fusion_params.hpp"
#include "surround/lane/lane_params.hpp"
#include "surround/lcm/lcm_params.hpp"
#include "surround/track/image_tracker.hpp"
#include "surround/tracking/multi_object_tracker.hpp"

namespace surround::pipeline {

// A camera image as it arrived: encoded bytes (JPEG/PNG) or a raw BGR/gray matrix.
struct CameraInput {
  std::string camera_id;
  std::vector<std::uint8_t> encoded;  // a complete JPEG or PNG file, or empty
  cv::Mat raw;                        // CV_8UC3 (BGR) or CV_8UC1, used when `encoded` is empty
};

// All inputs of one time step (mirrors surround.v1.SensorFrame).
struct FrameInput {
  std::uint64_t frame_index = 0;
  TimestampNs timestamp_ns = 0;  // [ns]
  std::optional<CameraInput> camera;
  std::vector<CanSample> can;
  std::vector<ObjectScan> scans;
};

struct PipelineParams {
  tracking::TrackerParams tracker;
  lane::LaneParams lanes;
  bool enable_lanes = true;         // run the camera lane tracker on frames with an image
  // Seed 5.4.1: the lane tracker ignores marking candidates under the vehicles the pipeline knows:
  // the previous frame's camera vehicles of the integration stage (predicted to this frame) and,
  // with lane_mask_object_tracks, the radar/lidar object tracks (predicted to this frame, their
  // 3-D boxes projected into the image). Off: no mask at all.
  bool lane_vehicle_mask = true;
  bool lane_mask_object_tracks = true;  // also mask the object tracks' image boxes (needs a camera:
                                        // the calibration, else the lane tracker's estimate)
  double lane_mask_car_height = 1.5;    // [m] box height of an object track that is not a truck; [0.5, 5]
  double lane_mask_truck_height = 3.5;  // [m] box height of a truck track; [0.5, 6]
  dpdm::DpdmParams map;
  lcm::LcmParams recommender;
  bool enable_map = true;           // the drivability map and the lane-change/merge recommender
  double nominal_lane_width = 3.7;  // [m] lane width assumed for lane indices when no lanes are known
  bool decode_camera = true;        // decode images (needed by camera stages and HUD watchers)
  // Camera vehicle detection (core/detect, chapters 3-4): the detector in `detection_model` (one of
  // models/ or any OpenCV Haar cascade) on every frame with an image, below the horizon (from the
  // lane tracker's vanishing point, else the calibrated camera; the whole image without either).
  bool enable_detection = false;
  std::string detection_model;      // path; required when enable_detection is true
  double detection_score_threshold = 0.5;  // [0, 1] detections scoring less are not reported
  int detection_min_width_px = 48;  // [px] narrowest window searched
  // A detection lying inside a larger one by more than this share of its own area is dropped (a part
  // of a vehicle beside the whole; DetectOptions::max_inside_fraction). [0.01, 1]; 1 = off.
  double detection_max_inside_fraction = 1.0;
  // Seed 5.4 (lanes help vehicles): the ground-plane size gate of core/detect on the detector's raw
  // windows, with the horizon the pipeline knows on each frame (the lanes' vanishing point, else the
  // calibrated camera's horizon; no horizon known: the frame is not gated). Its horizon_row_px is
  // replaced by that row on every frame. Off by default (enabled: false).
  detect::GroundGateParams detection_ground_gate;
  // Image-plane tracking of the detections (core/track, seed 3.6 / 6.3.3): with detection on, every
  // detection that overlaps a confirmed image track (IoU > 0.5) carries that track's id.
  bool enable_image_tracking = true;
  track::ImageTrackerParams image_tracker;  // method kalman (Eq. 6.6-6.7) or particle (Eq. 3.2-3.4)
  // Lane/vehicle integration and camera/radar fusion (core/fusion): the integration stage, after
  // tracking, whenever image tracking runs. Fills PerceptionResult::vehicles and horizon_row_px,
  // and appends camera-only tracks to PerceptionResult::tracks.
  fusion::FusionParams fusion;
};

// Reads the `pipeline` (nominal_lane_width, decode_camera, enable_lanes, lane_vehicle_mask,
// lane_mask_object_tracks, lane_mask_car_height, lane_mask_truck_height, enable_map,
// enable_detection, detection_model, detection_score_threshold, detection_min_width_px,
// detection_max_inside_fraction, enable_image_tracking, image_tracker_method, and the
// detection_ground_gate section with core/detect's ground-gate keys), `image_tracker`
// (core/track's keys; pipeline.image_tracker_method overrides its method), `tracker`,
// `lane`, `dpdm`, `lcm` and `fusion` sections. detection_model is returned as written (a caller that knows
// the config file's folder resolves a relative path).
Result<PipelineParams> load_pipeline_params(const ConfigReader& root);

// The files a config's `pipeline` section names (tracker_config, lane_config, dpdm_config,
// lcm_config: their `tracker`, `lane`, `dpdm`, `lcm` sections replace those of `params`) and its
// detection_model, all relative to `config_path`'s folder; detection_model becomes that resolved
// path. Errors name the config file and the key (e.g. "server.yaml: pipeline.lane_config").
Status load_pipeline_files(const ConfigReader& root, const std::string& config_path, PipelineParams& params);

// Sanity gate on one frame before it enters the pipeline: finite values, sensible ranges, and
// timestamps that do not go backwards (relative to `previous_timestamp_ns`, and within the
// frame: CAN and scans in time order, none later than the frame itself). The message names the
// frame, the field and the value.
Status validate_frame(const FrameInput& frame, std::optional<TimestampNs> previous_timestamp_ns);

// Per-frame working state shared by the stages.
struct FrameContext {
  const FrameInput* input = nullptr;
  cv::Mat image;  // decoded BGR image (empty if none)
  PerceptionResult result;
};

// What the lane stage masked in the last frame with an image (seed 5.4.1), for evaluation.
struct LaneMaskReport {
  std::vector<cv::Rect2d> camera_boxes;  // [px] last integration's camera vehicles, predicted to the frame
  std::vector<cv::Rect2d> object_boxes;  // [px] radar/lidar object tracks projected into the image
  int candidates = 0;                    // marking candidates before the mask (LaneFrameOutput)
  int candidates_on_vehicles = 0;        // ... removed as falling on a box
};

class Stage {
 public:
  virtual ~Stage() = default;
  virtual const char* name() const = 0;
  virtual Status process(FrameContext& context) = 0;
};

class Pipeline {
 public:
  static Result<std::unique_ptr<Pipeline>> create(const PipelineParams& params,
                                                  const std::optional<camera::PinholeCamera>& camera);
  virtual ~Pipeline() = default;

  // Runs every stage on the frame; the result has one timing per stage. An error (e.g. an
  // undecodable image) leaves the pipeline usable for the next frame.
  virtual Result<PerceptionResult> process(const FrameInput& frame) = 0;
  // Feeds only the frame's CAN samples (a frame dropped in live mode keeps ego motion exact).
  virtual Status absorb_can_only(const FrameInput& frame) = 0;
  // The last decoded image (for watchers that asked for the camera).
  virtual const cv::Mat& last_image() const = 0;
  // The lane stage's vehicle mask of the last frame it ran on (empty before, or without lanes).
  virtual LaneMaskReport last_lane_mask() const { return {}; }
};

}  // namespace surround::pipeline
