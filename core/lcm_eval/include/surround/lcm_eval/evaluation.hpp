// surround-eval-lcm's evaluation: seeded scenarios per traffic class run through the object-level
// path (sensor models -> tracker -> drivability map -> recommender); every valid recommendation is
// executed in a fork of the simulator and judged on ground truth; an oracle tries a grid of
// manoeuvres to count the opportunities the system missed. The same for two baselines.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "surround/common/status.hpp"
#include "surround/lcm/lcm_params.hpp"
#include "surround/lcm/recommender.hpp"
#include "surround/lcm_eval/baselines.hpp"
#include "surround/lcm_eval/manoeuvre.hpp"

namespace surround::lcm_eval {

struct EvalParams {
  double duration = 60.0;          // [s] per scenario, (0, 3600]
  double warmup = 2.0;             // [s] before the first decision (tracks confirm, P(D) settles)
  double decision_period = 0.1;    // [s] recommender and baselines, 10 Hz
  double oracle_period = 1.0;      // [s] the oracle's grid search
  std::vector<double> oracle_accelerations{0.0, -1.0, 1.0, -2.0, 2.0};  // [m/s^2] |a| <= 2
  std::vector<double> oracle_timings{0.0, 1.0, 2.0, 3.5, 5.0};          // [s] <= 5
  double constant_band = 0.1;      // [m/s^2] |a| below this counts as constant speed
  int threads = 2;                 // scenarios run in parallel
  // RSS at highway speed needs 90-150 m of clear target lane ahead and behind, more than the default
  // sensors reach (front lidar 100 m, rear radars 80 m). The evaluated vehicle adds a long-range
  // radar looking forward and one looking backward (ACC-class, narrow beam); the recommender's
  // observed ranges are set to their reach minus long_range_radar_margin. 0 = default sensors only.
  double long_range_radar_range = 250.0;  // [m]
  // Traffic density of every class relative to its simulator preset (1 = the preset's density,
  // 15-36 vehicles/km/lane, at which RSS-safe gaps almost never occur). See docs/lcm_eval.md.
  double density_scale = 0.35;
  double long_range_radar_margin = 10.0;  // [m]
  // Attribute every missed (and robust-missed) opportunity to the recommender's checks
  // (lcm::explain_invalid), on the tracked map and on a second map fed the ground-truth vehicles
  // (perfect tracking). JSON "miss_attribution"; the other figures do not change.
  bool explain_misses = false;
  SafetyParams safety;
  lcm::LcmParams lcm;
  MobilBaselineParams mobil;
  TimeGapBaselineParams time_gap;
};

Status validate(const EvalParams& params);

// Counts for one decision maker (the recommender or a baseline) over some scenarios.
struct SystemStats {
  std::int64_t decisions = 0;        // side x decision step
  std::int64_t recommendations = 0;  // valid ones
  std::int64_t unsafe = 0;           // collision or RSS violation
  std::int64_t collisions = 0;
  std::int64_t rss_violations = 0;
  std::int64_t illegal = 0;          // the change started across a solid boundary (not counted unsafe)
  std::int64_t not_executed = 0;     // the target lane did not exist when the change was commanded
  std::int64_t opportunities = 0;    // oracle steps x side with a safe manoeuvre
  std::int64_t missed = 0;           // of those, the system said invalid
  // The fairer oracle beside the issue's: an opportunity only if some grid manoeuvre is also safe
  // with the ego lane's leader and follower (at the decision) judged as target-lane vehicles
  // (ManoeuvreOutcome::robust_safe). robust_opportunities <= opportunities.
  std::int64_t robust_opportunities = 0;
  std::int64_t robust_missed = 0;    // of those, the system said invalid
  // Unsafe recommendations whose worst vehicle (min RSS margin) was entering the target lane: by a
  // change under way at the decision (ground truth already counts it in the target lane) or begun
  // after it; unsafe_entering_later: the latter only (the simulator's drivers keep the lane centre
  // until they change, so at the decision there was no lateral precursor to see).
  // Recommender only (0 for the baselines).
  std::int64_t unsafe_entering = 0;
  std::int64_t unsafe_entering_later = 0;
  std::vector<double> accelerations; // [m/s^2] of every recommendation
  void add(const SystemStats& other);
};

// Why the recommender missed opportunities (EvalParams::explain_misses), for one kind of
// opportunity (the issue's, or the robust ones).
struct MissCounts {
  std::int64_t missed = 0;
  // lcm::explanation_key on the tracked map -> count; the keys partition `missed`.
  std::map<std::string, std::int64_t> by_key;
  // [bit] missed ones that this check alone, left out, makes valid (one miss may count for several).
  std::array<std::int64_t, lcm::kCheckCount> by_single_check{};
  // Of `missed`: the recommender would have been valid on the map fed the ground-truth vehicles
  // (tracking, not the model, made the side invalid).
  std::int64_t valid_with_truth_objects = 0;
  // explanation_key on the ground-truth map, for the misses still invalid there.
  std::map<std::string, std::int64_t> truth_by_key;
  // What-if: of `missed`, valid on the tracked map with one modelling assumption of LcmParams
  // changed (name -> count; see miss_what_ifs()). Diagnostics, not candidate defaults.
  std::map<std::string, std::int64_t> valid_if;
  // How much room the oracle's best safe manoeuvre had: its min RSS margin over the change
  // (gap - d_min [m]), binned by kMarginBinEdges: [0] below 0.5 m, ..., last: 20 m and more.
  static constexpr std::array<double, 5> kMarginBinEdges{0.5, 2.0, 5.0, 10.0, 20.0};  // [m]
  std::array<std::int64_t, 6> by_oracle_margin{};
  // oracle_margin [m]: the oracle's best margin (non-finite: not known, not binned).
  void record(const lcm::InvalidExplanation& tracked, const lcm::InvalidExplanation& truth,
              const std::vector<std::string>& valid_if_names = {},
              double oracle_margin = std::numeric_limits<double>::quiet_NaN());
  void add(const MissCounts& other);
};

// The what-if variants of MissCounts::valid_if: a name and the LcmParams it changes.
struct MissWhatIf {
  std::string name;
  void (*apply)(lcm::LcmParams&);
};
const std::vector<MissWhatIf>& miss_what_ifs();

struct MissAttribution {
  MissCounts missed;         // the opportunities
  MissCounts robust_missed;  // the robust ones
  void add(const MissAttribution& other);
};

// How far the other vehicles' true motion departs from a constant-velocity prediction, the error
// the recommender's rss_other_accel stands for (explain_misses only): every oracle step, each vehicle
// within 150 m of the ego; tau = 1 .. kHorizons s later, |v(t + tau) - v(t)| and
// |s(t + tau) - s(t) - v(t) tau| (station s), in histograms; *_known_accel: the same errors of a
// prediction that also knows the true acceleration a(t) (v + a tau, s + v tau + a tau^2 / 2, speed
// floored at 0), what an acceleration-aware tracker could at best give.
struct PredictionErrors {
  static constexpr int kHorizons = 11;        // [s] tau = 1 .. 11
  static constexpr double kSpeedBin = 0.05;   // [m/s]
  static constexpr double kTravelBin = 0.1;   // [m]
  static constexpr int kBins = 1000;          // the last bin takes everything beyond
  std::array<std::array<std::int64_t, kBins>, kHorizons> speed{}, travel{}, speed_known_accel{}, travel_known_accel{};
  std::array<std::int64_t, kHorizons> samples{};
  // The q-quantile (0 < q <= 1) of |speed error| [m/s] or |travel error| [m] at tau [s] (bin upper edge).
  double speed_quantile(int tau, double q) const;
  double travel_quantile(int tau, double q) const;
  double speed_known_accel_quantile(int tau, double q) const;
  double travel_known_accel_quantile(int tau, double q) const;
  void add(const PredictionErrors& other);
};

// The seed's Tables 7.2-7.5: the ego's drive over the segments (ground truth, decision steps).
struct DriveStats {
  int segments = 0;
  double length_total = 0.0;   // [m]
  double speed_sum = 0.0, speed_sq = 0.0;  // [m/s], [m^2/s^2]
  double accel_sum = 0.0, accel_sq = 0.0;  // [m/s^2], [m^2/s^4]
  std::int64_t samples = 0;
  std::int64_t skipped_steps = 0;      // decision steps with the ego mid lane change (not judged)
  std::int64_t map_errors = 0;         // map updates rejected (the step is skipped)
  void add(const DriveStats& other);
};

struct ClassResult {
  std::string name;  // preset: merge, free-flow, dense, urban
  DriveStats drive;
  SystemStats lcm, mobil, time_gap;
  MissAttribution misses;  // EvalParams::explain_misses only
  PredictionErrors prediction_errors;  // explain_misses only
  void add(const ClassResult& other);
};

// One scenario of `preset` with `seed`.
Result<ClassResult> run_scenario(const std::string& preset, std::uint64_t seed, const EvalParams& params);
// `count` scenarios per preset with seeds seed, seed + 1, ..., all run in parallel on
// params.threads threads; the result does not depend on the thread count.
Result<std::vector<ClassResult>> run_classes(const std::vector<std::string>& presets, int count, std::uint64_t seed,
                                             const EvalParams& params);

// The "miss_attribution" JSON object of one class (no trailing comma or newline); `indent` prefixes
// its inner lines.
std::string miss_attribution_json(const MissAttribution& misses, const std::string& indent);

// The JSON report (see docs/lcm_eval.md for the keys).
std::string to_json(const std::vector<ClassResult>& classes, int scenarios, std::uint64_t seed,
                    const EvalParams& params);
// Fig. 7.6-style histogram of recommended accelerations, one panel per class.
Status write_histogram(const std::vector<ClassResult>& classes, const std::string& path);

}  // namespace surround::lcm_eval
