// Condensation for many vehicles with one sample set (seed section 3.6, after Koller-Meier
// and Ade). Each particle carries the id of the vehicle it belongs to; the posterior is the
// mixture p(x) = sum_i alpha_i p_i(x) with equal alpha_i = 1/K over the K vehicles that own
// particles (Eq. 3.2), so one vehicle's strong likelihood cannot starve the others.
//
// One update at time t with detections z_t:
//   1. sample from p'(x_{t-1}) = (1 - gamma) p(x_{t-1}|Z_{t-1}) + gamma p(x_{t-1}|z_{t-1})
//      (Eq. 3.3): N - M particles resampled from the posterior (equal share per vehicle,
//      systematic resampling on the weights inside each vehicle), M = gamma N (Eq. 3.4)
//      drawn around the previous frame's detections, each labelled with the vehicle the
//      detection was given to (a new vehicle if it matched none);
//   2. predict every particle with a constant-velocity model plus diffusion, over dt;
//   3. associate z_t to the vehicles' predicted means (gated greedy-best IoU);
//   4. weigh each matched vehicle's particles with a Gaussian likelihood of the box-corner
//      distance to its detection; an unmatched vehicle keeps uniform weights (it coasts);
//      weights are normalised inside each vehicle, then scaled by alpha_i = 1/K;
//   5. each vehicle's estimate is the weighted mean of its own particles.
#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <vector>

#include "surround/track/particle_image_tracker.hpp"
#include "track_management.hpp"

namespace surround::track {
namespace {


struct VehicleEstimate {
  internal::TrackLifecycle lifecycle;
  Particle mean;  // the weighted mean state of its particles (weight/track_id unused)
};

struct LabelledDetection {
  internal::Box box;
  std::int32_t track_id = -1;
};

internal::Box box_of_particle(const Particle& p) {
  return {p.center_u_px - 0.5 * p.width_px, p.center_v_px - 0.5 * p.height_px, p.width_px, p.height_px};
}

class CondensationImageTracker final : public ParticleImageTracker {
 public:
  explicit CondensationImageTracker(const ImageTrackerParams& params) : params_(params), rng_(params.seed) {}

  const std::vector<Particle>& particles() const override { return particles_; }

  Result<std::vector<ImageTrack>> update(const std::vector<ImageDetection>& detections,
                                         double timestamp_s) override {
    const Result<double> dt = clock_.advance(detections, timestamp_s);
    if (!dt.ok()) return dt.status();
    const double dt_s = *dt;

    draw_sample_set();          // step 1
    predict_particles(dt_s);    // step 2

    // Step 3: associate detections to the vehicles' predicted means.
    std::vector<internal::Box> predicted;
    predicted.reserve(vehicles_.size());
    const std::map<std::int32_t, Particle> predicted_means = mean_state_per_vehicle(/*weighted=*/false);
    for (const VehicleEstimate& vehicle : vehicles_) {
      const auto it = predicted_means.find(vehicle.lifecycle.id);
      predicted.push_back(box_of_particle(it != predicted_means.end() ? it->second : vehicle.mean));
    }
    std::vector<internal::Box> detection_boxes;
    detection_boxes.reserve(detections.size());
    for (const ImageDetection& d : detections) detection_boxes.push_back(internal::box_of(d));
    const std::vector<internal::Match> matches = internal::associate(
        predicted, detection_boxes, params_.gate_min_iou, params_.gate_max_center_distance_px);

    std::map<std::int32_t, internal::Box> detection_of_vehicle;
    std::vector<bool> vehicle_matched(vehicles_.size(), false), detection_matched(detections.size(), false);
    std::vector<LabelledDetection> labelled;
    for (const internal::Match& m : matches) {
      VehicleEstimate& vehicle = vehicles_[m.track_index];
      internal::record_hit(vehicle.lifecycle, detections[m.detection_index].score, params_);
      vehicle_matched[m.track_index] = true;
      detection_matched[m.detection_index] = true;
      detection_of_vehicle[vehicle.lifecycle.id] = detection_boxes[m.detection_index];
      labelled.push_back({detection_boxes[m.detection_index], vehicle.lifecycle.id});
    }

    weigh_particles(detection_of_vehicle);  // step 4 (inside each vehicle)

    // Step 5 and track management.
    const std::map<std::int32_t, Particle> posterior_means = mean_state_per_vehicle(/*weighted=*/true);
    std::vector<VehicleEstimate> kept;
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
      VehicleEstimate& vehicle = vehicles_[i];
      const auto it = posterior_means.find(vehicle.lifecycle.id);
      if (it != posterior_means.end()) vehicle.mean = it->second;
      if (vehicle_matched[i] || internal::record_miss(vehicle.lifecycle, params_)) {
        kept.push_back(vehicle);
      }
    }
    for (std::size_t d = 0; d < detections.size(); ++d) {
      if (detection_matched[d]) continue;
      VehicleEstimate vehicle;
      vehicle.lifecycle = internal::start_lifecycle(next_id_++, detections[d].score, params_);
      vehicle.mean.center_u_px = detection_boxes[d].center_u();
      vehicle.mean.center_v_px = detection_boxes[d].center_v();
      vehicle.mean.width_px = detection_boxes[d].width_px;
      vehicle.mean.height_px = detection_boxes[d].height_px;
      vehicle.mean.track_id = vehicle.lifecycle.id;
      kept.push_back(vehicle);
      labelled.push_back({detection_boxes[d], vehicle.lifecycle.id});
    }
    vehicles_ = std::move(kept);
    previous_detections_ = std::move(labelled);
    drop_particles_of_dead_vehicles();
    apply_equal_mixture_weights();  // alpha_i = 1 / K, Eq. 3.2

