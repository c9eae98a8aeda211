#include "cli_args.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace surround::cli {
namespace {

// The shortest text of a range bound ("0.5", "100", "1e+06"), not std::to_string's "0.500000".
std::string bound_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

Result<Args> Args::parse(int argc, char** argv, const std::vector<OptionSpec>& specs) {
  Args args;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a.rfind("--", 0) != 0) return invalid_argument("unexpected argument '" + a + "' (options start with --; see --help)");
    std::string name = a.substr(2), value;
    bool inline_value = false;
    if (auto eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      inline_value = true;
    }
    const OptionSpec* spec = nullptr;
    for (const auto& s : specs) {
      if (s.name == name) spec = &s;
    }
    if (!spec) return invalid_argument("unknown option '--" + name + "' (see --help)");
    if (spec->takes_value && !inline_value) {
      if (i + 1 >= argc) return invalid_argument("option --" + name + " needs a value");
      value = argv[++i];
    }
    if (!spec->takes_value && inline_value) return invalid_argument("option --" + name + " takes no value");
    args.values_[name] = value;
  }
  return args;
}

std::optional<std::string> Args::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::get_or(const std::string& name, const std::string& fallback) const {
  return get(name).value_or(fallback);
}

Result<std::string> Args::require(const std::string& name) const {
  auto v = get(name);
  if (!v || v->empty()) return invalid_argument("--" + name + " is required (see --help)");
  return *v;
}

Result<double> Args::number_or(const std::string& name, double fallback, double min, double max) const {
  auto v = get(name);
  if (!v) return fallback;
  char* end = nullptr;
  const double d = std::strtod(v->c_str(), &end);
  if (v->empty() || *end != '\0' || !std::isfinite(d)) {
    return invalid_argument("--" + name + " must be a number, got '" + *v + "'");
  }
  if (d < min || d > max) {
    return invalid_argument("--" + name + " = " + *v + " is out of range [" + bound_text(min) + ", " +
                            bound_text(max) + "]");
  }
  return d;
}

Result<long long> Args::integer_or(const std::string& name, long long fallback, long long min, long long max) const {
  auto v = get(name);
  if (!v) return fallback;
  char* end = nullptr;
  const long long d = std::strtoll(v->c_str(), &end, 10);
  if (v->empty() || *end != '\0') return invalid_argument("--" + name + " must be a whole number, got '" + *v + "'");
  if (d < min || d > max) {
    return invalid_argument("--" + name + " = " + *v + " is out of range [" + std::to_string(min) + ", " +
                            std::to_string(max) + "]");
  }
  return d;
}

Result<std::vector<std::string>> Args::list_or(const std::string& name,
                                               const std::vector<std::string>& fallback) const {
  auto v = get(name);
  if (!v) return fallback;
  std::vector<std::string> items;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = v->find(',', start);
    items.push_back(v->substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (items.back().empty()) return invalid_argument("--" + name + " '" + *v + "' has an empty item (use a,b,c)");
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return items;
}

}  // namespace surround::cli
