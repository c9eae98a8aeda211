// Constant-velocity Kalman filter per box, seed section 6.3.3.
// State V = [i, j, w, h, di, dj, dw, dh] (Eq. 6.6): box centre (i, j) and size (w, h) [px],
// their rates [px/s]. V_{k+1} = A V_k + eta_k, M_k = C V_k + xi_k (Eq. 6.7), eta ~ N(0, Q),
// xi ~ N(0, R). The seed's frame-step rates are scaled by the measured dt so timestamps matter.
#include <Eigen/Dense>
#include <algorithm>
#include <optional>
#include <vector>

#include "surround/track/image_tracker.hpp"
#include "track_management.hpp"

namespace surround::track {
namespace {

using StateVector = Eigen::Matrix<double, 8, 1>;        // V (Eq. 6.6)
using StateMatrix = Eigen::Matrix<double, 8, 8>;        // A, Q, P
using MeasurementVector = Eigen::Matrix<double, 4, 1>;  // M = [i, j, w, h]
using MeasurementMatrix = Eigen::Matrix<double, 4, 8>;  // C
using MeasurementCovariance = Eigen::Matrix<double, 4, 4>;  // R, S

struct KalmanTrack {
  internal::TrackLifecycle lifecycle;
  StateVector V;
  StateMatrix P;
  internal::Box posterior;                // [px] the box after the previous frame's update
  std::optional<internal::Box> last_part;  // [px] the part seen inside the track on the previous frame
};

// [px^2]
double area(const internal::Box& b) { return b.width_px * b.height_px; }

// Two part windows of about the same size (neither side changed by more than a factor 1.25): the
// same part, so the displacement of their centres is the vehicle's.
bool same_part_size(const internal::Box& a, const internal::Box& b) {
  constexpr double kMaxSizeFactor = 1.25;
  const auto close = [](double x, double y) { return std::max(x, y) <= kMaxSizeFactor * std::min(x, y); };
  return close(a.width_px, b.width_px) && close(a.height_px, b.height_px);
}

MeasurementVector measurement_of(const ImageDetection& d) {
  MeasurementVector M;
  M << d.left_px + 0.5 * d.width_px, d.top_px + 0.5 * d.height_px, d.width_px, d.height_px;
  return M;
}

internal::Box box_of_state(const StateVector& V) {
  return {V(0) - 0.5 * V(2), V(1) - 0.5 * V(3), V(2), V(3)};
}

class KalmanImageTracker final : public ImageTracker {
 public:
  explicit KalmanImageTracker(const ImageTrackerParams& params) : params_(params) {
    C_.setZero();
    C_.leftCols<4>().setIdentity();
    const double sigma_measurement = params_.kalman_measurement_noise_px;
    R_ = MeasurementCovariance::Identity() * sigma_measurement * sigma_measurement;
  }

