#include "surround/tracking/multi_object_tracker.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <set>
#include <sstream>
#include <string>

#include "surround/tracking/assignment.hpp"
#include "surround/tracking/kalman_filter.hpp"

namespace surround::tracking {

namespace {

constexpr int kClassCount = 6;  // ObjectClass values 0..5

double wrap_angle(double a) {  // to (-pi, pi] [rad]
  return std::remainder(a, 2.0 * std::numbers::pi);
}

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// The largest eigenvalue of the 2x2 position block, closed form [m^2].
double largest_position_variance(const StateCovariance& P) {
  const double a = P(kX, kX), b = P(kX, kZ), d = P(kZ, kZ);
  const double mean = 0.5 * (a + d);
  return mean + std::sqrt(0.25 * (a - d) * (a - d) + b * b);
}

// A measurement prepared for the filter: over-ground velocity, noise filled in.
struct PreparedMeasurement {
  MeasurementVector<2> position;            // [m] (X, Z)
  MeasurementCovariance<2> position_cov;    // [m^2]
  std::optional<Eigen::Vector2d> velocity;  // [m/s] over ground (vX, vZ)
  double velocity_variance = 0.0;           // [m^2/s^2] per axis
  const ObjectMeasurement* source = nullptr;
};

struct Track {
  std::uint32_t id = 0;
  StateVector x = StateVector::Zero();
  StateCovariance P = StateCovariance::Identity();
  TimestampNs born_ns = 0;         // [ns]
  TimestampNs last_update_ns = 0;  // [ns]
  double width = 1.8;              // [m]
  double length = 4.5;             // [m]
  bool has_extent = false;
  double heading = 0.0;            // [rad] relative to ego forward, CCW
  bool has_heading = false;
  double yaw_rate = 0.0;           // [rad/s] over ground
  double reference_heading = 0.0;  // [rad] last heading observation, carried into the current frame
  TimestampNs reference_heading_ns = 0;
  std::array<int, kClassCount> class_votes{};
  std::set<std::string> sensors;   // sensor ids that have updated this track
  std::uint64_t hit_history = 0;   // bit i: hit in the i-th most recent counted scan
  int counted_scans = 0;           // scans since birth from sensors that have seen the track
  int updates = 0;
  bool confirmed = false;

  ObjectClass object_class() const {
    int best = 0;
    for (int c = 1; c < kClassCount; ++c) {
      if (class_votes[c] > class_votes[best] || (best == 0 && class_votes[c] > 0)) best = c;
    }
    return static_cast<ObjectClass>(best);
  }
};

}  // namespace

struct MultiObjectTracker::Impl {
  TrackerParams params;
  ConstantVelocityModel model;
  std::vector<Track> tracks;
  std::optional<TimestampNs> time_ns;    // the tracks' common state time
  std::optional<TimestampNs> newest_ns;  // newest scan timestamp processed
  std::uint32_t next_id = 1;

  explicit Impl(const TrackerParams& p) : params(p), model{p.sigma_a} {}

  const SensorNoise& noise(SensorKind kind) const { return kind == SensorKind::kRadar ? params.radar : params.lidar; }

