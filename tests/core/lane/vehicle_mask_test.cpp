// Section 5.4.1: marking candidates on vehicles are removed before the fit (Eq. 5.7-5.8).
#include "surround/lane/vehicle_mask.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <random>

#include "render_road.hpp"
#include "surround/lane/lane_tracker.hpp"
#include "surround/lane/vanishing_point.hpp"

namespace surround::lane {
namespace {

using testing::PaintedBoundary;
using testing::box_over_ground;
using testing::find;
using testing::render_road;
using testing::road_camera;

// --- VehicleMask: Eq. 5.8 on rectangles ---

TEST(VehicleMask, MarkingRectangleInsideABoxIsCoveredAndOneOutsideIsNot) {
  VehicleMaskParams p;
  p.marking_size_px = 4.0;
  auto mask = VehicleMask::create({{100, 50, 40, 30}}, p);
  ASSERT_TRUE(mask.ok()) << mask.status().to_string();
  EXPECT_TRUE(mask->covers_marking({120, 65}));   // centre inside
  EXPECT_TRUE(mask->covers_marking({98.5, 65}));  // centre 1.5 px left of the box: the 4 x 4 rectangle reaches in
  EXPECT_FALSE(mask->covers_marking({98, 65}));   // touching the edge only: zero overlap area
  EXPECT_FALSE(mask->covers_marking({150, 65}));
  EXPECT_FALSE(mask->covers_marking({120, 90}));
  EXPECT_FALSE(mask->covers_pixel({98.5, 65}));  // the pixel itself is outside
}

TEST(VehicleMask, MarginGrowsEveryBox) {
  VehicleMaskParams p;
  p.marking_size_px = 2.0;
  p.box_margin_px = 10.0;
  auto mask = VehicleMask::create({{100, 50, 40, 30}}, p);
  ASSERT_TRUE(mask.ok());
  EXPECT_TRUE(mask->covers_marking({92, 65}));
  EXPECT_TRUE(mask->covers_marking({120, 88}));
  EXPECT_FALSE(mask->covers_marking({88, 65}));
  const cv::Mat m = mask->image_mask({200, 120});
  EXPECT_EQ(m.at<std::uint8_t>(65, 91), 255);
  EXPECT_EQ(m.at<std::uint8_t>(65, 89), 0);
  EXPECT_EQ(cv::countNonZero(m), 60 * 50);
}

TEST(VehicleMask, NoBoxesCoverNothing) {
  auto mask = VehicleMask::create({}, VehicleMaskParams{});
  ASSERT_TRUE(mask.ok());
  EXPECT_TRUE(mask->empty());
  EXPECT_FALSE(mask->covers_marking({0, 0}));
  EXPECT_EQ(cv::countNonZero(mask->image_mask({10, 10})), 0);
}

TEST(VehicleMask, NonFiniteOrNegativeSizeBoxIsRejectedNamingIt) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto a = VehicleMask::create({{0, 0, 10, 10}, {nan, 0, 10, 10}}, VehicleMaskParams{});
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(a.status().message().find("vehicle box 1"), std::string::npos) << a.status().message();
  EXPECT_NE(a.status().message().find("left_px"), std::string::npos) << a.status().message();
  auto b = VehicleMask::create({{0, 0, 10, -2}}, VehicleMaskParams{});
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(b.status().message().find("vehicle box 0"), std::string::npos) << b.status().message();
  EXPECT_NE(b.status().message().find("height_px"), std::string::npos) << b.status().message();
  auto c = VehicleMask::create({{0, 0, std::numeric_limits<double>::infinity(), 2}}, VehicleMaskParams{});
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.status().message().find("width_px"), std::string::npos) << c.status().message();
}

TEST(VehicleMask, OutOfRangeParametersNameTheKey) {
  VehicleMaskParams p;
  p.marking_size_px = 0.0;
  auto a = VehicleMask::create({}, p);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.status().message().find("lane.vehicle_mask.marking_size_px"), std::string::npos);
  p = VehicleMaskParams{};
  p.box_margin_px = -1.0;
  auto b = VehicleMask::create({}, p);
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.status().message().find("lane.vehicle_mask.box_margin_px"), std::string::npos);
  LaneParams lp;
  lp.vehicle_mask.marking_size_px = std::nan("");
  EXPECT_FALSE(LaneTracker::create(lp, road_camera()).ok());
}

