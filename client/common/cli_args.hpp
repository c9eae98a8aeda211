// A small command-line parser for the Surround tools: --name VALUE or --name=VALUE, flags,
// and errors that say which option was wrong.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "surround/common/status.hpp"

namespace surround::cli {

struct OptionSpec {
  std::string name;         // without the leading "--"
  bool takes_value = true;  // false: a flag
};

class Args {
 public:
  // Parses argv[1..]; unknown options, missing values and positional arguments are errors.
  static Result<Args> parse(int argc, char** argv, const std::vector<OptionSpec>& specs);

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::optional<std::string> get(const std::string& name) const;
  std::string get_or(const std::string& name, const std::string& fallback) const;
  // A required option: error "--name is required".
  Result<std::string> require(const std::string& name) const;
  // Numbers within [min, max]; error names the option and the range.
  Result<double> number_or(const std::string& name, double fallback, double min, double max) const;
  Result<long long> integer_or(const std::string& name, long long fallback, long long min, long long max) const;
  // A comma-separated list ("a,b,c"); the fallback when absent. An empty list or an empty item
  // ("a,,b") is an error naming the option.
  Result<std::vector<std::string>> list_or(const std::string& name, const std::vector<std::string>& fallback) const;

 private:
  std::map<std::string, std::string> values_;
};

}  // namespace surround::cli
