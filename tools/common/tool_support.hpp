// Small helpers the offline tools share: where the shipped default model is, the --frames LIST
// syntax (a file with one 1-based frame number a line, or "1,11,21"), and strict number parsing
// for the tools whose flags are order-dependent (so not parsed by client/common's cli::Args).
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "surround/common/status.hpp"

namespace surround::tools {

constexpr const char* kDefaultModel = "hog_svm_vehicle.yml";

// The shipped default model: $SURROUND_MODELS/<name>, then models/ two levels above the executable
// (build/bin/ -> the repository), then the source tree's models/. The error says how to fix it.
Result<std::string> default_model_path(const char* argv0, const std::string& name = kDefaultModel);

// Frame numbers from a file (one a line, blank lines skipped) or from "1,11,21". Errors name the
// file or --frames, the entry and its text.
Result<std::set<int>> read_frame_list(const std::string& arg);

// The whole text as a finite number / a base-10 integer; nullopt for an empty text, trailing
// characters ("3x"), overflow, NaN or infinity.
std::optional<double> parse_double(const std::string& text);
std::optional<long> parse_long(const std::string& text);

// The non-empty items of text between separators ("a,,b" -> {"a", "b"}).
std::vector<std::string> split_nonempty(const std::string& text, char separator);

}  // namespace surround::tools