// --- Ground contact (issue 6): a box beside the vanishing point keeps the road beside the vehicle's side ---

GroundContact contact_of(const camera::PinholeCamera& cam) {
  return GroundContact{forward_vanishing_point(cam), cam.extrinsics().height};
}

// The image point of ground point (x, z) [m].
Eigen::Vector2d ground_px(const camera::PinholeCamera& cam, double x, double z) {
  auto p = cam.project(x, z, 0.0);
  EXPECT_TRUE(p.has_value());
  return p ? *p : Eigen::Vector2d(0, 0);
}

bool inside(const VehicleBox& b, const Eigen::Vector2d& p) {
  return p.x() > b.left_px && p.x() < b.left_px + b.width_px && p.y() > b.top_px && p.y() < b.top_px + b.height_px;
}

TEST(VehicleMaskGroundContact, RoadBesideARightLaneVehicleIsKeptAndThePointsItHidesAreRemoved) {
  const camera::PinholeCamera cam = road_camera();
  // A 1.8 m wide car in the right lane: near side at x = 2.7 m, rear at 15 m, 1.5 m tall.
  const VehicleBox box = box_over_ground(cam, 2.7, 4.5, 15.0, 19.5, 1.5);
  const Eigen::Vector2d beside = ground_px(cam, 2.5, 16.0);  // road 0.2 m short of the car's side
  const Eigen::Vector2d behind = ground_px(cam, 4.0, 25.0);  // road hidden behind the car
  ASSERT_TRUE(inside(box, beside));
  ASSERT_TRUE(inside(box, behind));
  VehicleMaskParams p;
  p.vehicle_width = 1.8;
  auto rect = VehicleMask::create({box}, p, contact_of(cam));  // ground_contact off: the rectangle
  ASSERT_TRUE(rect.ok()) << rect.status().to_string();
  EXPECT_TRUE(rect->covers_marking(beside));
  EXPECT_TRUE(rect->covers_marking(behind));
  p.ground_contact = true;
  auto contact = VehicleMask::create({box}, p, contact_of(cam));
  ASSERT_TRUE(contact.ok()) << contact.status().to_string();
  EXPECT_FALSE(contact->covers_marking(beside));
  EXPECT_TRUE(contact->in_contact_triangle(beside));
  EXPECT_TRUE(contact->covers_marking(behind));
  EXPECT_FALSE(contact->in_contact_triangle(behind));
  // Beyond the near side, even just 0.2 m: on the vehicle's side of the line, removed.
  const Eigen::Vector2d under = ground_px(cam, 2.9, 16.0);
  ASSERT_TRUE(inside(box, under));
  EXPECT_TRUE(contact->covers_marking(under));
  // Without a contact geometry the flag cannot apply: the rectangle.
  auto no_geometry = VehicleMask::create({box}, p);
  ASSERT_TRUE(no_geometry.ok());
  EXPECT_TRUE(no_geometry->covers_marking(beside));
}

TEST(VehicleMaskGroundContact, LeftLaneVehicleIsTheMirrorImage) {
  const camera::PinholeCamera cam = road_camera();
  const VehicleBox box = box_over_ground(cam, -4.5, -2.7, 15.0, 19.5, 1.5);
  const Eigen::Vector2d beside = ground_px(cam, -2.5, 16.0);
  const Eigen::Vector2d behind = ground_px(cam, -4.0, 25.0);
  ASSERT_TRUE(inside(box, beside) && inside(box, behind));
  VehicleMaskParams p;
  p.ground_contact = true;
  p.vehicle_width = 1.8;
  auto mask = VehicleMask::create({box}, p, contact_of(cam));
  ASSERT_TRUE(mask.ok());
  EXPECT_FALSE(mask->covers_marking(beside));
  EXPECT_TRUE(mask->covers_marking(behind));
}