  Result<std::vector<ImageTrack>> update(const std::vector<ImageDetection>& detections,
                                         double timestamp_s) override {
    const Result<double> dt = clock_.advance(detections, timestamp_s);
    if (!dt.ok()) return dt.status();
    const double dt_s = *dt;

    // Predict every track to this frame.
    const StateMatrix A = transition(dt_s);
    const StateMatrix Q = process_noise(dt_s);
    std::vector<internal::Box> predicted;
    predicted.reserve(tracks_.size());
    for (KalmanTrack& track : tracks_) {
      track.V = A * track.V;
      track.P = A * track.P * A.transpose() + Q;
      predicted.push_back(box_of_state(track.V));
    }

    std::vector<internal::Box> detection_boxes;
    detection_boxes.reserve(detections.size());
    for (const ImageDetection& d : detections) detection_boxes.push_back(internal::box_of(d));
    // part_of[d]: the one confirmed track detection d is a part of (-1: none, or several).
    // too_small[t][d]: detection d is too small to be confirmed track t's whole box.
    std::vector<int> part_of;
    std::vector<std::vector<bool>> too_small;
    if (params_.part_observations) {
      part_of = parts_of(predicted, detection_boxes);
      too_small = too_small_for(predicted, detection_boxes);
    }
    const std::vector<internal::Match> matches = internal::associate(
        predicted, detection_boxes, params_.gate_min_iou, params_.gate_max_center_distance_px, too_small);

    std::vector<bool> track_matched(tracks_.size(), false), detection_matched(detections.size(), false);
    for (const internal::Match& m : matches) {
      KalmanTrack& track = tracks_[m.track_index];
      const ImageDetection& d = detections[m.detection_index];
      correct(track, measurement_of(d));
      internal::record_hit(track.lifecycle, d.score, params_);
      track_matched[m.track_index] = true;
      detection_matched[m.detection_index] = true;
    }

    // Each track's part this frame (the detection most like its previous part, else the best
    // scoring). A part may also be the whole-box match of a smaller track inside the vehicle's (a
    // track born on the part before the vehicle's box covered it): it is evidence of both.
    std::vector<int> part_of_track(tracks_.size(), -1);
    for (std::size_t d = 0; d < part_of.size(); ++d) {
      const int t = part_of[d];
      if (t < 0) continue;
      const int current = part_of_track[t];
      if (current < 0 || better_part(tracks_[t], detections[d], detections[current])) part_of_track[t] = static_cast<int>(d);
    }

    std::vector<KalmanTrack> kept;
    kept.reserve(tracks_.size() + detections.size());
    for (std::size_t t = 0; t < tracks_.size(); ++t) {
      KalmanTrack& track = tracks_[t];
      const std::optional<internal::Box> part =
          part_of_track[t] >= 0 ? std::optional<internal::Box>(detection_boxes[part_of_track[t]]) : std::nullopt;
      if (track_matched[t]) {
        track.last_part = part;
        track.posterior = box_of_state(track.V);
        kept.push_back(track);
        continue;
      }
      if (part) {
        const bool at_border = touches_border(predicted[t]);
        if (internal::accepts_part(track.lifecycle, at_border, params_)) {
          follow_part(track, *part, dt_s);
          internal::record_part(track.lifecycle, detections[part_of_track[t]].score, at_border, params_);
          if (track.V(2) >= internal::kMinimumBoxSizePx && track.V(3) >= internal::kMinimumBoxSizePx) {
            kept.push_back(track);
          }
          continue;
        }
      }
      track.last_part.reset();
      track.posterior = box_of_state(track.V);
      // A coasting box that collapsed (its width or height rate drove the size to ~0) is no vehicle.
      const bool collapsed = tracks_[t].V(2) < internal::kMinimumBoxSizePx || tracks_[t].V(3) < internal::kMinimumBoxSizePx;
      if (internal::record_miss(tracks_[t].lifecycle, params_) && !collapsed) {
        kept.push_back(tracks_[t]);
      }
    }
    for (std::size_t d = 0; d < detections.size(); ++d) {
      // A part of a confirmed track starts no track of its own.
      const bool is_part = !part_of.empty() && part_of[d] >= 0;
      if (!detection_matched[d] && !is_part) kept.push_back(start_track(detections[d]));
    }
    tracks_ = std::move(kept);

    std::vector<ImageTrack> out;
    out.reserve(tracks_.size());
    for (const KalmanTrack& track : tracks_) out.push_back(to_image_track(track));
    return out;
  }

