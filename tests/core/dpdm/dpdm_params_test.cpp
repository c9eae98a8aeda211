#include "surround/dpdm/dpdm_params.hpp"

#include <gtest/gtest.h>

namespace surround::dpdm {
namespace {

TEST(DpdmParams, DeployedConfigHoldsEveryKeyWithTheDefaults) {
  auto cfg = ConfigReader::from_file(std::string(SURROUND_SOURCE_DIR) + "/deploy/config/dpdm.yaml");
  ASSERT_TRUE(cfg.ok()) << cfg.status().to_string();
  auto params = load_dpdm_params(cfg->section("dpdm"));
  ASSERT_TRUE(params.ok()) << params.status().to_string();
  ASSERT_TRUE(cfg->finish().ok()) << cfg->finish().to_string();
  const DpdmParams d;
  EXPECT_EQ(params->rows, d.rows);
  EXPECT_EQ(params->rows_behind, d.rows_behind);
  EXPECT_EQ(params->lanes, d.lanes);
  EXPECT_EQ(params->cell_length, d.cell_length);
  EXPECT_EQ(params->default_lane_width, d.default_lane_width);
  EXPECT_EQ(params->min_lane_width, d.min_lane_width);
  EXPECT_EQ(params->max_lane_width, d.max_lane_width);
  EXPECT_EQ(params->min_speed_for_path_curvature, d.min_speed_for_path_curvature);
  EXPECT_EQ(params->prediction_horizon, d.prediction_horizon);
  EXPECT_EQ(params->prediction_accel_sigma, d.prediction_accel_sigma);
  EXPECT_EQ(params->occupancy_sample_spacing, d.occupancy_sample_spacing);
  EXPECT_EQ(params->transition_period, d.transition_period);
  EXPECT_EQ(params->p_drivable_given_drivable, d.p_drivable_given_drivable);
  EXPECT_EQ(params->p_drivable_given_blocked, d.p_drivable_given_blocked);
  EXPECT_EQ(params->initial_probability, d.initial_probability);
  EXPECT_EQ(params->p_vehicle_free_given_drivable, d.p_vehicle_free_given_drivable);
  EXPECT_EQ(params->p_vehicle_free_given_blocked, d.p_vehicle_free_given_blocked);
  EXPECT_EQ(params->p_lane_pass_given_drivable, d.p_lane_pass_given_drivable);
  EXPECT_EQ(params->p_lane_pass_given_blocked, d.p_lane_pass_given_blocked);
  EXPECT_EQ(params->undetected_marking_blocks, d.undetected_marking_blocks);
  EXPECT_TRUE(validate(d).ok());
}

TEST(DpdmParams, OutOfRangeValueIsRejectedNamingTheKey) {
  auto cfg = ConfigReader::from_string("dpdm:\n  cell_length: 0.2\n");
  ASSERT_TRUE(cfg.ok());
  auto params = load_dpdm_params(cfg->section("dpdm"));
  ASSERT_FALSE(params.ok());
  EXPECT_NE(params.status().message().find("dpdm.cell_length"), std::string::npos) << params.status().message();
}

TEST(DpdmParams, CrossKeyConstraintsAreChecked) {
  for (const char* yaml : {"dpdm:\n  lanes: 4\n", "dpdm:\n  rows: 6\n  rows_behind: 6\n",
                           "dpdm:\n  p_drivable_given_drivable: 0.3\n  p_drivable_given_blocked: 0.5\n",
                           "dpdm:\n  p_vehicle_free_given_blocked: 0.96\n"}) {
    auto cfg = ConfigReader::from_string(yaml);
    ASSERT_TRUE(cfg.ok());
    auto params = load_dpdm_params(cfg->section("dpdm"));
    EXPECT_FALSE(params.ok()) << yaml;
    EXPECT_NE(params.status().message().find("dpdm."), std::string::npos) << params.status().message();
  }
  DpdmParams p;
  p.lanes = 6;
  EXPECT_NE(validate(p).message().find("dpdm.lanes"), std::string::npos) << validate(p).message();
}

}  // namespace
}  // namespace surround::dpdm
