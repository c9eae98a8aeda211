// Where tests find the real data sets: $SURROUND_DATA, else ../shared/data beside the repository
// root. Tests that need a set check for it and GTEST_SKIP with a message naming the path.
#pragma once

#include <cstdlib>
#include <filesystem>

namespace surround::test_support {

inline std::filesystem::path real_data_dir() {
  if (const char* env = std::getenv("SURROUND_DATA"); env && *env) return env;
  return std::filesystem::path(SURROUND_SOURCE_DIR) / ".." / "shared" / "data";
}

}  // namespace surround::test_support
