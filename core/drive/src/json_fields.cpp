#include "json_fields.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

namespace surround::drive::detail {
namespace {

// Marker strings for the non-finite tokens; \u0001 cannot occur in a legitimate value of this format.
constexpr const char* kNanMarker = "\x01NaN";
constexpr const char* kPositiveInfinityMarker = "\x01Infinity";
constexpr const char* kNegativeInfinityMarker = "\x01-Infinity";

bool is_identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::string describe(const nlohmann::json& v) {
  std::string s = v.dump();
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}

}  // namespace

void fail(const std::string& key, const std::string& message, StatusCode code) {
  throw RecordError{code, key, message};
}

std::string format_double(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string quote_non_finite_tokens(const std::string& line) {
  static const std::pair<const char*, const char*> kTokens[] = {
      {"-Infinity", "\"\\u0001-Infinity\""}, {"Infinity", "\"\\u0001Infinity\""}, {"NaN", "\"\\u0001NaN\""}};
  std::string out;
  out.reserve(line.size());
  bool in_string = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < line.size()) {
        out += line[++i];
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
      out += c;
      continue;
    }
    bool replaced = false;
    if (i == 0 || !is_identifier_char(line[i - 1])) {
      for (const auto& [token, marker] : kTokens) {
        const std::size_t n = std::char_traits<char>::length(token);
        if (line.compare(i, n, token) == 0 && (i + n == line.size() || !is_identifier_char(line[i + n]))) {
          out += marker;
          i += n - 1;
          replaced = true;
          break;
        }
      }
    }
    if (!replaced) out += c;
  }
  return out;
}

JsonFields::JsonFields(const nlohmann::json& object, std::string prefix) : object_(object), prefix_(std::move(prefix)) {
  if (!object_.is_object()) fail(prefix_.empty() ? "" : prefix_.substr(0, prefix_.size() - 1), "must be a JSON object");
}

bool JsonFields::has(const std::string& key) const { return object_.contains(key); }

const nlohmann::json& JsonFields::required(const std::string& key) const {
  auto it = object_.find(key);
  if (it == object_.end()) fail(key_path(key), "is missing (a required key)");
  return *it;
}

double JsonFields::to_number(const std::string& key, const nlohmann::json& v) const {
  if (v.is_string()) {
    const auto& s = v.get_ref<const std::string&>();
    if (s == kNanMarker) fail(key_path(key), "is NaN");
    if (s == kPositiveInfinityMarker || s == kNegativeInfinityMarker) fail(key_path(key), "is infinite");
  }
  if (v.is_null()) fail(key_path(key), "is null (a JSON writer's NaN?); expected a finite number");
  if (!v.is_number()) fail(key_path(key), "must be a number, got " + describe(v));
  const double d = v.get<double>();
  if (std::isnan(d)) fail(key_path(key), "is NaN");
  if (!std::isfinite(d)) fail(key_path(key), "is infinite");
  return d;
}

std::int64_t JsonFields::to_integer(const std::string& key, const nlohmann::json& v) const {
  if (v.is_number_unsigned()) {
    if (v.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
      fail(key_path(key), "= " + v.dump() + " is too large for a signed 64-bit integer");
    }
    return static_cast<std::int64_t>(v.get<std::uint64_t>());
  }
  if (v.is_number_integer()) return v.get<std::int64_t>();
  to_number(key, v);  // reports NaN, null, strings the same way as for numbers
  fail(key_path(key), "must be a whole number, got " + describe(v));
}

double JsonFields::number(const std::string& key) const { return to_number(key, required(key)); }

std::optional<double> JsonFields::optional_number(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return to_number(key, object_.at(key));
}

std::int64_t JsonFields::integer(const std::string& key) const { return to_integer(key, required(key)); }

std::int64_t JsonFields::integer_or(const std::string& key, std::int64_t fallback) const {
  return has(key) ? to_integer(key, object_.at(key)) : fallback;
}

std::uint64_t JsonFields::unsigned_integer_or(const std::string& key, std::uint64_t fallback) const {
  if (!has(key)) return fallback;
  const nlohmann::json& v = object_.at(key);
  if (v.is_number_unsigned()) return v.get<std::uint64_t>();
  const std::int64_t i = to_integer(key, v);
  if (i < 0) fail(key_path(key), "= " + std::to_string(i) + " must not be negative");
  return static_cast<std::uint64_t>(i);
}

std::string JsonFields::string(const std::string& key) const {
  const nlohmann::json& v = required(key);
  if (!v.is_string() || (!v.get_ref<const std::string&>().empty() && v.get_ref<const std::string&>()[0] == '\x01')) {
    fail(key_path(key), "must be a string, got " + describe(v));
  }
  return v.get<std::string>();
}

std::string JsonFields::string_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

const nlohmann::json& JsonFields::array(const std::string& key) const {
  const nlohmann::json& v = required(key);
  if (!v.is_array()) fail(key_path(key), "must be an array, got " + describe(v));
  return v;
}

const nlohmann::json& JsonFields::object(const std::string& key) const {
  const nlohmann::json& v = required(key);
  if (!v.is_object()) fail(key_path(key), "must be an object, got " + describe(v));
  return v;
}

Status read_json_lines(const std::filesystem::path& path, const std::string& display_name,
                       const std::function<void(int, const nlohmann::json&)>& parse) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return not_found(display_name + " cannot be opened");
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const bool ends_with_newline = !in.eof();
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const std::string where = display_name + " line " + std::to_string(line_number);
    nlohmann::json record = nlohmann::json::parse(quote_non_finite_tokens(line), nullptr, /*allow_exceptions=*/false);
    if (record.is_discarded()) {
      if (!ends_with_newline) {
        return data_loss(where +
                         ": truncated (the file ends mid-record, without a newline); "
                         "remove the incomplete last line or re-record");
      }
      return data_loss(where + ": not valid JSON");
    }
    if (!record.is_object()) return data_loss(where + ": must be a JSON object, one record per line");
    try {
      parse(line_number, record);
    } catch (const RecordError& e) {
      return {e.code, where + ": " + (e.key.empty() ? "" : "'" + e.key + "' ") + e.message};
    } catch (const nlohmann::json::exception& e) {
      return data_loss(where + ": " + e.what());
    }
  }
  if (in.bad()) return data_loss(display_name + ": read error after line " + std::to_string(line_number));
  return Status::ok_status();
}

void require_finite(const nlohmann::json& value, const std::string& key) {
  if (value.is_number_float()) {
    const double d = value.get<double>();
    if (std::isnan(d)) fail(key, "is NaN");
    if (!std::isfinite(d)) fail(key, "is infinite");
  } else if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it) {
      require_finite(it.value(), key.empty() ? it.key() : key + "." + it.key());
    }
  } else if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i) require_finite(value[i], key + "[" + std::to_string(i) + "]");
  }
}

void MonotonicClock::advance(std::int64_t t_ns) {
  if (last_ && t_ns < *last_) {
    fail("t_ns",
         "= " + std::to_string(t_ns) + " goes backwards (the previous record has " + std::to_string(*last_) +
             "); timestamps must be non-decreasing within a file",
         StatusCode::kOutOfRange);
  }
  last_ = t_ns;
}

}  // namespace surround::drive::detail
