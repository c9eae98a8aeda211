// Issue 6, session 8: the band around each vehicle box (lane.vehicle_mask.fringe_px) where a candidate must be
// a bright bar against both sides (fringe_side_contrast) to be fitted.
#include <gtest/gtest.h>

#include <cmath>

#include "render_road.hpp"
#include "surround/common/config.hpp"
#include "surround/lane/lane_params.hpp"
#include "surround/lane/lane_tracker.hpp"
#include "surround/lane/vehicle_mask.hpp"

namespace surround::lane {
namespace {

using testing::box_over_ground;
using testing::find;
using testing::render_ground;
using testing::road_camera;

// A dark vehicle (50) standing on x in [2.55, 4.4] m, 8-30 m ahead, with its dark shadow strip (50) on the road
// at x in [2.15, 2.35] m: the asphalt (100) between them is a bar brighter than both sides, just outside the
// vehicle's box, solid over the vehicle's length. The ego lines are paint (220): the left solid, the right dashed.
struct ShadowGapScene {
  camera::PinholeCamera cam = road_camera();
  double z0 = 8.0, z1 = 30.0;  // [m]
  VehicleBox box = box_over_ground(cam, 2.55, 4.4, z0, z1);
  bool drawn = true;  // false: the box is given but the road is bare (no vehicle, no shadow)

