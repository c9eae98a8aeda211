// Before a side is mirrored about the lead vehicle (lane.fit.lead_vehicle_centring), the kept side's offset and
// heading are refitted to its own paint within lane.fit.lead_vehicle_refit_gate, the joint curvature held
// (lane.fit.lead_vehicle_refit_kept_side): the first fit gated it widely, and a car's edge beside the line
// (the lead car's flank next to the left line in the CULane jam) bends the kept side and, mirrored, the
// replaced one.
#include <gtest/gtest.h>

#include <cmath>

#include "render_road.hpp"
#include "surround/common/config.hpp"
#include "surround/lane/lane_params.hpp"
#include "surround/lane/lane_tracker.hpp"

namespace surround::lane {
namespace {

using testing::box_over_ground;
using testing::find;
using testing::render_ground;
using testing::road_camera;

constexpr double kLeftX = -1.6, kRightX = 1.6, kCarEdgeX = 2.8;  // [m]

// Left line painted, right line hidden, a neighbouring car's sill 1.2 m outside it, and the lead car's left
// flank: a stripe 0.35 m inside the left line from z = 14 m on, fanning inwards. (This rendered scene is fitted
// right with and without the refit: it guards the refit against moving a correct kept side; the CULane gain is
// checked by LaneRealData.CulaneSample*.)
cv::Mat scene(const camera::PinholeCamera& cam, std::uint32_t seed) {
  return render_ground(
      cam,
      [](double x, double z) {
        if (std::abs(x - kLeftX) < 0.075 || std::abs(x - kCarEdgeX) < 0.075) return 220;
        if (z > 14.0 && z < 30.0 && std::abs(x - (kLeftX + 0.35 + 0.02 * (z - 14.0))) < 0.075) return 220;
        return 100;
      },
      seed);
}

struct Sides {
  double left, right;  // [m] at z = 25 m
};

std::optional<Sides> fit(bool refit) {
  LaneParams p;
  p.fit.lead_vehicle_refit_kept_side = refit;
  const camera::PinholeCamera cam = road_camera();
  auto tracker = LaneTracker::create(p, cam);
  EXPECT_TRUE(tracker.ok());
  if (!tracker.ok()) return std::nullopt;
  const std::vector<VehicleBox> lead = {box_over_ground(cam, -0.9, 0.9, 12.0, 16.5, 1.5)};
  auto out = (*tracker)->process(scene(cam, 7), seconds_to_ns(0.0), std::nullopt, std::nullopt, lead);
  EXPECT_TRUE(out.ok()) << out.status().to_string();
  if (!out.ok()) return std::nullopt;
  const LaneEstimate* l = find(*out, BoundaryPosition::kEgoLeft);
  const LaneEstimate* r = find(*out, BoundaryPosition::kEgoRight);
  if (!l || !r) return std::nullopt;
  return Sides{lane_boundary_x(l->boundary, 25.0), lane_boundary_x(r->boundary, 25.0)};
}

TEST(LeadVehicleRefit, RefitKeepsACorrectSideAndMirrorsAboutTheLeadVehicle) {
  const auto with = fit(true);
  ASSERT_TRUE(with.has_value());
  EXPECT_NEAR(with->left, kLeftX, 0.1);
  EXPECT_NEAR(with->right, kRightX, 0.15);
  const auto without = fit(false);
  ASSERT_TRUE(without.has_value());
  RecordProperty("without_left", std::to_string(without->left));
  RecordProperty("without_right", std::to_string(without->right));
  EXPECT_TRUE(LaneParams{}.fit.lead_vehicle_refit_kept_side) << "on by default (docs/lanes.md, session 8 second pass)";
}

TEST(LeadVehicleRefit, KeysAreReadAndRangeChecked) {
  auto cfg = ConfigReader::from_string("lane:\n  fit:\n    lead_vehicle_refit_kept_side: false\n"
                                       "    lead_vehicle_refit_gate: 0.5\n");
  ASSERT_TRUE(cfg.ok());
  auto p = load_lane_params(cfg->section("lane"));
  ASSERT_TRUE(p.ok()) << p.status().to_string();
  EXPECT_TRUE(cfg->finish().ok());
  EXPECT_FALSE(p->fit.lead_vehicle_refit_kept_side);
  EXPECT_DOUBLE_EQ(p->fit.lead_vehicle_refit_gate, 0.5);
  auto bad = ConfigReader::from_string("lane:\n  fit:\n    lead_vehicle_refit_gate: 0.01\n");
  ASSERT_TRUE(bad.ok());
  auto q = load_lane_params(bad->section("lane"));
  ASSERT_FALSE(q.ok());
  EXPECT_NE(q.status().message().find("lane.fit.lead_vehicle_refit_gate"), std::string::npos) << q.status().message();
}

}  // namespace
}  // namespace surround::lane
