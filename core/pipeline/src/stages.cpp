#include "stages.hpp"

#include "object_image_box.hpp"

#include <cmath>

#include <opencv2/imgcodecs.hpp>

namespace surround::pipeline {

namespace {

class CameraDecodeStage final : public Stage {
 public:
  const char* name() const override { return "camera_decode"; }
  Status process(FrameContext& context) override {
    const auto& cam = context.input->camera;
    if (!cam) return Status::ok_status();
    if (!cam->encoded.empty()) {
      cv::Mat bytes(1, static_cast<int>(cam->encoded.size()), CV_8UC1, const_cast<std::uint8_t*>(cam->encoded.data()));
      context.image = cv::imdecode(bytes, cv::IMREAD_COLOR);
      if (context.image.empty()) {
        return invalid_argument("camera image (" + std::to_string(cam->encoded.size()) +
                                " bytes) could not be decoded as JPEG or PNG");
      }
    } else {
      context.image = cam->raw;
    }
    return Status::ok_status();
  }
};

class EgoMotionStage final : public Stage {
 public:
  explicit EgoMotionStage(std::shared_ptr<SharedState> shared) : shared_(std::move(shared)) {}
  const char* name() const override { return "ego_motion"; }
  Status process(FrameContext& context) override {
    for (const CanSample& c : context.input->can) SURROUND_RETURN_IF_ERROR(shared_->ego.add(c));
    auto state = shared_->ego.state_at(context.input->timestamp_ns);
    context.result.ego_motion_valid = state.has_value();
    if (state) {
      context.result.ego_speed = state->speed;
      context.result.ego_yaw_rate = state->yaw_rate;
    }
    return Status::ok_status();
  }

 private:
  std::shared_ptr<SharedState> shared_;
};

class TrackingStage final : public Stage {
 public:
  explicit TrackingStage(std::shared_ptr<SharedState> shared) : shared_(std::move(shared)) {}
  const char* name() const override { return "tracking"; }
  Status process(FrameContext& context) override {
    for (const ObjectScan& scan : context.input->scans) {
      SURROUND_RETURN_IF_ERROR(shared_->tracker.process_scan(scan, shared_->ego));
    }
    context.result.tracks = shared_->tracker.tracks_at(context.input->timestamp_ns, shared_->ego);
    for (TrackedObject& t : context.result.tracks) {
      t.lane_index = lane_index_of(t.position, context.result.lanes, shared_->params.nominal_lane_width);
    }
    context.result.tracks_valid = true;
    return Status::ok_status();
  }

 private:
  std::shared_ptr<SharedState> shared_;
};

// The camera lane tracker (chapter 5): boundaries as Eq. 7.1 clothoids with marking types.
class LaneStage final : public Stage {
 public:
  explicit LaneStage(std::shared_ptr<SharedState> shared) : shared_(std::move(shared)) {}
  const char* name() const override { return "lanes"; }
  Status process(FrameContext& context) override {
    shared_->lane_change = 0;
    if (!shared_->lanes || context.image.empty()) return Status::ok_status();
    std::optional<double> speed, yaw_rate;
    if (context.result.ego_motion_valid) {
      speed = context.result.ego_speed;
      yaw_rate = context.result.ego_yaw_rate;
    }
    // Seed 5.4.1: markings under the vehicles the pipeline knows are not fitted: the camera vehicles
    // of the last integration and the radar/lidar tracks, both moved to this frame. The two lists
    // overlap where a vehicle is seen by both; for a mask that does no harm.
    const TimestampNs t = context.input->timestamp_ns;
    LaneMaskReport& mask = shared_->lane_mask;
    mask = LaneMaskReport{};
    if (shared_->params.lane_vehicle_mask) {
      mask.camera_boxes = shared_->predicted_vehicle_boxes(t);
      if (shared_->params.lane_mask_object_tracks) mask.object_boxes = shared_->object_track_boxes(t, context.image.size());
    }
    std::vector<lane::VehicleBox> vehicles;
    for (const auto* list : {&mask.camera_boxes, &mask.object_boxes}) {
      for (const cv::Rect2d& b : *list) vehicles.push_back({b.x, b.y, b.width, b.height});
    }
    auto out = shared_->lanes->process(context.image, t, speed, yaw_rate, vehicles);
    if (!out.ok()) return out.status();
    mask.candidates = out->candidates;
    mask.candidates_on_vehicles = out->candidates_on_vehicles;
    context.result.lanes = out->lanes;
    context.result.lanes_valid = out->valid;
    shared_->lane_change = out->lane_change;
    if (out->valid && std::isfinite(out->vanishing_point_px.y())) shared_->horizon_row_px = out->vanishing_point_px.y();
    return Status::ok_status();
  }

