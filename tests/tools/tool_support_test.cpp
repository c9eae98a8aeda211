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

}  // namespace
}  // namespace surround::tools
