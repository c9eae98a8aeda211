#include "surround/lcm/lcm_params.hpp"

#include <gtest/gtest.h>

namespace surround::lcm {
namespace {

TEST(LcmParams, DeployedConfigHoldsEveryKeyWithTheDefaults) {
  auto cfg = ConfigReader::from_file(std::string(SURROUND_SOURCE_DIR) + "/deploy/config/lcm.yaml");
  ASSERT_TRUE(cfg.ok()) << cfg.status().to_string();
  auto params = load_lcm_params(cfg->section("lcm"));
  ASSERT_TRUE(params.ok()) << params.status().to_string();
  ASSERT_TRUE(cfg->finish().ok()) << cfg->finish().to_string();
  const LcmParams d;
  EXPECT_EQ(params->spatial_cost_gain, d.spatial_cost_gain);
  EXPECT_EQ(params->search_cells, d.search_cells);
  EXPECT_EQ(params->preparation_time, d.preparation_time);
  EXPECT_EQ(params->ttc_threshold, d.ttc_threshold);
  EXPECT_EQ(params->safe_time_gap, d.safe_time_gap);
  EXPECT_EQ(params->min_gap, d.min_gap);
  EXPECT_EQ(params->safe_acceleration_gain, d.safe_acceleration_gain);
  EXPECT_EQ(params->max_acceleration, d.max_acceleration);
  EXPECT_EQ(params->min_closing_speed, d.min_closing_speed);
  EXPECT_EQ(params->infeasible_cost, d.infeasible_cost);
  EXPECT_EQ(params->max_valid_cost, d.max_valid_cost);
  EXPECT_EQ(params->rss_enabled, d.rss_enabled);
  EXPECT_EQ(params->rss_response_time, d.rss_response_time);
  EXPECT_EQ(params->rss_max_accel, d.rss_max_accel);
  EXPECT_EQ(params->rss_min_brake, d.rss_min_brake);
  EXPECT_EQ(params->rss_max_brake, d.rss_max_brake);
  EXPECT_EQ(params->rss_lane_change_duration, d.rss_lane_change_duration);
  EXPECT_EQ(params->rss_distance_margin, d.rss_distance_margin);
  EXPECT_EQ(params->lane_entry_time, d.lane_entry_time);
  EXPECT_EQ(params->rss_beyond_lane_may_enter, d.rss_beyond_lane_may_enter);
  EXPECT_EQ(params->rss_passed_accel, d.rss_passed_accel);
  EXPECT_EQ(params->lane_entry_time_min_speed, d.lane_entry_time_min_speed);
  EXPECT_EQ(params->ego_length, d.ego_length);
  EXPECT_EQ(params->ego_centre_z, d.ego_centre_z);
  EXPECT_TRUE(validate(d).ok());
}

TEST(LcmParams, OutOfRangeValueIsRejectedNamingTheKey) {
  auto cfg = ConfigReader::from_string("lcm:\n  ttc_threshold: -1\n");
  ASSERT_TRUE(cfg.ok());
  auto params = load_lcm_params(cfg->section("lcm"));
  ASSERT_FALSE(params.ok());
  EXPECT_NE(params.status().message().find("lcm.ttc_threshold"), std::string::npos) << params.status().message();
}

TEST(LcmParams, RssBrakingOutOfRangeIsRejectedNamingTheKey) {
  auto cfg = ConfigReader::from_string("lcm:\n  rss_min_brake: 0\n");
  ASSERT_TRUE(cfg.ok());
  auto params = load_lcm_params(cfg->section("lcm"));
  ASSERT_FALSE(params.ok());
  EXPECT_NE(params.status().message().find("lcm.rss_min_brake"), std::string::npos) << params.status().message();
  LcmParams p;
  p.rss_max_brake = 20.0;
  EXPECT_FALSE(validate(p).ok());
}

TEST(LcmParams, LaneEntryTimeOutOfRangeIsRejectedNamingTheKey) {
  const std::pair<const char*, const char*> cases[] = {
      {"lcm:\n  lane_entry_time: -1\n", "lcm.lane_entry_time "},
      {"lcm:\n  lane_entry_time_min_speed: 0\n", "lcm.lane_entry_time_min_speed"},
      {"lcm:\n  rss_passed_accel: -1\n", "lcm.rss_passed_accel"},
      {"lcm:\n  rss_distance_margin: -0.5\n", "lcm.rss_distance_margin"}};
  for (const auto& [text, key] : cases) {
    auto cfg = ConfigReader::from_string(text);
    ASSERT_TRUE(cfg.ok());
    auto params = load_lcm_params(cfg->section("lcm"));
    ASSERT_FALSE(params.ok()) << text;
    EXPECT_NE(params.status().message().find(key), std::string::npos) << params.status().message();
  }
}

TEST(LcmParams, AValidThresholdMustBeBelowTheInfeasibleCost) {
  auto cfg = ConfigReader::from_string("lcm:\n  max_valid_cost: 2000\n  infeasible_cost: 1000\n");
  ASSERT_TRUE(cfg.ok());
  auto params = load_lcm_params(cfg->section("lcm"));
  ASSERT_FALSE(params.ok());
  EXPECT_NE(params.status().message().find("lcm.max_valid_cost"), std::string::npos) << params.status().message();
  LcmParams p;
  p.max_valid_cost = 5000;
  EXPECT_FALSE(validate(p).ok());
}

}  // namespace
}  // namespace surround::lcm