TEST(VehicleMaskGroundContact, WiderAssumedVehicleKeepsLess) {
  const camera::PinholeCamera cam = road_camera();
  const VehicleBox box = box_over_ground(cam, 2.7, 4.5, 15.0, 19.5, 1.5);
  const Eigen::Vector2d beside = ground_px(cam, 2.5, 16.0);
  VehicleMaskParams p;
  p.ground_contact = true;
  p.vehicle_width = 2.2;  // near side assumed at 2.3 m: the point at 2.5 m is on the vehicle's side
  auto mask = VehicleMask::create({box}, p, contact_of(cam));
  ASSERT_TRUE(mask.ok());
  EXPECT_TRUE(mask->covers_marking(beside));
}

TEST(VehicleMaskGroundContact, BoxStraddlingTheVanishingPointKeepsTheFullRectangle) {
  const camera::PinholeCamera cam = road_camera();
  const VehicleBox box = box_over_ground(cam, -0.9, 0.9, 15.0, 19.5, 1.5);  // the car ahead in the ego lane
  VehicleMaskParams p;
  auto rect = VehicleMask::create({box}, p);
  p.ground_contact = true;
  auto contact = VehicleMask::create({box}, p, contact_of(cam));
  ASSERT_TRUE(rect.ok() && contact.ok());
  int covered = 0;
  for (double u = box.left_px - 5; u < box.left_px + box.width_px + 5; u += 1.0) {
    for (double v = box.top_px - 5; v < box.top_px + box.height_px + 5; v += 1.0) {
      EXPECT_EQ(contact->covers_marking({u, v}), rect->covers_marking({u, v})) << u << ", " << v;
      EXPECT_FALSE(contact->in_contact_triangle({u, v}));
      covered += rect->covers_marking({u, v});
    }
  }
  EXPECT_GT(covered, 100);
}

TEST(VehicleMaskGroundContact, BadGeometryOrWidthIsRejectedNamingIt) {
  VehicleMaskParams p;
  p.ground_contact = true;
  auto a = VehicleMask::create({{0, 0, 10, 10}}, p, GroundContact{{352, 240}, 0.0});
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.status().message().find("camera height"), std::string::npos) << a.status().message();
  auto b = VehicleMask::create({{0, 0, 10, 10}}, p, GroundContact{{std::nan(""), 240}, 1.3});
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.status().message().find("vanishing point"), std::string::npos) << b.status().message();
  p.vehicle_width = 6.0;
  auto c = VehicleMask::create({}, p);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.status().message().find("lane.vehicle_mask.vehicle_width"), std::string::npos) << c.status().message();
}

TEST(LaneTrackerVehicleMask, GroundContactKeepsTheEgoLineBesideATruckAndRemovesNoMoreThanTheRectangle) {
  const camera::PinholeCamera cam = road_camera();
  const std::vector<PaintedBoundary> road = {{-1.8, MarkingType::kSolid}, {1.8, MarkingType::kSolid}};
  // A 2.5 m wide truck in the right lane, near side at 2.5 m, 10-22 m ahead (the road under it is painted here,
  // so only the box decides). Its box covers the ego right line from 10 m to about 15.8 m.
  const VehicleBox box = box_over_ground(cam, 2.5, 5.0, 10.0, 22.0, 3.0);
  LaneParams rect_params;
  rect_params.vehicle_mask.vehicle_width = 2.5;
  LaneParams contact_params = rect_params;
  contact_params.vehicle_mask.ground_contact = true;
  auto rect = LaneTracker::create(rect_params, cam);
  auto contact = LaneTracker::create(contact_params, cam);
  ASSERT_TRUE(rect.ok() && contact.ok());
  LaneFrameOutput r, c;
  for (int k = 0; k < 10; ++k) {
    const TimestampNs t = seconds_to_ns(k / 25.0);
    const cv::Mat img = render_road(cam, road, 0.8 * k, 10 + k);
    auto orr = (*rect)->process(img, t, 20.0, 0.0, {box});
    auto oc = (*contact)->process(img, t, 20.0, 0.0, {box});
    ASSERT_TRUE(orr.ok() && oc.ok());
    r = *orr;
    c = *oc;
  }
  EXPECT_EQ(r.candidates, c.candidates);
  // About one candidate per 0.1 m IPM row of the right line in the box: counted in the corner triangle by both,
  // removed by the rectangle only.
  EXPECT_GE(r.candidates_beside_vehicles, 30);
  EXPECT_EQ(c.candidates_beside_vehicles, r.candidates_beside_vehicles);
  EXPECT_GE(r.candidates_on_vehicles, r.candidates_beside_vehicles);
  EXPECT_EQ(c.candidates_on_vehicles, r.candidates_on_vehicles - r.candidates_beside_vehicles);
  for (const Eigen::Vector2d& xz : c.beside_vehicle_points) {
    EXPECT_NEAR(xz.x(), 1.8, 0.3) << "z " << xz.y();  // the ego right line, nothing under the truck
    EXPECT_LT(xz.y(), 17.0);
  }
  const LaneEstimate* cr = find(c, BoundaryPosition::kEgoRight);
  ASSERT_NE(cr, nullptr);
  EXPECT_NEAR(lane_boundary_x(cr->boundary, 12.0), 1.8, 0.1);
}

