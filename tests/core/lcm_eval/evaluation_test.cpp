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
