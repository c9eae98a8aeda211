#include "surround/lane/lane_params.hpp"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "surround/lane/lane_tracker.hpp"

namespace surround::lane {
namespace {

TEST(LaneParams, DeployConfigLoadsWithTheDefaults) {
  auto cfg = ConfigReader::from_file(std::string(SURROUND_SOURCE_DIR) + "/deploy/config/lane.yaml");
  ASSERT_TRUE(cfg.ok()) << cfg.status().to_string();
  auto p = load_lane_params(cfg->section("lane"));
  ASSERT_TRUE(p.ok()) << p.status().to_string();
  EXPECT_TRUE(cfg->finish().ok()) << cfg->finish().to_string();
  const LaneParams d;
  EXPECT_EQ(p->fit.ransac_iterations, d.fit.ransac_iterations);
  EXPECT_DOUBLE_EQ(p->ipm.resolution_x, d.ipm.resolution_x);
  EXPECT_DOUBLE_EQ(p->filter.min_ridge_response, d.filter.min_ridge_response);
  EXPECT_DOUBLE_EQ(p->output.polyline_z_max, d.output.polyline_z_max);
  EXPECT_DOUBLE_EQ(p->track.max_coast, d.track.max_coast);
  EXPECT_DOUBLE_EQ(p->output.inferred_confidence, d.output.inferred_confidence);
}

TEST(LaneParams, ARangeErrorNamesTheKey) {
  auto cfg = ConfigReader::from_string("lane:\n  fit:\n    ransac_iterations: 0\n");
  ASSERT_TRUE(cfg.ok());
  auto p = load_lane_params(cfg->section("lane"));
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.status().message().find("lane.fit.ransac_iterations"), std::string::npos) << p.status().message();
}

TEST(LaneParams, CrossKeyConstraintsAreChecked) {
  auto cfg = ConfigReader::from_string("lane:\n  track:\n    min_lane_width: 4.0\n    max_lane_width: 3.0\n");
  ASSERT_TRUE(cfg.ok());
  auto p = load_lane_params(cfg->section("lane"));
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.status().message().find("max_lane_width"), std::string::npos) << p.status().message();
}

TEST(LaneParams, VehicleMaskKeysAreReadAndRangeChecked) {
  auto cfg = ConfigReader::from_string(
      "lane:\n  vehicle_mask:\n    marking_size_px: 7\n    box_margin_px: 4\n    mask_ridge: true\n");
  ASSERT_TRUE(cfg.ok());
  auto p = load_lane_params(cfg->section("lane"));
  ASSERT_TRUE(p.ok()) << p.status().to_string();
  EXPECT_TRUE(cfg->finish().ok());
  EXPECT_DOUBLE_EQ(p->vehicle_mask.marking_size_px, 7.0);
  EXPECT_DOUBLE_EQ(p->vehicle_mask.box_margin_px, 4.0);
  EXPECT_TRUE(p->vehicle_mask.mask_ridge);
  auto bad = ConfigReader::from_string("lane:\n  vehicle_mask:\n    marking_size_px: 0.5\n");
  ASSERT_TRUE(bad.ok());
  auto q = load_lane_params(bad->section("lane"));
  ASSERT_FALSE(q.ok());
  EXPECT_NE(q.status().message().find("lane.vehicle_mask.marking_size_px"), std::string::npos) << q.status().message();
}

TEST(LaneParams, GroundContactKeysAreReadAndRangeChecked) {
  auto cfg = ConfigReader::from_string("lane:\n  vehicle_mask:\n    ground_contact: true\n    vehicle_width: 1.7\n");
  ASSERT_TRUE(cfg.ok());
  auto p = load_lane_params(cfg->section("lane"));
  ASSERT_TRUE(p.ok()) << p.status().to_string();
  EXPECT_TRUE(cfg->finish().ok());
  EXPECT_TRUE(p->vehicle_mask.ground_contact);
  EXPECT_DOUBLE_EQ(p->vehicle_mask.vehicle_width, 1.7);
  auto bad = ConfigReader::from_string("lane:\n  vehicle_mask:\n    vehicle_width: 5.5\n");
  ASSERT_TRUE(bad.ok());
  auto q = load_lane_params(bad->section("lane"));
  ASSERT_FALSE(q.ok());
  EXPECT_NE(q.status().message().find("lane.vehicle_mask.vehicle_width"), std::string::npos) << q.status().message();
  auto word = ConfigReader::from_string("lane:\n  vehicle_mask:\n    ground_contact: maybe\n");
  ASSERT_TRUE(word.ok());
  auto w = load_lane_params(word->section("lane"));
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.status().message().find("lane.vehicle_mask.ground_contact"), std::string::npos) << w.status().message();
}

TEST(LaneParams, InferredConfidenceIsReadAndRangeChecked) {
  auto cfg = ConfigReader::from_string("lane:\n  output:\n    inferred_confidence: 0.4\n");
  ASSERT_TRUE(cfg.ok());
  auto p = load_lane_params(cfg->section("lane"));
  ASSERT_TRUE(p.ok()) << p.status().to_string();
  EXPECT_DOUBLE_EQ(p->output.inferred_confidence, 0.4);
  auto bad = ConfigReader::from_string("lane:\n  output:\n    inferred_confidence: 1.5\n");
  ASSERT_TRUE(bad.ok());
  auto q = load_lane_params(bad->section("lane"));
  ASSERT_FALSE(q.ok());
  EXPECT_NE(q.status().message().find("lane.output.inferred_confidence"), std::string::npos) << q.status().message();
}

