// Constant-velocity Kalman filter per box, seed section 6.3.3.
// State V = [i, j, w, h, di, dj, dw, dh] (Eq. 6.6): box centre (i, j) and size (w, h) [px],
// their rates [px/s]. V_{k+1} = A V_k + eta_k, M_k = C V_k + xi_k (Eq. 6.7), eta ~ N(0, Q),
// xi ~ N(0, R). The seed's frame-step rates are scaled by the measured dt so timestamps matter.
#include <Eigen/Dense>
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
};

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
    const std::vector<internal::Match> matches = internal::associate(
        predicted, detection_boxes, params_.gate_min_iou, params_.gate_max_center_distance_px);

    std::vector<bool> track_matched(tracks_.size(), false), detection_matched(detections.size(), false);
    for (const internal::Match& m : matches) {
      KalmanTrack& track = tracks_[m.track_index];
      const ImageDetection& d = detections[m.detection_index];
      correct(track, measurement_of(d));
      internal::record_hit(track.lifecycle, d.score, params_);
      track_matched[m.track_index] = true;
      detection_matched[m.detection_index] = true;
    }

    std::vector<KalmanTrack> kept;
    kept.reserve(tracks_.size() + detections.size());
    for (std::size_t t = 0; t < tracks_.size(); ++t) {
      if (track_matched[t]) {
        kept.push_back(tracks_[t]);
        continue;
      }
      // A coasting box that collapsed (its width or height rate drove the size to ~0) is no vehicle.
      const bool collapsed = tracks_[t].V(2) < internal::kMinimumBoxSizePx || tracks_[t].V(3) < internal::kMinimumBoxSizePx;
      if (internal::record_miss(tracks_[t].lifecycle, params_) && !collapsed) {
        kept.push_back(tracks_[t]);
      }
    }
    for (std::size_t d = 0; d < detections.size(); ++d) {
      if (!detection_matched[d]) kept.push_back(start_track(detections[d]));
    }
    tracks_ = std::move(kept);

    std::vector<ImageTrack> out;
    out.reserve(tracks_.size());
    for (const KalmanTrack& track : tracks_) out.push_back(to_image_track(track));
    return out;
  }

 private:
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
    return track;
  }

  static ImageTrack to_image_track(const KalmanTrack& track) {
    ImageTrack out;
    const internal::Box box = box_of_state(track.V);
    out.id = track.lifecycle.id;
    out.left_px = box.left_px;
    out.top_px = box.top_px;
    out.width_px = box.width_px;
    out.height_px = box.height_px;
    out.velocity_u_px_per_s = track.V(4);
    out.velocity_v_px_per_s = track.V(5);
    out.confirmed = track.lifecycle.confirmed;
    out.age_frames = track.lifecycle.age_frames;
    out.missed_frames = track.lifecycle.missed_frames;
    out.score = track.lifecycle.track_score;
    out.detection_score = track.lifecycle.detection_score;
    return out;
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