 private:
  std::shared_ptr<SharedState> shared_;
};

// Camera vehicle detection (chapters 3-4): the configured detector below the horizon.
class DetectionStage final : public Stage {
 public:
  explicit DetectionStage(std::shared_ptr<SharedState> shared) : shared_(std::move(shared)) {}
  const char* name() const override { return "vehicle_detection"; }
  Status process(FrameContext& context) override {
    if (!shared_->detector || context.image.empty()) return Status::ok_status();
    detect::DetectOptions options;
    options.min_width_px = shared_->params.detection_min_width_px;
    options.score_threshold = shared_->params.detection_score_threshold;
    options.max_inside_fraction = shared_->params.detection_max_inside_fraction;
    std::optional<double> horizon = shared_->horizon_row_px;
    if (!horizon && shared_->camera) horizon = shared_->camera->horizon_row_px();
    if (horizon && *horizon > 0.0 && *horizon < context.image.rows - 1) {
      // Vehicles stand on the road: their boxes reach at most a box height above the horizon;
      // searching from a little above it keeps the whole of a near vehicle's box in the region.
      const int top = std::max(0, static_cast<int>(*horizon) - context.image.rows / 10);
      options.search_region = detect::below_horizon(top, context.image.size());
      options.ground_gate = shared_->params.detection_ground_gate;
      options.ground_gate.horizon_row_px = *horizon;
    }
    auto detections = shared_->detector->detect(context.image, options);
    if (!detections.ok()) return detections.status();
    context.result.detections = std::move(detections).value();
    context.result.detections_valid = true;
    return Status::ok_status();
  }

 private:
  std::shared_ptr<SharedState> shared_;
};

// Image-plane tracks of this frame's detections: each detection on a confirmed track gets its id.
class ImageTrackingStage final : public Stage {
 public:
  explicit ImageTrackingStage(std::shared_ptr<SharedState> shared) : shared_(std::move(shared)) {}
  const char* name() const override { return "image_tracking"; }
  Status process(FrameContext& context) override {
    if (!shared_->image_tracker || !context.result.detections_valid) return Status::ok_status();
    const TimestampNs t = context.input->timestamp_ns;
    // The tracker wants strictly increasing times; a repeated timestamp is the same instant.
    if (shared_->last_image_track_ns && t <= *shared_->last_image_track_ns) return Status::ok_status();
    if (shared_->image_tracker_wants_image_size && !shared_->last_image_track_ns && !context.image.empty()) {
      track::ImageTrackerParams sized = shared_->params.image_tracker;
      sized.image_width_px = context.image.cols;
      sized.image_height_px = context.image.rows;
      auto rebuilt = track::create_image_tracker(sized);
      if (!rebuilt.ok()) return rebuilt.status().with_context("image tracker with the frame's size");
      shared_->image_tracker = std::move(rebuilt).value();
      shared_->image_tracker_wants_image_size = false;
    }
    auto tracks = shared_->image_tracker->update(context.result.detections, ns_to_seconds(t));
    if (!tracks.ok()) return tracks.status();
    shared_->last_image_track_ns = t;
    shared_->image_tracks = *tracks;
    for (ImageDetection& d : context.result.detections) {
      double best = 0.5;
      for (const track::ImageTrack& tr : *tracks) {
        if (!tr.confirmed) continue;
        const double iou = track::box_iou(d.left_px, d.top_px, d.width_px, d.height_px, tr.left_px, tr.top_px,
                                          tr.width_px, tr.height_px);
        if (iou > best) {
          best = iou;
          d.track_id = tr.id;
        }
      }
    }
    return Status::ok_status();
  }

