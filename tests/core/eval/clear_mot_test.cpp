#include "surround/eval/clear_mot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace surround::eval {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

DistanceFrame frame(std::vector<std::int64_t> truth, std::vector<std::int64_t> tracks,
                    std::vector<std::vector<double>> d) {
  DistanceFrame f;
  f.truth_ids = std::move(truth);
  f.track_ids = std::move(tracks);
  f.distance.resize(static_cast<int>(f.truth_ids.size()), static_cast<int>(f.track_ids.size()));
  for (std::size_t i = 0; i < d.size(); ++i) {
    for (std::size_t j = 0; j < d[i].size(); ++j) f.distance(static_cast<int>(i), static_cast<int>(j)) = d[i][j];
  }
  return f;
}

// The three frames of the worked example in py-motmetrics' README (cheind/py-motmetrics, Readme.md,
// "Populating the accumulator" / "Computing metrics"): two objects, hypotheses 1-3, distances given.
std::vector<DistanceFrame> readme_example() {
  return {
      frame({1, 2}, {1, 2, 3}, {{0.1, kNan, 0.3}, {0.5, 0.2, 0.3}}),  // 2 matches, 1 false positive
      frame({1, 2}, {1}, {{0.2}, {0.4}}),                             // 1 match, 1 miss
      frame({1, 2}, {1, 3}, {{0.6, 0.2}, {0.1, 0.6}}),                // 1 kept match, 1 switch
  };
}

TEST(EvaluateDistances, ReproducesThePyMotmetricsReadmeSummary) {
  const MotSummary s = evaluate_distances(readme_example());
  // README "full": IDF1 83.3% IDP 83.3% IDR 83.3% Rcll 83.3% Prcn 83.3% GT 2 MT 1 PT 1 ML 0 FP 1 FN 1
  // IDs 1 FM 1 MOTA 50.0% MOTP 0.340.
  EXPECT_EQ(s.frames, 3);
  EXPECT_NEAR(s.identity.idf1, 5.0 / 6.0, 1e-12);
  EXPECT_NEAR(s.identity.idp, 5.0 / 6.0, 1e-12);
  EXPECT_NEAR(s.identity.idr, 5.0 / 6.0, 1e-12);
  EXPECT_NEAR(s.recall, 5.0 / 6.0, 1e-12);
  EXPECT_NEAR(s.precision, 5.0 / 6.0, 1e-12);
  EXPECT_EQ(s.unique_truth, 2);
  EXPECT_EQ(s.mostly_tracked, 1);
  EXPECT_EQ(s.partially_tracked, 1);
  EXPECT_EQ(s.mostly_lost, 0);
  EXPECT_EQ(s.false_positives, 1);
  EXPECT_EQ(s.misses, 1);
  EXPECT_EQ(s.identity_switches, 1);
  EXPECT_EQ(s.fragmentations, 1);
  EXPECT_NEAR(s.mota, 0.5, 1e-12);
  EXPECT_NEAR(s.motp, 0.34, 1e-12);
}

TEST(EvaluateDistances, ReproducesThePyMotmetricsReadmeSummaryOfTheFirstTwoFrames) {
  auto frames = readme_example();
  frames.pop_back();
  const MotSummary s = evaluate_distances(frames);
  // README "part": IDF1 75.0% ... FP 1 FN 1 IDs 0 FM 0 MOTA 50.0% MOTP 0.167.
  EXPECT_NEAR(s.identity.idf1, 0.75, 1e-12);
  EXPECT_NEAR(s.identity.idp, 0.75, 1e-12);
  EXPECT_NEAR(s.identity.idr, 0.75, 1e-12);
  EXPECT_EQ(s.identity_switches, 0);
  EXPECT_EQ(s.fragmentations, 0);
  EXPECT_NEAR(s.mota, 0.5, 1e-12);
  EXPECT_NEAR(s.motp, 0.5 / 3.0, 1e-12);
}

TEST(EvaluateDistances, KeepsThePreviousMatchOverACheaperPair) {
  // The README's third frame: (1, 3) costs 0.2 and (2, 1) 0.1, yet 1 keeps hypothesis 1 at 0.6.
  const MotSummary s = evaluate_distances(readme_example());
  ASSERT_EQ(s.matched_pairs.size(), 3u);
  const auto& last = s.matched_pairs[2];
  ASSERT_EQ(last.size(), 2u);
  EXPECT_EQ(last[0], std::make_pair(0, 0));
  EXPECT_EQ(last[1], std::make_pair(1, 1));
}

TEST(EvaluateIdentity, OneTrackFollowingTwoObjectsInTurnIsCreditedToOneOfThem) {
  // Track 7 follows truth 1 for 6 frames, then truth 2 for 4 frames: the global assignment gives it
  // truth 1 (6 frames); truth 2 is covered by nothing.
  std::vector<DistanceFrame> frames;
  for (int k = 0; k < 10; ++k) frames.push_back(k < 6 ? frame({1}, {7}, {{0.0}}) : frame({2}, {7}, {{0.0}}));
  const IdentityMetrics id = evaluate_identity(frames);
  EXPECT_EQ(id.true_positives, 6);
  EXPECT_EQ(id.false_positives, 4);
  EXPECT_EQ(id.false_negatives, 4);
  EXPECT_NEAR(id.idf1, 0.6, 1e-12);
  // CLEAR-MOT matches every frame: truth 2 is a new object, so no switch either.
  const MotSummary s = evaluate_distances(frames);
  EXPECT_EQ(s.matches, 10);
  EXPECT_EQ(s.identity_switches, 0);
}

TEST(EvaluateIdentity, IsOneForPerfectTracksAndInvariantToTrackIdNames) {
  std::vector<DistanceFrame> a, b;
  for (int k = 0; k < 5; ++k) {
    a.push_back(frame({1, 2}, {10, 20}, {{0.0, kNan}, {kNan, 0.0}}));
    b.push_back(frame({1, 2}, {20, 10}, {{0.0, kNan}, {kNan, 0.0}}));
  }
  EXPECT_EQ(evaluate_identity(a).idf1, 1.0);
  EXPECT_EQ(evaluate_identity(b).idf1, 1.0);
}

TEST(EvaluateIdentity, IgnoredUnmatchableTracksDoNotCountAsIdentityFalsePositives) {
  DistanceFrame f = frame({1}, {1, 9}, {{0.0, kNan}});
  f.track_ignored_if_unmatched = {false, true};
  const MotSummary s = evaluate_distances({f});
  EXPECT_EQ(s.false_positives, 0);
  EXPECT_EQ(s.identity.false_positives, 0);
  EXPECT_EQ(s.identity.idf1, 1.0);
}

TEST(EvaluateDistances, ValidateNamesTheFrameAndTheMismatch) {
  EXPECT_TRUE(validate(readme_example()).ok());
  auto frames = readme_example();
  frames[1].distance.resize(1, 1);
  const Status wrong_size = validate(frames);
  EXPECT_FALSE(wrong_size.ok());
  EXPECT_NE(wrong_size.message().find("distance frame 1"), std::string::npos);
  frames = readme_example();
  frames[2].truth_ids = {1, 1};
  EXPECT_NE(validate(frames).message().find("truth id 1 appears twice"), std::string::npos);
}

TEST(EvaluateDistances, RatiosAreNanWithoutGroundTruthOrTracks) {
  const MotSummary s = evaluate_distances({DistanceFrame{}});
  EXPECT_TRUE(std::isnan(s.mota));
  EXPECT_TRUE(std::isnan(s.motp));
  EXPECT_TRUE(std::isnan(s.identity.idf1));
}

}  // namespace
}  // namespace surround::eval
