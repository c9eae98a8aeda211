// The lead vehicle centres a first fit (lane.fit.lead_vehicle_centring): in slow traffic the ego boundary
// beside a neighbouring car is hidden under it and the fit finds the car's edge farther out; a vehicle ahead
// in the ego lane, which drives near the lane's middle, tells that side is off, and it is laid off from the
// other side mirrored about the vehicle. Nothing changes without a lead vehicle, for a lane centred on it,
// or for a vehicle off the camera's path.
#include <gtest/gtest.h>

#include "render_road.hpp"
#include "surround/common/config.hpp"
#include "surround/lane/lane_params.hpp"
#include "surround/lane/lane_tracker.hpp"

namespace surround::lane {
namespace {

using testing::PaintedBoundary;
using testing::box_over_ground;
using testing::find;
using testing::render_road;
using testing::road_camera;

// The lane is [-1.6, 1.6] m; its right line is hidden (not painted), and a bright stripe 1.2 m farther out
// stands for the neighbouring car's sill, the edge a fit without a track finds instead.
constexpr double kLeftX = -1.6, kRightX = 1.6, kCarEdgeX = 2.8;  // [m]
const std::vector<PaintedBoundary> kHiddenRight = {{kLeftX, MarkingType::kSolid}, {kCarEdgeX, MarkingType::kSolid}};

LaneParams centring(bool on) {
  LaneParams p;
  p.fit.lead_vehicle_centring = on;
  return p;
}

// A car 1.8 m wide and 1.5 m high whose rear stands at z0 [m], centred at x [m].
VehicleBox car_at(const camera::PinholeCamera& cam, double x, double z0) {
  return box_over_ground(cam, x - 0.9, x + 0.9, z0, z0 + 4.5, 1.5);
}

// One image on its own (a first fit), the right ego boundary's x at z [m].
std::optional<double> right_x(const LaneParams& p, const std::vector<PaintedBoundary>& road,
                              const std::vector<VehicleBox>& boxes, double z) {
  const camera::PinholeCamera cam = road_camera();
  auto tracker = LaneTracker::create(p, cam);
  EXPECT_TRUE(tracker.ok());
  if (!tracker.ok()) return std::nullopt;
  auto out = (*tracker)->process(render_road(cam, road, 0.0, 5), seconds_to_ns(0.0), std::nullopt, std::nullopt, boxes);
  EXPECT_TRUE(out.ok()) << out.status().to_string();
  if (!out.ok()) return std::nullopt;
  const LaneEstimate* l = find(*out, BoundaryPosition::kEgoLeft);
  EXPECT_NE(l, nullptr);
  if (l) {
    EXPECT_NEAR(lane_boundary_x(l->boundary, z), kLeftX, 0.1);
  }
  const LaneEstimate* r = find(*out, BoundaryPosition::kEgoRight);
  if (!r) return std::nullopt;
  return lane_boundary_x(r->boundary, z);
}

TEST(LeadVehicleCentring, HiddenBoundaryBesideACarIsMirroredAboutTheLeadVehicle) {
  const std::vector<VehicleBox> lead = {car_at(road_camera(), 0.0, 12.0)};
  const auto without = right_x(centring(false), kHiddenRight, lead, 15.0);
  ASSERT_TRUE(without.has_value());
  EXPECT_NEAR(*without, kCarEdgeX, 0.1) << "without the rule the fit follows the car's edge";
  const auto with = right_x(centring(true), kHiddenRight, lead, 15.0);
  ASSERT_TRUE(with.has_value());
  EXPECT_NEAR(*with, kRightX, 0.15) << "mirrored about the lead vehicle at x = 0";
  EXPECT_TRUE(LaneParams{}.fit.lead_vehicle_centring) << "on by default (docs/lanes.md, seventh round)";
}

TEST(LeadVehicleCentring, MirroredWidthIsNotAMeasuredWidth) {
  // Independent images of the hidden-right road: the lane widths the mirrored fits give are not measurements.
  const camera::PinholeCamera cam = road_camera();
  for (const bool on : {false, true}) {
    auto tracker = LaneTracker::create(centring(on), cam);
    ASSERT_TRUE(tracker.ok());
    for (int k = 0; k < 6; ++k) {
      (*tracker)->reset_tracks();
      auto out = (*tracker)->process(render_road(cam, kHiddenRight, 0.0, 40 + k), seconds_to_ns(10.0 * k), std::nullopt,
                                     std::nullopt, {car_at(cam, 0.0, 12.0)});
      ASSERT_TRUE(out.ok()) << out.status().to_string();
    }
    EXPECT_EQ((*tracker)->measured_lane_width().has_value(), !on) << (on ? "centring on" : "centring off");
  }
}

TEST(LeadVehicleCentring, NothingChangesWithoutALeadVehicleOnTheCameraPath) {
  // No boxes; a car in the neighbouring lane (off the camera's path); a car beyond lead_vehicle_max_range.
  for (const std::vector<VehicleBox>& boxes :
       {std::vector<VehicleBox>{}, std::vector<VehicleBox>{car_at(road_camera(), 4.4, 12.0)},
        std::vector<VehicleBox>{car_at(road_camera(), 0.0, 30.0)}}) {
    const auto x = right_x(centring(true), kHiddenRight, boxes, 15.0);
    ASSERT_TRUE(x.has_value());
    EXPECT_NEAR(*x, kCarEdgeX, 0.1);
  }
}

TEST(LeadVehicleCentring, LaneCentredOnTheLeadVehicleIsKept) {
  // Both lines painted, a 4.0 m lane with the lead vehicle 0.3 m right of its centre (within max_offset).
  const std::vector<PaintedBoundary> road = {{kLeftX, MarkingType::kSolid}, {2.4, MarkingType::kSolid}};
  const auto x = right_x(centring(true), road, {car_at(road_camera(), 0.7, 12.0)}, 15.0);
  ASSERT_TRUE(x.has_value());
  EXPECT_NEAR(*x, 2.4, 0.1);
}

TEST(LeadVehicleCentring, KeysAreReadAndRangeChecked) {
  auto cfg = ConfigReader::from_string(
      "lane:\n  fit:\n    lead_vehicle_centring: false\n    lead_vehicle_max_offset: 0.7\n"
      "    lead_vehicle_max_range: 30\n    lead_vehicle_min_width: 1.5\n");
  ASSERT_TRUE(cfg.ok());
  auto p = load_lane_params(cfg->section("lane"));
  ASSERT_TRUE(p.ok()) << p.status().to_string();
  EXPECT_TRUE(cfg->finish().ok());
  EXPECT_FALSE(p->fit.lead_vehicle_centring);
  EXPECT_DOUBLE_EQ(p->fit.lead_vehicle_max_offset, 0.7);
  EXPECT_DOUBLE_EQ(p->fit.lead_vehicle_max_range, 30.0);
  EXPECT_DOUBLE_EQ(p->fit.lead_vehicle_min_width, 1.5);
  for (const auto& [yaml, key] : std::vector<std::pair<std::string, std::string>>{
           {"lane:\n  fit:\n    lead_vehicle_max_offset: -0.1\n", "lane.fit.lead_vehicle_max_offset"},
           {"lane:\n  fit:\n    lead_vehicle_max_range: 0.5\n", "lane.fit.lead_vehicle_max_range"},
           {"lane:\n  fit:\n    lead_vehicle_min_width: 11\n", "lane.fit.lead_vehicle_min_width"},
           {"lane:\n  fit:\n    lead_vehicle_centring: 2\n", "lane.fit.lead_vehicle_centring"}}) {
    auto bad = ConfigReader::from_string(yaml);
    ASSERT_TRUE(bad.ok());
    auto q = load_lane_params(bad->section("lane"));
    ASSERT_FALSE(q.ok()) << yaml;
    EXPECT_NE(q.status().message().find(key), std::string::npos) << q.status().message();
  }
}

}  // namespace
}  // namespace surround::lane
