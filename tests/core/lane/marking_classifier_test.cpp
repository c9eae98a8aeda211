// Marking type of one frame's response profile along a boundary (core/lane/marking_classifier).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <optional>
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


// --- Occlusion: unknown samples are neither paint nor gap ---

// Which samples are observed: false where hidden(z).
template <typename F>
std::vector<std::uint8_t> observed(double length, F hidden) {
  std::vector<std::uint8_t> o;
  for (double z = 0; z < length; z += kStep) o.push_back(hidden(z) ? 0 : 1);
  return o;
}

std::optional<MarkingType> vote(const std::vector<float>& r, const std::vector<std::uint8_t>& o) {
  const MarkingParams p;
  return vote_marking(marking_features(r, o, kStep, p, 5.0), p, 5.0);
}

TEST(MarkingClassifier, SolidLineWhoseHiddenPartsAreUnknownIsSolid) {
  // The urban case: a solid line whose near part is outside the image (z < 3 m) and two vehicles hide
  // [8, 13) and [18, 23) m. The visible paint is runs of 5 m, like dashes; read as gaps, it is dashed.
  auto hidden = [](double z) { return z < 3.0 || (z >= 8.0 && z < 13.0) || (z >= 18.0 && z < 23.0); };
  const auto r = profile(24.0, [&](double z) { return !hidden(z); });  // hidden paint reads as bare road
  ASSERT_EQ(classify(r), MarkingType::kDashed);                        // the failure without the mask
  const auto o = observed(24.0, hidden);
  const MarkingProfileFeatures f = marking_features(r, o, kStep, MarkingParams{}, 5.0);
  EXPECT_NEAR(f.observed_length, 11.0, 0.2);
  EXPECT_NEAR(f.coverage, 1.0, 1e-9);
  EXPECT_EQ(f.seen_gaps, 0);
  EXPECT_EQ(f.censored_runs, 2);  // the runs that end at the vehicles (the one at the profile's end is not)
  EXPECT_NEAR(f.longest_bare, 0.0, 1e-9);
  EXPECT_EQ(vote(r, o), MarkingType::kSolid);
}

TEST(MarkingClassifier, CensoredRunsAreNoDashEvidence) {
  // Paint at [0, 5) m, then a vehicle: the run's true length is >= 5 m. Below solid_coverage overall only
  // if the gaps were counted; with the rest unknown, 5 m painted of 5 m seen is too short to vote.
  const auto r = profile(24.0, [](double z) { return z < 5.0; });
  const auto o = observed(24.0, [](double z) { return z >= 5.0; });
  EXPECT_EQ(vote(r, o), std::nullopt);
  // Seen longer (8 m: paint 5 m, 3 m of bare road beyond it) it is dashed: that gap was seen.
  const auto o2 = observed(24.0, [](double z) { return z >= 8.0; });
  EXPECT_EQ(vote(r, o2), MarkingType::kDashed);
}

TEST(MarkingClassifier, DashedLinePartlyHiddenIsStillDashed) {
  // 3 m dashes with 9 m gaps; a vehicle hides [10, 16) m. The gaps that are seen are bare road.
  for (double phase = 0; phase < 12.0; phase += 1.0) {
    const auto r = profile(24.0, [&](double z) { return std::fmod(z + phase, 12.0) < 3.0 && !(z >= 10.0 && z < 16.0); });
    const auto o = observed(24.0, [](double z) { return z >= 10.0 && z < 16.0; });
    EXPECT_EQ(vote(r, o), MarkingType::kDashed) << "phase " << phase;
  }
}

TEST(MarkingClassifier, DashesWhoseGapsAreAllHiddenDoNotVote) {
  // Dashes at [0, 3) and [12, 15) m, everything else hidden: no bare road is seen, no solid run either.
  const auto r = profile(24.0, [](double z) { return z < 3.0 || (z >= 12.0 && z < 15.0); });
  // Seen: 1.5 m of bare road either side of each dash (10.5 m in all, more than min_observed_length).
  const auto o = observed(24.0, [](double z) { return !(z < 4.5 || (z >= 10.5 && z < 16.5)); });
  const MarkingParams p;
  const MarkingProfileFeatures f = marking_features(r, o, kStep, p, 5.0);
  EXPECT_GE(f.observed_length, p.min_observed_length);
  EXPECT_LT(f.coverage, p.solid_coverage);
  EXPECT_LT(f.longest_bare, p.min_gap_length);
  EXPECT_EQ(vote_marking(f, p, 5.0), std::nullopt);
}

TEST(MarkingClassifier, FullyObservedProfileGivesTheSameFeaturesWithOrWithoutTheMask) {
  const auto r = profile(24.0, [](double z) { return std::fmod(z, 12.0) < 3.0; });
  const MarkingParams p;
  const MarkingProfileFeatures a = marking_features(r, kStep, p, 5.0);
  const MarkingProfileFeatures b = marking_features(r, std::vector<std::uint8_t>(r.size(), 1), kStep, p, 5.0);
  EXPECT_EQ(a.runs, b.runs);
  EXPECT_EQ(a.seen_gaps, 1);
  EXPECT_DOUBLE_EQ(a.coverage, b.coverage);
  EXPECT_DOUBLE_EQ(a.mean_gap_length, b.mean_gap_length);
  EXPECT_NEAR(a.mean_gap_length, 9.0, 0.2);
  EXPECT_NEAR(a.longest_bare, 9.0, 0.2);
  EXPECT_EQ(a.censored_runs, 0);
}

TEST(MarkingTypeFilter, KeepsItsTypeWhenNotUpdated) {
  MarkingTypeFilter filter;
  EXPECT_FALSE(filter.started());
  filter.update(MarkingType::kSolid, 0.2);
  EXPECT_TRUE(filter.started());
  EXPECT_EQ(filter.current(), MarkingType::kSolid);
  // Two dashed votes do not overturn a solid start (hysteresis), three more do.
  filter.update(MarkingType::kDashed, 0.2);
  filter.update(MarkingType::kDashed, 0.2);
  EXPECT_EQ(filter.current(), MarkingType::kSolid);
  for (int i = 0; i < 3; ++i) filter.update(MarkingType::kDashed, 0.2);
  EXPECT_EQ(filter.current(), MarkingType::kDashed);
}

}  // namespace
}  // namespace surround::lane
