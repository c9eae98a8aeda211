// The offline tools' shared helpers (tools/common): the --frames LIST syntax.
#include "tool_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace surround::tools {
namespace {

TEST(FrameList, ReadsACommaListAndAFileWithOneNumberALine) {
  auto list = read_frame_list("1,11, 21");
  ASSERT_TRUE(list.ok()) << list.status().message();
  EXPECT_EQ(*list, (std::set<int>{1, 11, 21}));
  const auto path = std::filesystem::temp_directory_path() / "surround_tool_support_frames.txt";
  {
    std::ofstream out(path);
    out << "5\n\n7\r\n";
  }
  auto file = read_frame_list(path.string());
  ASSERT_TRUE(file.ok()) << file.status().message();
  EXPECT_EQ(*file, (std::set<int>{5, 7}));
  std::filesystem::remove(path);
}

TEST(FrameList, ALongListIsAListNotAFileNameTooLong) {
  std::string text;
  for (int f = 1; f <= 2000; ++f) text += (f > 1 ? "," : "") + std::to_string(f);
  auto list = read_frame_list(text);
  ASSERT_TRUE(list.ok()) << list.status().message();
  EXPECT_EQ(list->size(), 2000u);
}

TEST(FrameList, BadEntriesAndMissingFilesAreNamed) {
  auto zero = read_frame_list("1,0,3");
  ASSERT_FALSE(zero.ok());
  EXPECT_NE(zero.status().message().find("'0'"), std::string::npos) << zero.status().message();
  auto missing = read_frame_list("/no/such/frames.txt");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("/no/such/frames.txt"), std::string::npos);
  EXPECT_FALSE(read_frame_list(",,").ok());
}

TEST(NumberParsing, AcceptsOnlyAWholeFiniteNumber) {
  EXPECT_EQ(parse_double("0.25"), 0.25);
  EXPECT_EQ(parse_double("-3e2"), -300.0);
  EXPECT_FALSE(parse_double("").has_value());
  EXPECT_FALSE(parse_double("1.5x").has_value());
  EXPECT_FALSE(parse_double("nan").has_value());
  EXPECT_FALSE(parse_double("inf").has_value());
  EXPECT_FALSE(parse_double("1e999").has_value());
  EXPECT_EQ(parse_long("42"), 42);
  EXPECT_EQ(parse_long("-7"), -7);
  EXPECT_FALSE(parse_long("4.2").has_value());
  EXPECT_FALSE(parse_long("12 ").has_value());
  EXPECT_FALSE(parse_long("99999999999999999999999").has_value());
}

TEST(SplitNonempty, DropsEmptyItemsAndKeepsOrder) {
  EXPECT_EQ(split_nonempty("24x18", 'x'), (std::vector<std::string>{"24", "18"}));
  EXPECT_EQ(split_nonempty("b,,a,", ','), (std::vector<std::string>{"b", "a"}));
  EXPECT_TRUE(split_nonempty("", ',').empty());
}

}  // namespace
}  // namespace surround::tools