 private:
  // For each detection, the index of the one confirmed track (confirm_frames hits) it is a part of:
  // >= part_min_inside_fraction of its area inside the track's predicted box and at most
  // part_max_area_ratio of that box's area. -1 when it is a part of none or of several.
  std::vector<int> parts_of(const std::vector<internal::Box>& predicted,
                            const std::vector<internal::Box>& detection_boxes) const {
    std::vector<int> part_of(detection_boxes.size(), -1);
    for (std::size_t d = 0; d < detection_boxes.size(); ++d) {
      const internal::Box& b = detection_boxes[d];
      int owners = 0;
      for (std::size_t t = 0; t < tracks_.size(); ++t) {
        const internal::TrackLifecycle& life = tracks_[t].lifecycle;
        if (!life.confirmed || life.total_hits < params_.confirm_frames) continue;
        const internal::Box& a = predicted[t];
        if (!(area(a) > 0) || area(b) > params_.part_max_area_ratio * area(a)) continue;
        if (box_inside_fraction(b.left_px, b.top_px, b.width_px, b.height_px, a.left_px, a.top_px, a.width_px,
                                a.height_px) < params_.part_min_inside_fraction) {
          continue;
        }
        ++owners;
        part_of[d] = static_cast<int>(t);
      }
      if (owners != 1) part_of[d] = -1;
    }
    return part_of;
  }

  // too_small[t][d]: track t is confirmed (confirm_frames hits) and detection d's area is at most
  // part_max_area_ratio of its predicted box's: not a detection of the whole vehicle, whether it is
  // its part (mostly inside) or not.
  std::vector<std::vector<bool>> too_small_for(const std::vector<internal::Box>& predicted,
                                               const std::vector<internal::Box>& detection_boxes) const {
    std::vector<std::vector<bool>> too_small(tracks_.size(), std::vector<bool>(detection_boxes.size(), false));
    for (std::size_t t = 0; t < tracks_.size(); ++t) {
      const internal::TrackLifecycle& life = tracks_[t].lifecycle;
      if (!life.confirmed || life.total_hits < params_.confirm_frames) continue;
      for (std::size_t d = 0; d < detection_boxes.size(); ++d) {
        too_small[t][d] = area(detection_boxes[d]) <= params_.part_max_area_ratio * area(predicted[t]);
      }
    }
    return too_small;
  }

  // Whether candidate part a is a better part of the track than b: with a previous part, the one
  // overlapping it more (the same part, so its displacement is the vehicle's); else the higher score.
  static bool better_part(const KalmanTrack& track, const ImageDetection& a, const ImageDetection& b) {
    if (track.last_part) {
      const internal::Box& p = *track.last_part;
      const double iou_a = box_iou(a.left_px, a.top_px, a.width_px, a.height_px, p.left_px, p.top_px, p.width_px,
                                   p.height_px);
      const double iou_b = box_iou(b.left_px, b.top_px, b.width_px, b.height_px, p.left_px, p.top_px, p.width_px,
                                   p.height_px);
      if (iou_a != iou_b) return iou_a > iou_b;
    }
    return a.score > b.score;
  }

  // The box lies within part_border_margin_px of an image edge (false when the image size is unknown).
  bool touches_border(const internal::Box& b) const {
    if (!(params_.image_width_px > 0 && params_.image_height_px > 0)) return false;
    const double m = params_.part_border_margin_px;
    return b.left_px <= m || b.top_px <= m || b.left_px + b.width_px >= params_.image_width_px - m ||
           b.top_px + b.height_px >= params_.image_height_px - m;
  }

  // A part observation. The box is the previous frame's box moved by the part's displacement since
  // that frame (when the previous frame saw the same part; else the predicted centre stands), its
  // size held at the previous box's (a part carries no scale, and a size rate learnt from boxes cut
  // by the image edge would shrink the box twice: by the rate and by the clipping), then clipped to
  // the image. The centre rate moves halfway to the part's (its windows step by detector cells);
  // the covariance stays the prediction's, so the next whole-box detection weighs fully.
  void follow_part(KalmanTrack& track, const internal::Box& part, double dt_s) const {
    constexpr double kRateGain = 0.5;  // [-] weight of the part's rate in the centre rate
    track.V(2) = track.posterior.width_px;
    track.V(3) = track.posterior.height_px;
    track.V(6) = 0;
    track.V(7) = 0;
    if (track.last_part && same_part_size(*track.last_part, part) && dt_s > 0) {
      const double du = part.center_u() - track.last_part->center_u();
      const double dv = part.center_v() - track.last_part->center_v();
      track.V(0) = track.posterior.center_u() + du;
      track.V(1) = track.posterior.center_v() + dv;
      track.V(4) += kRateGain * (du / dt_s - track.V(4));
      track.V(5) += kRateGain * (dv / dt_s - track.V(5));
    }
    if (params_.image_width_px > 0 && params_.image_height_px > 0) {
      const internal::Box b = box_of_state(track.V);
      const double left = std::max(b.left_px, 0.0), top = std::max(b.top_px, 0.0);
      const double right = std::min(b.left_px + b.width_px, params_.image_width_px);
      const double bottom = std::min(b.top_px + b.height_px, params_.image_height_px);
      track.V(0) = 0.5 * (left + right);
      track.V(1) = 0.5 * (top + bottom);
      track.V(2) = std::max(right - left, 0.0);
      track.V(3) = std::max(bottom - top, 0.0);
    }
    track.last_part = part;
    track.posterior = box_of_state(track.V);
  }

