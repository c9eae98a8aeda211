#include "tool_support.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;

namespace surround::tools {

std::optional<double> parse_double(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (errno != 0 || end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<long> parse_long(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (errno != 0 || end != text.c_str() + text.size()) return std::nullopt;
  return v;
}

std::vector<std::string> split_nonempty(const std::string& text, char separator) {
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, separator)) {
    if (!item.empty()) items.push_back(item);
  }
  return items;
}

Result<std::string> default_model_path(const char* argv0, const std::string& name) {
  std::vector<fs::path> tried;
  if (const char* env = std::getenv("SURROUND_MODELS"); env && *env) {
    const fs::path p = fs::path(env) / name;
    if (fs::is_regular_file(p)) return p.string();
    return not_found("no default model " + p.string() + " (SURROUND_MODELS is set to '" + env +
                     "'; unset it or give --model FILE)");
  }
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) exe = fs::absolute(argv0, ec);
  if (!exe.empty()) tried.push_back(exe.parent_path().parent_path().parent_path() / "models" / name);
#ifdef SURROUND_MODELS_DIR
  tried.push_back(fs::path(SURROUND_MODELS_DIR) / name);
#endif
  std::string list;
  for (const auto& p : tried) {
    if (fs::is_regular_file(p)) return p.lexically_normal().string();
    list += (list.empty() ? "" : ", ") + p.lexically_normal().string();
  }
  return not_found("no --model given and the default model is not at " + list +
                   " (set SURROUND_MODELS to the folder holding " + name + ", or give --model FILE)");
}

Result<std::set<int>> read_frame_list(const std::string& arg) {
  std::string text;
  std::string origin = "--frames";
  std::error_code ec;  // a long list is no valid file name: the non-throwing check says "no file"
  if (fs::is_regular_file(arg, ec)) {
    std::ifstream in(arg);
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
    origin = arg;
  } else if (arg.find_first_not_of("0123456789, ") == std::string::npos) {
    text = arg;
  } else {
    return not_found("--frames: no file '" + arg + "' (give a file or a list like 1,11,21)");
  }
  std::replace(text.begin(), text.end(), ',', '\n');
  std::set<int> frames;
  std::istringstream lines(text);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    ++n;
    line.erase(0, line.find_first_not_of(" \t\r"));
    line.erase(line.find_last_not_of(" \t\r") + 1);
    if (line.empty()) continue;
    const auto v = parse_long(line);
    if (!v || *v < 1 || *v > 100000000) {
      return invalid_argument(origin + " entry " + std::to_string(n) + ": '" + line + "' is not a frame number >= 1");
    }
    frames.insert(static_cast<int>(*v));
  }
  if (frames.empty()) return invalid_argument(origin + " lists no frames");
  return frames;
}

}  // namespace surround::tools