    std::vector<ImageTrack> out;
    out.reserve(vehicles_.size());
    for (const VehicleEstimate& vehicle : vehicles_) out.push_back(to_image_track(vehicle));
    return out;
  }

 private:
  double gaussian(double sigma) { return sigma > 0 ? std::normal_distribution<double>(0.0, sigma)(rng_) : 0.0; }

  const VehicleEstimate* find_vehicle(std::int32_t id) const {
    for (const VehicleEstimate& v : vehicles_) {
      if (v.lifecycle.id == id) return &v;
    }
    return nullptr;
  }

  // Step 1 (Eq. 3.3-3.4).
  void draw_sample_set() {
    const int total = params_.particle_count;
    std::map<std::int32_t, std::vector<const Particle*>> posterior_by_vehicle;
    for (const Particle& p : particles_) posterior_by_vehicle[p.track_id].push_back(&p);

    int injected = previous_detections_.empty() ? 0 : static_cast<int>(std::lround(params_.particle_gamma * total));
    if (posterior_by_vehicle.empty()) injected = previous_detections_.empty() ? 0 : total;
    const int resampled = total - injected;

    std::vector<Particle> next;
    next.reserve(total);
    // N - M from the posterior: an equal share per vehicle, systematic resampling inside it.
    if (!posterior_by_vehicle.empty()) {
      const int vehicle_count = static_cast<int>(posterior_by_vehicle.size());
      int vehicle_index = 0;
      for (const auto& [id, members] : posterior_by_vehicle) {
        const int share = resampled / vehicle_count + (vehicle_index < resampled % vehicle_count ? 1 : 0);
        ++vehicle_index;
        if (share == 0) continue;
        double weight_sum = 0;
        for (const Particle* p : members) weight_sum += p->weight;
        const double step = 1.0 / share;
        double pointer = std::uniform_real_distribution<double>(0.0, step)(rng_);
        double cumulative = 0;
        std::size_t j = 0;
        for (int k = 0; k < share; ++k) {
          const double target = pointer + k * step;
          while (j + 1 < members.size() &&
                 cumulative + (weight_sum > 0 ? members[j]->weight / weight_sum : 1.0 / members.size()) < target) {
            cumulative += weight_sum > 0 ? members[j]->weight / weight_sum : 1.0 / members.size();
            ++j;
          }
          next.push_back(*members[j]);
        }
      }
    }
    // M from the initialisation density p(x_{t-1} | z_{t-1}) around the previous detections.
    const int detection_count = static_cast<int>(previous_detections_.size());
    for (int d = 0; d < detection_count && injected > 0; ++d) {
      const int share = injected / detection_count + (d < injected % detection_count ? 1 : 0);
      const LabelledDetection& z = previous_detections_[d];
      const VehicleEstimate* owner = find_vehicle(z.track_id);
      if (owner == nullptr) continue;  // defensive: every labelled detection has a live owner
      const double spread = params_.particle_init_spread_px;
      for (int k = 0; k < share; ++k) {
        Particle p;
        p.center_u_px = z.box.center_u() + gaussian(spread);
        p.center_v_px = z.box.center_v() + gaussian(spread);
        p.width_px = std::max(internal::kMinimumBoxSizePx, z.box.width_px + gaussian(spread));
        p.height_px = std::max(internal::kMinimumBoxSizePx, z.box.height_px + gaussian(spread));
        p.velocity_u_px_per_s = owner->mean.velocity_u_px_per_s + gaussian(params_.particle_velocity_noise_px_per_s);
        p.velocity_v_px_per_s = owner->mean.velocity_v_px_per_s + gaussian(params_.particle_velocity_noise_px_per_s);
        p.track_id = z.track_id;
        next.push_back(p);
      }
    }
    particles_ = std::move(next);
    const double uniform = particles_.empty() ? 0.0 : 1.0 / particles_.size();
    for (Particle& p : particles_) p.weight = uniform;
  }