  // A: position += rate * dt for (i, j, w, h).
  static StateMatrix transition(double dt_s) {
    StateMatrix A = StateMatrix::Identity();
    A.topRightCorner<4, 4>() = Eigen::Matrix4d::Identity() * dt_s;
    return A;
  }

  // Q: piecewise-constant white acceleration of std kalman_process_noise_px_per_s2 on each axis.
  StateMatrix process_noise(double dt_s) const {
    const double q = params_.kalman_process_noise_px_per_s2 * params_.kalman_process_noise_px_per_s2;
    const double dt2 = dt_s * dt_s;
    StateMatrix Q = StateMatrix::Zero();
    const Eigen::Matrix4d I = Eigen::Matrix4d::Identity();
    Q.topLeftCorner<4, 4>() = I * (0.25 * dt2 * dt2 * q);
    Q.topRightCorner<4, 4>() = I * (0.5 * dt2 * dt_s * q);
    Q.bottomLeftCorner<4, 4>() = I * (0.5 * dt2 * dt_s * q);
    Q.bottomRightCorner<4, 4>() = I * (dt2 * q);
    return Q;
  }

  void correct(KalmanTrack& track, const MeasurementVector& M) const {
    const MeasurementVector innovation = M - C_ * track.V;
    const MeasurementCovariance S = C_ * track.P * C_.transpose() + R_;
    const Eigen::Matrix<double, 8, 4> K = track.P * C_.transpose() * S.inverse();
    track.V += K * innovation;
    const StateMatrix I_KC = StateMatrix::Identity() - K * C_;
    track.P = I_KC * track.P * I_KC.transpose() + K * R_ * K.transpose();  // Joseph form
  }

  KalmanTrack start_track(const ImageDetection& d) {
    KalmanTrack track;
    track.lifecycle = internal::start_lifecycle(next_id_++, d.score, params_);
    track.V.setZero();
    track.V.head<4>() = measurement_of(d);
    track.P.setZero();
    track.P.topLeftCorner<4, 4>() = R_;
    const double sigma_rate = params_.kalman_initial_velocity_sigma_px_per_s;
    track.P.bottomRightCorner<4, 4>() = Eigen::Matrix4d::Identity() * sigma_rate * sigma_rate;
    track.posterior = internal::box_of(d);
    return track;
  }

  static ImageTrack to_image_track(const KalmanTrack& track) {
    return internal::image_track_of(track.lifecycle, box_of_state(track.V), track.V(4), track.V(5));
  }

  ImageTrackerParams params_;
  MeasurementMatrix C_;      // C (Eq. 6.7)
  MeasurementCovariance R_;  // covariance of xi_k
  std::vector<KalmanTrack> tracks_;
  std::int32_t next_id_ = 0;
  internal::FrameClock clock_;
};

}  // namespace

std::unique_ptr<ImageTracker> make_kalman_image_tracker(const ImageTrackerParams& params) {
  return std::make_unique<KalmanImageTracker>(params);
}

}  // namespace surround::track