  Status validate(const ObjectScan& scan) const;
  void predict_track(Track& t, double dt, const ego::EgoDelta& delta) const;
  void update_track(Track& t, const PreparedMeasurement& m, TimestampNs now) const;
  Track new_track(const PreparedMeasurement& m, TimestampNs now);
  void update_attributes(Track& t, const ObjectMeasurement& m, TimestampNs now) const;
  bool are_duplicates(const Track& a, const Track& b) const;
  void merge_duplicates();
};

Status MultiObjectTracker::Impl::validate(const ObjectScan& scan) const {
  const std::string where = "scan from '" + scan.sensor_id + "' at t=" + std::to_string(scan.timestamp_ns) + " ns: ";
  if (newest_ns && scan.timestamp_ns < *newest_ns - seconds_to_ns(params.timestamp_tolerance)) {
    return out_of_range(where + "timestamp_ns is " + num(ns_to_seconds(*newest_ns - scan.timestamp_ns)) +
                        " s older than the newest scan processed (" + std::to_string(*newest_ns) +
                        " ns); allowed " + num(params.timestamp_tolerance) +
                        " s (tracker.timestamp_tolerance): feed scans of all sensors in time order");
  }
  for (std::size_t i = 0; i < scan.objects.size(); ++i) {
    const ObjectMeasurement& m = scan.objects[i];
    const std::string obj = where + "objects[" + std::to_string(i) + "].";
    if (!m.position.allFinite()) return invalid_argument(obj + "position is not finite");
    if (m.relative_velocity && !m.relative_velocity->allFinite()) {
      return invalid_argument(obj + "relative_velocity is not finite");
    }
    if (m.width && !(std::isfinite(*m.width) && *m.width >= 0)) {
      return invalid_argument(obj + "width = " + num(*m.width) + " must be finite and >= 0 m");
    }
    if (m.length && !(std::isfinite(*m.length) && *m.length >= 0)) {
      return invalid_argument(obj + "length = " + num(*m.length) + " must be finite and >= 0 m");
    }
    if (m.heading && !std::isfinite(*m.heading)) return invalid_argument(obj + "heading is not finite");
    if (m.position_covariance && !is_symmetric_positive_definite(*m.position_covariance)) {
      std::ostringstream os;
      os << m.position_covariance->format(Eigen::IOFormat(Eigen::StreamPrecision, 0, ", ", "; ", "", "", "[", "]"));
      return invalid_argument(obj + "position_covariance " + os.str() +
                              " is not a finite symmetric positive definite matrix [m^2]");
    }
    if (static_cast<int>(m.object_class) < 0 || static_cast<int>(m.object_class) >= kClassCount) {
      return invalid_argument(obj + "object_class = " + std::to_string(static_cast<int>(m.object_class)) +
                              " is not a known class");
    }
  }
  return Status::ok_status();
}

void MultiObjectTracker::Impl::predict_track(Track& t, double dt, const ego::EgoDelta& delta) const {
  // Eq. 7.3 in the old ego frame (over-ground velocity), then the frame change of Eq. 7.4.
  predict(model, dt, t.x, t.P);
  compensate_ego_motion(delta, t.x, t.P);
  t.heading = wrap_angle(t.heading + t.yaw_rate * dt - delta.rotation);
  t.reference_heading = wrap_angle(t.reference_heading - delta.rotation);
}

void MultiObjectTracker::Impl::update_attributes(Track& t, const ObjectMeasurement& m, TimestampNs now) const {
  const double alpha = params.attribute_smoothing;
  if (m.width && m.length) {
    if (!t.has_extent) {
      t.width = *m.width;
      t.length = *m.length;
      t.has_extent = true;
    } else {
      t.width += alpha * (*m.width - t.width);
      t.length += alpha * (*m.length - t.length);
    }
  }
  std::optional<double> observed_heading = m.heading;
  const Eigen::Vector2d v(t.x(kVx), t.x(kVz));
  if (!observed_heading && v.norm() > params.min_speed_for_heading) {
    observed_heading = std::atan2(-v.x(), v.y());  // R(h) (0, 1) = (-sin h, cos h) along v
  }
  if (observed_heading) {
    const double h = wrap_angle(*observed_heading);
    if (!t.has_heading) {
      t.heading = h;
      t.has_heading = true;
    } else {
      const double dt = ns_to_seconds(now - t.reference_heading_ns);
      if (dt > 1e-3) {
        const double observed_rate = wrap_angle(h - t.reference_heading) / dt;  // [rad/s]
        t.yaw_rate += alpha * (observed_rate - t.yaw_rate);
      }
      t.heading = wrap_angle(t.heading + alpha * wrap_angle(h - t.heading));
    }
    t.reference_heading = h;
    t.reference_heading_ns = now;
  }
  ++t.class_votes[static_cast<int>(m.object_class)];
}

void MultiObjectTracker::Impl::update_track(Track& t, const PreparedMeasurement& m, TimestampNs now) const {
  if (m.velocity) {
    MeasurementVector<4> z;
    z << m.position, *m.velocity;
    MeasurementCovariance<4> R = MeasurementCovariance<4>::Zero();
    R.topLeftCorner<2, 2>() = m.position_cov;
    R.bottomRightCorner<2, 2>() = Eigen::Matrix2d::Identity() * m.velocity_variance;
    update<4>(t.x, t.P, z, position_velocity_measurement_matrix(), R);
  } else {
    update<2>(t.x, t.P, m.position, position_measurement_matrix(), m.position_cov);
  }
  update_attributes(t, *m.source, now);
  t.last_update_ns = now;
  ++t.updates;
}

Track MultiObjectTracker::Impl::new_track(const PreparedMeasurement& m, TimestampNs now) {
  Track t;
  t.id = next_id++;
  t.born_ns = now;
  t.last_update_ns = now;
  t.x.setZero();
  t.x(kX) = m.position(0);
  t.x(kZ) = m.position(1);
  t.P.setZero();
  t.P(kX, kX) = m.position_cov(0, 0);
  t.P(kX, kZ) = t.P(kZ, kX) = m.position_cov(0, 1);
  t.P(kZ, kZ) = m.position_cov(1, 1);
  if (m.velocity) {
    t.x(kVx) = m.velocity->x();
    t.x(kVz) = m.velocity->y();
    t.P(kVx, kVx) = t.P(kVz, kVz) = m.velocity_variance;
  } else {
    t.P(kVx, kVx) = t.P(kVz, kVz) = params.initial_velocity_sigma * params.initial_velocity_sigma;
  }
  update_attributes(t, *m.source, now);
  t.updates = 1;
  return t;
}

// Track-to-track test: |p_a - p_b| <= merge_max_distance and d^2 = (x_a - x_b)^T (P_a + P_b)^-1 (x_a - x_b)
// <= merge_chi2. P_a + P_b ignores the cross-covariance of two tracks fed by the same measurements,
// which makes the gate wider for true duplicates; the distance bound keeps uncertain (coasting or
// newborn) tracks of real neighbours apart, where d^2 alone would pass.
bool MultiObjectTracker::Impl::are_duplicates(const Track& a, const Track& b) const {
  const Eigen::Vector2d dp(a.x(kX) - b.x(kX), a.x(kZ) - b.x(kZ));
  if (dp.squaredNorm() > params.merge_max_distance * params.merge_max_distance) return false;
  const StateVector dx = a.x - b.x;
  const Eigen::LLT<StateCovariance> S(a.P + b.P);
  if (S.info() != Eigen::Success) return false;
  return dx.dot(S.solve(dx)) <= params.merge_chi2;
}

// Keeps, of every group of duplicates, the confirmed track, else the older one (smaller id).
void MultiObjectTracker::Impl::merge_duplicates() {
  if (params.merge_chi2 <= 0.0 || tracks.size() < 2) return;
  std::vector<std::size_t> order(tracks.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    if (tracks[i].confirmed != tracks[j].confirmed) return tracks[i].confirmed;
    return tracks[i].id < tracks[j].id;
  });
  std::vector<char> dropped(tracks.size(), false);
  for (std::size_t a = 0; a < order.size(); ++a) {
    if (dropped[order[a]]) continue;
    for (std::size_t b = a + 1; b < order.size(); ++b) {
      if (!dropped[order[b]] && are_duplicates(tracks[order[a]], tracks[order[b]])) dropped[order[b]] = true;
    }
  }
  std::vector<Track> kept;
  kept.reserve(tracks.size());
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    if (!dropped[i]) kept.push_back(std::move(tracks[i]));
  }
  tracks = std::move(kept);
}