  cv::Mat render(int k) const {
    const double travelled = 1.0 * k;
    return render_ground(
        cam,
        [&](double x, double z) {
          if (std::abs(x + 1.8) < 0.075) return 220;
          const double s = z + travelled;
          if (std::abs(x - 1.8) < 0.075 && s - 12.0 * std::floor(s / 12.0) < 3.0) return 220;
          if (z > z0 && z < z1 && drawn && ((x > 2.15 && x < 2.35) || (x > 2.55 && x < 4.4))) return 50;
          return 100;
        },
        80 + k);
  }
};

struct RunResult {
  double right_error = 0;  // [m] mean |x_right(20 m) - 1.8| over frames 10..29 (1 m when not reported)
  int removed = 0;         // candidates removed by the mask over all frames
};

RunResult run(const ShadowGapScene& scene, const LaneParams& params) {
  auto tracker = LaneTracker::create(params, scene.cam);
  EXPECT_TRUE(tracker.ok());
  RunResult r;
  int n = 0;
  for (int k = 0; k < 30; ++k) {
    auto out = (*tracker)->process(scene.render(k), seconds_to_ns(k / 25.0), 25.0, 0.0, {scene.box});
    EXPECT_TRUE(out.ok());
    r.removed += out->candidates_on_vehicles;
    if (k < 10) continue;
    const LaneEstimate* e = find(*out, BoundaryPosition::kEgoRight);
    r.right_error += e ? std::abs(lane_boundary_x(e->boundary, 20.0) - 1.8) : 1.0;
    ++n;
  }
  r.right_error /= n;
  return r;
}

TEST(LaneTrackerVehicleFringe, NonBarCandidatesBesideAVehicleAreDroppedAndThePaintKept) {
  ShadowGapScene scene;
  LaneParams plain;  // fringe off
  plain.vehicle_mask.fringe_px = 0.0;
  LaneParams fringe;
  fringe.vehicle_mask.fringe_relative_contrast = 0.0;  // the absolute test
  fringe.vehicle_mask.fringe_px = 12.0;
  fringe.vehicle_mask.fringe_side_contrast = 60.0;
  const RunResult without = run(scene, plain);
  const RunResult with = run(scene, fringe);
  scene.drawn = false;
  const RunResult control_without = run(scene, plain);
  const RunResult control_with = run(scene, fringe);
  // Non-bars within 12 px of the box go as well: on the bare road weak noise maxima (~6 a frame here), beside the
  // drawn vehicle also the candidates its and its shadow's edges make (the asphalt bar between them, the
  // filter's lobes beside the dark edges).
  const int beside_vehicle = with.removed - without.removed;
  const int bare_road = control_with.removed - control_without.removed;
  EXPECT_GT(bare_road, 0);
  EXPECT_GT(beside_vehicle, bare_road + 30) << beside_vehicle << " vs " << bare_road;
  EXPECT_LT(with.right_error, 0.1);
  EXPECT_LE(with.right_error, without.right_error + 0.01);
}

TEST(LaneTrackerVehicleFringe, PaintInTheFringeIsKept) {
  // A fringe so wide that it holds the ego right line: the paint (120 grey levels above the road) stays, so the
  // output is that of the plain box on a road without the vehicle's bar.
  const camera::PinholeCamera cam = road_camera();
  const std::vector<testing::PaintedBoundary> road = {{-1.8, MarkingType::kSolid}, {1.8, MarkingType::kSolid}};
  const VehicleBox box = box_over_ground(cam, 2.6, 4.4, 10.0, 22.0, 1.5);
  LaneParams plain;
  plain.vehicle_mask.fringe_px = 0.0;
  LaneParams wide = plain;
  wide.vehicle_mask.fringe_px = 50.0;
  wide.vehicle_mask.fringe_side_contrast = 60.0;
  wide.vehicle_mask.fringe_relative_contrast = 0.0;  // the absolute test
  auto a = LaneTracker::create(plain, cam);
  auto b = LaneTracker::create(wide, cam);
  ASSERT_TRUE(a.ok() && b.ok());
  for (int k = 0; k < 10; ++k) {
    const cv::Mat img = testing::render_road(cam, road, 0.8 * k, 20 + k);
    auto oa = (*a)->process(img, seconds_to_ns(k / 25.0), 20.0, 0.0, {box});
    auto ob = (*b)->process(img, seconds_to_ns(k / 25.0), 20.0, 0.0, {box});
    ASSERT_TRUE(oa.ok() && ob.ok());
    // Only weak noise candidates in the band may go; the ego line's ~1 per IPM row stay.
    EXPECT_LE(ob->candidates_on_vehicles - oa->candidates_on_vehicles, 5) << k;
    const LaneEstimate* r = find(*ob, BoundaryPosition::kEgoRight);
    ASSERT_NE(r, nullptr);
    EXPECT_NEAR(lane_boundary_x(r->boundary, 20.0), 1.8, 0.05);
  }
}

TEST(LaneTrackerVehicleFringe, NoBoxesNoFringe) {
  const camera::PinholeCamera cam = road_camera();
  const std::vector<testing::PaintedBoundary> road = {{-1.8, MarkingType::kSolid}, {1.8, MarkingType::kDashed}};
  LaneParams fringe;
  fringe.vehicle_mask.fringe_px = 12.0;
  LaneParams off;
  off.vehicle_mask.fringe_px = 0.0;
  auto a = LaneTracker::create(off, cam);
  auto b = LaneTracker::create(fringe, cam);
  ASSERT_TRUE(a.ok() && b.ok());
  for (int k = 0; k < 10; ++k) {
    const cv::Mat img = testing::render_road(cam, road, 1.0 * k, 30 + k);
    auto oa = (*a)->process(img, seconds_to_ns(k / 25.0), 25.0, 0.0);
    auto ob = (*b)->process(img, seconds_to_ns(k / 25.0), 25.0, 0.0, {});
    ASSERT_TRUE(oa.ok() && ob.ok());
    ASSERT_EQ(oa->lanes.size(), ob->lanes.size());
    for (std::size_t i = 0; i < oa->lanes.size(); ++i) {
      EXPECT_DOUBLE_EQ(oa->lanes[i].boundary.lateral_offset, ob->lanes[i].boundary.lateral_offset);
    }
  }
}

// Session 8, second pass: the relative bar test (fringe_relative_contrast) sets the fringe's threshold from the
// frame's own paint, so faint paint (50 grey levels above the road, below the absolute 60) beside a box stays.
TEST(LaneTrackerVehicleFringe, RelativeTestKeepsFaintPaintInTheFringe) {
  const camera::PinholeCamera cam = road_camera();
  const VehicleBox box = box_over_ground(cam, 2.6, 4.4, 10.0, 22.0, 1.5);
  auto faint_road = [](double x, double) { return std::abs(std::abs(x) - 1.8) < 0.075 ? 150 : 100; };
  LaneParams plain;
  plain.vehicle_mask.fringe_px = 0.0;
  LaneParams absolute = plain;
  absolute.vehicle_mask.fringe_px = 50.0;
  absolute.vehicle_mask.fringe_side_contrast = 60.0;
  absolute.vehicle_mask.fringe_relative_contrast = 0.0;
  LaneParams relative = absolute;
  relative.vehicle_mask.fringe_relative_contrast = 0.4;
  relative.vehicle_mask.fringe_reference_quantile = 0.9;
  auto a = LaneTracker::create(plain, cam);
  auto b = LaneTracker::create(absolute, cam);
  auto c = LaneTracker::create(relative, cam);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  int absolute_extra = 0, relative_extra = 0;
  for (int k = 0; k < 10; ++k) {
    const cv::Mat img = render_ground(cam, faint_road, 40 + k);
    auto oa = (*a)->process(img, seconds_to_ns(k / 25.0), 20.0, 0.0, {box});
    auto ob = (*b)->process(img, seconds_to_ns(k / 25.0), 20.0, 0.0, {box});
    auto oc = (*c)->process(img, seconds_to_ns(k / 25.0), 20.0, 0.0, {box});
    ASSERT_TRUE(oa.ok() && ob.ok() && oc.ok());
    absolute_extra += ob->candidates_on_vehicles - oa->candidates_on_vehicles;
    relative_extra += oc->candidates_on_vehicles - oa->candidates_on_vehicles;
    EXPECT_LE(oc->candidates_on_vehicles - oa->candidates_on_vehicles, 5) << k;
    if (k < 3) continue;
    const LaneEstimate* r = find(*oc, BoundaryPosition::kEgoRight);
    ASSERT_NE(r, nullptr) << k;
    EXPECT_NEAR(lane_boundary_x(r->boundary, 20.0), 1.8, 0.05) << k;
  }
  // The absolute threshold drops the faint line's candidates in the band (about one per IPM row).
  EXPECT_GT(absolute_extra, relative_extra + 100) << absolute_extra << " vs " << relative_extra;
}

TEST(LaneTrackerVehicleFringe, RelativeTestDropsTheVehicleCandidates) {
  ShadowGapScene scene;
  LaneParams plain;
  plain.vehicle_mask.fringe_px = 0.0;
  LaneParams relative;
  relative.vehicle_mask.fringe_px = 12.0;
  relative.vehicle_mask.fringe_relative_contrast = 0.4;
  relative.vehicle_mask.fringe_reference_quantile = 0.9;
  const RunResult without = run(scene, plain);
  const RunResult with = run(scene, relative);
  scene.drawn = false;
  const RunResult control_without = run(scene, plain);
  const RunResult control_with = run(scene, relative);
  const int beside_vehicle = with.removed - without.removed;
  const int bare_road = control_with.removed - control_without.removed;
  EXPECT_GT(beside_vehicle, bare_road + 30) << beside_vehicle << " vs " << bare_road;
  EXPECT_LT(with.right_error, 0.1);
  EXPECT_LE(with.right_error, without.right_error + 0.01);
}

TEST(LaneParams, RelativeFringeKeysAreReadAndRangeChecked) {
  auto cfg = ConfigReader::from_string(
      "lane:\n  vehicle_mask:\n    fringe_relative_contrast: 0.4\n    fringe_reference_quantile: 0.9\n");
  ASSERT_TRUE(cfg.ok());
  auto p = load_lane_params(cfg->section("lane"));
  ASSERT_TRUE(p.ok()) << p.status().to_string();
  EXPECT_TRUE(cfg->finish().ok());
  EXPECT_DOUBLE_EQ(p->vehicle_mask.fringe_relative_contrast, 0.4);
  EXPECT_DOUBLE_EQ(p->vehicle_mask.fringe_reference_quantile, 0.9);
  for (const char* bad : {"lane:\n  vehicle_mask:\n    fringe_relative_contrast: 2.5\n",
                          "lane:\n  vehicle_mask:\n    fringe_reference_quantile: 1.5\n"}) {
    auto c = ConfigReader::from_string(bad);
    ASSERT_TRUE(c.ok());
    auto q = load_lane_params(c->section("lane"));
    ASSERT_FALSE(q.ok()) << bad;
    EXPECT_NE(q.status().message().find("lane.vehicle_mask.fringe_re"), std::string::npos) << q.status().message();
  }
  LaneParams direct;
  direct.vehicle_mask.fringe_reference_quantile = -0.1;
  auto m = VehicleMask::create({}, direct.vehicle_mask);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.status().message().find("fringe_reference_quantile"), std::string::npos) << m.status().message();
}

TEST(LaneParams, FringeKeysAreReadAndRangeChecked) {
  auto cfg = ConfigReader::from_string("lane:\n  vehicle_mask:\n    fringe_px: 12\n    fringe_side_contrast: 60\n");
  ASSERT_TRUE(cfg.ok());
  auto p = load_lane_params(cfg->section("lane"));
  ASSERT_TRUE(p.ok()) << p.status().to_string();
  EXPECT_TRUE(cfg->finish().ok());
  EXPECT_DOUBLE_EQ(p->vehicle_mask.fringe_px, 12.0);
  EXPECT_DOUBLE_EQ(p->vehicle_mask.fringe_side_contrast, 60.0);
  EXPECT_DOUBLE_EQ(LaneParams{}.vehicle_mask.fringe_px, 12.0);  // on by default since session 8's second pass
  for (const char* bad : {"lane:\n  vehicle_mask:\n    fringe_px: 51\n",
                          "lane:\n  vehicle_mask:\n    fringe_side_contrast: -1\n"}) {
    auto c = ConfigReader::from_string(bad);
    ASSERT_TRUE(c.ok());
    auto q = load_lane_params(c->section("lane"));
    ASSERT_FALSE(q.ok()) << bad;
    EXPECT_NE(q.status().message().find("lane.vehicle_mask.fringe"), std::string::npos) << q.status().message();
  }
  LaneParams direct;
  direct.vehicle_mask.fringe_px = -2.0;
  auto m = VehicleMask::create({}, direct.vehicle_mask);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.status().message().find("lane.vehicle_mask.fringe_px"), std::string::npos) << m.status().message();
}

}  // namespace
}  // namespace surround::lane
