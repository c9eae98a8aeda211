#include "surround/common/param_check.hpp"

#include <cmath>
#include <sstream>

namespace surround {

namespace {
std::string format_number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}
}  // namespace

void ParamCheck::real(const char* key, double& value, double min, double max) {
  if (reader_) {
    reader_->read(key, value, min, max);
  } else if (first_.ok() && !(std::isfinite(value) && value >= min && value <= max)) {
    first_ = invalid_argument(prefix_ + "." + key + " = " + format_number(value) + " is out of range: allowed [" +
                              format_number(min) + ", " + format_number(max) + "]");
  }
}

void ParamCheck::whole(const char* key, int& value, int min, int max) {
  if (reader_) {
    reader_->read(key, value, min, max);
  } else if (first_.ok() && (value < min || value > max)) {
    first_ = invalid_argument(prefix_ + "." + key + " = " + std::to_string(value) + " is out of range: allowed [" +
                              std::to_string(min) + ", " + std::to_string(max) + "]");
  }
}

void ParamCheck::flag(const char* key, bool& value) {
  if (reader_) reader_->read(key, value);
}

void ParamCheck::fail(const char* key, const std::string& message) {
  if (reader_) {
    reader_->fail(key, message);
  } else if (first_.ok()) {
    first_ = invalid_argument(prefix_ + "." + key + " " + message);
  }
}

}  // namespace surround