 private:
  std::shared_ptr<SharedState> shared_;
};

// Lane and vehicle integration (seed 5.4.2-5.4.3) and camera / radar-lidar fusion (core/fusion):
// the confirmed image tracks of this frame become result.vehicles; camera-only tracks join
// result.tracks before the drivability map.
class IntegrationStage final : public Stage {
 public:
  explicit IntegrationStage(std::shared_ptr<SharedState> shared) : shared_(std::move(shared)) {}
  const char* name() const override { return "integration"; }
  Status process(FrameContext& context) override {
    const TimestampNs t = context.input->timestamp_ns;
    if (!shared_->fusion || !shared_->last_image_track_ns || *shared_->last_image_track_ns != t) {
      return Status::ok_status();  // no image tracks of this frame
    }
    fusion::FusionInput in;
    in.timestamp_ns = t;
    in.image_tracks = shared_->image_tracks;
    in.camera = shared_->active_camera();
    in.lanes = context.result.lanes;
    in.ego_lane_change = shared_->lane_change;
    in.lane_horizon_row_px = shared_->horizon_row_px;
    in.ego_speed = context.result.ego_speed;
    in.ego_yaw_rate = context.result.ego_yaw_rate;
    // Boxes are in the image's pixels; the camera's are the calibration's (an image of another size
    // is a scaled copy).
    double sx = 1.0, sy = 1.0;
    if (in.camera && !context.image.empty()) {
      sx = static_cast<double>(in.camera->intrinsics().width_px) / context.image.cols;
      sy = static_cast<double>(in.camera->intrinsics().height_px) / context.image.rows;
    }
    for (track::ImageTrack& tr : in.image_tracks) {
      tr.left_px *= sx;
      tr.width_px *= sx;
      tr.top_px *= sy;
      tr.height_px *= sy;
    }
    auto out = shared_->fusion->process(in, context.result.tracks);
    if (!out.ok()) return out.status();
    shared_->last_vehicle_boxes.clear();
    for (ImageVehicle& v : out->vehicles) {
      v.left_px /= sx;
      v.width_px /= sx;
      v.top_px /= sy;
      v.height_px /= sy;
      SharedState::VehicleBox b{cv::Rect2d(v.left_px, v.top_px, v.width_px, v.height_px)};
      for (const track::ImageTrack& tr : shared_->image_tracks) {
        if (tr.id != v.track_id) continue;
        b.velocity_u_px_per_s = tr.velocity_u_px_per_s;
        b.velocity_v_px_per_s = tr.velocity_v_px_per_s;
      }
      shared_->last_vehicle_boxes.push_back(b);
    }
    shared_->last_vehicle_boxes_ns = t;
    context.result.vehicles = std::move(out->vehicles);
    context.result.horizon_row_px = out->horizon_row_px >= 0 ? out->horizon_row_px / sy : -1.0;
    context.result.vehicles_valid = true;
    return Status::ok_status();
  }

 private:
  std::shared_ptr<SharedState> shared_;
};

// The Dynamic Probabilistic Drivability Map (Sec. 7.3) from this frame's lanes and tracks.
class MapStage final : public Stage {
 public:
  explicit MapStage(std::shared_ptr<SharedState> shared) : shared_(std::move(shared)) {}
  const char* name() const override { return "drivability_map"; }
  Status process(FrameContext& context) override {
    if (!shared_->map) return Status::ok_status();
    std::vector<LaneBoundary> boundaries;
    for (const LaneEstimate& l : context.result.lanes) boundaries.push_back(l.boundary);
    SURROUND_RETURN_IF_ERROR(shared_->map->update(context.input->timestamp_ns, boundaries, context.result.tracks,
                                                 context.result.ego_speed, context.result.ego_yaw_rate));
    context.result.cells = shared_->map->cells();
    context.result.map_valid = true;
    return Status::ok_status();
  }

 private:
  std::shared_ptr<SharedState> shared_;
};

// The lane change / merge recommender (Algorithm 2) over the map.
class RecommenderStage final : public Stage {
 public:
  explicit RecommenderStage(std::shared_ptr<SharedState> shared) : shared_(std::move(shared)) {}
  const char* name() const override { return "recommender"; }
  Status process(FrameContext& context) override {
    if (!shared_->map || !context.result.map_valid) return Status::ok_status();
    // Without ego motion (no CAN yet, or a camera-only drive) the ego speed is unknown, not zero: the
    // accelerations, timings and RSS gaps would be those of a stopped car on a moving road. No advice
    // then; valid.recommendations stays false.
    if (!context.result.ego_motion_valid) return Status::ok_status();
    context.result.recommendations =
        lcm::recommend(*shared_->map, context.result.ego_speed, shared_->params.recommender);
    context.result.recommendations_valid = true;
    return Status::ok_status();
  }

