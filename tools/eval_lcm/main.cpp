// surround-eval-lcm: proves the lane change / merge recommender safe (or not) on simulated traffic.
//
//   surround-eval-lcm --scenarios 3 --seed 1 --out /tmp/lcm.json --histogram /tmp/lcm.png
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include "surround/common/config.hpp"
#include "surround/lcm/lcm_params.hpp"
#include "surround/lcm_eval/evaluation.hpp"

using namespace surround;

namespace {

constexpr const char* kUsage =
    "usage: surround-eval-lcm --scenarios N --seed S --out FILE.json [options]\n"
    "  --scenarios N                 seeded scenarios per class (merge, free-flow, dense, urban), >= 1\n"
    "  --seed S                      first seed (scenario i uses S + i), >= 0\n"
    "  --out FILE.json               the report\n"
    "  --histogram FILE.png          histogram of recommended accelerations per class\n"
    "  --duration-per-scenario SEC   simulated seconds per scenario, default 60, (1, 3600]\n"
    "  --threads N                   scenarios in parallel, default 2\n"
    "  --classes a,b                 subset of merge,free-flow,dense,urban\n"
    "  --density-scale X             traffic density relative to each class's preset, default 0.35, [0, 3]\n"
    "  --long-range-radar M          reach of the added forward and backward long-range radars [m],\n"
    "                                default 200; 0 = the default sensors only\n"
    "  --lcm-config FILE.yaml        the recommender's LcmParams (the lcm: section, as deploy/config/lcm.yaml)\n"
    "  --lcm-safe-time-gap SEC       recommender's t_s (LcmParams::safe_time_gap), default 1\n"
    "  --lcm-min-gap M               recommender's min_gap [m], default 2\n"
    "  --lcm-ttc-threshold SEC       recommender's tau [s], default 5\n"
    "  --help\n";

int fail(const std::string& m) {
  std::cerr << "surround-eval-lcm: " << m << "\n";
  return 2;
}

bool parse_double(const std::string& s, double& out) {
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return !s.empty() && end && *end == '\0' && std::isfinite(out);
}

}  // namespace

int main(int argc, char** argv) {
  int scenarios = -1;
  long long seed = -1;
  std::string out, histogram;
  std::vector<std::string> classes{"merge", "free-flow", "dense", "urban"};
  lcm_eval::EvalParams params;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      std::cout << kUsage;
      return 0;
    }
    if (i + 1 >= argc) return fail(flag + " needs a value (see --help)");
    const std::string value = argv[++i];
    double v = 0.0;
    auto number = [&](double lo, double hi) {
      if (!parse_double(value, v) || v < lo || v > hi) {
        std::cerr << "surround-eval-lcm: " << flag << " '" << value << "' must be a number in [" << lo << ", " << hi
                  << "]\n";
        return false;
      }
      return true;
    };
    if (flag == "--scenarios") {
      if (!parse_double(value, v) || v < 1 || v > 100000 || v != std::floor(v)) return fail("--scenarios must be a whole number >= 1");
      scenarios = static_cast<int>(v);
    } else if (flag == "--seed") {
      if (!parse_double(value, v) || v < 0 || v > 9e15 || v != std::floor(v)) return fail("--seed must be a whole number >= 0");
      seed = static_cast<long long>(v);
    } else if (flag == "--out") {
      out = value;
    } else if (flag == "--histogram") {
      histogram = value;
    } else if (flag == "--duration-per-scenario") {
      if (!number(1, 3600)) return 2;
      params.duration = v;
    } else if (flag == "--threads") {
      if (!parse_double(value, v) || v < 1 || v > 256 || v != std::floor(v)) return fail("--threads must be a whole number in [1, 256]");
      params.threads = static_cast<int>(v);
    } else if (flag == "--density-scale") {
      if (!number(0, 3)) return 2;
      params.density_scale = v;
    } else if (flag == "--long-range-radar") {
      if (!number(0, 500) || (v != 0 && v < 20)) return fail("--long-range-radar must be 0 (none) or a range in [20, 500] m");
      params.long_range_radar_range = v;
    } else if (flag == "--classes") {
      classes.clear();
      std::size_t start = 0;
      while (start <= value.size()) {
        const std::size_t comma = value.find(',', start);
        const std::string c = value.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (c != "merge" && c != "free-flow" && c != "dense" && c != "urban") {
          return fail("--classes: unknown class '" + c + "' (use merge, free-flow, dense, urban)");
        }
        classes.push_back(c);
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
    } else if (flag == "--lcm-config") {
      // The recommender's parameters as the server reads them (deploy/config/lcm.yaml); the
      // --lcm-* flags below override single keys.
      auto cfg = ConfigReader::from_file(value);
      if (!cfg.ok()) return fail("--lcm-config: " + cfg.status().message());
      auto loaded = lcm::load_lcm_params(cfg->section("lcm"));
      if (!loaded.ok()) return fail("--lcm-config '" + value + "': " + loaded.status().message());
      if (const Status s = cfg->finish(); !s.ok()) return fail("--lcm-config '" + value + "': " + s.message());
      params.lcm = *loaded;
    } else if (flag == "--lcm-safe-time-gap") {
      if (!number(0, 10)) return 2;
      params.lcm.safe_time_gap = v;
    } else if (flag == "--lcm-min-gap") {
      if (!number(0, 100)) return 2;
      params.lcm.min_gap = v;
    } else if (flag == "--lcm-ttc-threshold") {
      if (!number(0.1, 60)) return 2;
      params.lcm.ttc_threshold = v;
    } else {
      return fail("unknown flag '" + flag + "' (see --help)");
    }
  }
  if (scenarios < 0) return fail("--scenarios N is required (see --help)");
  if (seed < 0) return fail("--seed S is required (see --help)");
  if (out.empty()) return fail("--out FILE.json is required (see --help)");
  if (params.warmup >= params.duration) return fail("--duration-per-scenario must exceed the 2 s warm-up");
  if (const Status s = lcm_eval::validate(params); !s.ok()) return fail(s.message());
  {
    std::ofstream probe(out, std::ios::app);
    if (!probe) return fail("cannot write --out '" + out + "': check the folder exists");
  }
  auto result = lcm_eval::run_classes(classes, scenarios, static_cast<std::uint64_t>(seed), params);
  if (!result.ok()) return fail(result.status().message());
  const std::string json = lcm_eval::to_json(*result, scenarios, static_cast<std::uint64_t>(seed), params);
  std::ofstream file(out, std::ios::trunc);
  file << json;
  if (!file) return fail("cannot write --out '" + out + "'");
  if (!histogram.empty()) {
    if (const Status s = lcm_eval::write_histogram(*result, histogram); !s.ok()) return fail(s.message());
  }
  std::cout << json;
  return 0;
}
