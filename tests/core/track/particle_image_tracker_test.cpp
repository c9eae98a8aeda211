// Condensation-specific checks (Eq. 3.2-3.4) on seeded synthetic boxes.
#include "surround/track/particle_image_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "support/detections.hpp"

namespace surround::track {
namespace {

constexpr double kFrameStepS = 1.0 / 30.0;  // [s]

ImageDetection box(double left, double top, double width, double height) {
  return test_support::detection_box(left, top, width, height, 1.0);
}

std::unique_ptr<ParticleImageTracker> make(std::uint64_t seed) {
  ImageTrackerParams p;
  p.method = "particle";
  p.seed = seed;
  auto tracker = create_particle_image_tracker(p);
  EXPECT_TRUE(tracker.ok()) << tracker.status().to_string();
  return tracker.ok() ? std::move(tracker).value() : nullptr;
}

double weight_sum(const std::vector<Particle>& particles) {
  double sum = 0;
  for (const Particle& p : particles) sum += p.weight;
  return sum;
}

TEST(ParticleImageTracker, WeightsStayNormalisedAndTheMixtureDoesNotCollapse) {
  auto tracker = make(3);
  ASSERT_NE(tracker, nullptr);
  const ImageTrackerParams defaults;
  for (int frame = 0; frame < 40; ++frame) {
    const double shift = 30.0 * frame * kFrameStepS;  // [px]
    std::vector<ImageDetection> detections{box(100 + shift, 200, 80, 60), box(900 - shift, 260, 120, 90)};
    if (frame == 20) detections.pop_back();  // the right car is missed once: its share must survive
    auto tracks = tracker->update(detections, frame * kFrameStepS);
    ASSERT_TRUE(tracks.ok()) << tracks.status().to_string();
    const std::vector<Particle>& particles = tracker->particles();
    if (frame == 0) continue;  // the first frame has no sample set yet (detections seed the next)
    ASSERT_EQ(static_cast<int>(particles.size()), defaults.particle_count) << "frame " << frame;
    EXPECT_NEAR(weight_sum(particles), 1.0, 1e-9) << "frame " << frame;
    std::map<std::int32_t, int> count;
    std::map<std::int32_t, double> mass;
    for (const Particle& p : particles) {
      EXPECT_GE(p.weight, 0.0);
      ++count[p.track_id];
      mass[p.track_id] += p.weight;
    }
    ASSERT_EQ(count.size(), 2u) << "frame " << frame;
    for (const auto& [id, n] : count) {
      // At least its half of the N - M resampled ones (a missed vehicle gets no injected ones).
      const int resampled = defaults.particle_count - static_cast<int>(std::lround(defaults.particle_gamma * defaults.particle_count));
      EXPECT_GE(n, resampled / 2) << "vehicle " << id << " frame " << frame;
      EXPECT_NEAR(mass[id], 0.5, 1e-9) << "equal alpha_i (Eq. 3.2), vehicle " << id << " frame " << frame;
    }
    ASSERT_EQ(tracks->size(), 2u) << "frame " << frame;
  }
}

TEST(ParticleImageTracker, OneVehicleGetsTheWholeSampleSetWithTheRightShareFromDetections) {
  auto tracker = make(4);
  ASSERT_NE(tracker, nullptr);
  ASSERT_TRUE(tracker->update({box(100, 100, 50, 40)}, 0.0).ok());
  ASSERT_TRUE(tracker->update({box(101, 100, 50, 40)}, kFrameStepS).ok());
  // Frame 1 had no posterior: all N particles come from the initialisation density.
  EXPECT_EQ(tracker->particles().size(), 300u);
  ASSERT_TRUE(tracker->update({box(102, 100, 50, 40)}, 2 * kFrameStepS).ok());
  EXPECT_EQ(tracker->particles().size(), 300u);
  EXPECT_NEAR(weight_sum(tracker->particles()), 1.0, 1e-9);
}

TEST(ParticleImageTracker, SameSeedSameParticles) {
  auto a = make(9), b = make(9);
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  for (int frame = 0; frame < 5; ++frame) {
    ASSERT_TRUE(a->update({box(100 + frame, 100, 50, 40)}, frame * kFrameStepS).ok());
    ASSERT_TRUE(b->update({box(100 + frame, 100, 50, 40)}, frame * kFrameStepS).ok());
  }
  ASSERT_EQ(a->particles().size(), b->particles().size());
  for (std::size_t k = 0; k < a->particles().size(); ++k) {
    EXPECT_EQ(a->particles()[k].center_u_px, b->particles()[k].center_u_px);
    EXPECT_EQ(a->particles()[k].weight, b->particles()[k].weight);
  }
}

}  // namespace
}  // namespace surround::track
