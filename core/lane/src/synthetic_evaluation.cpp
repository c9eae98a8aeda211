#include "surround/lane/synthetic_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "surround/lane/lane_tracker.hpp"

namespace surround::lane {
namespace {

// Sums of |e| and e^2 for the mean and population standard deviation.
struct Accumulator {
  int n = 0;
  double sum = 0.0;
  double sum_sq = 0.0;
  void add(double abs_error) {
    ++n;
    sum += abs_error;
    sum_sq += abs_error * abs_error;
  }
  ErrorStats stats() const {
    ErrorStats s;
    s.samples = n;
    if (n == 0) return s;
    s.mean_abs_error = sum / n;
    s.std_abs_error = std::sqrt(std::max(0.0, sum_sq / n - s.mean_abs_error * s.mean_abs_error));
    return s;
  }
};

struct BoundaryAccumulator {
  int with_truth = 0, detected = 0, type_right = 0;
  std::array<Accumulator, kEvaluationDistances.size()> at;
  Accumulator at_40m_polynomial;
};

// Eq. 7.1 without Eq. 7.2's extension.
double polynomial_x(const LaneBoundary& b, double z) {
  return b.curvature_rate * z * z * z / 6.0 + b.curvature * z * z / 2.0 + std::tan(b.heading) * z + b.lateral_offset;
}

template <typename T>
const T* nearest_by_time(const std::vector<T>& sorted, TimestampNs t) {
  if (sorted.empty()) return nullptr;
  auto it = std::lower_bound(sorted.begin(), sorted.end(), t,
                             [](const T& s, TimestampNs v) { return s.timestamp_ns < v; });
  if (it == sorted.end()) return &sorted.back();
  if (it == sorted.begin()) return &*it;
  auto prev = std::prev(it);
  return (t - prev->timestamp_ns) <= (it->timestamp_ns - t) ? &*prev : &*it;
}

double abs_seconds(TimestampNs a, TimestampNs b) { return std::abs(static_cast<double>(a - b)) * 1e-9; }

}  // namespace

std::optional<VehicleMasking> parse_vehicle_masking(const std::string& name) {
  if (name == "none") return VehicleMasking::kNone;
  if (name == "truth") return VehicleMasking::kTruth;
  return std::nullopt;
}

const char* vehicle_masking_name(VehicleMasking m) { return m == VehicleMasking::kTruth ? "truth" : "none"; }

const BoundaryEvaluation* SyntheticEvaluation::find(BoundaryPosition p) const {
  for (const auto& b : boundaries) {
    if (b.position == p) return &b;
  }
  return nullptr;
}

Result<SyntheticEvaluation> evaluate_synthetic_drive(const drive::Drive& drive, const LaneParams& params,
                                                     const std::optional<camera::PinholeCamera>& camera,
                                                     const SyntheticEvaluationOptions& options) {
  const std::string where = "drive '" + drive.directory + "': ";
  if (drive.camera_frames.empty()) return invalid_argument(where + "has no camera frames (write it with the camera on)");
  if (drive.ground_truth.empty()) {
    return invalid_argument(where + "has no ground truth (only synthetic drives from surround-sim have it)");
  }
  if (!(options.warm_up >= 0.0) || !(options.max_truth_skew >= 0.0) || !(options.max_can_skew >= 0.0)) {
    return invalid_argument("warm_up, max_truth_skew and max_can_skew must be finite and >= 0 [s]");
  }
  if (!(options.min_visible_fraction >= 0.0 && options.min_visible_fraction < 1.0)) {
    return invalid_argument("min_visible_fraction must lie in [0, 1)");
  }
  auto tracker = LaneTracker::create(params, camera ? camera : drive.camera);
  if (!tracker.ok()) return tracker.status().with_context(where);

  SyntheticEvaluation eval;
  std::map<int, BoundaryAccumulator> acc;  // keyed by BoundaryPosition, which sorts left to right
  const TimestampNs t0 = drive.camera_frames.front().timestamp_ns;
  std::vector<VehicleBox> boxes;
  for (std::size_t k = 0; k < drive.camera_frames.size(); ++k) {
    const drive::CameraFrame& frame = drive.camera_frames[k];
    const std::string frame_name = where + "camera frame " + std::to_string(k) + " ('" + frame.image_path + "'): ";
    auto image = drive::load_camera_image(frame);
    if (!image.ok()) return image.status().with_context(frame_name);

    std::optional<double> speed, yaw_rate;
    const CanSample* can = nearest_by_time(drive.can, frame.timestamp_ns);
    if (can && abs_seconds(can->timestamp_ns, frame.timestamp_ns) <= options.max_can_skew) {
      speed = can->speed;
      yaw_rate = can->yaw_rate;
    } else {
      ++eval.frames_without_can;
    }
    const drive::GroundTruthFrame* truth = nearest_by_time(drive.ground_truth, frame.timestamp_ns);
    if (truth && abs_seconds(truth->timestamp_ns, frame.timestamp_ns) > options.max_truth_skew) truth = nullptr;
    boxes.clear();
    if (truth && options.mask_vehicles == VehicleMasking::kTruth) {
      for (const drive::VehicleTruth& v : truth->vehicles) {
        if (!v.image_box || !(v.image_box->visible_fraction > options.min_visible_fraction)) continue;
        const drive::ImageBoxTruth& b = *v.image_box;
        boxes.push_back({b.left_px, b.top_px, b.width_px, b.height_px});
      }
    }
    auto out = (*tracker)->process(*image, frame.timestamp_ns, speed, yaw_rate, boxes);
    if (!out.ok()) return out.status().with_context(frame_name);
    ++eval.frames;
    eval.candidates += out->candidates;
    eval.candidates_on_vehicles += out->candidates_on_vehicles;
    eval.vehicle_boxes += static_cast<std::int64_t>(boxes.size());
    eval.candidates_beside_vehicles += out->candidates_beside_vehicles;
    if (truth) {
      for (const Eigen::Vector2d& c : out->beside_vehicle_points) {
        for (const LaneBoundary& gt : truth->boundaries) {
          if (std::abs(c.x() - lane_boundary_x(gt, c.y())) < SyntheticEvaluation::kPaintTolerance) {
            ++eval.beside_vehicles_on_paint;
            break;
          }
        }
      }
    }

    if (abs_seconds(frame.timestamp_ns, t0) < options.warm_up) continue;
    if (!truth) continue;
    ++eval.frames_scored;
    FrameEvaluation fe;
    fe.timestamp_ns = frame.timestamp_ns;
    fe.candidates = out->candidates;
    fe.candidates_on_vehicles = out->candidates_on_vehicles;
    fe.vehicle_boxes = static_cast<int>(boxes.size());
    fe.estimated_20m.fill(std::nan(""));
    fe.true_20m.fill(std::nan(""));
    auto slot = [](BoundaryPosition p) {  // -2, -1, 1, 2 -> 0..3
      const int v = static_cast<int>(p);
      return v < 0 ? v + 2 : v + 1;
    };
    fe.estimated_type.fill(MarkingType::kNotDetected);
    fe.true_type.fill(MarkingType::kNotDetected);
    for (const LaneEstimate& e : out->lanes) {
      fe.estimated_20m[slot(e.boundary.position)] = lane_boundary_x(e.boundary, 20.0);
      fe.estimated_type[slot(e.boundary.position)] = e.boundary.marking;
    }
    for (const LaneBoundary& gt : truth->boundaries) {
      fe.true_20m[slot(gt.position)] = lane_boundary_x(gt, 20.0);
      fe.true_type[slot(gt.position)] = gt.marking;
    }
    if (options.keep_frames) eval.scored_frames.push_back(fe);

    for (const LaneBoundary& gt : truth->boundaries) {
      BoundaryAccumulator& a = acc[static_cast<int>(gt.position)];
      ++a.with_truth;
      const LaneEstimate* est = nullptr;
      for (const LaneEstimate& e : out->lanes) {
        if (e.boundary.position == gt.position) est = &e;
      }
      const MarkingType typed = est ? est->boundary.marking : MarkingType::kNotDetected;
      a.type_right += typed == gt.marking;
      if (!est) continue;
      ++a.detected;
      for (std::size_t i = 0; i < kEvaluationDistances.size(); ++i) {
        const double z = kEvaluationDistances[i];
        a.at[i].add(std::abs(lane_boundary_x(est->boundary, z) - lane_boundary_x(gt, z)));
      }
      a.at_40m_polynomial.add(std::abs(polynomial_x(est->boundary, 40.0) - polynomial_x(gt, 40.0)));
    }
  }
  for (const auto& [position, a] : acc) {
    BoundaryEvaluation b;
    b.position = static_cast<BoundaryPosition>(position);
    b.frames_with_truth = a.with_truth;
    b.frames_detected = a.detected;
    b.frames_type_right = a.type_right;
    for (std::size_t i = 0; i < kEvaluationDistances.size(); ++i) b.at[i] = a.at[i].stats();
    b.at_40m_polynomial = a.at_40m_polynomial.stats();
    eval.boundaries.push_back(b);
  }
  return eval;
}

}  // namespace surround::lane