TEST(LaneParams, AnUnknownKeyIsAnError) {
  auto cfg = ConfigReader::from_string("lane:\n  filter:\n    sigma: 2.0\n");
  ASSERT_TRUE(cfg.ok());
  ASSERT_TRUE(load_lane_params(cfg->section("lane")).ok());
  const Status s = cfg->finish();
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("sigma"), std::string::npos);
}


TEST(LaneParams, TaperAndOcclusionKeysAreReadAndRangeChecked) {
  auto cfg = ConfigReader::from_string(
      "lane:\n  track:\n    min_tracked_lane_width: 0.8\n    max_taper: 0.05\n"
      "  marking:\n    min_observed_length: 6\n    min_gap_length: 1.5\n    unseen_support: 0.4\n"
      "    max_hidden_travel: 12\n");
  ASSERT_TRUE(cfg.ok());
  auto p = load_lane_params(cfg->section("lane"));
  ASSERT_TRUE(p.ok()) << p.status().to_string();
  EXPECT_TRUE(cfg->finish().ok());
  EXPECT_DOUBLE_EQ(p->track.min_tracked_lane_width, 0.8);
  EXPECT_DOUBLE_EQ(p->track.max_taper, 0.05);
  EXPECT_DOUBLE_EQ(p->marking.min_observed_length, 6.0);
  EXPECT_DOUBLE_EQ(p->marking.min_gap_length, 1.5);
  EXPECT_DOUBLE_EQ(p->marking.unseen_support, 0.4);
  EXPECT_DOUBLE_EQ(p->marking.max_hidden_travel, 12.0);
  for (const auto& [yaml, key] : std::vector<std::pair<std::string, std::string>>{
           {"lane:\n  marking:\n    unseen_support: 1.5\n", "lane.marking.unseen_support"},
           {"lane:\n  marking:\n    min_gap_length: 0\n", "lane.marking.min_gap_length"},
           {"lane:\n  marking:\n    max_hidden_travel: -1\n", "lane.marking.max_hidden_travel"},
           {"lane:\n  marking:\n    min_observed_length: -1\n", "lane.marking.min_observed_length"},
           {"lane:\n  track:\n    max_taper: 2\n", "lane.track.max_taper"},
           {"lane:\n  track:\n    min_tracked_lane_width: 0\n", "lane.track.min_tracked_lane_width"},
           // Wider than a new lane may start: a taper rule that could never apply.
           {"lane:\n  track:\n    min_tracked_lane_width: 3.0\n", "track.min_tracked_lane_width"}}) {
    auto bad = ConfigReader::from_string(yaml);
    ASSERT_TRUE(bad.ok());
    auto q = load_lane_params(bad->section("lane"));
    ASSERT_FALSE(q.ok()) << yaml;
    EXPECT_NE(q.status().message().find(key), std::string::npos) << q.status().message();
  }
}

TEST(LaneParams, FirstFitKeysAreReadAndRangeChecked) {
  auto cfg = ConfigReader::from_string(
      "lane:\n  fit:\n    initial_search_length: 25\n    initial_heading_sigma: 0\n    complete_lane: false\n");
  ASSERT_TRUE(cfg.ok());
  auto p = load_lane_params(cfg->section("lane"));
  ASSERT_TRUE(p.ok()) << p.status().to_string();
  EXPECT_TRUE(cfg->finish().ok());
  EXPECT_DOUBLE_EQ(p->fit.initial_search_length, 25.0);
  EXPECT_DOUBLE_EQ(p->fit.initial_heading_sigma, 0.0);
  EXPECT_FALSE(p->fit.complete_lane);
  const LaneParams d;
  EXPECT_TRUE(d.fit.complete_lane);
  EXPECT_DOUBLE_EQ(d.fit.initial_heading_sigma, 0.1);
  for (const auto& [yaml, key] : std::vector<std::pair<std::string, std::string>>{
           {"lane:\n  fit:\n    initial_search_length: 0.5\n", "lane.fit.initial_search_length"},
           {"lane:\n  fit:\n    initial_heading_sigma: -0.1\n", "lane.fit.initial_heading_sigma"},
           {"lane:\n  fit:\n    complete_lane: 3\n", "lane.fit.complete_lane"}}) {
    auto bad = ConfigReader::from_string(yaml);
    ASSERT_TRUE(bad.ok());
    auto q = load_lane_params(bad->section("lane"));
    ASSERT_FALSE(q.ok()) << yaml;
    EXPECT_NE(q.status().message().find(key), std::string::npos) << q.status().message();
  }
}

TEST(LaneParams, TrackerRejectsATrackedWidthAboveTheNewLaneWidth) {
  LaneParams p;
  p.track.min_tracked_lane_width = p.track.min_lane_width + 0.1;
  auto t = LaneTracker::create(p, std::nullopt);
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.status().message().find("min_tracked_lane_width"), std::string::npos) << t.status().message();
}

}  // namespace
}  // namespace surround::lane
