#include "surround/fusion/vehicle_fusion.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "surround/fusion/geometry.hpp"

namespace surround::fusion {
namespace {

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

Status check_box(const track::ImageTrack& t) {
  const std::string at = "fusion: image track " + std::to_string(t.id);
  for (double v : {t.left_px, t.top_px, t.width_px, t.height_px, t.velocity_u_px_per_s, t.velocity_v_px_per_s}) {
    if (!std::isfinite(v)) {
      return invalid_argument(at + " has a NaN or infinite box or velocity (left " + num(t.left_px) + ", top " +
                              num(t.top_px) + ", width " + num(t.width_px) + ", height " + num(t.height_px) +
                              " px); the image tracker must only report finite boxes");
    }
  }
  return Status::ok_status();
}

// Rotation by +theta (CCW seen from above) of an ego-frame vector (x right, z forward).
Eigen::Matrix2d rotation(double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  return Eigen::Matrix2d{{c, -s}, {s, c}};
}

struct TrackState {
  explicit TrackState(const FusionParams& p) : lane(p.lane_hold_frames, p.lane_switch_margin) {}
  LaneHysteresis lane;
  std::optional<Eigen::Vector2d> last_ground;  // [m] in the ego frame at last_ground_ns
  TimestampNs last_ground_ns = 0;              // [ns]
  TimestampNs last_detected_ns = 0;            // [ns] last frame with missed_frames == 0
  std::optional<Eigen::Vector2d> velocity;     // [m/s] over ground, smoothed
};

class VehicleFusionImpl final : public VehicleFusion {
 public:
  explicit VehicleFusionImpl(const FusionParams& p) : params_(p) {}

