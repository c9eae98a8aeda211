// One list of a params struct's keys and ranges that serves both its loader (reading from a
// ConfigReader section) and its validate() (checking a struct already filled in code), so the
// two can never disagree:
//
//   void visit(MyParams& p, ParamCheck& c) { c.real("gain", p.gain, 0.0, 100.0); ... }
//   Status validate(MyParams p) { auto c = ParamCheck::validating("my"); visit(p, c); return c.status(); }
//   Result<MyParams> load(ConfigReader s) { MyParams p; auto c = ParamCheck::reading(s); visit(p, c); ... }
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

}  // namespace surround