// --- LaneTracker with vehicle boxes ---

TEST(LaneTrackerVehicleMask, CandidatesOnABoxAreRemovedAndOthersKept) {
  const camera::PinholeCamera cam = road_camera();
  const std::vector<PaintedBoundary> road = {{-1.8, MarkingType::kSolid}, {1.8, MarkingType::kSolid}};
  const std::vector<PaintedBoundary> left_only = {{-1.8, MarkingType::kSolid}};
  // A box over the right marking from 12 to 22 m (a stopped car would hide it; here it is painted).
  const VehicleBox box = box_over_ground(cam, 1.5, 2.1, 12.0, 22.0);
  auto masked = LaneTracker::create(LaneParams{}, cam);
  auto plain = LaneTracker::create(LaneParams{}, cam);
  auto left = LaneTracker::create(LaneParams{}, cam);
  ASSERT_TRUE(masked.ok() && plain.ok() && left.ok());
  LaneFrameOutput m, p, l;
  for (int k = 0; k < 10; ++k) {
    const TimestampNs t = seconds_to_ns(k / 25.0);
    const cv::Mat img = render_road(cam, road, 0.8 * k, 10 + k);
    auto om = (*masked)->process(img, t, 20.0, 0.0, {box});
    auto op = (*plain)->process(img, t, 20.0, 0.0);
    auto ol = (*left)->process(render_road(cam, left_only, 0.8 * k, 10 + k), t, 20.0, 0.0);
    ASSERT_TRUE(om.ok() && op.ok() && ol.ok());
    m = *om;
    p = *op;
    l = *ol;
  }
  EXPECT_EQ(p.candidates_on_vehicles, 0);
  EXPECT_EQ(m.candidates, p.candidates);  // the mask comes after the extraction
  // The right marking leaves about one candidate per IPM row (0.1 m) over 12-22 m: those go, the
  // left marking's and the right marking's outside the box stay.
  const int right_marking = p.candidates - l.candidates;
  EXPECT_GT(right_marking, 200);
  EXPECT_GE(m.candidates_on_vehicles, 80);
  EXPECT_LE(m.candidates_on_vehicles, 160);
  EXPECT_LT(m.candidates_on_vehicles, right_marking / 2);
  const LaneEstimate* ml = find(m, BoundaryPosition::kEgoLeft);
  const LaneEstimate* mr = find(m, BoundaryPosition::kEgoRight);
  ASSERT_NE(ml, nullptr);
  ASSERT_NE(mr, nullptr);
  EXPECT_NEAR(lane_boundary_x(ml->boundary, 20.0), -1.8, 0.1);
  EXPECT_NEAR(lane_boundary_x(mr->boundary, 20.0), 1.8, 0.1);
  bool timed = false;
  for (const auto& s : m.timings) timed = timed || s.stage == "vehicle_mask";
  EXPECT_TRUE(timed);
}

