// The camera path of surround-track and the camera-path benchmark: the core/pipeline (decode,
// lanes, vehicle detection, image tracking, and the integration stage once it lands) run on one
// image per call, returning the confirmed tracked vehicles that stand below the horizon.
//
//   auto path = tools::CameraPath::create(params);           // params.pipeline.enable_detection = true
//   auto frame = (*path)->process(bgr, frame_index, t_ns);   // frame->vehicles: boxes in bgr's pixels
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "surround/common/perception_result.hpp"
#include "surround/common/status.hpp"
#include "surround/lane/lane_tracker.hpp"
#include "surround/pipeline/pipeline.hpp"
#include "surround/track/image_tracker.hpp"

namespace surround::tools {

struct CameraPathParams {
  pipeline::PipelineParams pipeline;  // detection must be enabled; the map is switched off here
  // true: the pipeline's image_tracking and integration stages (core/fusion) give the vehicles;
  // false: the pipeline runs decode, lanes and detection only, and the interim integration below
  // tracks and gates (for when the pipeline's integration cannot be used).
  bool pipeline_integration = true;
  // true: fill CameraFrame::image_tracks with the pipeline integration too (runs a copy of its
  // image tracker, < 0.1 ms a frame; offline tools only).
  bool report_image_tracks = false;
};

struct CameraFrame {
  std::vector<ImageVehicle> vehicles;        // confirmed image tracks passing the horizon gate
  std::vector<ImageDetection> detections;    // this frame's detections (before tracking)
  double horizon_row_px = -1;                // [px] the horizon the gate used, -1 none (no lanes yet)
  std::vector<StageTiming> timings;          // [s] per pipeline stage, plus the interim stages below
  bool from_pipeline = false;                // vehicles came from PerceptionResult::vehicles
  // Every live image track (tentative and confirmed) of this frame, for offline use (the fixed-lag
  // backfill of surround-track): with the pipeline's integration, a copy of the pipeline's image
  // tracker fed the same detections and times (so the same ids and boxes), else the interim tracker's.
  std::vector<track::ImageTrack> image_tracks;
};

class CameraPath {
 public:
  static Result<std::unique_ptr<CameraPath>> create(const CameraPathParams& params);

  // One BGR frame; timestamp_ns [ns] must increase from call to call.
  Result<CameraFrame> process(const cv::Mat& bgr, std::uint64_t frame_index, TimestampNs timestamp_ns);

 private:
  CameraPath() = default;
  // Interim integration, until the pipeline fills PerceptionResult::vehicles: an image tracker and
  // lane tracker of our own with the pipeline's parameters, fed the same inputs (so they reproduce
  // its image tracks and vanishing point), and the seed 5.4.2 gate: a box whose bottom edge is
  // above the horizon row is not a vehicle on the road.
  Status interim_vehicles(const cv::Mat& bgr, TimestampNs timestamp_ns, CameraFrame& out);

  CameraPathParams params_;
  std::unique_ptr<pipeline::Pipeline> pipeline_;
  std::unique_ptr<track::ImageTracker> image_tracker_;  // interim, or the copy of the pipeline's (image_tracks)
  std::unique_ptr<lane::LaneTracker> lanes_;            // interim only, null without lanes
};

// The seed 5.4.2 horizon gate: true when the box's bottom edge lies below (greater row than) the
// horizon, or when the horizon is unknown (horizon_row_px < 0).
bool stands_below_horizon(double top_px, double height_px, double horizon_row_px);

}  // namespace surround::tools