  Result<FusionOutput> process(const FusionInput& in, std::vector<TrackedObject>& tracks) override {
    if (last_ns_ && in.timestamp_ns < *last_ns_) {
      return out_of_range("fusion: timestamp " + std::to_string(in.timestamp_ns) + " ns goes backwards (previous " +
                          std::to_string(*last_ns_) + " ns)");
    }
    if (in.ego_lane_change < -1 || in.ego_lane_change > 1) {
      return invalid_argument("fusion: ego_lane_change = " + std::to_string(in.ego_lane_change) +
                              " must be -1, 0 or +1");
    }
    for (const track::ImageTrack& t : in.image_tracks) {
      if (t.confirmed) SURROUND_RETURN_IF_ERROR(check_box(t));
    }
    const double dt = last_ns_ ? ns_to_seconds(in.timestamp_ns - *last_ns_) : 0.0;  // [s]
    last_ns_ = in.timestamp_ns;

    FusionOutput out;
    if (in.lane_horizon_row_px && std::isfinite(*in.lane_horizon_row_px)) {
      out.horizon_row_px = *in.lane_horizon_row_px;
    } else if (in.camera) {
      out.horizon_row_px = in.camera->horizon_row_px();
    }
    const bool have_horizon = in.lane_horizon_row_px.has_value() || in.camera.has_value();

    for (auto& [id, state] : states_) state.lane.on_ego_lane_change(in.ego_lane_change);

    // Gates (5.4.2 and the size gate); the survivors are the candidates for suppression.
    struct Candidate {
      const track::ImageTrack* track;
      std::optional<Eigen::Vector2d> ground;
      std::optional<double> width;
      bool suppressed = false;
    };
    std::unordered_set<std::int32_t> alive;
    std::vector<Candidate> candidates;
    for (const track::ImageTrack& t : in.image_tracks) {
      if (!t.confirmed) continue;
      if (t.missed_frames > params_.max_coasting_frames) {
        ++out.rejected_coasting;
        alive.insert(t.id);  // still tracked: its lane state waits for the next detection
        continue;
      }
      const BoxPx box{t.left_px, t.top_px, t.width_px, t.height_px};
      if (t.width_px <= 0 || t.height_px <= 0) {  // a coasting prediction that collapsed: no vehicle to place
        ++out.rejected_degenerate;
        continue;
      }
      if (have_horizon && !below_horizon(box, out.horizon_row_px, params_.horizon_margin_px)) {
        ++out.rejected_above_horizon;
        continue;
      }
      std::optional<Eigen::Vector2d> ground;
      std::optional<double> width;
      if (in.camera) {
        ground = place_on_ground(*in.camera, box);
        width = ground ? ground_width(*in.camera, box) : std::nullopt;
        if (params_.enable_size_gate && width &&
            (*width < params_.min_vehicle_width || *width > params_.max_vehicle_width)) {
          ++out.rejected_by_size;
          continue;
        }
      }
      candidates.push_back({&t, ground, width});
    }
    suppress_duplicates(candidates, out);
    if (params_.duplicate_sticky) {
      std::erase_if(sticky_suppressed_, [&](std::int32_t id) {
        return std::none_of(in.image_tracks.begin(), in.image_tracks.end(),
                            [&](const track::ImageTrack& t) { return t.id == id; });
      });
    }

    for (const Candidate& c : candidates) {
      const track::ImageTrack& t = *c.track;
      alive.insert(t.id);
      if (c.suppressed) continue;  // its lane state is kept for when it is reported again
      const std::optional<Eigen::Vector2d>& ground = c.ground;
      auto [it, born] = states_.try_emplace(t.id, params_);
      TrackState& state = it->second;
      if (born) state.last_detected_ns = in.timestamp_ns;
      ImageVehicle v;
      v.track_id = t.id;
      v.left_px = t.left_px;
      v.top_px = t.top_px;
      v.width_px = t.width_px;
      v.height_px = t.height_px;
      v.score = t.score;
      v.missed_frames = t.missed_frames;
      if (t.missed_frames == 0) state.last_detected_ns = in.timestamp_ns;
      if (ground) {
        v.has_ground_position = true;
        v.ground_position = *ground;
        // An unknown observation (no lanes this frame, too far) is reported as unknown; the held
        // lane survives it for when the lanes come back.
        const LanePosition observed = lane_position(*ground, in.lanes, params_);
        const int held = state.lane.update(observed);
        v.lane_index = observed.lane == kLaneUnknown ? kLaneUnknown : held;
        update_velocity(state, *ground, in, dt);
      } else {
        v.lane_index = kLaneUnknown;
        state.last_ground.reset();
      }
      out.vehicles.push_back(v);
      widths_[t.id] = c.width;
    }
    std::erase_if(states_, [&](const auto& kv) { return !alive.count(kv.first); });
    std::erase_if(widths_, [&](const auto& kv) { return !alive.count(kv.first); });

    if (params_.enable_fusion) associate(in, out, tracks);
    if (params_.publish_camera_tracks) append_camera_tracks(in, out, tracks);
    return out;
  }