TEST(LaneTrackerVehicleMask, EmptyBoxListGivesTheOutputOfTheCallWithoutBoxes) {
  const camera::PinholeCamera cam = road_camera();
  const std::vector<PaintedBoundary> road = {
      {-5.4, MarkingType::kSolid}, {-1.8, MarkingType::kDashed}, {1.8, MarkingType::kSolid}};
  // A box above the horizon covers no ground: it must not change anything either.
  const VehicleBox sky{300, 10, 100, 40};
  ASSERT_LT(sky.top_px + sky.height_px, cam.horizon_row_px());
  auto a = LaneTracker::create(LaneParams{}, cam);
  auto b = LaneTracker::create(LaneParams{}, cam);
  auto c = LaneTracker::create(LaneParams{}, cam);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  for (int k = 0; k < 20; ++k) {
    const TimestampNs t = seconds_to_ns(k / 25.0);
    const cv::Mat img = render_road(cam, road, 1.0 * k, 40 + k);
    auto oa = (*a)->process(img, t, 25.0, 0.01);
    auto ob = (*b)->process(img, t, 25.0, 0.01, {});
    auto oc = (*c)->process(img, t, 25.0, 0.01, {sky});
    ASSERT_TRUE(oa.ok() && ob.ok() && oc.ok());
    for (const LaneFrameOutput* o : {&*ob, &*oc}) {
      EXPECT_EQ(o->candidates, oa->candidates);
      EXPECT_EQ(o->candidates_on_vehicles, 0);
      EXPECT_EQ(o->valid, oa->valid);
      ASSERT_EQ(o->lanes.size(), oa->lanes.size()) << k;
      for (std::size_t i = 0; i < oa->lanes.size(); ++i) {
        const LaneBoundary& x = oa->lanes[i].boundary;
        const LaneBoundary& y = o->lanes[i].boundary;
        EXPECT_EQ(x.position, y.position);
        EXPECT_EQ(x.marking, y.marking);
        EXPECT_DOUBLE_EQ(x.lateral_offset, y.lateral_offset);
        EXPECT_DOUBLE_EQ(x.heading, y.heading);
        EXPECT_DOUBLE_EQ(x.curvature, y.curvature);
        EXPECT_DOUBLE_EQ(x.confidence, y.confidence);
        EXPECT_EQ(oa->lanes[i].image_polyline, o->lanes[i].image_polyline);
      }
    }
  }
}

// A vehicle in the right lane at 9-22 m, as a dark body in the image with a bright highlight
// streak that lies like a solid stripe 0.6 m right of the (dashed) right marking. Unmasked, the
// streak out-weighs the dashes and takes the right boundary; masked (Section 5.4.1), it is removed.
struct HighlightScene {
  camera::PinholeCamera cam = road_camera();
  std::vector<PaintedBoundary> road = {{-1.8, MarkingType::kSolid}, {1.8, MarkingType::kDashed}};
  double streak_x = 2.4, streak_width = 0.25, streak_z0 = 9.0, streak_z1 = 22.0;  // [m]
  VehicleBox box = box_over_ground(cam, 2.1, 2.7, 9.0, 22.0);

  cv::Mat render(int k) const {
    cv::Mat img = render_road(cam, road, 1.0 * k, 70 + k);
    std::mt19937 rng(900 + k);
    std::normal_distribution<double> noise(0.0, 4.0);
    const int u0 = static_cast<int>(box.left_px), v0 = static_cast<int>(box.top_px);
    const int u1 = static_cast<int>(box.left_px + box.width_px), v1 = static_cast<int>(box.top_px + box.height_px);
    for (int v = v0; v < v1; ++v) {
      for (int u = u0; u < u1; ++u) {
        auto g = cam.ground_point(u, v);
        const bool streak =
            g && std::abs(g->x() - streak_x) < 0.5 * streak_width && g->y() > streak_z0 && g->y() < streak_z1;
        const int value = static_cast<int>(std::lround((streak ? 235.0 : 60.0) + noise(rng)));
        const auto c = static_cast<std::uint8_t>(std::clamp(value, 0, 255));
        img.at<cv::Vec3b>(v, u) = cv::Vec3b(c, c, c);
      }
    }
    return img;
  }
};