MultiObjectTracker::MultiObjectTracker(const TrackerParams& params) : impl_(std::make_unique<Impl>(params)) {}
MultiObjectTracker::~MultiObjectTracker() = default;
MultiObjectTracker::MultiObjectTracker(const MultiObjectTracker& other)
    : impl_(std::make_unique<Impl>(*other.impl_)) {}
MultiObjectTracker& MultiObjectTracker::operator=(const MultiObjectTracker& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
MultiObjectTracker::MultiObjectTracker(MultiObjectTracker&&) noexcept = default;
MultiObjectTracker& MultiObjectTracker::operator=(MultiObjectTracker&&) noexcept = default;

const TrackerParams& MultiObjectTracker::params() const { return impl_->params; }
std::optional<TimestampNs> MultiObjectTracker::time() const { return impl_->time_ns; }
std::size_t MultiObjectTracker::track_count() const { return impl_->tracks.size(); }

void MultiObjectTracker::reset() {
  impl_->tracks.clear();
  impl_->time_ns.reset();
  impl_->newest_ns.reset();
}

Status MultiObjectTracker::process_scan(const ObjectScan& scan, const ego::EgoMotionEstimator& ego) {
  Impl& s = *impl_;
  SURROUND_RETURN_IF_ERROR(s.validate(scan));
  const TimestampNs now = scan.timestamp_ns;

  // 1. Predict every track to the scan time and into the ego frame at that time.
  if (s.time_ns) {
    const double dt = ns_to_seconds(now - *s.time_ns);
    const ego::EgoDelta delta = ego.delta(*s.time_ns, now);
    for (Track& t : s.tracks) s.predict_track(t, dt, delta);
  }
  s.time_ns = now;
  s.newest_ns = s.newest_ns ? std::max(*s.newest_ns, now) : now;

  // 2. Prepare the measurements: noise from the sensor when absent, velocity over ground.
  const std::optional<CanSample> ego_state = ego.state_at(now);
  const double ego_speed = ego_state ? ego_state->speed : 0.0;        // [m/s]
  const double ego_yaw_rate = ego_state ? ego_state->yaw_rate : 0.0;  // [rad/s]
  const SensorNoise& noise = s.noise(scan.kind);
  std::vector<PreparedMeasurement> measurements;
  measurements.reserve(scan.objects.size());
  for (const ObjectMeasurement& m : scan.objects) {
    PreparedMeasurement p;
    p.source = &m;
    p.position = m.position;
    if (m.position_covariance) {
      p.position_cov = 0.5 * (*m.position_covariance + m.position_covariance->transpose());
    } else {
      p.position_cov.setZero();
      p.position_cov(0, 0) = noise.position_sigma_x * noise.position_sigma_x;
      p.position_cov(1, 1) = noise.position_sigma_z * noise.position_sigma_z;
    }
    if (m.relative_velocity) {
      p.velocity = ego::over_ground_velocity(*m.relative_velocity, m.position, ego_speed, ego_yaw_rate);
      p.velocity_variance = noise.velocity_sigma * noise.velocity_sigma;
    }
    measurements.push_back(p);
  }

  // 3. Gated global nearest neighbour. Gate: squared Mahalanobis distance d^2 of the position
  // innovation <= chi-square threshold. Cost: d^2 + ln det S, the innovation's negative
  // log-likelihood (up to a constant); d^2 alone would hand measurements to the most uncertain
  // track (e.g. a newborn one next to an established track).
  const int n_tracks = static_cast<int>(s.tracks.size()), n_meas = static_cast<int>(measurements.size());
  Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(n_tracks, n_meas, kForbiddenCost);
  const MeasurementMatrix<2> H = position_measurement_matrix();
  for (int i = 0; i < n_tracks; ++i) {
    const Eigen::Matrix2d predicted_cov = H * s.tracks[i].P * H.transpose();
    for (int j = 0; j < n_meas; ++j) {
      const double d2 = mahalanobis_squared<2>(s.tracks[i].x, s.tracks[i].P, measurements[j].position, H,
                                               measurements[j].position_cov);
      if (d2 <= s.params.gate_chi2) {
        cost(i, j) = d2 + std::log((predicted_cov + measurements[j].position_cov).determinant());
      }
    }
  }
  const std::vector<int> assigned = solve_assignment(cost);

  // 4. Update the assigned tracks; record a hit or a miss for the tracks this sensor has seen.
  std::vector<char> measurement_used(n_meas, false);
  for (int i = 0; i < n_tracks; ++i) {
    Track& t = s.tracks[i];
    const bool hit = assigned[i] >= 0;
    if (hit) {
      s.update_track(t, measurements[assigned[i]], now);
      measurement_used[assigned[i]] = true;
      t.sensors.insert(scan.sensor_id);
    }
    if (hit || t.sensors.count(scan.sensor_id)) {
      t.hit_history = (t.hit_history << 1) | (hit ? 1u : 0u);
      ++t.counted_scans;
    }
  }

  // 5. Track management: confirm M of N, delete stale, uncertain or unconfirmable tracks.
  const std::uint64_t window_mask =
      s.params.confirm_window >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << s.params.confirm_window) - 1;
  std::erase_if(s.tracks, [&](Track& t) {
    const int hits_in_window = std::popcount(t.hit_history & window_mask);
    if (!t.confirmed && hits_in_window >= s.params.confirm_hits) t.confirmed = true;
    if (ns_to_seconds(now - t.last_update_ns) > s.params.max_coast) return true;
    if (largest_position_variance(t.P) > s.params.max_position_sigma * s.params.max_position_sigma) return true;
    return !t.confirmed && t.counted_scans >= s.params.confirm_window;
  });

  // 6. Births from the unassigned measurements.
  for (int j = 0; j < n_meas; ++j) {
    if (measurement_used[j] || static_cast<int>(s.tracks.size()) >= s.params.max_tracks) continue;
    Track t = s.new_track(measurements[j], now);
    t.sensors.insert(scan.sensor_id);
    t.hit_history = 1;
    t.counted_scans = 1;
    t.confirmed = s.params.confirm_hits <= 1;
    s.tracks.push_back(std::move(t));
  }

  // 7. Duplicates: two tracks of one object (e.g. one that a radar keeps updating, one a lidar) or
  // a birth inside an existing track's gate (a split or ghost detection) become one track.
  s.merge_duplicates();
  return Status::ok_status();
}

