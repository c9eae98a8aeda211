// BM_DpdmLcmUpdate: one full map update and recommendation (30 objects, 20 x 5 map, both sides,
// forward and rearward), the hot path of the map and recommender stages. Target <= 20 us.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "surround/dpdm/drivability_map.hpp"
#include "surround/lcm/recommender.hpp"

namespace {

using surround::BoundaryPosition;
using surround::LaneBoundary;
using surround::MarkingType;
using surround::TrackedObject;

LaneBoundary boundary(BoundaryPosition position, double offset, MarkingType marking) {
  LaneBoundary b;
  b.position = position;
  b.lateral_offset = offset;   // [m]
  b.heading = 0.01;            // [rad]
  b.curvature = 1e-3;          // [1/m]
  b.curvature_rate = -1e-5;    // [1/m^2]
  b.marking = marking;
  b.confidence = 0.9;
  return b;
}

// A seeded dense highway: 30 cars over five lanes, -60 .. 60 m, 20 .. 30 m/s.
std::vector<TrackedObject> traffic() {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<TrackedObject> objects;
  for (int i = 0; i < 30; ++i) {
    TrackedObject o;
    o.track_id = static_cast<std::uint32_t>(i + 1);
    const double lane = static_cast<double>(i % 5) - 2.0;
    o.position = {3.7 * lane + 0.4 * u(rng) - 0.2, 120.0 * u(rng) - 60.0};  // [m]
    o.velocity = {0.2 * u(rng) - 0.1, 20.0 + 10.0 * u(rng)};              // [m/s]
    o.length = i % 7 == 0 ? 12.0 : 4.5;                                      // [m] some trucks
    o.width = i % 7 == 0 ? 2.5 : 1.8;                                        // [m]
    o.heading = 0.02 * u(rng) - 0.01;                                        // [rad]
    o.confirmed = true;
    objects.push_back(o);
  }
  return objects;
}

void BM_DpdmLcmUpdate(benchmark::State& state) {
  auto map = surround::dpdm::DrivabilityMap::create(surround::dpdm::DpdmParams{});
  if (!map.ok()) {
    state.SkipWithError(map.status().to_string().c_str());
    return;
  }
  const surround::lcm::LcmParams params;
  const std::vector<LaneBoundary> lanes = {boundary(BoundaryPosition::kLeftOfLeftLane, -5.55, MarkingType::kDashed),
                                           boundary(BoundaryPosition::kEgoLeft, -1.85, MarkingType::kDashed),
                                           boundary(BoundaryPosition::kEgoRight, 1.85, MarkingType::kDashed),
                                           boundary(BoundaryPosition::kRightOfRightLane, 5.55, MarkingType::kSolid)};
  const std::vector<TrackedObject> objects = traffic();
  constexpr double kEgoSpeed = 25.0;  // [m/s]
  surround::TimestampNs t = 0;
  std::array<surround::lcm::SidePlan, 2> plans;
  for (auto _ : state) {
    t += 50'000'000;  // [ns] 20 Hz
    const surround::Status s = map->update(t, lanes, objects, kEgoSpeed, 0.01);
    if (!s.ok()) {
      state.SkipWithError(s.to_string().c_str());
      return;
    }
    plans = surround::lcm::plan_maneuvers(*map, kEgoSpeed, params);
    benchmark::DoNotOptimize(plans);
  }
  // Still right: every cell in [0, 1], occupied cells low, both sides and directions planned.
  int occupied = 0;
  for (const auto& c : map->map_cells()) {
    if (!(c.probability_drivable >= 0.0 && c.probability_drivable <= 1.0)) {
      state.SkipWithError("P(D) left [0, 1]");
      return;
    }
    if (c.occupied) {
      ++occupied;
      if (c.probability_drivable > 0.1) {
        state.SkipWithError("an occupied cell kept a high P(D)");
        return;
      }
    }
  }
  if (map->cells().size() != 100 || occupied < 30 || map->objects().size() != 30) {
    state.SkipWithError("the map lost cells or objects");
    return;
  }
  for (const auto& p : plans) {
    if (p.forward.cells[1].size() != 6 || p.rearward.cells[1].size() != 6 || !std::isfinite(p.best.acceleration)) {
      state.SkipWithError("a side was not planned in both directions");
      return;
    }
  }
  state.counters["occupied_cells"] = occupied;
  state.counters["valid_sides"] = static_cast<int>(plans[0].best.valid) + static_cast<int>(plans[1].best.valid);
}
BENCHMARK(BM_DpdmLcmUpdate)->Unit(benchmark::kMicrosecond);

// The two halves of BM_DpdmLcmUpdate apart, to see where the time goes.
void BM_DpdmUpdateOnly(benchmark::State& state) {
  auto map = surround::dpdm::DrivabilityMap::create(surround::dpdm::DpdmParams{});
  const std::vector<LaneBoundary> lanes = {boundary(BoundaryPosition::kEgoLeft, -1.85, MarkingType::kDashed),
                                           boundary(BoundaryPosition::kEgoRight, 1.85, MarkingType::kDashed)};
  const std::vector<TrackedObject> objects = traffic();
  surround::TimestampNs t = 0;
  for (auto _ : state) {
    t += 50'000'000;
    benchmark::DoNotOptimize(map->update(t, lanes, objects, 25.0, 0.01));
  }
}
BENCHMARK(BM_DpdmUpdateOnly)->Unit(benchmark::kMicrosecond);

void BM_LcmPlanOnly(benchmark::State& state) {
  auto map = surround::dpdm::DrivabilityMap::create(surround::dpdm::DpdmParams{});
  const std::vector<LaneBoundary> lanes = {boundary(BoundaryPosition::kEgoLeft, -1.85, MarkingType::kDashed),
                                           boundary(BoundaryPosition::kEgoRight, 1.85, MarkingType::kDashed)};
  (void)map->update(0, lanes, traffic(), 25.0, 0.01);
  const surround::lcm::LcmParams params;
  for (auto _ : state) benchmark::DoNotOptimize(surround::lcm::plan_maneuvers(*map, 25.0, params));
}
BENCHMARK(BM_LcmPlanOnly)->Unit(benchmark::kMicrosecond);

// The same with every opt-in check on (the session-5 held-out variant of docs/lcm_eval.md).
void BM_LcmPlanOnlyAllChecks(benchmark::State& state) {
  auto map = surround::dpdm::DrivabilityMap::create(surround::dpdm::DpdmParams{});
  const std::vector<LaneBoundary> lanes = {boundary(BoundaryPosition::kEgoLeft, -1.85, MarkingType::kDashed),
                                           boundary(BoundaryPosition::kEgoRight, 1.85, MarkingType::kDashed)};
  (void)map->update(0, lanes, traffic(), 25.0, 0.01);
  surround::lcm::LcmParams params;
  params.rss_ego_idm = true;
  params.rss_leader_may_change = true;
  params.lane_entry_time = 6.0;
  params.rss_beyond_lane_may_enter = true;
  for (auto _ : state) benchmark::DoNotOptimize(surround::lcm::plan_maneuvers(*map, 25.0, params));
}
BENCHMARK(BM_LcmPlanOnlyAllChecks)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