// Mean |x_right(20 m) - truth| [m] over frames 10..29 (an unreported boundary counts as 1 m).
double right_boundary_error(const HighlightScene& scene, bool masked, int* removed) {
  auto tracker = LaneTracker::create(LaneParams{}, scene.cam);
  EXPECT_TRUE(tracker.ok());
  double sum = 0;
  int n = 0;
  *removed = 0;
  for (int k = 0; k < 30; ++k) {
    const std::vector<VehicleBox> boxes = masked ? std::vector<VehicleBox>{scene.box} : std::vector<VehicleBox>{};
    auto out = (*tracker)->process(scene.render(k), seconds_to_ns(k / 25.0), 25.0, 0.0, boxes);
    EXPECT_TRUE(out.ok());
    *removed += out->candidates_on_vehicles;
    if (k < 10) continue;
    const LaneEstimate* r = find(*out, BoundaryPosition::kEgoRight);
    sum += r ? std::abs(lane_boundary_x(r->boundary, 20.0) - 1.8) : 1.0;
    ++n;
  }
  return sum / n;
}

TEST(LaneTrackerVehicleMask, HighlightOnAVehiclePullsTheFitOnlyWithoutTheMask) {
  const HighlightScene scene;
  int removed_plain = 0, removed_masked = 0;
  const double error_plain = right_boundary_error(scene, false, &removed_plain);
  const double error_masked = right_boundary_error(scene, true, &removed_masked);
  EXPECT_EQ(removed_plain, 0);
  EXPECT_GT(removed_masked, 0);
  EXPECT_GT(error_plain, 0.3) << "the scene must pull the unmasked fit";
  EXPECT_LT(error_masked, error_plain);
  EXPECT_LT(error_masked, 0.1);
}

TEST(LaneTrackerVehicleMask, BadBoxIsRejectedNamingItAndLeavesTheStateAlone) {
  const camera::PinholeCamera cam = road_camera();
  auto tracker = LaneTracker::create(LaneParams{}, cam);
  ASSERT_TRUE(tracker.ok());
  const cv::Mat img = render_road(cam, {{-1.8, MarkingType::kSolid}, {1.8, MarkingType::kSolid}}, 0.0, 3);
  ASSERT_TRUE((*tracker)->process(img, 1000, 20.0, 0.0).ok());
  auto bad = (*tracker)->process(img, 3000, 20.0, 0.0, {{10, 10, 5, 5}, {0, 0, -1, 4}});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(bad.status().message().find("vehicle box 1"), std::string::npos) << bad.status().message();
  EXPECT_NE(bad.status().message().find("width_px"), std::string::npos) << bad.status().message();
  auto nan = (*tracker)->process(img, 3000, 20.0, 0.0, {{std::nan(""), 10, 5, 5}});
  ASSERT_FALSE(nan.ok());
  EXPECT_EQ(nan.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(nan.status().message().find("vehicle box 0"), std::string::npos) << nan.status().message();
  // The rejected frames did not advance the clock: a frame between them and the last good one is fine.
  EXPECT_TRUE((*tracker)->process(img, 2000, 20.0, 0.0).ok());
}

TEST(LaneTrackerVehicleMask, MaskRidgeZeroesTheRidgeUnderTheBox) {
  const camera::PinholeCamera cam = road_camera();
  LaneParams p;
  p.vehicle_mask.mask_ridge = true;
  auto tracker = LaneTracker::create(p, cam);
  ASSERT_TRUE(tracker.ok());
  const VehicleBox box = box_over_ground(cam, 1.5, 2.1, 12.0, 22.0);
  const cv::Mat img = render_road(cam, {{-1.8, MarkingType::kSolid}, {1.8, MarkingType::kSolid}}, 0.0, 5);
  auto out = (*tracker)->process(img, 0, 20.0, 0.0, {box});
  ASSERT_TRUE(out.ok());
  EXPECT_GT(out->candidates_on_vehicles, 0);
  const cv::Mat ridge = (*tracker)->last_ridge();
  const IpmParams ipm;  // the default region
  auto cell = [&](double x, double z) {
    return ridge.at<float>(static_cast<int>((ipm.z_max - z) / ipm.resolution_z),
                           static_cast<int>((x - ipm.x_min) / ipm.resolution_x));
  };
  double under = 0, left = 0;
  for (double dx = -0.1; dx <= 0.1; dx += 0.05) {
    under = std::max<double>(under, cell(1.8 + dx, 17.0));
    left = std::max<double>(left, cell(-1.8 + dx, 17.0));
  }
  EXPECT_EQ(under, 0.0);
  EXPECT_GT(left, p.filter.min_ridge_response);
}

}  // namespace
}  // namespace surround::lane
