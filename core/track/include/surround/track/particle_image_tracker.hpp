// The Condensation tracker's concrete type, for callers (and tests) that inspect the sample set.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "surround/track/image_tracker.hpp"

namespace surround::track {

struct Particle {
  // State: box centre (u, v), size (w, h) [px] and centre rates (du, dv) [px/s].
  double center_u_px = 0, center_v_px = 0, width_px = 0, height_px = 0;
  double velocity_u_px_per_s = 0, velocity_v_px_per_s = 0;
  std::int32_t track_id = -1;  // the vehicle (mixture component i of Eq. 3.2) it belongs to
  double weight = 0;           // normalised over the whole set after each update
};

class ParticleImageTracker : public ImageTracker {
 public:
  virtual ~ParticleImageTracker() = default;
  // The weighted sample set after the last update.
  virtual const std::vector<Particle>& particles() const = 0;
};

Result<std::unique_ptr<ParticleImageTracker>> create_particle_image_tracker(const ImageTrackerParams& params);

}  // namespace surround::track