std::vector<TrackedObject> MultiObjectTracker::tracks_at(TimestampNs t, const ego::EgoMotionEstimator& ego,
                                                         bool include_tentative) const {
  const Impl& s = *impl_;
  std::vector<TrackedObject> out;
  if (!s.time_ns) return out;
  const double dt = ns_to_seconds(t - *s.time_ns);
  const ego::EgoDelta delta = ego.delta(*s.time_ns, t);
  for (const Track& track : s.tracks) {
    if (!track.confirmed && !include_tentative) continue;
    Track p = track;
    s.predict_track(p, dt, delta);
    TrackedObject o;
    o.track_id = p.id;
    o.position = Eigen::Vector2d(p.x(kX), p.x(kZ));
    o.velocity = Eigen::Vector2d(p.x(kVx), p.x(kVz));
    o.covariance = p.P;
    o.width = p.width;
    o.length = p.length;
    o.heading = p.heading;
    o.yaw_rate = p.yaw_rate;
    o.object_class = p.object_class();
    o.lane_index = kLaneUnknown;
    o.confirmed = p.confirmed;
    o.age_frames = p.updates;
    o.time_since_update = ns_to_seconds(t - p.last_update_ns);
    out.push_back(o);
  }
  return out;
}

}  // namespace surround::tracking
