// Marking type of one frame's response profile along a boundary (core/lane/marking_classifier).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "surround/lane/marking_classifier.hpp"

namespace surround::lane {
namespace {

constexpr double kStep = 0.1;      // [m] between profile samples (the IPM's resolution_z)
constexpr float kPaint = 40.0f;    // ridge response on paint (grey levels)
constexpr float kRoad = 0.5f;      // ... on bare road

// A profile over `length` metres, painted where paint(z) says so.
template <typename F>
std::vector<float> profile(double length, F paint) {
  std::vector<float> r;
  for (double z = 0; z < length; z += kStep) r.push_back(paint(z) ? kPaint : kRoad);
  return r;
}

MarkingType classify(const std::vector<float>& r) {
  const MarkingParams p;
  return classify_marking(marking_features(r, kStep, p, 5.0), p, 5.0);
}

TEST(MarkingClassifier, SolidLineHiddenByAVehicleStaysSolid) {
  // 24 m of profile; a vehicle hides z in [10, 20) m: only 58 % painted, below solid_coverage.
  const auto r = profile(24.0, [](double z) { return z < 10.0 || z >= 20.0; });
  const MarkingProfileFeatures f = marking_features(r, kStep, MarkingParams{}, 5.0);
  ASSERT_LT(f.coverage, MarkingParams{}.solid_coverage);
  EXPECT_NEAR(f.longest_run, 10.0, 0.2);
  EXPECT_EQ(classify(r), MarkingType::kSolid);
}

TEST(MarkingClassifier, DashesOfSixMetresAreNotSolid) {
  // The longest dashes in use (6 m paint, 9 m gap), whichever phase the profile starts at.
  for (double phase = 0; phase < 15.0; phase += 1.5) {
    const auto r = profile(24.0, [&](double z) { return std::fmod(z + phase, 15.0) < 6.0; });
    EXPECT_EQ(classify(r), MarkingType::kDashed) << "phase " << phase;
  }
}

TEST(MarkingClassifier, ShortRunsWithShortGapsAreBottsDots) {
  const auto r = profile(24.0, [](double z) { return std::fmod(z, 1.8) < 0.3; });
  EXPECT_EQ(classify(r), MarkingType::kBottsDots);
}

TEST(MarkingClassifier, BareRoadIsNotDetected) {
  EXPECT_EQ(classify(profile(24.0, [](double) { return false; })), MarkingType::kNotDetected);
}

}  // namespace
}  // namespace surround::lane