 private:
  // Track NMS (FusionParams::duplicate_max_iou / duplicate_max_inside_fraction): in priority order
  // (older, then higher track score, then lower id), a candidate overlapping an already kept one
  // too much is suppressed; suppressed candidates do not suppress others.
  template <typename Candidate>
  void suppress_duplicates(std::vector<Candidate>& candidates, FusionOutput& out) {
    const bool by_iou = params_.duplicate_max_iou < 1.0;
    const bool by_inside = params_.duplicate_max_inside_fraction < 1.0;
    if (!by_iou && !by_inside) return;
    std::vector<std::size_t> order(candidates.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      const track::ImageTrack& x = *candidates[a].track;
      const track::ImageTrack& y = *candidates[b].track;
      if (x.age_frames != y.age_frames) return x.age_frames > y.age_frames;
      if (x.score != y.score) return x.score > y.score;
      return x.id < y.id;
    });
    std::vector<const track::ImageTrack*> kept;
    for (std::size_t i : order) {
      const track::ImageTrack& t = *candidates[i].track;
      bool duplicate = params_.duplicate_sticky && sticky_suppressed_.count(t.id) > 0;
      for (const track::ImageTrack* k : kept) {
        if (duplicate) break;
        const double iou =
            track::box_iou(t.left_px, t.top_px, t.width_px, t.height_px, k->left_px, k->top_px, k->width_px, k->height_px);
        double inside = track::box_inside_fraction(t.left_px, t.top_px, t.width_px, t.height_px, k->left_px,
                                                   k->top_px, k->width_px, k->height_px);
        if (params_.duplicate_containing && k->missed_frames == 0) {
          inside = std::max(inside, track::box_inside_fraction(k->left_px, k->top_px, k->width_px, k->height_px,
                                                               t.left_px, t.top_px, t.width_px, t.height_px));
        }
        if ((by_iou && iou > params_.duplicate_max_iou) || (by_inside && inside > params_.duplicate_max_inside_fraction)) {
          duplicate = true;
          break;
        }
      }
      if (duplicate) {
        candidates[i].suppressed = true;
        ++out.rejected_duplicate;
        if (params_.duplicate_sticky) sticky_suppressed_.insert(t.id);
      } else {
        kept.push_back(&t);
      }
    }
  }

  void update_velocity(TrackState& s, const Eigen::Vector2d& ground, const FusionInput& in, double dt) {
    if (s.last_ground && dt > 0.0) {
      // The previous point in this frame's ego frame: the ego moved speed dt along the chord of its
      // arc and turned by yaw_rate dt (a point fixed on the ground gives zero velocity).
      const double theta = in.ego_yaw_rate * dt;  // [rad]
      const double d = in.ego_speed * dt;         // [m]
      const Eigen::Vector2d moved = rotation(theta / 2.0) * Eigen::Vector2d(0.0, d);
      const Eigen::Vector2d previous = rotation(-theta) * (*s.last_ground - moved);
      const Eigen::Vector2d sample = (ground - previous) / dt;  // [m/s]
      s.velocity = s.velocity ? Eigen::Vector2d(*s.velocity + params_.velocity_smoothing * (sample - *s.velocity))
                              : sample;
    }
    if (dt > 0.0 || !s.last_ground) {
      s.last_ground = ground;
      s.last_ground_ns = in.timestamp_ns;
    }
  }

  // Longitudinal gate [m] at range z: fixed + proportional + the range change of
  // bottom_edge_error_px rows, dz/dv = z^2 / (fy h) for a camera at height h.
  double longitudinal_gate(const FusionInput& in, double z) const {
    double g = params_.gate_longitudinal + params_.gate_longitudinal_per_m * std::abs(z);
    if (in.camera) g += params_.bottom_edge_error_px * z * z / (in.camera->intrinsics().fy_px * in.camera->extrinsics().height);
    return g;
  }

