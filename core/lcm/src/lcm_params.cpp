#include "surround/lcm/lcm_params.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace surround::lcm {

namespace {

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// One place for every range, used both by the loader and by validate().
struct Check {
  ConfigReader* reader;  // null: validate a struct
  Status first;
  void real(const char* key, double& v, double lo, double hi) {
    if (reader) {
      reader->read(key, v, lo, hi);
    } else if (first.ok() && !(std::isfinite(v) && v >= lo && v <= hi)) {
      first = invalid_argument(std::string("lcm.") + key + " = " + fmt(v) + " is out of range: allowed [" + fmt(lo) +
                               ", " + fmt(hi) + "]");
    }
  }
  void whole(const char* key, int& v, int lo, int hi) {
    if (reader) {
      reader->read(key, v, lo, hi);
    } else if (first.ok() && (v < lo || v > hi)) {
      first = invalid_argument(std::string("lcm.") + key + " = " + std::to_string(v) + " is out of range: allowed [" +
                               std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
  }
  void fail(const char* key, const std::string& message) {
    if (reader) {
      reader->fail(key, message);
    } else if (first.ok()) {
      first = invalid_argument(std::string("lcm.") + key + " " + message);
    }
  }
  Status status() const { return reader ? reader->status() : first; }
};

void visit(LcmParams& p, Check& c) {
  c.real("spatial_cost_gain", p.spatial_cost_gain, 0.0, 1e4);
  c.whole("search_cells", p.search_cells, 0, 50);
  c.real("preparation_time", p.preparation_time, 0.5, 20.0);
  c.real("ttc_threshold", p.ttc_threshold, 0.0, 60.0);
  c.real("safe_time_gap", p.safe_time_gap, 0.0, 5.0);
  c.real("min_gap", p.min_gap, 0.0, 50.0);
  c.real("safe_acceleration_gain", p.safe_acceleration_gain, 0.5, 10.0);
  c.real("max_acceleration", p.max_acceleration, 0.1, 10.0);
  c.real("min_closing_speed", p.min_closing_speed, 0.001, 5.0);
  c.real("infeasible_cost", p.infeasible_cost, 1.0, 1e9);
  c.real("max_valid_cost", p.max_valid_cost, 0.0, 1e9);
  c.real("ego_length", p.ego_length, 1.0, 30.0);
  c.real("ego_centre_z", p.ego_centre_z, -10.0, 10.0);
  if (!c.status().ok()) return;
  if (p.max_valid_cost >= p.infeasible_cost) {
    c.fail("max_valid_cost", "= " + fmt(p.max_valid_cost) + " must be below infeasible_cost = " +
                                 fmt(p.infeasible_cost) + " (else an infeasible manoeuvre could be valid)");
  }
}

}  // namespace

Status validate(const LcmParams& params) {
  LcmParams copy = params;
  Check c{nullptr, {}};
  visit(copy, c);
  return c.status();
}

Result<LcmParams> load_lcm_params(ConfigReader section) {
  LcmParams p;
  Check c{&section, {}};
  visit(p, c);
  SURROUND_RETURN_IF_ERROR(section.status());
  return p;
}

}  // namespace surround::lcm
