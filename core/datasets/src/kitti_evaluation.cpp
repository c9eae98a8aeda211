#include "surround/datasets/kitti_evaluation.hpp"

#include <cmath>
#include <limits>
#include <set>

#include "surround/datasets/pipeline_frames.hpp"

namespace surround::datasets {

Status KittiEvalParams::validate() const {
  auto check = [](const char* key, double v, double lo, double hi) -> Status {
    if (!std::isfinite(v) || v < lo || v > hi) {
      return invalid_argument(std::string("kitti evaluation: ") + key + " = " + std::to_string(v) +
                              " is out of range: allowed [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return Status::ok_status();
  };
  SURROUND_RETURN_IF_ERROR(check("match_gate", match_gate, 0.1, 20.0));
  SURROUND_RETURN_IF_ERROR(check("max_range", max_range, 1.0, 1000.0));
  SURROUND_RETURN_IF_ERROR(check("image_width_px", image_width_px, 1.0, 10000.0));
  SURROUND_RETURN_IF_ERROR(check("object_camera_y", object_camera_y, -5.0, 5.0));
  SURROUND_RETURN_IF_ERROR(check("settle_time", settle_time, 0.0, 100.0));
  return Status::ok_status();
}

bool in_kitti_label_region(const KittiEgoTransform& transform, const KittiEvalParams& params, const Eigen::Vector2d& p) {
  if (p.norm() > params.max_range) return false;
  const auto pixel = transform.project(transform.camera_point(p, params.object_camera_y));
  return pixel && pixel->x() >= 0.0 && pixel->x() < params.image_width_px;
}

pipeline::PipelineParams kitti_pipeline_params(const tracking::TrackerParams& tracker) {
  pipeline::PipelineParams p;
  p.tracker = tracker;
  p.decode_camera = false;
  p.enable_lanes = false;
  p.enable_map = true;
  p.map.undetected_marking_blocks = false;
  return p;
}

namespace {

bool in_box(const Eigen::Vector2d& pixel, const Eigen::Vector4d& box) {
  return pixel.x() >= box[0] && pixel.x() <= box[2] && pixel.y() >= box[1] && pixel.y() <= box[3];
}

}  // namespace

Result<KittiSequenceEvaluation> evaluate_kitti_sequence(const KittiDrive& kitti,
                                                        const pipeline::PipelineParams& pipeline_params,
                                                        const KittiEvalParams& params,
                                                        const std::function<void(int, const PerceptionResult&)>& on_result) {
  SURROUND_RETURN_IF_ERROR(params.validate());
  auto pipe = pipeline::Pipeline::create(pipeline_params, std::nullopt);
  if (!pipe.ok()) return pipe.status();
  std::vector<TimestampNs> times;
  for (const KittiFrameExtras& f : kitti.frames) times.push_back(f.timestamp_ns);
  const std::vector<pipeline::FrameInput> inputs = pipeline_frames(kitti.drive, times);

  KittiSequenceEvaluation out;
  std::set<std::uint32_t> confirmed;
  std::optional<TimestampNs> previous;
  double measurement_sq = 0.0;  // [m^2]
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    SURROUND_RETURN_IF_ERROR(pipeline::validate_frame(inputs[k], previous));
    previous = inputs[k].timestamp_ns;
    auto result = (*pipe)->process(inputs[k]);
    if (!result.ok()) return result.status();
    ++out.frames;
    if (on_result) on_result(static_cast<int>(k), *result);
    for (const TrackedObject& t : result->tracks) confirmed.insert(t.track_id);
    if (ns_to_seconds(inputs[k].timestamp_ns - inputs.front().timestamp_ns) < params.settle_time) continue;

    std::vector<eval::EvalObject> truth;
    for (const drive::VehicleTruth& v : kitti.drive.ground_truth[k].vehicles) {
      truth.push_back({v.id, v.position});
      if (!in_kitti_label_region(kitti.transform, params, v.position)) continue;
      for (const ObjectScan& scan : inputs[k].scans) {
        for (const ObjectMeasurement& m : scan.objects) {
          if (m.object_id != v.id) continue;
          measurement_sq += (m.position - v.position).squaredNorm();
          ++out.measurements_scored;
        }
      }
    }
    eval::EvalFrame frame = eval::make_eval_frame(result->timestamp_ns, {}, std::move(truth));
    for (const TrackedObject& t : result->tracks) {
      bool near_truth = false;
      for (const eval::EvalObject& o : frame.truth) near_truth = near_truth || (o.position - t.position).norm() <= params.match_gate;
      bool in_dont_care = false;
      if (!near_truth) {
        const auto pixel = kitti.transform.project(kitti.transform.camera_point(t.position, params.object_camera_y));
        for (const Eigen::Vector4d& box : kitti.frames[k].dont_care) in_dont_care = in_dont_care || (pixel && in_box(*pixel, box));
      }
      if (in_dont_care) {
        ++out.tracks_ignored_in_dont_care;
        continue;
      }
      frame.tracks.push_back({static_cast<std::int64_t>(t.track_id), t.position});
    }
    out.eval_frames.push_back(std::move(frame));
  }
  out.confirmed_tracks = static_cast<int>(confirmed.size());
  out.measurement_rmse = out.measurements_scored > 0 ? std::sqrt(measurement_sq / out.measurements_scored)
                                                     : std::numeric_limits<double>::quiet_NaN();

  eval::EvalParams ep;
  ep.match_gate = params.match_gate;
  const KittiEgoTransform transform = kitti.transform;
  ep.in_coverage = [transform, params](const Eigen::Vector2d& p) { return in_kitti_label_region(transform, params, p); };
  out.metrics = eval::evaluate_tracking(out.eval_frames, ep);
  return out;
}

eval::TrackingMetrics pool_tracking_metrics(const std::vector<eval::TrackingMetrics>& parts) {
  eval::TrackingMetrics m;
  double sum_distance = 0.0, sum_squared = 0.0;  // [m], [m^2]
  for (const eval::TrackingMetrics& p : parts) {
    m.matches += p.matches;
    m.misses += p.misses;
    m.false_positives += p.false_positives;
    m.identity_switches += p.identity_switches;
    m.fragmentations += p.fragmentations;
    m.ground_truth_count += p.ground_truth_count;
    if (p.matches > 0) {
      sum_distance += p.motp * p.matches;
      sum_squared += p.position_rmse * p.position_rmse * p.matches;
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  m.position_rmse = m.matches > 0 ? std::sqrt(sum_squared / m.matches) : nan;
  m.motp = m.matches > 0 ? sum_distance / m.matches : nan;
  m.mota = m.ground_truth_count > 0
               ? 1.0 - static_cast<double>(m.misses + m.false_positives + m.identity_switches) / m.ground_truth_count
               : nan;
  m.recall = m.ground_truth_count > 0 ? static_cast<double>(m.matches) / m.ground_truth_count : nan;
  m.precision = m.matches + m.false_positives > 0 ? static_cast<double>(m.matches) / (m.matches + m.false_positives) : nan;
  return m;
}

int vehicles_in_extent(const drive::GroundTruthFrame& truth, double half_width, double z_min, double z_max) {
  int n = 0;
  for (const drive::VehicleTruth& v : truth.vehicles) {
    if (std::abs(v.position.x()) <= half_width && v.position.y() >= z_min && v.position.y() <= z_max) ++n;
  }
  return n;
}

}  // namespace surround::datasets