  void associate(const FusionInput& in, FusionOutput& out, std::vector<TrackedObject>& tracks) const {
    struct Pair {
      double cost;  // normalised squared distance
      std::size_t vehicle, track;
    };
    std::vector<Pair> pairs;
    for (std::size_t i = 0; i < out.vehicles.size(); ++i) {
      const ImageVehicle& v = out.vehicles[i];
      if (!v.has_ground_position) continue;
      const double gx = params_.gate_lateral, gz = longitudinal_gate(in, v.ground_position.y());
      for (std::size_t j = 0; j < tracks.size(); ++j) {
        const TrackedObject& t = tracks[j];
        if (t.track_id >= kCameraTrackIdBase) continue;
        // The camera sees the near (rear) face: compare with the track's centre moved back by half its length.
        const Eigen::Vector2d forward(-std::sin(t.heading), std::cos(t.heading));
        const Eigen::Vector2d near_face = t.position - 0.5 * t.length * forward;
        const double dx = near_face.x() - v.ground_position.x(), dz = near_face.y() - v.ground_position.y();
        if (std::abs(dx) > gx || std::abs(dz) > gz) continue;
        pairs.push_back({(dx / gx) * (dx / gx) + (dz / gz) * (dz / gz), i, j});
      }
    }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.cost < b.cost; });
    std::vector<bool> vehicle_used(out.vehicles.size(), false), track_used(tracks.size(), false);
    for (const Pair& p : pairs) {
      if (vehicle_used[p.vehicle] || track_used[p.track]) continue;
      vehicle_used[p.vehicle] = track_used[p.track] = true;
      ImageVehicle& v = out.vehicles[p.vehicle];
      TrackedObject& t = tracks[p.track];
      v.fused_track_id = t.track_id;
      if (params_.fused_track_takes_camera_lane && v.lane_index != kLaneUnknown) t.lane_index = v.lane_index;
      ++out.fused;
    }
  }

  void append_camera_tracks(const FusionInput& in, FusionOutput& out, std::vector<TrackedObject>& tracks) const {
    if (!in.camera) return;
    const double fx = in.camera->intrinsics().fx_px, fy = in.camera->intrinsics().fy_px;
    const double h = in.camera->extrinsics().height;
    const double e = std::max(params_.bottom_edge_error_px, 1.0);  // [px] at least one row of quantisation
    for (const ImageVehicle& v : out.vehicles) {
      if (!v.has_ground_position || v.fused_track_id >= 0) continue;
      const TrackState& s = states_.at(v.track_id);
      const double x = v.ground_position.x(), z = std::max(v.ground_position.y(), 0.1);
      TrackedObject o;
      o.track_id = kCameraTrackIdBase + static_cast<std::uint32_t>(v.track_id);
      o.position = v.ground_position + Eigen::Vector2d(0.0, 0.5 * params_.camera_track_length);
      o.velocity = s.velocity.value_or(Eigen::Vector2d::Zero());
      // Monocular errors: range e z^2 / (fy h) per e rows; lateral e z / fx plus the bearing's share of the range error.
      const double sigma_z = std::max(params_.camera_track_min_position_sigma, e * z * z / (fy * h));
      const double sigma_x =
          std::max(params_.camera_track_min_position_sigma, e * z / fx + sigma_z * std::abs(x) / z);
      const double sigma_v = params_.camera_track_velocity_sigma;
      o.covariance = Eigen::Vector4d(sigma_x * sigma_x, sigma_v * sigma_v, sigma_z * sigma_z, sigma_v * sigma_v)
                         .asDiagonal();
      const auto w = widths_.at(v.track_id);
      o.width = w && params_.enable_size_gate ? *w : params_.camera_track_width;
      o.length = params_.camera_track_length;
      o.object_class = ObjectClass::kCar;
      o.lane_index = v.lane_index;
      o.confirmed = true;
      o.age_frames = 0;
      for (const track::ImageTrack& t : in.image_tracks) {
        if (t.id == v.track_id) o.age_frames = t.age_frames;
      }
      o.time_since_update = ns_to_seconds(in.timestamp_ns - s.last_detected_ns);
      tracks.push_back(o);
      ++out.camera_only;
    }
  }

  FusionParams params_;
  std::optional<TimestampNs> last_ns_;
  std::unordered_map<std::int32_t, TrackState> states_;
  std::unordered_map<std::int32_t, std::optional<double>> widths_;  // [m] this frame's ground width per vehicle
  std::unordered_set<std::int32_t> sticky_suppressed_;               // ids suppressed once (duplicate_sticky)
};

}  // namespace

Result<std::unique_ptr<VehicleFusion>> VehicleFusion::create(const FusionParams& params) {
  SURROUND_RETURN_IF_ERROR(validate(params));
  return std::unique_ptr<VehicleFusion>(std::make_unique<VehicleFusionImpl>(params));
}

}  // namespace surround::fusion
