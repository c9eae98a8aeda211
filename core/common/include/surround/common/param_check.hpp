// One list of a params struct's keys and ranges that serves both its loader (reading from a
// ConfigReader section) and its validate() (checking a struct already filled in code), so the
// two can never disagree:
//
//   void visit(MyParams& p, ParamCheck& c) { c.real("gain", p.gain, 0.0, 100.0); ... }
//   Status validate(const MyParams& p) { return validate_with_visit(p, "my", visit); }
//   Result<MyParams> load(ConfigReader s) { return load_with_visit<MyParams>(s, visit); }
#pragma once

#include <string>

#include "surround/common/config.hpp"
#include "surround/common/status.hpp"

namespace surround {

class ParamCheck {
 public:
  static ParamCheck reading(ConfigReader& section) { return ParamCheck(&section, ""); }
  // Errors name the key as "<prefix>.<key>".
  static ParamCheck validating(std::string prefix) { return ParamCheck(nullptr, std::move(prefix)); }

  void real(const char* key, double& value, double min, double max);
  void whole(const char* key, int& value, int min, int max);
  void flag(const char* key, bool& value);
  void fail(const char* key, const std::string& message);
  Status status() const { return reader_ ? reader_->status() : first_; }

 private:
  ParamCheck(ConfigReader* reader, std::string prefix) : reader_(reader), prefix_(std::move(prefix)) {}
  ConfigReader* reader_;  // null: validating
  std::string prefix_;
  Status first_;
};

// validate() from a visit function: checks a copy (visit takes the struct by reference); errors name
// "<prefix>.<key>".
template <class Params, class Visit>
Status validate_with_visit(Params params, const std::string& prefix, Visit&& visit) {
  ParamCheck check = ParamCheck::validating(prefix);
  visit(params, check);
  return check.status();
}

// The loader from a visit function: the defaults of Params, overridden by the keys of `section`.
template <class Params, class Visit>
Result<Params> load_with_visit(ConfigReader& section, Visit&& visit) {
  Params params;
  ParamCheck check = ParamCheck::reading(section);
  visit(params, check);
  SURROUND_RETURN_IF_ERROR(section.status());
  return params;
}

}  // namespace surround
