#include "surround/lcm_eval/evaluation.hpp"

#include <gtest/gtest.h>

namespace surround::lcm_eval {
namespace {

TEST(Evaluation, OneScenarioRunReportsEveryKey) {
  EvalParams params;
  params.duration = 6.0;
  params.threads = 1;
  auto result = run_classes({"merge", "urban"}, 1, 11, params);
  ASSERT_TRUE(result.ok()) << result.status().message();
  ASSERT_EQ(result->size(), 2u);
  for (const ClassResult& c : *result) {
    EXPECT_GT(c.lcm.decisions, 0);
    EXPECT_EQ(c.lcm.decisions, c.mobil.decisions);
    EXPECT_LE(c.lcm.unsafe, c.lcm.recommendations);
    EXPECT_LE(c.lcm.missed, c.lcm.opportunities);
    EXPECT_EQ(c.lcm.opportunities, c.time_gap.opportunities);  // one oracle for all
    // The fairer oracle counts a subset of the opportunities.
    EXPECT_LE(c.lcm.robust_opportunities, c.lcm.opportunities);
    EXPECT_LE(c.lcm.robust_missed, c.lcm.robust_opportunities);
    EXPECT_LE(c.lcm.robust_missed, c.lcm.missed);
    EXPECT_EQ(c.lcm.robust_opportunities, c.mobil.robust_opportunities);
    EXPECT_LE(c.lcm.unsafe_entering_later, c.lcm.unsafe_entering);
    EXPECT_LE(c.lcm.unsafe_entering, c.lcm.unsafe);
  }
  const std::string json = to_json(*result, 1, 11, params);
  for (const char* key : {"\"lanes\": \"ground_truth\"", "\"merge\"", "\"urban\"", "\"recommendations\"", "\"unsafe\"",
                          "\"opportunities\"", "\"missed\"", "\"mean_abs_accel\"", "\"pct_accel\"", "\"pct_decel\"",
                          "\"pct_constant\"", "\"segment_length_m_mean\"", "\"ego_speed_mean\"", "\"ego_speed_std\"",
                          "\"ego_accel_mean\"", "\"ego_accel_std\"", "\"baselines\"", "\"mobil\"", "\"time_gap\"",
                          "\"robust_opportunities\"", "\"robust_missed\"", "\"robust_missed_pct\"",
                          "\"unsafe_entering\"", "\"unsafe_entering_later\"", "\"judge_lanes\": \"overlap\""}) {
    EXPECT_NE(json.find(key), std::string::npos) << key;
  }
}

TEST(Evaluation, SameSeedSameResultWhateverTheThreadCount) {
  EvalParams params;
  params.duration = 4.0;
  params.threads = 1;
  auto one = run_classes({"free-flow", "dense"}, 1, 2, params);
  params.threads = 2;
  auto two = run_classes({"free-flow", "dense"}, 1, 2, params);
  ASSERT_TRUE(one.ok() && two.ok());
  EXPECT_EQ(to_json(*one, 1, 2, params), to_json(*two, 1, 2, params));
}

TEST(Evaluation, TheJudgeLaneRuleIsRecordedAndTheIndexRuleStillRuns) {
  EvalParams params;
  params.duration = 5.0;
  params.threads = 1;
  params.safety.lanes = JudgeLanes::kIndex;
  auto result = run_classes({"urban"}, 1, 5, params);
  ASSERT_TRUE(result.ok()) << result.status().message();
  EXPECT_GT((*result)[0].lcm.decisions, 0);
  EXPECT_NE(to_json(*result, 1, 5, params).find("\"judge_lanes\": \"index\""), std::string::npos);
}

// A hand-made pair of misses: one that the leader check alone (or the cost limit alone) explains
// and that perfect tracking would not have missed, one that needs a pair of checks left out.
TEST(MissAttribution, CountsEachMissUnderItsKeyItsSingleChecksAndTheTruthMap) {
  lcm::InvalidExplanation leader;
  leader.single = lcm::kCheckRssLeader | lcm::kCheckCostLimit;
  lcm::InvalidExplanation truth_valid;
  truth_valid.valid = true;
  lcm::InvalidExplanation pair;
  pair.pairs = {lcm::kCheckSpatialTarget | lcm::kCheckRssTargetAhead};
  MissAttribution a;
  a.missed.record(leader, truth_valid, {"no_drift"}, 0.1);  // a tight opportunity: below 0.5 m
  a.missed.record(pair, pair, {}, 3.0);                     // 2-5 m
  a.robust_missed.record(pair, pair, {}, 25.0);             // 20 m and more
  MissAttribution total;
  total.add(a);
  total.add(a);
  EXPECT_EQ(total.missed.missed, 4);
  EXPECT_EQ(total.missed.by_key.at("rss_leader|cost_limit"), 2);
  EXPECT_EQ(total.missed.by_key.at("spatial_target+rss_target_ahead"), 2);
  EXPECT_EQ(total.missed.by_key.size(), 2u);
  EXPECT_EQ(total.missed.by_single_check[9], 2);   // rss_leader is bit 9
  EXPECT_EQ(total.missed.by_single_check[13], 2);  // cost_limit is bit 13
  EXPECT_EQ(total.missed.by_single_check[6], 0);   // rss_target_ahead: only in a pair
  EXPECT_EQ(total.missed.valid_with_truth_objects, 2);
  EXPECT_EQ(total.missed.truth_by_key.at("spatial_target+rss_target_ahead"), 2);
  EXPECT_EQ(total.robust_missed.missed, 2);
  EXPECT_EQ(total.robust_missed.valid_with_truth_objects, 0);
  EXPECT_EQ(total.missed.valid_if.at("no_drift"), 2);
  EXPECT_EQ(total.missed.by_oracle_margin, (std::array<std::int64_t, 6>{2, 0, 2, 0, 0, 0}));
  EXPECT_EQ(total.robust_missed.by_oracle_margin, (std::array<std::int64_t, 6>{0, 0, 0, 0, 0, 2}));
  const std::string json = miss_attribution_json(total, "");
  for (const char* key : {"\"rss_leader|cost_limit\": 2", "\"rss_leader\": 2", "\"valid_with_truth_objects\": 2",
                          "\"robust_missed\": {", "\"truth_by_key\": {\"spatial_target+rss_target_ahead\": 2}",
                          "\"below_0.5\": 2", "\"2_5\": 2", "\"20_up\": 0"}) {
    EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
  }
}

// On a seeded drive every miss gets exactly one key, the robust misses are a subset, and the other
// figures are those of a run without the attribution.
TEST(MissAttribution, EveryMissOfASeededDriveIsAttributedOnceAndNothingElseChanges) {
  EvalParams params;
  params.duration = 20.0;
  params.threads = 1;
  const EvalParams plain_params = params;
  auto plain = run_classes({"urban"}, 1, 5, plain_params);
  params.explain_misses = true;
  auto explained = run_classes({"urban"}, 1, 5, params);
  ASSERT_TRUE(plain.ok() && explained.ok());
  const ClassResult& c = (*explained)[0];
  ASSERT_GT(c.lcm.missed, 0) << "the drive must have misses for this test to say anything";
  EXPECT_EQ(c.misses.missed.missed, c.lcm.missed);
  EXPECT_EQ(c.misses.robust_missed.missed, c.lcm.robust_missed);
  for (const MissCounts* m : {&c.misses.missed, &c.misses.robust_missed}) {
    std::int64_t keyed = 0, truth_keyed = 0;
    for (const auto& [key, n] : m->by_key) {
      EXPECT_FALSE(key.empty());
      keyed += n;
    }
    for (const auto& [key, n] : m->truth_by_key) truth_keyed += n;
    EXPECT_EQ(keyed, m->missed);
    EXPECT_EQ(truth_keyed + m->valid_with_truth_objects, m->missed);
    std::int64_t binned = 0;
    for (std::int64_t n : m->by_oracle_margin) binned += n;
    EXPECT_EQ(binned, m->missed);  // a miss has a safe oracle manoeuvre, so a margin
  }
  const PredictionErrors& pe = c.prediction_errors;
  EXPECT_GT(pe.samples[0], 0);
  for (int t = 0; t < PredictionErrors::kHorizons; ++t) {
    std::int64_t n = 0, n_known = 0;
    for (int i = 0; i < PredictionErrors::kBins; ++i) {
      n += pe.travel[t][i];
      n_known += pe.travel_known_accel[t][i];
    }
    EXPECT_EQ(n, pe.samples[t]);
    EXPECT_EQ(n_known, pe.samples[t]);
  }
  EXPECT_EQ((*plain)[0].prediction_errors.samples[0], 0);  // only with explain_misses
  EXPECT_EQ((*plain)[0].lcm.recommendations, c.lcm.recommendations);
  EXPECT_EQ((*plain)[0].lcm.unsafe, c.lcm.unsafe);
  EXPECT_EQ((*plain)[0].lcm.opportunities, c.lcm.opportunities);
  EXPECT_EQ(to_json(*plain, 1, 5, plain_params).find("miss_attribution"), std::string::npos);
  EXPECT_NE(to_json(*explained, 1, 5, params).find("\"miss_attribution\""), std::string::npos);
}

TEST(PredictionErrors, QuantilesAreTheUpperEdgesOfTheBinsThatReachThem) {
  PredictionErrors e;
  // tau = 2 s: 90 samples with a 0.01 m/s speed error (bin 0), 9 with 1.02 (bin 20), 1 with 7.0 (bin 140).
  e.samples[1] = 100;
  e.speed[1][0] = 90;
  e.speed[1][20] = 9;
  e.speed[1][140] = 1;
  e.travel[1][0] = 100;
  EXPECT_DOUBLE_EQ(e.speed_quantile(2, 0.9), 0.05);
  EXPECT_DOUBLE_EQ(e.speed_quantile(2, 0.99), 21 * PredictionErrors::kSpeedBin);
  EXPECT_DOUBLE_EQ(e.speed_quantile(2, 1.0), 141 * PredictionErrors::kSpeedBin);
  EXPECT_DOUBLE_EQ(e.travel_quantile(2, 1.0), PredictionErrors::kTravelBin);
  EXPECT_DOUBLE_EQ(e.speed_quantile(3, 0.99), 0.0);  // no samples
  PredictionErrors twice;
  twice.add(e);
  twice.add(e);
  EXPECT_EQ(twice.samples[1], 200);
  EXPECT_DOUBLE_EQ(twice.speed_quantile(2, 0.99), e.speed_quantile(2, 0.99));
}

TEST(Evaluation, RejectsBadParams) {
  EvalParams params;
  params.oracle_accelerations = {3.0};
  EXPECT_FALSE(validate(params).ok());
  params = EvalParams{};
  params.duration = 0.0;
  EXPECT_FALSE(validate(params).ok());
  EXPECT_FALSE(run_classes({"nowhere"}, 1, 1, EvalParams{}).ok());
}

}  // namespace
}  // namespace surround::lcm_eval
