// preparation_time_step / min_preparation_time: a target-lane cell infeasible in preparation_time
// is tried with quicker preparations (opt-in, docs/lcm_eval.md "Session 7").
#include <gtest/gtest.h>

#include <random>

#include "core/dpdm/dpdm_scene.hpp"
#include "surround/lcm/recommender.hpp"

namespace surround::lcm {
namespace {

using dpdm::testing::make_car;
using dpdm::testing::three_lanes;

constexpr TimestampNs kStep = 100'000'000;  // [ns] 10 Hz

dpdm::DrivabilityMap settled(const std::vector<TrackedObject>& objects, double speed) {
  auto map = dpdm::DrivabilityMap::create({});
  EXPECT_TRUE(map.ok());
  const auto lanes = three_lanes(MarkingType::kDashed, MarkingType::kDashed);
  for (int k = 0; k < 20; ++k) EXPECT_TRUE(map->update(k * kStep, lanes, objects, speed, 0.0).ok());
  return std::move(map).value();
}

// Seeded random scenes, the default params with and without quicker preparations: a target cell
// feasible in preparation_time is unchanged, and so is one infeasible before the RSS check; one that
// only RSS rejects may become feasible, only with a quicker preparation from the list, its
// acceleration then 2 D / t^2 within max_acceleration.
TEST(QuickerPreparation, OnlyInfeasibleTargetCellsChangeAndOnlyToQuickerFeasibleOnes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> z(-120.0, 120.0), dv(-4.0, 4.0);
  std::uniform_int_distribution<int> lane(-1, 1), count(1, 6);
  LcmParams off;
  off.preparation_time_step = 0.0;
  LcmParams on = off;
  on.preparation_time_step = 1.5;
  on.min_preparation_time = 2.0;
  int became_feasible = 0;
  for (int scene = 0; scene < 60; ++scene) {
    const double speed = 12.0 + 2.0 * (scene % 8);  // [m/s]
    std::vector<TrackedObject> cars;
    const int n = count(rng);
    for (int i = 0; i < n; ++i) cars.push_back(make_car(i + 1, 3.7 * lane(rng), z(rng), speed + dv(rng)));
    const dpdm::DrivabilityMap map = settled(cars, speed);
    const auto a = plan_maneuvers(map, speed, off);
    const auto b = plan_maneuvers(map, speed, on);
    for (int s = 0; s < 2; ++s) {
      for (const auto* plans : {&a[s].forward, &a[s].rearward}) {
        const ManeuverPlan& with = plans == &a[s].forward ? b[s].forward : b[s].rearward;
        for (std::size_t j = 1; j < plans->cells[1].size(); ++j) {
          const CellCost& before = plans->cells[1][j];
          const CellCost& after = with.cells[1][j];
          if (!before.available) continue;
          if (before.feasible) {
            EXPECT_TRUE(after.feasible);
            EXPECT_EQ(after.local, before.local) << scene;
            EXPECT_EQ(after.preparation_time, before.preparation_time);
          } else if (!before.rss_rejected) {
            // Infeasible before the RSS check (Eq. 7.10-7.12, spatial): not retried.
            EXPECT_FALSE(after.feasible);
            EXPECT_EQ(after.preparation_time, before.preparation_time);
          } else if (after.feasible) {
            ++became_feasible;
            EXPECT_TRUE(after.preparation_time == 3.5 || after.preparation_time == 2.0) << after.preparation_time;
            const double distance = plans->direction * static_cast<double>(j) * map.cell_length();
            EXPECT_NEAR(after.preparation_acceleration, 2.0 * distance / (after.preparation_time * after.preparation_time),
                        1e-12);
            EXPECT_LE(std::abs(after.preparation_acceleration), on.max_acceleration);
          }
        }
      }
      if (a[s].best.valid) EXPECT_TRUE(b[s].best.valid) << scene;  // more feasible cells, never fewer
    }
  }
  EXPECT_GT(became_feasible, 0) << "the scenes must exercise the rule";
}

}  // namespace
}  // namespace surround::lcm
