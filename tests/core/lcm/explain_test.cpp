// explain_invalid: which of the recommender's checks, left out, make an invalid side valid.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/dpdm/dpdm_scene.hpp"
#include "core/lcm/scene_params.hpp"
#include "surround/lcm/recommender.hpp"

namespace surround::lcm {
namespace {

using dpdm::testing::make_car;
using dpdm::testing::mirrored;
using dpdm::testing::three_lanes;

constexpr TimestampNs kStep = 100'000'000;  // [ns] 10 Hz
constexpr double kSpeed = 25.0;             // [m/s]

dpdm::DrivabilityMap settled_map(const std::vector<LaneBoundary>& lanes, const std::vector<TrackedObject>& objects) {
  auto map = dpdm::DrivabilityMap::create({});
  EXPECT_TRUE(map.ok());
  for (int k = 0; k < 30; ++k) EXPECT_TRUE(map->update(k * kStep, lanes, objects, kSpeed, 0.0).ok());
  return std::move(map).value();
}

// Fully observed, constant-speed predictions, no optional vehicle rule: each test turns on one.
LcmParams plain() { return testing::fully_observed_constant_speed(); }

const auto kDashed = three_lanes(MarkingType::kDashed, MarkingType::kDashed);

TEST(ExplainInvalid, AValidSideHasNothingToExplain) {
  const dpdm::DrivabilityMap map = settled_map(kDashed, {});
  const InvalidExplanation e = explain_invalid(map, kSpeed, plain(), {}, Side::kLeft);
  EXPECT_TRUE(e.valid);
  EXPECT_EQ(e.single, 0u);
  EXPECT_EQ(explanation_key(e), "");
}

// The ego lane's leader 30 m ahead at the ego's speed, both target lanes empty: with
// rss_leader_may_change it is checked as if in the target lane, and RSS at 25 m/s wants ~89 m.
// Only that check blocks every plan that costs little; the one it leaves (drop back 25 m at
// -2 m/s^2, then change: the leader 55 m ahead is outside the RSS distance of a 15 m/s ego) costs
// more than max_valid_cost (the five ego-lane cells' Eq. 7.11 costs add up), so leaving out
// cost_limit alone makes the side valid too.
TEST(ExplainInvalid, AnEgoLaneLeaderCheckedAsIfChangingIsTheOnlyCause) {
  const dpdm::DrivabilityMap map = settled_map(kDashed, {make_car(1, 0.0, 30.0, kSpeed)});
  LcmParams p = plain();
  ASSERT_TRUE(explain_invalid(map, kSpeed, p, {}, Side::kLeft).valid);  // without the rule: valid
  p.rss_leader_may_change = true;
  p.rss_leader_change_above = -10.0;
  for (Side side : {Side::kLeft, Side::kRight}) {
    const InvalidExplanation e = explain_invalid(map, kSpeed, p, {}, side);
    EXPECT_FALSE(e.valid);
    EXPECT_TRUE(e.structural.empty());
    EXPECT_EQ(e.single, static_cast<std::uint32_t>(kCheckRssLeader | kCheckCostLimit));
    EXPECT_EQ(explanation_key(e), "rss_leader|cost_limit");
  }
  // Far enough ahead, it blocks nothing.
  const dpdm::DrivabilityMap far = settled_map(kDashed, {make_car(1, 0.0, 200.0, kSpeed)});
  EXPECT_TRUE(explain_invalid(far, kSpeed, p, {}, Side::kLeft).valid);
}

// Nothing seen, but the sensors reach only 50 m: the assumed vehicles at the edge (ahead and behind
// in the target lane, closing at 2 m/s) are inside the RSS distance.
TEST(ExplainInvalid, AShortSensorReachIsAttributedToTheUnseenVehicle) {
  const dpdm::DrivabilityMap map = settled_map(kDashed, {});
  LcmParams p = plain();
  p.observed_range_ahead = 50.0;
  p.observed_range_behind = 50.0;
  const InvalidExplanation e = explain_invalid(map, kSpeed, p, {}, Side::kRight);
  EXPECT_FALSE(e.valid);
  EXPECT_EQ(e.single, static_cast<std::uint32_t>(kCheckRssUnseen));
  EXPECT_EQ(explanation_key(e), "rss_unseen");
}

// A solid left boundary blocks the crossing (Eq. 7.6) and makes the left cells undrivable in
// P(D | L) as well: neither check alone, left out, helps; the pair does. The right side is valid.
TEST(ExplainInvalid, ASolidBoundaryNeedsTheCrossingAndTheLaneLikelihoodLeftOut) {
  const dpdm::DrivabilityMap map = settled_map(three_lanes(MarkingType::kSolid, MarkingType::kDashed), {});
  const InvalidExplanation left = explain_invalid(map, kSpeed, plain(), {}, Side::kLeft);
  EXPECT_FALSE(left.valid);
  EXPECT_EQ(left.single, 0u);
  ASSERT_FALSE(left.pairs.empty());
  for (std::uint32_t pair : left.pairs) EXPECT_TRUE(pair & kCheckCrossing) << explanation_key(left);
  const std::uint32_t crossing_and_spatial = kCheckCrossing | kCheckSpatialTarget;
  EXPECT_NE(std::find(left.pairs.begin(), left.pairs.end(), crossing_and_spatial), left.pairs.end())
      << explanation_key(left);
  // The lane is not passable now: this update's evidence, not the filter's memory.
  const std::uint32_t crossing_and_lag = kCheckCrossing | kCheckSpatialTargetLag;
  EXPECT_EQ(std::find(left.pairs.begin(), left.pairs.end(), crossing_and_lag), left.pairs.end());
  EXPECT_TRUE(explain_invalid(map, kSpeed, plain(), {}, Side::kRight).valid);
}

// A car alongside the ego in the right lane: the cell beside is occupied in this update, so leaving
// out the filter's memory (spatial_target_lag) does not help, and neither does any one check alone:
// the car blocks by occupancy and by RSS together.
TEST(ExplainInvalid, ACarAlongsideIsOccupancyAndRssNotFilterLag) {
  const dpdm::DrivabilityMap map = settled_map(kDashed, {make_car(1, 3.7, 1.4, kSpeed)});
  const InvalidExplanation e = explain_invalid(map, kSpeed, plain(), {}, Side::kRight);
  ASSERT_FALSE(e.valid);
  EXPECT_EQ(e.single & kCheckSpatialTargetLag, 0u) << explanation_key(e);
  for (std::uint32_t pair : e.pairs) {
    EXPECT_EQ(pair & kCheckSpatialTargetLag, 0u) << explanation_key(e);
  }
  EXPECT_TRUE(explain_invalid(map, kSpeed, plain(), {}, Side::kLeft).valid);
}

TEST(ExplainInvalid, MirroredScenesGiveMirroredExplanations) {
  const std::vector<TrackedObject> cars{make_car(1, 3.7, 8.0, 23.0), make_car(2, -3.7, -40.0, 27.0),
                                        make_car(3, 0.0, 45.0, 24.0)};
  const dpdm::DrivabilityMap map = settled_map(kDashed, cars);
  const dpdm::DrivabilityMap flipped = settled_map(mirrored(kDashed), mirrored(cars));
  const LcmParams p;  // the defaults, every rule on
  for (Side side : {Side::kLeft, Side::kRight}) {
    const Side other = side == Side::kLeft ? Side::kRight : Side::kLeft;
    const InvalidExplanation a = explain_invalid(map, kSpeed, p, {}, side);
    const InvalidExplanation b = explain_invalid(flipped, kSpeed, p, {}, other);
    EXPECT_EQ(a.valid, b.valid);
    EXPECT_EQ(explanation_key(a), explanation_key(b));
  }
}

TEST(ExplainInvalid, KeysNameSingleChecksThenPairsInBitOrder) {
  InvalidExplanation e;
  e.single = kCheckRssLeader | kCheckRssTargetAhead;
  EXPECT_EQ(explanation_key(e), "rss_target_ahead|rss_leader");
  e.single = 0;
  e.pairs = {kCheckSpatialTarget | kCheckCostLimit, kCheckRssTargetAhead | kCheckCrossing};
  EXPECT_EQ(explanation_key(e), "spatial_target+cost_limit|rss_target_ahead+crossing");
  e.pairs.clear();
  e.needs_more = true;
  EXPECT_EQ(explanation_key(e), "three_or_more");
  e.structural = "no_lane";
  EXPECT_EQ(explanation_key(e), "no_lane");
  for (int i = 0; i < kCheckCount; ++i) EXPECT_STRNE(check_name(static_cast<Check>(1u << i)), "unknown") << i;
}

// Leaving out no check is the normal plan.
TEST(ExplainInvalid, NoCheckLeftOutIsTheNormalPlan) {
  const std::vector<TrackedObject> cars{make_car(1, 3.7, 8.0, 23.0), make_car(3, 0.0, 45.0, 24.0)};
  const dpdm::DrivabilityMap map = settled_map(kDashed, cars);
  const LcmParams p;
  const auto a = plan_maneuvers(map, kSpeed, p);
  const auto b = plan_maneuvers(map, kSpeed, p, {}, 0u);
  for (int s = 0; s < 2; ++s) {
    EXPECT_EQ(a[s].best.valid, b[s].best.valid);
    EXPECT_EQ(a[s].best.cost, b[s].best.cost);
    EXPECT_EQ(a[s].best.acceleration, b[s].best.acceleration);
  }
}

}  // namespace
}  // namespace surround::lcm
