// Small helpers the offline tools share: where the shipped default model is, and the --frames LIST
// syntax (a file with one 1-based frame number a line, or "1,11,21").
#pragma once

#include <set>
#include <string>

#include "surround/common/status.hpp"

namespace surround::tools {

constexpr const char* kDefaultModel = "hog_svm_vehicle.yml";

// The shipped default model: $SURROUND_MODELS/<name>, then models/ two levels above the executable
// (build/bin/ -> the repository), then the source tree's models/. The error says how to fix it.
Result<std::string> default_model_path(const char* argv0, const std::string& name = kDefaultModel);

// Frame numbers from a file (one a line, blank lines skipped) or from "1,11,21". Errors name the
// file or --frames, the entry and its text.
Result<std::set<int>> read_frame_list(const std::string& arg);

}  // namespace surround::tools
