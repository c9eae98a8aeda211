// Session 8 (issue 4, marking types on new seeds): boundaries hidden for seconds by a vehicle alongside stay
// reported, and the marking evidence accumulated along the road reads far paint and dashes right.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "render_road.hpp"
#include "surround/common/config.hpp"
#include "surround/lane/lane_params.hpp"
#include "surround/lane/lane_tracker.hpp"
#include "surround/lane/marking_accumulator.hpp"
#include "surround/lane/marking_classifier.hpp"

namespace surround::lane {
namespace {

using testing::box_over_ground;
using testing::find;
using testing::Ground;
using testing::render_ground;
using testing::road_camera;

constexpr double kSpeed = 20.0;  // [m/s]
constexpr double kDt = 0.04;     // [s] 25 Hz
constexpr int kHideFrom = 20, kHideTo = 90;  // frames in which the vehicle alongside hides the line: 2.8 s, 56 m

bool on_line(double x, double line_x) { return std::abs(x - line_x) < 0.075; }  // 15 cm paint
bool dash(double s, double length, double gap) { return s - (length + gap) * std::floor(s / (length + gap)) < length; }

struct HoldCounts {
  int hidden_frames = 0, reported = 0;
  double worst_error = 0;  // [m] at 10 m of the reported boundary while hidden
};

// The ego left line (x = -1.8 m, dashed 3 m / 9 m) hidden beyond z = 9 m by a flat dark patch whose box is given,
// while the solid right line (1.8 m) is seen all along: only a piece of one dash (< 3 m, less than fit.min_length)
// shows near the camera, as behind the long truck of urban seed 4 at 22-25 s. `line_ends`: the left line is not
// painted at all while hidden (and nothing hides it), so the frames see bare road where it was.
HoldCounts hidden_ego_left(const LaneParams& params, bool line_ends = false) {
  const camera::PinholeCamera cam = road_camera();
  const VehicleBox box = box_over_ground(cam, -3.2, -0.6, 9.0, 40.0);
  auto tracker = LaneTracker::create(params, cam);
  EXPECT_TRUE(tracker.ok());
  HoldCounts c;
  for (int k = 0; k < kHideTo + 10; ++k) {
    const bool hidden = k >= kHideFrom && k < kHideTo;
    const double travelled = kSpeed * kDt * k;
    const Ground ground = [&](double x, double z) {
      if (hidden && !line_ends && x > -3.2 && x < -0.6 && z >= 9.0) return 70;
      const double s = z + travelled;
      const bool left = on_line(x, -1.8) && dash(s, 3.0, 9.0) && !(hidden && line_ends);
      return (left || on_line(x, 1.8)) ? 220 : 100;
    };
    std::vector<VehicleBox> boxes;
    if (hidden && !line_ends) boxes.push_back(box);
    auto out = (*tracker)->process(render_ground(cam, ground, 900 + k), seconds_to_ns(k * kDt), kSpeed, 0.0, boxes);
    EXPECT_TRUE(out.ok());
    if (!out.ok() || !hidden) continue;
    ++c.hidden_frames;
    if (const LaneEstimate* l = find(*out, BoundaryPosition::kEgoLeft)) {
      ++c.reported;
      c.worst_error = std::max(c.worst_error, std::abs(lane_boundary_x(l->boundary, 10.0) + 1.8));
    }
  }
  return c;
}

TEST(LaneHold, HiddenEgoSideStaysReportedWhileTheOtherSideIsFitted) {
  const HoldCounts held = hidden_ego_left(LaneParams{});
  ASSERT_EQ(held.hidden_frames, kHideTo - kHideFrom);
  EXPECT_GE(held.reported, held.hidden_frames - 2);
  EXPECT_LT(held.worst_error, 0.15);
  LaneParams off;
  off.marking.hold_ego_travel = 0.0;  // before session 8: dropped a few frames after its last fit
  EXPECT_LT(hidden_ego_left(off).reported, held.hidden_frames / 2);
}

TEST(LaneHold, EgoSideWhoseLineEndsIsNotHeld) {
  // Seen bare road all along where the dashed line was: longer than its type's gaps, so evidence it is gone.
  const HoldCounts c = hidden_ego_left(LaneParams{}, true);
  EXPECT_LT(c.reported, c.hidden_frames / 4);
}

// The solid left-of-left line (x = -5.4 m) hidden over the whole view by a vehicle alongside for 2.8 s (its box
// given), as the truck beside merge seed 4 at 7.8-10.3 s.
int hidden_outer_reported(const LaneParams& params) {
  const camera::PinholeCamera cam = road_camera();
  const VehicleBox box = box_over_ground(cam, -6.4, -4.6, 6.0, 40.0);
  auto tracker = LaneTracker::create(params, cam);
  EXPECT_TRUE(tracker.ok());
  int reported = 0;
  for (int k = 0; k < kHideTo; ++k) {
    const bool hidden = k >= kHideFrom;
    const double travelled = kSpeed * kDt * k;
    const Ground ground = [&](double x, double z) {
      if (hidden && x > -6.4 && x < -4.6) return 70;
      const double s = z + travelled;
      return (on_line(x, -5.4) || on_line(x, -1.8) || (on_line(x, 1.8) && dash(s, 3.0, 9.0))) ? 220 : 100;
    };
    std::vector<VehicleBox> boxes;
    if (hidden) boxes.push_back(box);
    auto out = (*tracker)->process(render_ground(cam, ground, 1100 + k), seconds_to_ns(k * kDt), kSpeed, 0.0, boxes);
    EXPECT_TRUE(out.ok());
    if (out.ok() && hidden) reported += find(*out, BoundaryPosition::kLeftOfLeftLane) != nullptr;
  }
  return reported;
}

TEST(LaneHold, OuterBoundaryHiddenByAVehicleAlongsideStaysTracked) {
  EXPECT_GE(hidden_outer_reported(LaneParams{}), kHideTo - kHideFrom - 2);
  LaneParams off;
  off.marking.hold_hidden_travel = 0.0;  // before session 8: dropped after track.max_coast (1.5 s)
  EXPECT_LT(hidden_outer_reported(off), kHideTo - kHideFrom - 20);
}

constexpr double kStep = 0.1;  // [m]
constexpr double kMinResponse = 5.0;

// An outer line's accumulated profile: strong paint near (seen from nearby), ~1/3 of it where the bins were seen
// beyond ~22 m (the IPM's smear), a transition between that flickers about 0.4 of the peak.
TEST(MarkingHysteresis, WeakFarPaintJoinedToTheLineIsPaintButAnIsolatedWeakSampleIsNot) {
  std::vector<float> r;
  for (int i = 0; i < 150; ++i) r.push_back(50.0f);                      // 15 m near
  for (int i = 0; i < 30; ++i) r.push_back(i % 5 < 2 ? 16.0f : 24.0f);  // 3 m flickering about 0.4 x 50
  for (int i = 0; i < 60; ++i) r.push_back(15.0f);                       // 6 m far
  for (int i = 0; i < 40; ++i) r.push_back(0.5f);                        // bare
  r.push_back(12.0f);                                                    // isolated weak sample
  for (int i = 0; i < 19; ++i) r.push_back(0.5f);
  const std::vector<std::uint8_t> seen(r.size(), 1);
  MarkingParams p;
  p.weak_threshold = 0.25;  // the key's measured value (off by default)
  const MarkingProfileFeatures with = marking_features(r, seen, kStep, p, kMinResponse, p.weak_threshold);
  EXPECT_EQ(with.runs, 1);
  EXPECT_NEAR(with.longest_run, 24.0, 0.05);
  const MarkingProfileFeatures without = marking_features(r, seen, kStep, p, kMinResponse, 0.0);
  EXPECT_GE(without.runs, 6);  // the flicker splits it, and the far part reads as bare road
  EXPECT_LT(without.longest_run, 16.0);
  // The accumulated profile's features use it; a frame's own do not.
  MarkingProfile acc;
  acc.responses = r;
  acc.observed = seen;
  EXPECT_EQ(profile_features(acc, p, kMinResponse).runs, 1);
  EXPECT_GE(marking_features(r, seen, kStep, p, kMinResponse).runs, 6);
}

// A dashed left-of-left line (x = -5.4 m) whose near part (z 6-20 m) is under a vehicle alongside (its box given),
// moving with the ego vehicle, and the box's edge just beyond it: a bright band at z 20.5-20.8 m across the line
// (as free-flow seed 3's truck left one short spike per frame there). Counts frames typed Botts' dots.
int dots_beyond_a_box(const LaneParams& params) {
  const camera::PinholeCamera cam = road_camera();
  const VehicleBox box = box_over_ground(cam, -6.4, -4.4, 6.0, 20.0);
  auto tracker = LaneTracker::create(params, cam);
  EXPECT_TRUE(tracker.ok());
  int dots = 0;
  for (int k = 0; k < 100; ++k) {
    const double travelled = kSpeed * kDt * k;
    const Ground ground = [&](double x, double z) {
      if (x > -6.4 && x < -4.4 && z < 20.0) return 70;
      if (x > -5.6 && x < -5.2 && z >= 20.5 && z < 20.8) return 220;
      const double s = z + travelled;
      return (on_line(x, -1.8) || on_line(x, 1.8) || (on_line(x, -5.4) && dash(s, 3.0, 9.0))) ? 220 : 100;
    };
    auto out = (*tracker)->process(render_ground(cam, ground, 1300 + k), seconds_to_ns(k * kDt), kSpeed, 0.0, {box});
    EXPECT_TRUE(out.ok());
    if (!out.ok() || k < 20) continue;
    const LaneEstimate* ll = find(*out, BoundaryPosition::kLeftOfLeftLane);
    dots += ll && ll->boundary.marking == MarkingType::kBottsDots;
  }
  return dots;
}

TEST(LaneHold, TheEdgeJustBeyondAVehicleBoxIsNotWrittenAsPaint) {
  LaneParams off;
  off.marking.far_guard = 0.0;  // before session 8
  const int before = dots_beyond_a_box(off);
  EXPECT_GT(before, 20);
  EXPECT_LT(dots_beyond_a_box(LaneParams{}), before / 4);
}

TEST(LaneParams, SessionEightMarkingKeysAreReadAndChecked) {
  auto cfg = ConfigReader::from_string(
      "lane:\n  marking:\n    weak_threshold: 0.2\n    hold_ego_travel: 40\n"
      "    hold_hidden_travel: 30\n    max_dash_gap: 10\n    far_guard: 1.0\n");
  ASSERT_TRUE(cfg.ok());
  auto p = load_lane_params(cfg->section("lane"));
  ASSERT_TRUE(p.ok()) << p.status().message();
  EXPECT_DOUBLE_EQ(p->marking.weak_threshold, 0.2);
  EXPECT_DOUBLE_EQ(p->marking.hold_ego_travel, 40.0);
  EXPECT_DOUBLE_EQ(p->marking.hold_hidden_travel, 30.0);
  EXPECT_DOUBLE_EQ(p->marking.max_dash_gap, 10.0);
  EXPECT_DOUBLE_EQ(p->marking.far_guard, 1.0);
  auto above = ConfigReader::from_string("lane:\n  marking:\n    weak_threshold: 0.5\n");
  ASSERT_TRUE(above.ok());
  auto q = load_lane_params(above->section("lane"));
  ASSERT_FALSE(q.ok());
  EXPECT_NE(q.status().message().find("marking.weak_threshold"), std::string::npos) << q.status().message();
  auto range = ConfigReader::from_string("lane:\n  marking:\n    hold_ego_travel: -1\n");
  ASSERT_TRUE(range.ok());
  auto r = load_lane_params(range->section("lane"));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("marking.hold_ego_travel"), std::string::npos) << r.status().message();
}

}  // namespace
}  // namespace surround::lane
