// The tools' command-line parser (client/common/cli_args): values, flags, ranges, lists, errors.
#include "cli_args.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace surround::cli {
namespace {

Result<Args> parse(std::vector<std::string> words, const std::vector<OptionSpec>& specs) {
  std::vector<char*> argv{const_cast<char*>("tool")};
  for (auto& w : words) argv.push_back(w.data());
  return Args::parse(static_cast<int>(argv.size()), argv.data(), specs);
}

const std::vector<OptionSpec> kSpecs = {{"out"}, {"rate"}, {"count"}, {"classes"}, {"quick", false}};

TEST(CliArgs, ReadsSeparateAndInlineValuesAndFlags) {
  auto args = parse({"--out", "a.json", "--rate=0.5", "--quick"}, kSpecs);
  ASSERT_TRUE(args.ok()) << args.status().message();
  EXPECT_EQ(args->get_or("out", ""), "a.json");
  EXPECT_DOUBLE_EQ(*args->number_or("rate", 1.0, 0.0, 1.0), 0.5);
  EXPECT_TRUE(args->has("quick"));
  EXPECT_FALSE(args->has("count"));
  EXPECT_EQ(*args->integer_or("count", 7, 0, 10), 7);
}

TEST(CliArgs, UnknownOptionsMissingValuesAndPositionalsAreErrorsThatNameThem) {
  auto unknown = parse({"--bogus", "1"}, kSpecs);
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.status().message().find("--bogus"), std::string::npos);
  auto missing = parse({"--out"}, kSpecs);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("--out needs a value"), std::string::npos);
  auto positional = parse({"file.txt"}, kSpecs);
  ASSERT_FALSE(positional.ok());
  EXPECT_NE(positional.status().message().find("file.txt"), std::string::npos);
  auto flag_with_value = parse({"--quick=yes"}, kSpecs);
  EXPECT_FALSE(flag_with_value.ok());
}

TEST(CliArgs, NumbersOutOfRangeOrNotNumbersSayWhichAndTheRange) {
  auto args = parse({"--rate", "1.5", "--count", "2.5"}, kSpecs);
  ASSERT_TRUE(args.ok());
  auto rate = args->number_or("rate", 0.0, 0.0, 1.0);
  ASSERT_FALSE(rate.ok());
  EXPECT_NE(rate.status().message().find("--rate = 1.5 is out of range [0, 1]"), std::string::npos)
      << rate.status().message();
  auto count = args->integer_or("count", 0, 0, 10);
  ASSERT_FALSE(count.ok());
  EXPECT_NE(count.status().message().find("whole number"), std::string::npos);
  auto nan = parse({"--rate", "nan"}, kSpecs);
  ASSERT_TRUE(nan.ok());
  EXPECT_FALSE(nan->number_or("rate", 0.0, -1e9, 1e9).ok());
}

TEST(CliArgs, ListsSplitOnCommasAndRejectEmptyItems) {
  auto args = parse({"--classes", "merge,urban"}, kSpecs);
  ASSERT_TRUE(args.ok());
  EXPECT_EQ(*args->list_or("classes", {}), (std::vector<std::string>{"merge", "urban"}));
  EXPECT_EQ(*args->list_or("out", {"x"}), (std::vector<std::string>{"x"}));
  auto empty_item = parse({"--classes", "merge,,urban"}, kSpecs);
  ASSERT_TRUE(empty_item.ok());
  auto list = empty_item->list_or("classes", {});
  ASSERT_FALSE(list.ok());
  EXPECT_NE(list.status().message().find("--classes"), std::string::npos);
  auto empty = parse({"--classes="}, kSpecs);
  ASSERT_TRUE(empty.ok());
  EXPECT_FALSE(empty->list_or("classes", {}).ok());
}

TEST(CliArgs, RequireNamesTheMissingOption) {
  auto args = parse({}, kSpecs);
  ASSERT_TRUE(args.ok());
  auto out = args->require("out");
  ASSERT_FALSE(out.ok());
  EXPECT_NE(out.status().message().find("--out is required"), std::string::npos);
}

}  // namespace
}  // namespace surround::cli
