// Query functions on hand-made cases: Eq. 4.5 (query by confidence), Eq. 4.6-4.7 (overlap rule on
// labelled images), query by misclassification (Section 3.4.2) and random sampling.
#include "surround/learn/query.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "support/detections.hpp"

namespace surround::learn {
namespace {

ImageDetection det(double left, double top, double width, double height, double score) {
  return test_support::detection_box(left, top, width, height, score);
}

TEST(QueryRandom, DrawsDistinctIndicesOfThePoolReproducibly) {
  const auto a = query_random(100, 30, 7);
  ASSERT_EQ(a.size(), 30u);
  EXPECT_EQ(std::set<std::size_t>(a.begin(), a.end()).size(), 30u);
  EXPECT_TRUE(std::all_of(a.begin(), a.end(), [](std::size_t i) { return i < 100; }));
  EXPECT_EQ(a, query_random(100, 30, 7));
  EXPECT_NE(a, query_random(100, 30, 8));
  const auto all = query_random(5, 10, 1);
  EXPECT_EQ(std::set<std::size_t>(all.begin(), all.end()), (std::set<std::size_t>{0, 1, 2, 3, 4}));
}

TEST(QueryRandom, DrawIsRoughlyUniform) {
  std::vector<int> hits(10, 0);
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    for (const auto i : query_random(10, 3, seed)) ++hits[i];
  }
  for (const int h : hits) EXPECT_NEAR(h, 600, 90);  // 2000 * 3 / 10, ~4 sigma
}

TEST(QueryByConfidence, Eq45RegionIsStrict) {
  EXPECT_TRUE(in_query_region(0.5, 0.1));
  EXPECT_TRUE(in_query_region(0.41, 0.1));
  EXPECT_FALSE(in_query_region(0.75, 0.25));  // |0.75 - 0.5| = 0.25 (exact in binary) is not < 0.25
  EXPECT_FALSE(in_query_region(0.25, 0.25));
  EXPECT_FALSE(in_query_region(0.95, 0.1));
}

TEST(QueryByConfidence, PicksTheSamplesNearestTheBoundaryFirst) {
  const std::vector<double> p = {0.9, 0.52, 0.45, 0.1, 0.75, 0.5, 0.47};
  EXPECT_EQ(query_by_confidence(p, 0.25), (std::vector<std::size_t>{5, 1, 6, 2}));
  EXPECT_EQ(query_by_confidence(p, 0.25, 2), (std::vector<std::size_t>{5, 1}));
  EXPECT_TRUE(query_by_confidence(p, 0.001, 0).size() == 1);
  EXPECT_TRUE(query_by_confidence({0.0, 1.0}, 0.2).empty());
}

TEST(Overlap, IsEq46IntersectionOverUnion) {
  EXPECT_DOUBLE_EQ(overlap({0, 0, 10, 10}, {0, 0, 10, 10}), 1.0);
  EXPECT_DOUBLE_EQ(overlap({0, 0, 10, 10}, {5, 0, 10, 10}), 50.0 / 150.0);
  EXPECT_DOUBLE_EQ(overlap({0, 0, 10, 10}, {20, 0, 10, 10}), 0.0);
  EXPECT_DOUBLE_EQ(overlap({0, 0, 10, 10}, {0, 0, 0, 10}), 0.0);
  EXPECT_DOUBLE_EQ(overlap({2, 3, 4, 5}, {1, 1, 8, 8}), overlap({1, 1, 8, 8}, {2, 3, 4, 5}));
}

TEST(LabelledQuery, OverlapRuleOfEq47LabelsTheWindowsNearTheBoundary) {
  const std::vector<detect::TruthBox> annotations = {{0, 0, 10, 10, true}, {50, 0, 10, 10, false}};
  const std::vector<ScoredWindow> windows = {
      {{1, 0, 10, 10}, 0.50},   // 0: overlap 9/11 > tau -> positive
      {{5, 0, 10, 10}, 0.55},   // 1: overlap 1/3, between the bounds -> dropped
      {{30, 0, 10, 10}, 0.45},  // 2: overlaps nothing -> negative
      {{50, 0, 10, 10}, 0.50},  // 3: on the don't-care box -> dropped
      {{0, 0, 10, 10}, 0.95},   // 4: outside the Eq. 4.5 region -> not queried at all
      {{80, 0, 10, 10}, 0.02},  // 5: same
      {{0, 1, 10, 10}, 0.61},   // 6: overlap 9/11, |0.61 - 0.5| < 0.2 -> positive, after window 0
  };
  LabelledQueryParams params;
  params.epsilon = 0.2;
  params.tau = 0.5;
  params.negative_max_overlap = 0.2;
  const auto kept = query_labelled_by_confidence(windows, annotations, params);
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_EQ(kept[0].window, 0u);
  EXPECT_EQ(kept[0].label, Label::kPositive);
  EXPECT_NEAR(kept[0].overlap, 90.0 / 110.0, 1e-12);
  EXPECT_EQ(kept[1].window, 2u);
  EXPECT_EQ(kept[1].label, Label::kNegative);
  EXPECT_EQ(kept[2].window, 6u);
  EXPECT_EQ(kept[2].label, Label::kPositive);
}

TEST(LabelledQuery, TauDecidesWhetherAPartialWindowIsAPositive) {
  const std::vector<detect::TruthBox> annotations = {{0, 0, 10, 10, true}};
  const std::vector<ScoredWindow> windows = {{{5, 0, 10, 10}, 0.5}};  // overlap 1/3
  LabelledQueryParams params;
  params.tau = 0.3;
  ASSERT_EQ(query_labelled_by_confidence(windows, annotations, params).size(), 1u);
  params.tau = 0.4;
  EXPECT_TRUE(query_labelled_by_confidence(windows, annotations, params).empty());
}

TEST(LabelledQuery, ParamsValidationNamesTheField) {
  LabelledQueryParams p;
  p.epsilon = 0.0;
  EXPECT_NE(p.validate().message().find("confidence.epsilon"), std::string::npos);
  p = {};
  p.negative_max_overlap = 0.7;
  EXPECT_NE(p.validate().message().find("confidence.negative_max_overlap"), std::string::npos);
  EXPECT_TRUE(LabelledQueryParams{}.validate().ok());
}

TEST(Misclassification, MarksTruePositivesFalsePositivesAndMissedVehiclesIgnoringDontCare) {
  const std::vector<detect::TruthBox> truth = {
      {0, 0, 10, 10, true},     // 0: found
      {100, 0, 10, 10, true},   // 1: missed
      {200, 0, 10, 10, false},  // 2: don't care
  };
  const std::vector<ImageDetection> dets = {
      det(300, 0, 10, 10, 0.7),  // nothing there: false positive
      det(1, 0, 10, 10, 0.9),    // vehicle 0
      det(0, 1, 10, 10, 0.8),    // vehicle 0 again: false positive
      det(201, 0, 10, 10, 0.6),  // don't care: ignored
  };
  const auto r = review_detections(dets, truth);
  ASSERT_EQ(r.verdicts.size(), 4u);
  EXPECT_EQ(r.verdicts[0], Verdict::kFalsePositive);
  EXPECT_EQ(r.verdicts[1], Verdict::kTruePositive);
  EXPECT_EQ(r.verdicts[2], Verdict::kFalsePositive);
  EXPECT_EQ(r.verdicts[3], Verdict::kIgnored);
  EXPECT_EQ(r.missed, (std::vector<std::size_t>{1}));
}

TEST(Misclassification, BestScoreClaimsTheVehicleAndIouMustExceedTheThreshold) {
  const std::vector<detect::TruthBox> truth = {{0, 0, 10, 10, true}};
  const auto r = review_detections({det(0, 1, 10, 10, 0.6), det(1, 0, 10, 10, 0.9)}, truth);
  EXPECT_EQ(r.verdicts[0], Verdict::kFalsePositive);
  EXPECT_EQ(r.verdicts[1], Verdict::kTruePositive);
  // An IoU of 1/3 is no match when the threshold is just above it.
  const auto s = review_detections({det(5, 0, 10, 10, 0.9)}, truth, 1.0 / 3.0 + 1e-12);
  EXPECT_EQ(s.verdicts[0], Verdict::kFalsePositive);
  EXPECT_EQ(s.missed.size(), 1u);
  EXPECT_TRUE(review_detections({}, {}).missed.empty());
}

}  // namespace
}  // namespace surround::learn