 private:
  std::shared_ptr<SharedState> shared_;
};

}  // namespace

std::unique_ptr<Stage> make_detection_stage(std::shared_ptr<SharedState> s) {
  return std::make_unique<DetectionStage>(std::move(s));
}
std::unique_ptr<Stage> make_image_tracking_stage(std::shared_ptr<SharedState> s) {
  return std::make_unique<ImageTrackingStage>(std::move(s));
}
std::unique_ptr<Stage> make_integration_stage(std::shared_ptr<SharedState> s) {
  return std::make_unique<IntegrationStage>(std::move(s));
}
std::unique_ptr<Stage> make_map_stage(std::shared_ptr<SharedState> s) { return std::make_unique<MapStage>(std::move(s)); }
std::unique_ptr<Stage> make_recommender_stage(std::shared_ptr<SharedState> s) {
  return std::make_unique<RecommenderStage>(std::move(s));
}

std::unique_ptr<Stage> make_lane_stage(std::shared_ptr<SharedState> s) { return std::make_unique<LaneStage>(std::move(s)); }

std::unique_ptr<Stage> make_camera_decode_stage() { return std::make_unique<CameraDecodeStage>(); }
std::unique_ptr<Stage> make_ego_motion_stage(std::shared_ptr<SharedState> s) {
  return std::make_unique<EgoMotionStage>(std::move(s));
}
std::unique_ptr<Stage> make_tracking_stage(std::shared_ptr<SharedState> s) {
  return std::make_unique<TrackingStage>(std::move(s));
}

std::vector<cv::Rect2d> SharedState::predicted_vehicle_boxes(TimestampNs t) const {
  constexpr double kMaxPredictionTime = 0.5;  // [s] older boxes are not moved on (the vehicles may be gone)
  std::vector<cv::Rect2d> boxes;
  if (!last_vehicle_boxes_ns) return boxes;
  const double dt = ns_to_seconds(t - *last_vehicle_boxes_ns);  // [s]
  if (dt < 0.0 || dt > kMaxPredictionTime) return boxes;
  for (const VehicleBox& b : last_vehicle_boxes) {
    boxes.emplace_back(b.box.x + b.velocity_u_px_per_s * dt, b.box.y + b.velocity_v_px_per_s * dt, b.box.width,
                       b.box.height);
  }
  return boxes;
}

std::optional<camera::PinholeCamera> SharedState::active_camera() const {
  if (camera) return camera;
  if (lanes) return lanes->camera();
  return std::nullopt;
}

std::vector<cv::Rect2d> SharedState::object_track_boxes(TimestampNs t, const cv::Size& image_size) const {
  std::vector<cv::Rect2d> boxes;
  const std::optional<camera::PinholeCamera> cam = active_camera();
  if (!cam) return boxes;
  for (const TrackedObject& o : tracker.tracks_at(t, ego)) {
    const double height =
        o.object_class == ObjectClass::kTruck ? params.lane_mask_truck_height : params.lane_mask_car_height;  // [m]
    if (auto box = object_image_box(o, height, *cam, image_size)) boxes.push_back(*box);
  }
  return boxes;
}

int lane_index_of(const Eigen::Vector2d& position, const std::vector<LaneEstimate>& lanes, double nominal_lane_width) {
  const LaneEstimate* left = nullptr;
  const LaneEstimate* right = nullptr;
  for (const auto& l : lanes) {
    if (l.boundary.position == BoundaryPosition::kEgoLeft && l.boundary.marking != MarkingType::kNotDetected) left = &l;
    if (l.boundary.position == BoundaryPosition::kEgoRight && l.boundary.marking != MarkingType::kNotDetected) right = &l;
  }
  const double z = position.y();
  if (left && right) {
    const double xl = lane_boundary_x(left->boundary, z);
    const double xr = lane_boundary_x(right->boundary, z);
    const double width = xr - xl;
    if (width > 1.5) return static_cast<int>(std::floor((position.x() - xl) / width));
  }
  return static_cast<int>(std::lround(position.x() / nominal_lane_width));
}

}  // namespace surround::pipeline
