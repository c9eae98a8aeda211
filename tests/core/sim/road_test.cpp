#include <gtest/gtest.h>

#include <cmath>

#include "surround/sim/road.hpp"
#include "surround/sim/scenario.hpp"

namespace surround::sim {
namespace {

Road make_road(const RoadParams& params, std::uint64_t seed) {
  Result<Road> road = Road::create(params, seed);
  EXPECT_TRUE(road.ok()) << road.status().to_string();
  return std::move(road).value();
}

TEST(Road, CurvatureIsPiecewiseLinearAndWithinRadiusLimits) {
  RoadParams params;
  Road road = make_road(params, 3);
  road.extend_to(20000.0);
  for (double s = 0.0; s < 20000.0; s += 7.0) {
    const double k = road.pose(s).curvature;
    EXPECT_LE(std::abs(k), 1.0 / params.min_curve_radius + 1e-9) << "s=" << s;
  }
}

TEST(Road, PositionIsContinuousAndUnitSpeedAlongStation) {
  Road road = make_road(RoadParams{}, 11);
  road.extend_to(10000.0);
  for (double s = 0.0; s < 10000.0; s += 3.3) {
    const double d = (road.pose(s + 0.5).position - road.pose(s).position).norm();
    EXPECT_NEAR(d, 0.5, 1e-4) << "s=" << s;
  }
}

TEST(Road, HeadingIsTheIntegralOfCurvature) {
  Road road = make_road(RoadParams{}, 5);
  road.extend_to(8000.0);
  double heading = road.pose(0.0).heading;
  const double ds = 0.5;
  for (double s = 0.0; s < 8000.0; s += ds) {
    heading += 0.5 * (road.pose(s).curvature + road.pose(s + ds).curvature) * ds;
  }
  EXPECT_NEAR(heading, road.pose(8000.0).heading, 1e-3);
}

TEST(Road, ExtensionOrderDoesNotChangeTheRoad) {
  Road a = make_road(RoadParams{}, 9);
  Road b = make_road(RoadParams{}, 9);
  a.extend_to(30000.0);
  for (double s = 5000.0; s <= 30000.0; s += 5000.0) b.extend_to(s);
  for (double s = 0.0; s < 30000.0; s += 97.0) {
    EXPECT_EQ(a.pose(s).position, b.pose(s).position);
    for (int boundary = 0; boundary <= a.lane_count(); ++boundary) {
      EXPECT_EQ(a.marking(boundary, s), b.marking(boundary, s));
    }
  }
}

TEST(Road, OuterEdgesAreSolidAndInnerBoundariesMostlyCrossable) {
  RoadParams params;
  Road road = make_road(params, 2);
  road.extend_to(50000.0);
  int crossable = 0, total = 0;
  bool seen_dots = false, seen_solid_inner = false;
  for (double s = 0.0; s < 50000.0; s += 10.0) {
    EXPECT_EQ(road.marking(0, s), MarkingType::kSolid);
    EXPECT_EQ(road.marking(params.lane_count, s), MarkingType::kSolid);
    for (int b = 1; b < params.lane_count; ++b) {
      ++total;
      crossable += road.crossable(b, s) ? 1 : 0;
      seen_dots |= road.marking(b, s) == MarkingType::kBottsDots;
      seen_solid_inner |= road.marking(b, s) == MarkingType::kSolid;
    }
  }
  EXPECT_GT(static_cast<double>(crossable) / total, 0.85);
  EXPECT_TRUE(seen_dots);
  EXPECT_TRUE(seen_solid_inner);
}

TEST(Road, DashedPaintFollowsTheThreeNinePattern) {
  RoadParams params;
  params.botts_dots_probability = 0.0;
  params.solid_section_probability = 0.0;
  Road road = make_road(params, 4);
  const auto pieces = road.paint(1, 100.0, 220.0);
  ASSERT_EQ(pieces.size(), 10u);
  for (const PaintPiece& p : pieces) {
    EXPECT_EQ(p.type, MarkingType::kDashed);
    EXPECT_NEAR(p.end - p.start, params.dash_length, 1e-9);
    EXPECT_NEAR(std::fmod(p.start, params.dash_length + params.dash_gap), 0.0, 1e-9);
  }
}

TEST(Road, BottsDotsAreSpacedEvenly) {
  RoadParams params;
  params.botts_dots_probability = 1.0;
  params.solid_section_probability = 0.0;
  Road road = make_road(params, 4);
  const auto pieces = road.paint(1, 100.0, 200.0);
  ASSERT_GT(pieces.size(), 50u);
  for (std::size_t i = 1; i < pieces.size(); ++i) {
    EXPECT_NEAR(pieces[i].start - pieces[i - 1].start, params.botts_dot_spacing, 1e-9);
  }
}

TEST(Road, OnRampBoundaryIsSolidThenDashedAndTheRampEnds) {
  const ScenarioConfig merge = preset("merge", 1).value();
  Road road = make_road(merge.road, 1);
  const OnRampParams& ramp = *merge.road.on_ramp;
  const int boundary = merge.road.lane_count;
  EXPECT_EQ(road.marking(boundary, ramp.solid_end - 10.0), MarkingType::kSolid);
  EXPECT_EQ(road.marking(boundary, ramp.solid_end + 10.0), MarkingType::kDashed);
  EXPECT_TRUE(road.lane_exists(road.ramp_lane(), ramp.taper_start));
  EXPECT_FALSE(road.lane_exists(road.ramp_lane(), ramp.taper_end + 1.0));
  EXPECT_NEAR(road.lane_width(road.ramp_lane(), 0.5 * (ramp.taper_start + ramp.taper_end)), 0.5 * merge.road.lane_width, 1e-9);
  EXPECT_EQ(road.marking(boundary, ramp.taper_end + 10.0), MarkingType::kSolid);
}

TEST(Road, InvalidParamsNameTheField) {
  RoadParams params;
  params.lane_width = 9.0;
  Result<Road> road = Road::create(params, 1);
  ASSERT_FALSE(road.ok());
  EXPECT_NE(road.status().message().find("road.lane_width"), std::string::npos);
}

}  // namespace
}  // namespace surround::sim