  // Step 2: constant velocity plus diffusion.
  void predict_particles(double dt_s) {
    for (Particle& p : particles_) {
      p.center_u_px += p.velocity_u_px_per_s * dt_s + gaussian(params_.particle_position_noise_px);
      p.center_v_px += p.velocity_v_px_per_s * dt_s + gaussian(params_.particle_position_noise_px);
      p.width_px = std::max(internal::kMinimumBoxSizePx, p.width_px + gaussian(params_.particle_size_noise_px));
      p.height_px = std::max(internal::kMinimumBoxSizePx, p.height_px + gaussian(params_.particle_size_noise_px));
      p.velocity_u_px_per_s += gaussian(params_.particle_velocity_noise_px_per_s);
      p.velocity_v_px_per_s += gaussian(params_.particle_velocity_noise_px_per_s);
    }
  }

  // Step 4: weights normalised inside each vehicle (log domain, so far particles do not underflow).
  void weigh_particles(const std::map<std::int32_t, internal::Box>& detection_of_vehicle) {
    const double inverse_variance = 1.0 / (params_.particle_likelihood_sigma_px * params_.particle_likelihood_sigma_px);
    std::vector<double> log_weight(particles_.size(), 0.0);
    std::map<std::int32_t, double> max_log_weight;
    for (std::size_t k = 0; k < particles_.size(); ++k) {
      const Particle& p = particles_[k];
      const auto it = detection_of_vehicle.find(p.track_id);
      if (it != detection_of_vehicle.end()) {
        const internal::Box b = box_of_particle(p);
        const internal::Box& z = it->second;
        const double d_left = b.left_px - z.left_px, d_top = b.top_px - z.top_px;
        const double d_right = (b.left_px + b.width_px) - (z.left_px + z.width_px);
        const double d_bottom = (b.top_px + b.height_px) - (z.top_px + z.height_px);
        log_weight[k] = -0.5 * inverse_variance * (d_left * d_left + d_top * d_top + d_right * d_right + d_bottom * d_bottom);
      }
      auto [slot, inserted] = max_log_weight.emplace(p.track_id, log_weight[k]);
      if (!inserted) slot->second = std::max(slot->second, log_weight[k]);
    }
    std::map<std::int32_t, double> sum_per_vehicle;
    for (std::size_t k = 0; k < particles_.size(); ++k) {
      particles_[k].weight = std::exp(log_weight[k] - max_log_weight[particles_[k].track_id]);
      sum_per_vehicle[particles_[k].track_id] += particles_[k].weight;
    }
    for (Particle& p : particles_) p.weight /= sum_per_vehicle[p.track_id];  // each sum >= 1 (its max is 1)
  }

  std::map<std::int32_t, Particle> mean_state_per_vehicle(bool weighted) const {
    std::map<std::int32_t, Particle> mean;
    std::map<std::int32_t, double> total;
    for (const Particle& p : particles_) {
      const double w = weighted ? p.weight : 1.0;
      Particle& m = mean[p.track_id];
      m.track_id = p.track_id;
      m.center_u_px += w * p.center_u_px;
      m.center_v_px += w * p.center_v_px;
      m.width_px += w * p.width_px;
      m.height_px += w * p.height_px;
      m.velocity_u_px_per_s += w * p.velocity_u_px_per_s;
      m.velocity_v_px_per_s += w * p.velocity_v_px_per_s;
      total[p.track_id] += w;
    }
    for (auto& [id, m] : mean) {
      const double t = total[id];
      if (t <= 0) continue;
      m.center_u_px /= t;
      m.center_v_px /= t;
      m.width_px /= t;
      m.height_px /= t;
      m.velocity_u_px_per_s /= t;
      m.velocity_v_px_per_s /= t;
    }
    return mean;
  }

  void drop_particles_of_dead_vehicles() {
    particles_.erase(std::remove_if(particles_.begin(), particles_.end(),
                                    [this](const Particle& p) { return find_vehicle(p.track_id) == nullptr; }),
                     particles_.end());
  }

  // Weights inside each vehicle sum to 1 here; scale every vehicle by alpha_i = 1/K.
  void apply_equal_mixture_weights() {
    std::map<std::int32_t, double> sum_per_vehicle;
    for (const Particle& p : particles_) sum_per_vehicle[p.track_id] += p.weight;
    const double alpha = sum_per_vehicle.empty() ? 0.0 : 1.0 / sum_per_vehicle.size();
    for (Particle& p : particles_) p.weight = alpha * p.weight / sum_per_vehicle[p.track_id];
  }

  static ImageTrack to_image_track(const VehicleEstimate& vehicle) {
    return internal::image_track_of(vehicle.lifecycle, box_of_particle(vehicle.mean), vehicle.mean.velocity_u_px_per_s,
                                    vehicle.mean.velocity_v_px_per_s);
  }

  ImageTrackerParams params_;
  std::mt19937_64 rng_;
  std::vector<Particle> particles_;
  std::vector<VehicleEstimate> vehicles_;
  std::vector<LabelledDetection> previous_detections_;  // z_{t-1}, each with its vehicle's id
  std::int32_t next_id_ = 0;
  internal::FrameClock clock_;
};

}  // namespace

std::unique_ptr<ParticleImageTracker> make_particle_image_tracker(const ImageTrackerParams& params) {
  return std::make_unique<CondensationImageTracker>(params);
}

}  // namespace surround::track
