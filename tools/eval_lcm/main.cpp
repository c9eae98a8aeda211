// surround-eval-lcm: proves the lane change / merge recommender safe (or not) on simulated traffic.
//
//   surround-eval-lcm --scenarios 3 --seed 1 --out /tmp/lcm.json --histogram /tmp/lcm.png
#include <algorithm>
#include <fstream>
#include <iostream>
#include <string>

#include "cli_args.hpp"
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
    "                                default 250; 0 = the default sensors only\n"
    "  --judge-lanes index|overlap   which vehicles the judge, the oracle and the baselines count in a lane:\n"
    "                                overlap (default) = the body overlaps the lane; index = the simulator's\n"
    "                                lane index (switches at a change's decision, before any lateral motion)\n"
    "  --lcm-config FILE.yaml        the recommender's LcmParams (the lcm: section, as deploy/config/lcm.yaml)\n"
    "  --lcm-safe-time-gap SEC       recommender's t_s (LcmParams::safe_time_gap), default 1\n"
    "  --lcm-min-gap M               recommender's min_gap [m], default 2\n"
    "  --lcm-ttc-threshold SEC       recommender's tau [s], default 5\n"
    "  --explain-misses              attribute every missed opportunity to the recommender's checks (each\n"
    "                                left out in turn, then in pairs) on the tracked map and on a map of the\n"
    "                                ground-truth vehicles: JSON \"miss_attribution\" per class\n"
    "  --help\n";

int fail(const std::string& m) {
  std::cerr << "surround-eval-lcm: " << m << "\n";
  return 2;
}

const std::vector<std::string> kClasses{"merge", "free-flow", "dense", "urban"};

}  // namespace

int main(int argc, char** argv) {
  auto args = cli::Args::parse(argc, argv,
                               {{"scenarios"}, {"seed"}, {"out"}, {"histogram"}, {"duration-per-scenario"},
                                {"threads"}, {"classes"}, {"density-scale"}, {"long-range-radar"}, {"lcm-config"},
                                {"lcm-safe-time-gap"}, {"lcm-min-gap"}, {"lcm-ttc-threshold"}, {"judge-lanes"}, {"explain-misses", false},
                                {"help", false}});
  if (!args.ok()) return fail(args.status().message());
  if (args->has("help")) {
    std::cout << kUsage;
    return 0;
  }
  auto scenarios = args->integer_or("scenarios", -1, 1, 100000);
  auto seed = args->integer_or("seed", -1, 0, 9000000000000000LL);
  auto out = args->require("out");
  auto classes = args->list_or("classes", kClasses);
  lcm_eval::EvalParams params;
  // The recommender's parameters as the server reads them (deploy/config/lcm.yaml); the --lcm-*
  // flags below override single keys.
  if (auto file = args->get("lcm-config")) {
    auto cfg = ConfigReader::from_file(*file);
    if (!cfg.ok()) return fail("--lcm-config: " + cfg.status().message());
    auto loaded = lcm::load_lcm_params(cfg->section("lcm"));
    if (!loaded.ok()) return fail("--lcm-config '" + *file + "': " + loaded.status().message());
    if (const Status s = cfg->finish(); !s.ok()) return fail("--lcm-config '" + *file + "': " + s.message());
    params.lcm = *loaded;
  }
  if (auto lanes = args->get("judge-lanes")) {
    auto rule = lcm_eval::parse_judge_lanes(*lanes);
    if (!rule.ok()) return fail("--judge-lanes: unknown value '" + *lanes + "' (use index or overlap)");
    params.safety.lanes = *rule;
  }
  auto duration = args->number_or("duration-per-scenario", params.duration, 1, 3600);
  auto threads = args->integer_or("threads", params.threads, 1, 256);
  auto density = args->number_or("density-scale", params.density_scale, 0, 3);
  auto radar = args->number_or("long-range-radar", params.long_range_radar_range, 0, 500);
  auto gap = args->number_or("lcm-safe-time-gap", params.lcm.safe_time_gap, 0, 10);
  auto min_gap = args->number_or("lcm-min-gap", params.lcm.min_gap, 0, 100);
  auto ttc = args->number_or("lcm-ttc-threshold", params.lcm.ttc_threshold, 0.1, 60);
  for (const Status& s : {scenarios.status(), seed.status(), out.status(), classes.status(), duration.status(),
                          threads.status(), density.status(), radar.status(), gap.status(), min_gap.status(),
                          ttc.status()}) {
    if (!s.ok()) return fail(s.message());
  }
  if (*scenarios < 0) return fail("--scenarios N is required (see --help)");
  if (*seed < 0) return fail("--seed S is required (see --help)");
  for (const std::string& c : *classes) {
    if (std::find(kClasses.begin(), kClasses.end(), c) == kClasses.end()) {
      return fail("--classes: unknown class '" + c + "' (use merge, free-flow, dense, urban)");
    }
  }
  if (*radar != 0 && *radar < 20) return fail("--long-range-radar must be 0 (none) or a range in [20, 500] m");
  params.explain_misses = args->has("explain-misses");
  params.duration = *duration;
  params.threads = static_cast<int>(*threads);
  params.density_scale = *density;
  params.long_range_radar_range = *radar;
  params.lcm.safe_time_gap = *gap;
  params.lcm.min_gap = *min_gap;
  params.lcm.ttc_threshold = *ttc;
  if (params.warmup >= params.duration) return fail("--duration-per-scenario must exceed the 2 s warm-up");
  if (const Status s = lcm_eval::validate(params); !s.ok()) return fail(s.message());
  {
    std::ofstream probe(*out, std::ios::app);
    if (!probe) return fail("cannot write --out '" + *out + "': check the folder exists");
  }
  auto result = lcm_eval::run_classes(*classes, static_cast<int>(*scenarios), static_cast<std::uint64_t>(*seed), params);
  if (!result.ok()) return fail(result.status().message());
  const std::string json = lcm_eval::to_json(*result, static_cast<int>(*scenarios), static_cast<std::uint64_t>(*seed), params);
  std::ofstream file(*out, std::ios::trunc);
  file << json;
  if (!file) return fail("cannot write --out '" + *out + "'");
  if (auto histogram = args->get("histogram")) {
    if (const Status s = lcm_eval::write_histogram(*result, *histogram); !s.ok()) return fail(s.message());
  }
  std::cout << json;
  return 0;
}
