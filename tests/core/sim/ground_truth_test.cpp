#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_helpers.hpp"
#include "surround/sim/ground_truth.hpp"

namespace surround::sim {
namespace {

using testing::make_simulator;

const LaneBoundary* find(const std::vector<LaneBoundary>& list, BoundaryPosition position) {
  for (const LaneBoundary& b : list) {
    if (b.position == position) return &b;
  }
  return nullptr;
}

TEST(GroundTruth, EgoLaneBoundariesAreOneLaneWidthApart) {
  for (const char* name : {"dense", "urban"}) {
    Simulator sim = make_simulator(name, 12);
    const double width = sim.config().road.lane_width;
    int checked = 0;
    for (int i = 0; i < 12000; ++i) {
      sim.step();
      if (i % 50 != 0) continue;
      const auto boundaries = lane_boundaries(sim.world());
      const LaneBoundary* left = find(boundaries, BoundaryPosition::kEgoLeft);
      const LaneBoundary* right = find(boundaries, BoundaryPosition::kEgoRight);
      ASSERT_TRUE(left && right) << name;
      EXPECT_NEAR(right->lateral_offset - left->lateral_offset, width, 0.05) << name << " step " << i;
      EXPECT_LT(left->lateral_offset, 0.0 + 1e-9 + width);  // the ego origin lies between them
      EXPECT_LE(left->lateral_offset, 0.0 + 0.5 * width);
      EXPECT_GE(right->lateral_offset, -0.5 * width);
      ++checked;
    }
    EXPECT_GT(checked, 200);
  }
}

TEST(GroundTruth, FittedClothoidMatchesTheBoundaryToFortyMetresOnCurves) {
  Simulator sim = make_simulator("urban", 4);
  int curved = 0;
  for (int i = 0; i < 20000 && curved < 30; ++i) {
    sim.step();
    const World& w = sim.world();
    const double k = w.road->pose(w.ego().station + 20.0).curvature;
    if (i % 25 != 0 || std::abs(k) < 1.0 / 600.0) continue;
    ++curved;
    const int lane = w.ego_lane();
    for (const LaneBoundary& b : lane_boundaries(w)) {
      const int boundary = lane + (b.position == BoundaryPosition::kLeftOfLeftLane ? -1
                                   : b.position == BoundaryPosition::kEgoLeft      ? 0
                                   : b.position == BoundaryPosition::kEgoRight     ? 1
                                                                                    : 2);
      for (const Eigen::Vector2d& p : boundary_points(w, boundary, 0.0, 40.0, 0.5)) {
        EXPECT_NEAR(clothoid_x(b, p.y()), p.x(), 0.05) << "z=" << p.y() << " curvature " << k;
      }
      // A left curve (positive world curvature) bends toward -x: Eq. 7.1's curvature is negative.
      if (std::abs(k) > 1.0 / 400.0) {
        EXPECT_LT(b.curvature * k, 0.0);
      }
    }
  }
  EXPECT_EQ(curved, 30);
}

TEST(GroundTruth, VehiclesAreWithinRangeAndLaneIndicesRelativeToTheEgoLane) {
  Simulator sim = make_simulator("dense", 9);
  for (int i = 0; i < 3000; ++i) sim.step();
  const World& w = sim.world();
  const drive::GroundTruthFrame frame = ground_truth(w);
  ASSERT_FALSE(frame.vehicles.empty());
  EXPECT_EQ(frame.timestamp_ns, w.time_ns);
  EXPECT_EQ(frame.ego.lane, w.ego_lane());
  for (const drive::VehicleTruth& v : frame.vehicles) {
    EXPECT_LE(v.position.norm(), 150.0);
    const Vehicle* truth = nullptr;
    for (const Vehicle& o : w.vehicles) {
      if (o.id == v.id) truth = &o;
    }
    ASSERT_NE(truth, nullptr);
    EXPECT_EQ(v.lane_index, w.road->lane_at(truth->station, truth->lateral) - w.ego_lane());
    // Over-ground velocity: mostly forward at about the vehicle's speed.
    EXPECT_NEAR(v.velocity.norm(), truth->speed, 0.5);
  }
}

TEST(GroundTruth, MergeEgoLeftBoundaryIsSolidThenDashedOnTheRamp) {
  Simulator sim = make_simulator("merge", 2);
  const int ramp = sim.world().road->ramp_lane();
  bool solid = false, dashed_after_solid = false;
  for (int i = 0; i < 4000 && sim.world().ego_lane() == ramp; ++i) {
    sim.step();
    if (i % 10 != 0 || sim.world().ego_lane() != ramp) continue;
    const LaneBoundary* left = find(lane_boundaries(sim.world()), BoundaryPosition::kEgoLeft);
    ASSERT_NE(left, nullptr);
    solid |= left->marking == MarkingType::kSolid;
    dashed_after_solid |= solid && left->marking == MarkingType::kDashed;
  }
  EXPECT_TRUE(solid);
  EXPECT_TRUE(dashed_after_solid);
}

TEST(GroundTruth, FitNeedsEnoughPoints) {
  EXPECT_FALSE(fit_clothoid({{0, 0}, {0, 1}}).has_value());
  std::vector<Eigen::Vector2d> line;
  for (double z = 0; z <= 40; z += 1) line.emplace_back(1.5 + 0.1 * z, z);
  const auto b = fit_clothoid(line);
  ASSERT_TRUE(b.has_value());
  EXPECT_NEAR(b->lateral_offset, 1.5, 1e-9);
  EXPECT_NEAR(b->heading, std::atan(0.1), 1e-9);
  EXPECT_NEAR(b->curvature, 0.0, 1e-9);
}

}  // namespace
}  // namespace surround::sim
