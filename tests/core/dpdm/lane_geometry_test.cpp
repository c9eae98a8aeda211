#include "surround/dpdm/lane_geometry.hpp"

#include <gtest/gtest.h>

#include <random>

#include "core/dpdm/dpdm_scene.hpp"

namespace surround::dpdm {
namespace {

using testing::make_boundary;
using testing::three_lanes;

std::vector<double> xs_at(const LaneGeometry& g, double z) {
  std::vector<double> xs(g.boundary_count());
  g.boundaries_x(z, xs.data());
  return xs;
}

TEST(LaneGeometry, MeasuredBoundariesFollowEquations71And72) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const DpdmParams params;
  for (int n = 0; n < 50; ++n) {
    const auto lanes = three_lanes(MarkingType::kDashed, MarkingType::kDashed, 3.5 + 0.2 * u(rng), 0.05 * u(rng),
                                   1e-3 * u(rng), 1e-5 * u(rng));
    const LaneGeometry g = LaneGeometry::build(lanes, params, 20.0, 0.0);
    for (double z = -60.0; z <= 60.0; z += 2.5) {
      const auto xs = xs_at(g, z);
      for (const LaneBoundary& b : lanes) {
        const int k = boundary_index(b.position);
        EXPECT_TRUE(g.measured(k));
        EXPECT_NEAR(xs[k + g.lanes_per_side()], lane_boundary_x(b, z), 1e-9) << "k " << k << " z " << z;
      }
    }
  }
}

TEST(LaneGeometry, MissingBoundariesAreExtrapolatedWithTheMeasuredWidth) {
  const DpdmParams params;  // 5 lanes: boundaries -2 .. 3
  const LaneGeometry g = LaneGeometry::build(
      {make_boundary(BoundaryPosition::kEgoLeft, -1.6, MarkingType::kDashed),
       make_boundary(BoundaryPosition::kEgoRight, 1.8, MarkingType::kSolid)},
      params, 25.0, 0.0);
  EXPECT_NEAR(g.lane_width(), 3.4, 1e-12);
  const auto xs = xs_at(g, 0.0);
  const double expected[] = {-1.6 - 2 * 3.4, -1.6 - 3.4, -1.6, 1.8, 1.8 + 3.4, 1.8 + 2 * 3.4};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(xs[i], expected[i], 1e-12) << i;
  EXPECT_FALSE(g.measured(-1));
  EXPECT_EQ(g.boundary(-1).marking, MarkingType::kNotDetected);
  EXPECT_TRUE(g.passable(0));
  EXPECT_FALSE(g.passable(1));   // solid
  EXPECT_FALSE(g.passable(-1));  // not detected blocks (Eq. 7.6)
}

TEST(LaneGeometry, OneBoundaryUsesTheDefaultWidth) {
  DpdmParams params;
  const LaneGeometry g =
      LaneGeometry::build({make_boundary(BoundaryPosition::kEgoRight, 1.5, MarkingType::kDashed)}, params, 25.0, 0.0);
  EXPECT_EQ(g.lane_width(), params.default_lane_width);
  EXPECT_NEAR(xs_at(g, 0.0)[2], 1.5 - params.default_lane_width, 1e-12);  // ego left
}

TEST(LaneGeometry, AnImplausibleOuterBoundaryIsDropped) {
  const DpdmParams params;
  auto lanes = three_lanes(MarkingType::kDashed, MarkingType::kDashed, 3.6);
  lanes[0].lateral_offset = -1.8 - 0.9;  // a 0.9 m wide left lane: a mis-detection
  const LaneGeometry g = LaneGeometry::build(lanes, params, 25.0, 0.0);
  EXPECT_FALSE(g.measured(-1));
  EXPECT_NEAR(xs_at(g, 0.0)[1], -1.8 - 3.6, 1e-12);
}

TEST(LaneGeometry, WithoutBoundariesTheLanesAreCentredAndFollowTheEgoPath) {
  const DpdmParams params;
  // A left turn (positive yaw rate): the lanes bend toward -x ahead.
  const LaneGeometry g = LaneGeometry::build({}, params, 20.0, 0.1);
  const auto near = xs_at(g, 0.0), far = xs_at(g, 20.0);
  EXPECT_NEAR(near[2], -0.5 * params.default_lane_width, 1e-12);
  EXPECT_NEAR(near[3], 0.5 * params.default_lane_width, 1e-12);
  EXPECT_LT(far[2], near[2] - 0.5);
  EXPECT_NEAR(g.boundary(0).curvature, -0.1 / 20.0, 1e-15);
}

TEST(LaneGeometry, BoundariesStayOrderedAtLeastAMinimumWidthApart) {
  DpdmParams params;
  // Fits that cross far ahead: the left lane curves right hard, the right one left.
  auto lanes = three_lanes(MarkingType::kDashed, MarkingType::kDashed);
  lanes[0].curvature = 0.02;
  lanes[3].curvature = -0.02;
  const LaneGeometry g = LaneGeometry::build(lanes, params, 25.0, 0.0);
  for (double z = -50.0; z <= 50.0; z += 1.0) {
    const auto xs = xs_at(g, z);
    for (int i = 0; i + 1 < static_cast<int>(xs.size()); ++i) {
      EXPECT_GE(xs[i + 1] - xs[i], params.min_lane_width - 1e-9) << "z " << z << " i " << i;
    }
  }
}

}  // namespace
}  // namespace surround::dpdm
