#include "surround/pipeline/pipeline.hpp"

#include <chrono>
#include <filesystem>
#include <cmath>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "stages.hpp"
#include "surround/common/param_check.hpp"

namespace surround::pipeline {

namespace {

// The `pipeline` section's scalar keys and their ranges, once: load_pipeline_params reads them and
// Pipeline::create validates a struct filled in code with the same list.
void visit_scalars(PipelineParams& params, ParamCheck& c) {
  c.real("nominal_lane_width", params.nominal_lane_width, 2.0, 6.0);
  c.flag("decode_camera", params.decode_camera);
  c.flag("enable_lanes", params.enable_lanes);
  c.flag("lane_vehicle_mask", params.lane_vehicle_mask);
  c.flag("lane_mask_object_tracks", params.lane_mask_object_tracks);
  c.real("lane_mask_car_height", params.lane_mask_car_height, 0.5, 5.0);
  c.real("lane_mask_truck_height", params.lane_mask_truck_height, 0.5, 6.0);
  c.flag("enable_map", params.enable_map);
  c.flag("enable_detection", params.enable_detection);
  c.real("detection_score_threshold", params.detection_score_threshold, 0.0, 1.0);
  c.whole("detection_min_width_px", params.detection_min_width_px, 8, 4096);
  c.real("detection_max_inside_fraction", params.detection_max_inside_fraction, 0.01, 1.0);  // 1 = off
  c.flag("enable_image_tracking", params.enable_image_tracking);
}

}  // namespace

Result<PipelineParams> load_pipeline_params(const ConfigReader& root) {
  PipelineParams params;
  ConfigReader p = root.section("pipeline");
  ParamCheck scalars = ParamCheck::reading(p);
  visit_scalars(params, scalars);
  p.read("detection_model", params.detection_model);
  auto ground_gate = detect::load_ground_gate_params(p.section("detection_ground_gate"));
  if (!ground_gate.ok()) return ground_gate.status();
  params.detection_ground_gate = *ground_gate;
  // The image tracker's own section (core/track keys, errors name image_tracker.<key>); the older
  // pipeline.image_tracker_method, when given, still picks the method.
  auto image_tracker = track::load_image_tracker_params(root.section("image_tracker"));
  if (!image_tracker.ok()) return image_tracker.status();
  params.image_tracker = *image_tracker;
  p.read("image_tracker_method", params.image_tracker.method);
  std::string other_file;
  p.read("tracker_config", other_file);  // resolved by the caller that knows the file's folder
  p.read("lane_config", other_file);
  p.read("dpdm_config", other_file);
  p.read("lcm_config", other_file);
  auto tracker = tracking::load_tracker_params(root.section("tracker"));
  if (!tracker.ok()) return tracker.status();
  params.tracker = *tracker;
  auto lanes = lane::load_lane_params(root.section("lane"));
  if (!lanes.ok()) return lanes.status();
  params.lanes = *lanes;
  auto map = dpdm::load_dpdm_params(root.section("dpdm"));
  if (!map.ok()) return map.status();
  params.map = *map;
  auto recommender = lcm::load_lcm_params(root.section("lcm"));
  if (!recommender.ok()) return recommender.status();
  params.recommender = *recommender;
  auto fusion = fusion::load_fusion_params(root.section("fusion"));
  if (!fusion.ok()) return fusion.status();
  params.fusion = *fusion;
  SURROUND_RETURN_IF_ERROR(root.status());
  if (const Status s = track::validate_image_tracker_params(params.image_tracker); !s.ok()) {
    return invalid_argument("pipeline.image_tracker_method: " + s.message());
  }
  if (params.enable_detection && params.detection_model.empty()) {
    return invalid_argument("pipeline.detection_model must name a model file when pipeline.enable_detection is true");
  }
  return params;
}

Status load_pipeline_files(const ConfigReader& root, const std::string& config_path, PipelineParams& params) {
  auto resolve = [&](const std::string& file) {
    const std::filesystem::path fp(file);
    return (fp.is_relative() ? std::filesystem::path(config_path).parent_path() / fp : fp).lexically_normal().string();
  };
  ConfigReader section = root.section("pipeline");
  // One named file: its `name` section loaded by `load` into `into`.
  auto load_file = [&](const char* key, const char* name, auto load, auto& into) -> Status {
    std::string file;
    section.read(key, file);
    if (file.empty()) return Status::ok_status();
    auto cfg = ConfigReader::from_file(resolve(file));
    if (!cfg.ok()) return cfg.status().with_context(config_path + ": pipeline." + key);
    auto loaded = load(cfg->section(name));
    if (!loaded.ok()) return loaded.status();
    SURROUND_RETURN_IF_ERROR(cfg->finish());
    into = *loaded;
    return Status::ok_status();
  };
  SURROUND_RETURN_IF_ERROR(load_file("tracker_config", "tracker", tracking::load_tracker_params, params.tracker));
  SURROUND_RETURN_IF_ERROR(load_file("dpdm_config", "dpdm", dpdm::load_dpdm_params, params.map));
  SURROUND_RETURN_IF_ERROR(load_file("lcm_config", "lcm", lcm::load_lcm_params, params.recommender));
  SURROUND_RETURN_IF_ERROR(load_file("lane_config", "lane", lane::load_lane_params, params.lanes));
  if (!params.detection_model.empty()) params.detection_model = resolve(params.detection_model);
  return Status::ok_status();
}

namespace {

std::string frame_prefix(const FrameInput& f) { return "frame " + std::to_string(f.frame_index); }

bool finite2(const Eigen::Vector2d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

Status validate_frame(const FrameInput& frame, std::optional<TimestampNs> previous_timestamp_ns) {
  const std::string at = frame_prefix(frame);
  if (frame.timestamp_ns < 0) {
    return invalid_argument(at + ": timestamp_ns must not be negative, got " + std::to_string(frame.timestamp_ns));
  }
  if (previous_timestamp_ns && frame.timestamp_ns < *previous_timestamp_ns) {
    return out_of_range(at + ": timestamp_ns " + std::to_string(frame.timestamp_ns) +
                        " goes backwards (previous frame was " + std::to_string(*previous_timestamp_ns) + ")");
  }
  TimestampNs last_can = std::numeric_limits<TimestampNs>::min();
  for (std::size_t i = 0; i < frame.can.size(); ++i) {
    const CanSample& c = frame.can[i];
    const std::string where = at + ": can[" + std::to_string(i) + "]";
    if (!std::isfinite(c.speed) || !std::isfinite(c.yaw_rate) || !std::isfinite(c.steering_angle) ||
        !std::isfinite(c.longitudinal_acceleration)) {
      return invalid_argument(where + " has a NaN or infinite value (speed " + num(c.speed) + ", yaw_rate " +
                              num(c.yaw_rate) + ", steering_angle " + num(c.steering_angle) +
                              ", longitudinal_acceleration " + num(c.longitudinal_acceleration) + ")");
    }
    if (c.speed < 0 || c.speed > 100) {
      return invalid_argument(where + ".speed = " + num(c.speed) + " m/s is out of range [0, 100]");
    }
    if (std::abs(c.yaw_rate) > 3.0) {
      return invalid_argument(where + ".yaw_rate = " + num(c.yaw_rate) + " rad/s is out of range [-3, 3]");
    }
    if (c.timestamp_ns < last_can) {
      return out_of_range(where + ".timestamp_ns goes backwards within the frame");
    }
    if (c.timestamp_ns > frame.timestamp_ns) {
      return out_of_range(where + ".timestamp_ns " + std::to_string(c.timestamp_ns) +
                          " is later than the frame's timestamp " + std::to_string(frame.timestamp_ns));
    }
    last_can = c.timestamp_ns;
  }
  TimestampNs last_scan = std::numeric_limits<TimestampNs>::min();
  for (std::size_t s = 0; s < frame.scans.size(); ++s) {
    const ObjectScan& scan = frame.scans[s];
    const std::string where = at + ": scans[" + std::to_string(s) + "] (" + scan.sensor_id + ")";
    if (scan.timestamp_ns < last_scan) return out_of_range(where + ".timestamp_ns goes backwards within the frame");
    if (scan.timestamp_ns > frame.timestamp_ns) {
      return out_of_range(where + ".timestamp_ns " + std::to_string(scan.timestamp_ns) +
                          " is later than the frame's timestamp " + std::to_string(frame.timestamp_ns));
    }
    last_scan = scan.timestamp_ns;
    for (std::size_t o = 0; o < scan.objects.size(); ++o) {
      const ObjectMeasurement& m = scan.objects[o];
      const std::string obj = where + ".objects[" + std::to_string(o) + "]";
      if (!finite2(m.position)) return invalid_argument(obj + ".position has a NaN or infinite value");
      if (m.position.norm() > 1000.0) {
        return invalid_argument(obj + ".position is " + num(m.position.norm()) + " m away (limit 1000 m)");
      }
      if (m.relative_velocity && !finite2(*m.relative_velocity)) {
        return invalid_argument(obj + ".relative_velocity has a NaN or infinite value");
      }
      for (auto [field, value] : {std::pair{"width", m.width}, std::pair{"length", m.length}}) {
        if (value && (!std::isfinite(*value) || *value < 0 || *value > 50)) {
          return invalid_argument(obj + "." + field + " = " + num(*value) + " m is out of range [0, 50]");
        }
      }
      if (m.heading && !std::isfinite(*m.heading)) return invalid_argument(obj + ".heading is NaN or infinite");
      if (m.position_covariance) {
        const Eigen::Matrix2d& c = *m.position_covariance;
        const bool finite = c.allFinite();
        const double det = c(0, 0) * c(1, 1) - c(0, 1) * c(1, 0);
        if (!finite || c(0, 0) <= 0 || c(1, 1) <= 0 || det <= 0) {
          return invalid_argument(obj + ".position_covariance is not positive definite (xx " + num(c(0, 0)) +
                                  ", xz " + num(c(0, 1)) + ", zz " + num(c(1, 1)) + ")");
        }
      }
    }
  }
  if (frame.camera) {
    const CameraInput& cam = *frame.camera;
    if (cam.encoded.empty() && cam.raw.empty()) return invalid_argument(at + ": camera image has no data");
  }
  return Status::ok_status();
}

namespace {

class PipelineImpl final : public Pipeline {
 public:
  PipelineImpl(const PipelineParams& params, const std::optional<camera::PinholeCamera>& cam)
      : shared_(std::make_shared<SharedState>(params, cam)) {
    if (params.decode_camera) stages_.push_back(make_camera_decode_stage());
    stages_.push_back(make_ego_motion_stage(shared_));
    if (params.decode_camera && params.enable_lanes) stages_.push_back(make_lane_stage(shared_));
    if (params.decode_camera && params.enable_detection) {
      stages_.push_back(make_detection_stage(shared_));
      if (params.enable_image_tracking) stages_.push_back(make_image_tracking_stage(shared_));
    }
    stages_.push_back(make_tracking_stage(shared_));
    if (params.decode_camera && params.enable_detection && params.enable_image_tracking) {
      stages_.push_back(make_integration_stage(shared_));
    }
    if (params.enable_map) {
      stages_.push_back(make_map_stage(shared_));
      stages_.push_back(make_recommender_stage(shared_));
    }
  }

  Result<PerceptionResult> process(const FrameInput& frame) override {
    FrameContext context;
    context.input = &frame;
    context.result.frame_index = frame.frame_index;
    context.result.timestamp_ns = frame.timestamp_ns;
    for (auto& stage : stages_) {
      const auto start = std::chrono::steady_clock::now();
      Status s = stage->process(context);
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      context.result.timings.push_back({stage->name(), elapsed});
      if (!s.ok()) return s.with_context("frame " + std::to_string(frame.frame_index) + " stage " + stage->name());
    }
    last_image_ = context.image;
    return std::move(context.result);
  }

  Status absorb_can_only(const FrameInput& frame) override {
    for (const CanSample& c : frame.can) SURROUND_RETURN_IF_ERROR(shared_->ego.add(c));
    return Status::ok_status();
  }

  const cv::Mat& last_image() const override { return last_image_; }
  LaneMaskReport last_lane_mask() const override { return shared_->lane_mask; }
  void set_lane_tracker(std::unique_ptr<lane::LaneTracker> t) { shared_->lanes = std::move(t); }
  void set_map(dpdm::DrivabilityMap map) { shared_->map = std::move(map); }
  void set_detector(std::unique_ptr<detect::VehicleDetector> d) { shared_->detector = std::move(d); }
  void set_image_tracker(std::unique_ptr<track::ImageTracker> t, bool wants_image_size = false) {
    shared_->image_tracker = std::move(t);
    shared_->image_tracker_wants_image_size = wants_image_size;
  }
  void set_fusion(std::unique_ptr<fusion::VehicleFusion> f) { shared_->fusion = std::move(f); }

 private:
  std::shared_ptr<SharedState> shared_;
  std::vector<std::unique_ptr<Stage>> stages_;
  cv::Mat last_image_;
};

}  // namespace

Result<std::unique_ptr<Pipeline>> Pipeline::create(const PipelineParams& params,
                                                   const std::optional<camera::PinholeCamera>& camera) {
  SURROUND_RETURN_IF_ERROR(fusion::validate(params.fusion));
  {
    PipelineParams copy = params;
    ParamCheck scalars = ParamCheck::validating("pipeline");
    visit_scalars(copy, scalars);
    SURROUND_RETURN_IF_ERROR(scalars.status());
  }
  if (const Status s = detect::validate(params.detection_ground_gate); !s.ok()) {
    return invalid_argument("pipeline.detection_" + s.message());  // "pipeline.detection_ground_gate.<key> ..."
  }
  std::unique_ptr<PipelineImpl> p(new PipelineImpl(params, camera));
  if (params.decode_camera && params.enable_lanes) {
    auto lanes = lane::LaneTracker::create(params.lanes, camera);
    if (!lanes.ok()) return lanes.status().with_context("lane tracker");
    p->set_lane_tracker(std::move(lanes).value());
  }
  if (params.decode_camera && params.enable_detection) {
    if (params.detection_model.empty()) {
      return invalid_argument("pipeline.detection_model must name a model file when pipeline.enable_detection is true");
    }
    auto detector = detect::load_detector(params.detection_model);
    if (!detector.ok()) return detector.status().with_context("pipeline.detection_model");
    p->set_detector(std::move(detector).value());
    if (params.enable_image_tracking) {
      auto image_tracker = track::create_image_tracker(params.image_tracker);
      if (!image_tracker.ok()) return image_tracker.status().with_context("pipeline.image_tracker");
      const bool sized = params.image_tracker.image_width_px > 0 || params.image_tracker.image_height_px > 0;
      p->set_image_tracker(std::move(image_tracker).value(), /*wants_image_size=*/!sized);
      auto fusion = fusion::VehicleFusion::create(params.fusion);
      if (!fusion.ok()) return fusion.status();  // the message names fusion.<key>
      p->set_fusion(std::move(fusion).value());
    }
  }
  if (params.enable_map) {
    auto map = dpdm::DrivabilityMap::create(params.map);
    if (!map.ok()) return map.status().with_context("drivability map");
    p->set_map(std::move(map).value());
  }
  return std::unique_ptr<Pipeline>(std::move(p));
}

}  // namespace surround::pipeline
