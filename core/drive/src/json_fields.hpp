// Private: typed, validated access to the keys of one JSON record, and a JSON-lines file reader.
// Errors are thrown as RecordError inside this module only and turned into Status per line.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "surround/common/status.hpp"

namespace surround::drive::detail {

// What is wrong with one key of a record; never leaves the drive module.
struct RecordError {
  StatusCode code = StatusCode::kDataLoss;
  std::string key;      // dotted path inside the record, e.g. "objects[2].x"; empty = the whole record
  std::string message;  // e.g. "is NaN"
};

[[noreturn]] void fail(const std::string& key, const std::string& message, StatusCode code = StatusCode::kDataLoss);

// Replaces the bare tokens NaN, Infinity and -Infinity (which some JSON writers emit but JSON does
// not allow) outside strings by marker strings, so the value is reported by key rather than as a
// parse error.
std::string quote_non_finite_tokens(const std::string& line);

class JsonFields {
 public:
  // Keeps a reference to `object`: it must outlive this JsonFields.
  JsonFields(const nlohmann::json& object, std::string prefix);

  bool has(const std::string& key) const;
  double number(const std::string& key) const;  // required, finite
  std::optional<double> optional_number(const std::string& key) const;
  std::int64_t integer(const std::string& key) const;  // required whole number
  std::int64_t integer_or(const std::string& key, std::int64_t fallback) const;
  std::uint64_t unsigned_integer_or(const std::string& key, std::uint64_t fallback) const;
  std::string string(const std::string& key) const;
  std::string string_or(const std::string& key, const std::string& fallback) const;
  const nlohmann::json& array(const std::string& key) const;   // required array
  const nlohmann::json& object(const std::string& key) const;  // required object
  std::string key_path(const std::string& key) const { return prefix_ + key; }

 private:
  const nlohmann::json& required(const std::string& key) const;
  double to_number(const std::string& key, const nlohmann::json& v) const;
  std::int64_t to_integer(const std::string& key, const nlohmann::json& v) const;
  const nlohmann::json& object_;
  std::string prefix_;
};

// Calls `parse` for every non-blank line of `path` (blank lines are skipped), with its 1-based line
// number. A line that is not a JSON object, or any RecordError thrown by `parse`, stops the
// reading with "<display_name> line <n>: '<key>' <message>".
Status read_json_lines(const std::filesystem::path& path, const std::string& display_name,
                       const std::function<void(int line_number, const nlohmann::json& record)>& parse);

// Throws a RecordError on `key` when any number inside `value` is not finite (the writer's gate).
void require_finite(const nlohmann::json& value, const std::string& key = "");

// Checks that timestamps do not go backwards within one file.
class MonotonicClock {
 public:
  // Throws a RecordError (out of range) on "t_ns" when t goes backwards.
  void advance(std::int64_t t_ns);

 private:
  std::optional<std::int64_t> last_;
};

std::string format_double(double v);  // %.17g

}  // namespace surround::drive::detail
