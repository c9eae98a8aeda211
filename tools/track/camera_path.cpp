#include "camera_path.hpp"

#include <chrono>
#include <cmath>

namespace surround::tools {

bool stands_below_horizon(double top_px, double height_px, double horizon_row_px) {
  return horizon_row_px < 0 || top_px + height_px > horizon_row_px;
}

Result<std::unique_ptr<CameraPath>> CameraPath::create(const CameraPathParams& params) {
  if (!params.pipeline.enable_detection) {
    return invalid_argument("pipeline.enable_detection must be true for the camera path");
  }
  std::unique_ptr<CameraPath> path(new CameraPath());
  path->params_ = params;
  path->params_.pipeline.enable_map = false;
  path->params_.pipeline.enable_image_tracking = params.pipeline_integration;
  path->params_.pipeline.decode_camera = true;
  auto p = pipeline::Pipeline::create(path->params_.pipeline, std::nullopt);
  if (!p.ok()) return p.status();
  path->pipeline_ = std::move(p).value();
  auto tracker = track::create_image_tracker(path->params_.pipeline.image_tracker);
  if (!tracker.ok()) return tracker.status().with_context("pipeline.image_tracker");
  path->image_tracker_ = std::move(tracker).value();
  if (path->params_.pipeline.enable_lanes) {
    auto lanes = lane::LaneTracker::create(path->params_.pipeline.lanes, std::nullopt);
    if (!lanes.ok()) return lanes.status().with_context("lane tracker");
    path->lanes_ = std::move(lanes).value();
  }
  return path;
}

Result<CameraFrame> CameraPath::process(const cv::Mat& bgr, std::uint64_t frame_index, TimestampNs timestamp_ns) {
  pipeline::FrameInput in;
  in.frame_index = frame_index;
  in.timestamp_ns = timestamp_ns;
  in.camera = pipeline::CameraInput{"front", {}, bgr};
  auto result = pipeline_->process(in);
  if (!result.ok()) return result.status();
  CameraFrame out;
  out.detections = result->detections;
  out.timings = result->timings;
  if (params_.pipeline_integration && result->vehicles_valid) {
    if (params_.report_image_tracks) {
      // The pipeline's tracker ran on exactly these detections at this time: the copy gives its tracks.
      auto tracks = image_tracker_->update(out.detections, ns_to_seconds(timestamp_ns));
      if (!tracks.ok()) return tracks.status().with_context("copy of the pipeline's image tracker");
      out.image_tracks = std::move(tracks).value();
    }
    out.vehicles = result->vehicles;
    out.horizon_row_px = result->horizon_row_px;
    out.from_pipeline = true;
    return out;
  }
  SURROUND_RETURN_IF_ERROR(interim_vehicles(bgr, timestamp_ns, out));
  return out;
}

Status CameraPath::interim_vehicles(const cv::Mat& bgr, TimestampNs timestamp_ns, CameraFrame& out) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  auto tracks = image_tracker_->update(out.detections, ns_to_seconds(timestamp_ns));
  if (!tracks.ok()) return tracks.status();
  out.image_tracks = *tracks;
  const auto t1 = clock::now();
  if (lanes_) {
    // Same image, time and (absent) ego motion as the pipeline's lane stage: the same vanishing point.
    auto lanes = lanes_->process(bgr, timestamp_ns, std::nullopt, std::nullopt);
    if (!lanes.ok()) return lanes.status();
    if (lanes->valid && std::isfinite(lanes->vanishing_point_px.y())) out.horizon_row_px = lanes->vanishing_point_px.y();
  }
  const auto t2 = clock::now();
  for (const track::ImageTrack& t : *tracks) {
    if (!t.confirmed || t.width_px <= 0 || t.height_px <= 0) continue;
    if (!stands_below_horizon(t.top_px, t.height_px, out.horizon_row_px)) continue;
    ImageVehicle v;
    v.track_id = t.id;
    v.left_px = t.left_px;
    v.top_px = t.top_px;
    v.width_px = t.width_px;
    v.height_px = t.height_px;
    v.score = t.score;
    v.missed_frames = t.missed_frames;
    out.vehicles.push_back(v);
  }
  const auto t3 = clock::now();
  // The duplicate lane run is bookkeeping of the interim, not a stage of the camera path.
  out.timings.push_back({"integration(interim)", std::chrono::duration<double>((t1 - t0) + (t3 - t2)).count()});
  return Status::ok_status();
}

}  // namespace surround::tools
