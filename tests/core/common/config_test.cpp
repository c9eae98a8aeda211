#include "surround/common/config.hpp"

#include <gtest/gtest.h>

namespace surround {
namespace {

TEST(ConfigReader, KeepsDefaultsForAbsentKeysAndReadsPresentOnes) {
  auto cfg = ConfigReader::from_string("tracker:\n  gate: 9.5\n  max_tracks: 40\n");
  ASSERT_TRUE(cfg.ok()) << cfg.status().to_string();
  double gate = 1.0, other = 2.0;
  int max_tracks = 10;
  auto t = cfg->section("tracker");
  t.read("gate", gate, 1.0, 100.0);
  t.read("other", other, 0.0, 10.0);
  t.read("max_tracks", max_tracks, 1, 1000);
  ASSERT_TRUE(cfg->finish().ok()) << cfg->finish().to_string();
  EXPECT_DOUBLE_EQ(gate, 9.5);
  EXPECT_DOUBLE_EQ(other, 2.0);
  EXPECT_EQ(max_tracks, 40);
}

TEST(ConfigReader, OutOfRangeErrorNamesFullKeyAndRange) {
  auto cfg = ConfigReader::from_string("tracker:\n  gate: -3\n");
  ASSERT_TRUE(cfg.ok());
  double gate = 1.0;
  cfg->section("tracker").read("gate", gate, 1.0, 100.0);
  Status s = cfg->finish();
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("tracker.gate"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("[1, 100]"), std::string::npos) << s.message();
  EXPECT_DOUBLE_EQ(gate, 1.0);  // a rejected value never replaces the default
}

TEST(ConfigReader, RejectsUnknownKeysAndWrongTypes) {
  auto cfg = ConfigReader::from_string("tracker:\n  gaet: 3\n");
  ASSERT_TRUE(cfg.ok());
  double gate = 1.0;
  cfg->section("tracker").read("gate", gate, 1.0, 100.0);
  Status s = cfg->finish();
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("tracker.gaet"), std::string::npos) << s.message();

  auto typed = ConfigReader::from_string("mode: [1, 2]\nn: abc\n");
  ASSERT_TRUE(typed.ok());
  int n = 0;
  typed->read("n", n, 0, 5);
  EXPECT_FALSE(typed->status().ok());
  EXPECT_NE(typed->status().message().find("n must be a whole number"), std::string::npos);
}

TEST(ConfigReader, MalformedYamlAndMissingFileAreClearErrors) {
  auto bad = ConfigReader::from_string("a: [1, 2\n", "x.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("x.yaml"), std::string::npos);
  auto missing = ConfigReader::from_file("/nonexistent/surround.yaml");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.status().code(), StatusCode::kNotFound);
}

TEST(ConfigReader, StringChoicesAreValidated) {
  auto cfg = ConfigReader::from_string("mode: fast\n");
  ASSERT_TRUE(cfg.ok());
  std::string mode = "replay";
  cfg->read("mode", mode, {"replay", "live"});
  Status s = cfg->finish();
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("replay, live"), std::string::npos);
  EXPECT_EQ(mode, "replay");
}

}  // namespace
}  // namespace surround

#include "surround/common/param_check.hpp"

namespace surround {
namespace {

struct ToyParams {
  double gain = 1.0;  // [1]
  int rows = 5;
};
void visit(ToyParams& p, ParamCheck& c) {
  c.real("gain", p.gain, 0.0, 10.0);
  c.whole("rows", p.rows, 1, 20);
}

TEST(ParamCheck, LoaderAndValidatorShareOneListOfRanges) {
  ToyParams bad;
  bad.rows = 0;
  ParamCheck validator = ParamCheck::validating("toy");
  visit(bad, validator);
  ASSERT_FALSE(validator.status().ok());
  EXPECT_NE(validator.status().message().find("toy.rows = 0 is out of range: allowed [1, 20]"), std::string::npos)
      << validator.status().message();

  auto cfg = ConfigReader::from_string("toy:\n  gain: 11\n");
  ASSERT_TRUE(cfg.ok());
  ConfigReader section = cfg->section("toy");
  ToyParams loaded;
  ParamCheck loader = ParamCheck::reading(section);
  visit(loaded, loader);
  ASSERT_FALSE(loader.status().ok());
  EXPECT_NE(loader.status().message().find("toy.gain"), std::string::npos) << loader.status().message();
}

}  // namespace
}  // namespace surround
