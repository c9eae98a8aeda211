#include <gtest/gtest.h>

#include "server_config.hpp"

namespace surround::server {
namespace {

TEST(ServerConfig, DefaultsAreValidAndFitARawFullHdFrame) {
  auto config = server_config_from_yaml("{}", "test");
  ASSERT_TRUE(config.ok()) << config.status().to_string();
  EXPECT_GE(config->server.max_message_bytes, 1920 * 1080 * 3);
}

TEST(ServerConfig, TheShippedConfigFileLoads) {
  auto config = load_server_config(std::string(SURROUND_SOURCE_DIR) + "/deploy/config/server.yaml");
  ASSERT_TRUE(config.ok()) << config.status().to_string();
}

TEST(ServerConfig, TheFusionSectionIsReadAndItsBadKeysAreNamed) {
  auto shipped = load_server_config(std::string(SURROUND_SOURCE_DIR) + "/deploy/config/server.yaml");
  ASSERT_TRUE(shipped.ok()) << shipped.status().to_string();
  EXPECT_TRUE(shipped->pipeline.fusion.enable_fusion);
  auto set = server_config_from_yaml("fusion:\n  gate_lateral: 2.25\n", "x.yaml");
  ASSERT_TRUE(set.ok()) << set.status().to_string();
  EXPECT_DOUBLE_EQ(set->pipeline.fusion.gate_lateral, 2.25);
  auto bad = server_config_from_yaml("fusion:\n  gate_lateral: 99\n", "x.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("fusion.gate_lateral"), std::string::npos) << bad.status().message();
  auto typo = server_config_from_yaml("fusion:\n  gate_lateal: 2\n", "x.yaml");
  ASSERT_FALSE(typo.ok());
  EXPECT_NE(typo.status().message().find("fusion.gate_lateal"), std::string::npos) << typo.status().message();
}

TEST(ServerConfig, OutOfRangeValueNamesTheKeyAndRange) {
  auto config = server_config_from_yaml("server:\n  worker_threads: 0\n", "x.yaml");
  ASSERT_FALSE(config.ok());
  EXPECT_NE(config.status().message().find("server.worker_threads"), std::string::npos) << config.status().message();
  EXPECT_NE(config.status().message().find("[1, 256]"), std::string::npos) << config.status().message();
}

TEST(ServerConfig, UnknownKeyIsAnError) {
  auto config = server_config_from_yaml("server:\n  listne: \"0.0.0.0:1\"\n", "x.yaml");
  ASSERT_FALSE(config.ok());
  EXPECT_NE(config.status().message().find("server.listne"), std::string::npos) << config.status().message();
}

TEST(ServerCommandLine, FlagsOverrideTheFileAndBadFlagsAreNamed) {
  auto cl = parse_server_command_line({"--listen", "127.0.0.1:0", "--threads=3"}, "");
  ASSERT_TRUE(cl.ok()) << cl.status().to_string();
  EXPECT_EQ(cl->config.server.listen, "127.0.0.1:0");
  EXPECT_EQ(cl->config.server.worker_threads, 3);

  auto unknown = parse_server_command_line({"--lisen", "x"}, "");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.status().message().find("--lisen"), std::string::npos);

  auto range = parse_server_command_line({"--threads", "0"}, "");
  ASSERT_FALSE(range.ok());
  EXPECT_NE(range.status().message().find("--threads"), std::string::npos) << range.status().message();

  auto missing = parse_server_command_line({"--listen"}, "");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("needs a value"), std::string::npos);

  auto help = parse_server_command_line({"--help"}, "");
  ASSERT_TRUE(help.ok());
  EXPECT_TRUE(help->help);
}

}  // namespace
}  // namespace surround::server
