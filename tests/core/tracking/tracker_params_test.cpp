#include "surround/tracking/tracker_params.hpp"

#include <gtest/gtest.h>

namespace surround::tracking {
namespace {

TEST(TrackerParams, DeployedConfigHoldsEveryKeyWithTheDefaults) {
  auto cfg = ConfigReader::from_file(std::string(SURROUND_SOURCE_DIR) + "/deploy/config/tracker.yaml");
  ASSERT_TRUE(cfg.ok()) << cfg.status().to_string();
  auto params = load_tracker_params(cfg->section("tracker"));
  ASSERT_TRUE(params.ok()) << params.status().to_string();
  ASSERT_TRUE(cfg->finish().ok()) << cfg->finish().to_string();  // no unknown keys
  const TrackerParams defaults;
  EXPECT_EQ(params->sigma_a, defaults.sigma_a);
  EXPECT_EQ(params->gate_chi2, defaults.gate_chi2);
  EXPECT_EQ(params->confirm_hits, defaults.confirm_hits);
  EXPECT_EQ(params->confirm_window, defaults.confirm_window);
  EXPECT_EQ(params->max_coast, defaults.max_coast);
  EXPECT_EQ(params->max_position_sigma, defaults.max_position_sigma);
  EXPECT_EQ(params->max_tracks, defaults.max_tracks);
  EXPECT_EQ(params->merge_chi2, defaults.merge_chi2);
  EXPECT_EQ(params->merge_max_distance, defaults.merge_max_distance);
  EXPECT_EQ(params->initial_velocity_sigma, defaults.initial_velocity_sigma);
  EXPECT_EQ(params->attribute_smoothing, defaults.attribute_smoothing);
  EXPECT_EQ(params->min_speed_for_heading, defaults.min_speed_for_heading);
  EXPECT_EQ(params->timestamp_tolerance, defaults.timestamp_tolerance);
  EXPECT_EQ(params->radar.position_sigma_x, defaults.radar.position_sigma_x);
  EXPECT_EQ(params->radar.position_sigma_z, defaults.radar.position_sigma_z);
  EXPECT_EQ(params->radar.velocity_sigma, defaults.radar.velocity_sigma);
  EXPECT_EQ(params->lidar.position_sigma_x, defaults.lidar.position_sigma_x);
  EXPECT_EQ(params->lidar.position_sigma_z, defaults.lidar.position_sigma_z);
  EXPECT_EQ(params->lidar.velocity_sigma, defaults.lidar.velocity_sigma);
}

TEST(TrackerParams, OutOfRangeValueIsRejectedNamingTheKey) {
  auto cfg = ConfigReader::from_string("tracker:\n  radar:\n    velocity_sigma: -1\n");
  ASSERT_TRUE(cfg.ok());
  auto params = load_tracker_params(cfg->section("tracker"));
  ASSERT_FALSE(params.ok());
  EXPECT_NE(params.status().message().find("tracker.radar.velocity_sigma"), std::string::npos)
      << params.status().message();
}

TEST(TrackerParams, MergeGateOutOfRangeIsRejectedNamingTheKey) {
  for (const std::string key : {"merge_chi2: -1", "merge_max_distance: 11"}) {
    auto cfg = ConfigReader::from_string("tracker:\n  " + key + "\n");
    ASSERT_TRUE(cfg.ok());
    auto params = load_tracker_params(cfg->section("tracker"));
    ASSERT_FALSE(params.ok()) << key;
    EXPECT_NE(params.status().message().find("tracker." + key.substr(0, key.find(':'))), std::string::npos)
        << params.status().message();
  }
}

TEST(TrackerParams, ConfirmHitsMustNotExceedTheWindow) {
  auto cfg = ConfigReader::from_string("tracker:\n  confirm_hits: 6\n  confirm_window: 4\n");
  ASSERT_TRUE(cfg.ok());
  auto params = load_tracker_params(cfg->section("tracker"));
  ASSERT_FALSE(params.ok());
  EXPECT_NE(params.status().message().find("tracker.confirm_hits"), std::string::npos)
      << params.status().message();
}

TEST(TrackerParams, ReadsOverriddenValues) {
  auto cfg = ConfigReader::from_string("tracker:\n  max_coast: 2.5\n  lidar:\n    position_sigma_x: 0.2\n");
  ASSERT_TRUE(cfg.ok());
  auto params = load_tracker_params(cfg->section("tracker"));
  ASSERT_TRUE(params.ok()) << params.status().to_string();
  EXPECT_EQ(params->max_coast, 2.5);
  EXPECT_EQ(params->lidar.position_sigma_x, 0.2);
  EXPECT_EQ(params->lidar.position_sigma_z, TrackerParams{}.lidar.position_sigma_z);
}

}  // namespace
}  // namespace surround::tracking
