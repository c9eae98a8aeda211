#include "surround/common/status.hpp"

#include <gtest/gtest.h>

namespace surround {
namespace {

Result<int> parse_positive(int v) {
  if (v <= 0) return invalid_argument("value must be positive, got " + std::to_string(v));
  return v;
}

Status chain(int v) {
  auto r = parse_positive(v);
  SURROUND_RETURN_IF_ERROR(r.status());
  return Status::ok_status();
}

TEST(Status, ResultCarriesValueOrError) {
  auto good = parse_positive(3);
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(*good, 3);
  auto bad = parse_positive(-1);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(bad.status().message().find("-1"), std::string::npos);
}

TEST(Status, ReturnIfErrorPropagatesAndContextPrefixes) {
  EXPECT_TRUE(chain(1).ok());
  Status s = chain(0).with_context("reading can.jsonl line 4");
  EXPECT_EQ(s.to_string(), "INVALID_ARGUMENT: reading can.jsonl line 4: value must be positive, got 0");
}

}  // namespace
}  // namespace surround
