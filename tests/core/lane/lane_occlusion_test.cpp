// Issue 4 on rendered roads: occlusion-aware marking types (a hidden stretch is unknown, not a gap), a
// tapering lane's outer boundary tracked below the width of a new lane, and a dashed boundary that keeps
// its track in the frames between dashes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "render_road.hpp"
#include "surround/lane/lane_params.hpp"
#include "surround/lane/lane_tracker.hpp"

namespace surround::lane {
namespace {

using testing::box_over_ground;
using testing::find;
using testing::road_camera;

using testing::Ground;
using testing::render_ground;

bool on_line(double x, double line_x) { return std::abs(x - line_x) < 0.075; }  // 15 cm paint
bool dash(double s, double length, double gap) { return s - (length + gap) * std::floor(s / (length + gap)) < length; }

constexpr double kSpeed = 20.0;  // [m/s]
constexpr double kDt = 0.04;     // [s] 25 Hz

// Two patches that hide the right-of-right line (x = 5.4 m) over z in [14, 19) and [24, 29) m: the line
// enters the image only beyond ~9 m (x / z = cx / fx), so the visible paint is runs of ~5 m, like dashes.
// They move with the ego vehicle (vehicles in the next lane at the same speed); flat, so their image
// box covers exactly their stretch of ground.
bool under_vehicle(double x, double z) { return x > 4.6 && x < 6.4 && ((z >= 14 && z < 19) || (z >= 24 && z < 29)); }

struct TypeCounts {
  int frames = 0, reported = 0, solid = 0, dashed = 0;
};

// Runs 50 frames of a road with the outer line `outer_dashed` or solid, hidden by the two patches, with or
// without their boxes; counts the right-of-right boundary's types after 10 frames.
TypeCounts outer_types(bool outer_dashed, bool give_boxes, const LaneParams& params = LaneParams{}) {
  const camera::PinholeCamera cam = road_camera();
  const std::vector<VehicleBox> boxes = {box_over_ground(cam, 4.6, 6.4, 14.0, 19.0),
                                         box_over_ground(cam, 4.6, 6.4, 24.0, 29.0)};
  auto tracker = LaneTracker::create(params, cam);
  EXPECT_TRUE(tracker.ok());
  TypeCounts c;
  for (int k = 0; k < 50; ++k) {
    const double travelled = kSpeed * kDt * k;
    const Ground ground = [&](double x, double z) {
      if (under_vehicle(x, z)) return 70;
      const double s = z + travelled;
      const bool paint = on_line(x, -1.8) || (on_line(x, 1.8) && dash(s, 3.0, 9.0)) ||
                         (on_line(x, 5.4) && (!outer_dashed || dash(s, 3.0, 9.0)));
      return paint ? 220 : 100;
    };
    auto out = (*tracker)->process(render_ground(cam, ground, 100 + k), seconds_to_ns(k * kDt), kSpeed, 0.0,
                                   give_boxes ? boxes : std::vector<VehicleBox>{});
    EXPECT_TRUE(out.ok());
    if (!out.ok() || k < 10) continue;
    ++c.frames;
    const LaneEstimate* rr = find(*out, BoundaryPosition::kRightOfRightLane);
    if (!rr) continue;
    ++c.reported;
    c.solid += rr->boundary.marking == MarkingType::kSolid;
    c.dashed += rr->boundary.marking == MarkingType::kDashed;
  }
  return c;
}

TEST(LaneOcclusion, SolidLinePartlyHiddenByVehicleBoxesIsTypedSolid) {
  LaneParams per_frame;
  per_frame.marking.accumulate = false;
  const TypeCounts without = outer_types(false, false, per_frame);
  const TypeCounts with = outer_types(false, true, per_frame);
  // Each frame alone, without the boxes the hidden stretches read as gaps between ~5 m runs: dashed (the old
  // failure).
  ASSERT_GE(without.reported, 30);
  EXPECT_GT(without.dashed, without.frames / 2);
  // With them those stretches are unknown and the seen paint is unbroken: solid.
  ASSERT_GE(with.reported, 38);
  EXPECT_GE(with.solid, with.frames - 2);
  // With the evidence accumulated along the road (the default), the line seen from ~9 m to the first patch keeps
  // its paint on record after it leaves the view: 6 m more of unbroken paint behind the near end, a run longer
  // than any dash even without the boxes.
  const TypeCounts accumulated = outer_types(false, false);
  ASSERT_GE(accumulated.reported, 30);
  EXPECT_GT(accumulated.solid, accumulated.frames / 2);
  EXPECT_LE(accumulated.dashed, accumulated.frames / 10);
  EXPECT_GE(outer_types(false, true).solid, with.frames - 2);
}

TEST(LaneOcclusion, DashedLinePartlyHiddenByVehicleBoxesIsStillDashed) {
  const TypeCounts with = outer_types(true, true);
  ASSERT_GE(with.reported, 38);
  EXPECT_GE(with.dashed, with.frames - 2);
}

// An on-ramp's outer boundary: a solid line 3.6 m right of the dashed ego right line until s = 60 m along
// the road, then tapering linearly onto it at s = 110 m (1:14, steeper than motorway tapers).
double ramp_width(double s) { return s < 60.0 ? 3.6 : std::max(0.0, 3.6 * (110.0 - s) / 50.0); }

struct TaperCounts {
  int narrow_frames = 0, narrow_reported = 0, after_end = 0, after_end_reported = 0;
  double worst_error = 0;     // [m] at 10 m while narrower than a new lane
  double min_confidence = 1;  // ... of the reported boundary then
};

TaperCounts run_taper(const LaneParams& params) {
  const camera::PinholeCamera cam = road_camera();
  auto tracker = LaneTracker::create(params, cam);
  EXPECT_TRUE(tracker.ok());
  TaperCounts c;
  for (int k = 0; k < 150; ++k) {
    const double travelled = kSpeed * kDt * k;
    const Ground ground = [&](double x, double z) {
      const double s = z + travelled, w = ramp_width(s);
      const bool paint = on_line(x, -1.8) || (on_line(x, 1.8) && dash(s, 3.0, 9.0)) || (w > 0 && on_line(x, 1.8 + w));
      return paint ? 220 : 100;
    };
    auto out = (*tracker)->process(render_ground(cam, ground, 300 + k), seconds_to_ns(k * kDt), kSpeed, 0.0);
    EXPECT_TRUE(out.ok());
    if (!out.ok()) return c;
    const LaneEstimate* rr = find(*out, BoundaryPosition::kRightOfRightLane);
    // Narrower than a new lane already at z = 0 (the tracker's d), the line still seen from 6 m to >= 10 m ahead.
    const double w0 = ramp_width(travelled), w10 = ramp_width(10.0 + travelled);
    if (w0 < params.track.min_lane_width && w10 > 0.3) {
      ++c.narrow_frames;
      if (rr) {
        ++c.narrow_reported;
        c.worst_error = std::max(c.worst_error, std::abs(lane_boundary_x(rr->boundary, 10.0) - (1.8 + w10)));
        c.min_confidence = std::min(c.min_confidence, rr->boundary.confidence);
      }
    }
    if (6.0 + travelled > 115.0) {  // the taper has ended before the near edge of the IPM
      ++c.after_end;
      c.after_end_reported += rr != nullptr;
    }
  }
  return c;
}

TEST(LaneTaper, TaperingRampBoundaryStaysTrackedUntilTheTaperEnd) {
  const TaperCounts c = run_taper(LaneParams{});
  ASSERT_GT(c.narrow_frames, 15);
  EXPECT_GE(c.narrow_reported, c.narrow_frames - 2) << "of " << c.narrow_frames;
  EXPECT_LT(c.worst_error, 0.3);
  ASSERT_GT(c.after_end, 10);
  EXPECT_LE(c.after_end_reported, 3) << "the boundary outlives its line";
  EXPECT_GT(c.min_confidence, 0.8);  // measured all along, not coasted
  // Held to the width of a new lane, the narrow part is not measured: the boundary only coasts (its
  // predicted line still runs over paint, so it is reported at a lower confidence).
  LaneParams old_rule;
  old_rule.track.min_tracked_lane_width = old_rule.track.min_lane_width;
  const TaperCounts o = run_taper(old_rule);
  EXPECT_LT(o.min_confidence, 0.7);
}

TEST(LaneTaper, NoNarrowLaneIsStartedFromScratch) {
  // A second line 1.5 m right of the ego right line from the start: narrower than track.min_lane_width, so
  // no outer boundary is started on it (a taper is followed only by a track that was wide at first).
  const camera::PinholeCamera cam = road_camera();
  auto tracker = LaneTracker::create(LaneParams{}, cam);
  ASSERT_TRUE(tracker.ok());
  int reported = 0;
  for (int k = 0; k < 30; ++k) {
    const double travelled = kSpeed * kDt * k;
    const Ground ground = [&](double x, double z) {
      const double s = z + travelled;
      const bool paint = on_line(x, -1.8) || (on_line(x, 1.8) && dash(s, 3.0, 9.0)) || on_line(x, 3.3);
      return paint ? 220 : 100;
    };
    auto out = (*tracker)->process(render_ground(cam, ground, 500 + k), seconds_to_ns(k * kDt), kSpeed, 0.0);
    ASSERT_TRUE(out.ok());
    reported += find(*out, BoundaryPosition::kRightOfRightLane) != nullptr;
  }
  EXPECT_EQ(reported, 0);
}


// The left-of-left line (x = -5.4 m), solid: in 5 frames of every 10 (0.2 s) a vehicle in the left lane hides it
// from 6 m on (a flat dark patch; with its box given, those frames observe next to nothing of the line).
TEST(LaneOcclusion, BoundaryHiddenForAFewFramesKeepsItsTrackWhileABareRoadOneDoesNot) {
  const camera::PinholeCamera cam = road_camera();
  const VehicleBox box = box_over_ground(cam, -6.4, -4.6, 6.0, 40.0);
  int dropped[2] = {0, 0};  // [0] boxes given, [1] not (the hidden paint reads as bare road)
  for (int mode = 0; mode < 2; ++mode) {
    auto tracker = LaneTracker::create(LaneParams{}, cam);
    ASSERT_TRUE(tracker.ok());
    for (int k = 0; k < 60; ++k) {
      const bool hidden = k % 10 >= 4 && k % 10 <= 8;
      const double travelled = kSpeed * kDt * k;
      const Ground ground = [&](double x, double z) {
        if (hidden && x > -6.4 && x < -4.6) return 70;
        const double s = z + travelled;
        return (on_line(x, -5.4) || on_line(x, -1.8) || (on_line(x, 1.8) && dash(s, 3.0, 9.0))) ? 220 : 100;
      };
      std::vector<VehicleBox> boxes;
      if (hidden && mode == 0) boxes.push_back(box);
      auto out = (*tracker)->process(render_ground(cam, ground, 700 + k), seconds_to_ns(k * kDt), kSpeed, 0.0, boxes);
      ASSERT_TRUE(out.ok());
      if (k >= 10 && !find(*out, BoundaryPosition::kLeftOfLeftLane)) ++dropped[mode];
    }
  }
  EXPECT_EQ(dropped[0], 0);  // unobservable frames are no evidence against the boundary
  EXPECT_GT(dropped[1], 0);  // five frames of seen bare road are
}

}  // namespace
}  // namespace surround::lane
