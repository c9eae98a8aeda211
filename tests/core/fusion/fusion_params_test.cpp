#include "surround/fusion/fusion_params.hpp"

#include <gtest/gtest.h>

#include "surround/fusion/vehicle_fusion.hpp"

namespace surround::fusion {
namespace {

TEST(FusionParams, DefaultsAreValid) { EXPECT_TRUE(validate(FusionParams{}).ok()); }

TEST(FusionParams, BadValuesAreInvalidArgumentNamingTheKey) {
  FusionParams p;
  p.gate_lateral = -1.0;
  Status s = validate(p);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("fusion.gate_lateral"), std::string::npos) << s.message();
  auto created = VehicleFusion::create(p);
  ASSERT_FALSE(created.ok());
  EXPECT_NE(created.status().message().find("fusion.gate_lateral"), std::string::npos);

  p = {};
  p.max_vehicle_width = 0.9;  // below min_vehicle_width
  s = validate(p);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("fusion.max_vehicle_width"), std::string::npos) << s.message();

  p = {};
  p.max_coasting_frames = -1;
  EXPECT_NE(validate(p).message().find("fusion.max_coasting_frames"), std::string::npos);

  p = {};
  p.duplicate_max_iou = 1.5;
  EXPECT_NE(validate(p).message().find("fusion.duplicate_max_iou"), std::string::npos) << validate(p).message();

  p = {};
  p.duplicate_max_inside_fraction = -0.1;
  EXPECT_NE(validate(p).message().find("fusion.duplicate_max_inside_fraction"), std::string::npos)
      << validate(p).message();

  p = {};
  p.velocity_smoothing = std::nan("");
  EXPECT_NE(validate(p).message().find("fusion.velocity_smoothing"), std::string::npos);
}

TEST(FusionParams, LoadsFromConfigAndNamesBadOrUnknownKeys) {
  auto cfg = ConfigReader::from_string("fusion:\n  gate_lateral: 2.5\n  lane_hold_frames: 4\n  enable_fusion: false\n");
  ASSERT_TRUE(cfg.ok());
  auto p = load_fusion_params(cfg->section("fusion"));
  ASSERT_TRUE(p.ok()) << p.status().to_string();
  EXPECT_DOUBLE_EQ(p->gate_lateral, 2.5);
  EXPECT_EQ(p->lane_hold_frames, 4);
  EXPECT_FALSE(p->enable_fusion);
  EXPECT_TRUE(cfg->finish().ok());

  auto bad = ConfigReader::from_string("fusion:\n  lane_hold_frames: 0\n");
  ASSERT_TRUE(bad.ok());
  auto q = load_fusion_params(bad->section("fusion"));
  ASSERT_FALSE(q.ok());
  EXPECT_EQ(q.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(q.status().message().find("fusion.lane_hold_frames"), std::string::npos) << q.status().message();

  auto sticky = ConfigReader::from_string(
      "fusion:\n  duplicate_sticky: true\n  duplicate_max_iou: 0.4\n  duplicate_containing: false\n");
  ASSERT_TRUE(sticky.ok());
  auto st = load_fusion_params(sticky->section("fusion"));
  ASSERT_TRUE(st.ok()) << st.status().to_string();
  EXPECT_TRUE(st->duplicate_sticky);
  EXPECT_DOUBLE_EQ(st->duplicate_max_iou, 0.4);
  EXPECT_FALSE(st->duplicate_containing);
  EXPECT_TRUE(FusionParams{}.duplicate_containing);

  auto dup = ConfigReader::from_string("fusion:\n  duplicate_max_iou: 0.5\n  duplicate_max_inside_fraction: 2\n");
  ASSERT_TRUE(dup.ok());
  auto d = load_fusion_params(dup->section("fusion"));
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.status().message().find("fusion.duplicate_max_inside_fraction"), std::string::npos)
      << d.status().message();

  auto typo = ConfigReader::from_string("fusion:\n  gate_lateal: 2.0\n");
  ASSERT_TRUE(typo.ok());
  ASSERT_TRUE(load_fusion_params(typo->section("fusion")).ok());
  const Status unknown = typo->finish();
  EXPECT_FALSE(unknown.ok());
  EXPECT_NE(unknown.message().find("gate_lateal"), std::string::npos) << unknown.message();
}

}  // namespace
}  // namespace surround::fusion
