#include "surround/fusion/vehicle_fusion.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "scene.hpp"

namespace surround::fusion {
namespace {

using testing::box_of_vehicle;
using testing::image_track;
using testing::kLaneWidth;
using testing::radar_track;
using testing::straight_lanes;

constexpr TimestampNs kFrameNs = 100'000'000;  // [ns] 10 Hz

std::unique_ptr<VehicleFusion> make(const FusionParams& p = {}) {
  auto f = VehicleFusion::create(p);
  EXPECT_TRUE(f.ok()) << f.status().to_string();
  return std::move(f).value();
}

FusionInput frame(int index, std::vector<track::ImageTrack> image_tracks, std::vector<LaneEstimate> lanes = {}) {
  FusionInput in;
  in.timestamp_ns = index * kFrameNs;
  in.image_tracks = std::move(image_tracks);
  in.camera = camera::PinholeCamera();
  in.lanes = std::move(lanes);
  return in;
}

const ImageVehicle* find(const FusionOutput& out, std::int32_t id) {
  for (const auto& v : out.vehicles) {
    if (v.track_id == id) return &v;
  }
  return nullptr;
}

TEST(VehicleFusion, RejectsABoxAboveTheHorizonAndKeepsOneBelow) {
  const camera::PinholeCamera cam;
  auto fusion = make();
  // A sign gantry: 3 m wide, standing 5 m above the road 40 m ahead (its bottom is above the horizon).
  const BoxPx gantry = box_of_vehicle(cam, 0.0, 40.0, 1.8, 6.0);
  BoxPx sign = gantry;
  sign.height_px = cam.project(0.0, 40.0, 5.0)->y() - sign.top_px;
  ASSERT_LT(sign.top_px + sign.height_px, cam.horizon_row_px());
  std::vector<TrackedObject> tracks;
  auto out = fusion->process(frame(0, {image_track(1, sign), image_track(2, box_of_vehicle(cam, 0.0, 25.0))}), tracks);
  ASSERT_TRUE(out.ok()) << out.status().to_string();
  EXPECT_EQ(out->rejected_above_horizon, 1);
  EXPECT_EQ(find(*out, 1), nullptr);
  ASSERT_NE(find(*out, 2), nullptr);
  EXPECT_TRUE(find(*out, 2)->has_ground_position);
  EXPECT_NEAR(out->horizon_row_px, cam.horizon_row_px(), 1e-9);
}

TEST(VehicleFusion, TheLanesHorizonOverridesTheCalibratedOne) {
  const camera::PinholeCamera cam;
  auto fusion = make();
  const BoxPx far = box_of_vehicle(cam, 0.0, 60.0);  // bottom edge just below the calibrated horizon
  auto in = frame(0, {image_track(1, far)});
  in.lane_horizon_row_px = far.top_px + far.height_px + 5.0;  // the road pitches up: the horizon is lower
  std::vector<TrackedObject> tracks;
  auto out = fusion->process(in, tracks);
  ASSERT_TRUE(out.ok());
  EXPECT_TRUE(out->vehicles.empty());
  EXPECT_EQ(out->rejected_above_horizon, 1);
  EXPECT_DOUBLE_EQ(out->horizon_row_px, *in.lane_horizon_row_px);
}

TEST(VehicleFusion, SizeGateRejectsImplausibleWidthsUnlessDisabled) {
  const camera::PinholeCamera cam;
  const auto boxes = std::vector<track::ImageTrack>{image_track(1, box_of_vehicle(cam, 2.0, 20.0, 0.4, 1.0)),
                                                    image_track(2, box_of_vehicle(cam, -3.7, 20.0, 1.8)),
                                                    image_track(3, box_of_vehicle(cam, 0.0, 30.0, 6.0, 3.0))};
  std::vector<TrackedObject> tracks;
  auto out = make()->process(frame(0, boxes), tracks);
  ASSERT_TRUE(out.ok());
  ASSERT_EQ(out->vehicles.size(), 1u);
  EXPECT_EQ(out->vehicles[0].track_id, 2);
  EXPECT_EQ(out->rejected_by_size, 2);
  FusionParams off;
  off.enable_size_gate = false;
  tracks.clear();
  auto all = make(off)->process(frame(0, boxes), tracks);
  ASSERT_TRUE(all.ok());
  EXPECT_EQ(all->vehicles.size(), 3u);
}

TEST(VehicleFusion, VehiclesPlacedInEachLaneGetTheirLaneIndex) {
  const camera::PinholeCamera cam;
  std::vector<track::ImageTrack> boxes;
  for (int lane = -2; lane <= 2; ++lane) boxes.push_back(image_track(10 + lane, box_of_vehicle(cam, lane * kLaneWidth, 30.0)));
  std::vector<TrackedObject> tracks;
  auto out = make()->process(frame(0, boxes, straight_lanes(true)), tracks);
  ASSERT_TRUE(out.ok());
  ASSERT_EQ(out->vehicles.size(), 5u);
  for (int lane = -2; lane <= 2; ++lane) {
    const ImageVehicle* v = find(*out, 10 + lane);
    ASSERT_NE(v, nullptr);
    EXPECT_EQ(v->lane_index, lane);
    EXPECT_NEAR(v->ground_position.x(), lane * kLaneWidth, 1e-6);
    EXPECT_NEAR(v->ground_position.y(), 30.0, 1e-6);
  }
  // Without lanes every index is unknown.
  tracks.clear();
  auto no_lanes = make()->process(frame(0, boxes), tracks);
  ASSERT_TRUE(no_lanes.ok());
  for (const auto& v : no_lanes->vehicles) EXPECT_EQ(v.lane_index, kLaneUnknown);
}

TEST(VehicleFusion, LaneIndexSurvivesAnEgoLaneChange) {
  const camera::PinholeCamera cam;
  // A car 25 m ahead in the left lane, driving along with the ego; then the ego moves one lane left.
  // After the change the same car is straight ahead (x = 0) and the boundaries are renumbered.
  auto with_shift = make();
  auto without_shift = make();
  std::vector<TrackedObject> tracks;
  for (int i = 0; i < 5; ++i) {
    const auto in = frame(i, {image_track(7, box_of_vehicle(cam, -kLaneWidth, 25.0))}, straight_lanes(true));
    ASSERT_EQ(find(*with_shift->process(in, tracks), 7)->lane_index, -1);
    ASSERT_EQ(find(*without_shift->process(in, tracks), 7)->lane_index, -1);
  }
  // The frame of the change: the lane tracker says lane_change = -1 and reports the new ego lane.
  // The car is 0.3 m inside the new ego lane boundary-wise (not deep enough to switch at once).
  auto in = frame(5, {image_track(7, box_of_vehicle(cam, 1.55, 25.0))}, straight_lanes(true));
  in.ego_lane_change = -1;
  auto shifted = with_shift->process(in, tracks);
  ASSERT_TRUE(shifted.ok());
  EXPECT_EQ(find(*shifted, 7)->lane_index, 0);
  in.ego_lane_change = 0;  // a caller that drops lane_change leaves the car in the old numbering
  auto stale = without_shift->process(in, tracks);
  EXPECT_EQ(find(*stale, 7)->lane_index, -1);
  // Later frames keep the right index.
  for (int i = 6; i < 10; ++i) {
    auto later = with_shift->process(frame(i, {image_track(7, box_of_vehicle(cam, 0.0, 25.0))}, straight_lanes(true)), tracks);
    EXPECT_EQ(find(*later, 7)->lane_index, 0);
  }
}

TEST(VehicleFusion, HysteresisStopsLaneFlickerOnABoundary) {
  const camera::PinholeCamera cam;
  auto fusion = make();
  std::vector<TrackedObject> tracks;
  int changes = 0, last = kLaneUnknown;
  for (int i = 0; i < 20; ++i) {
    const double x = 0.5 * kLaneWidth + (i % 2 == 0 ? -0.15 : 0.15);
    auto out = fusion->process(frame(i, {image_track(3, box_of_vehicle(cam, x, 20.0))}, straight_lanes()), tracks);
    ASSERT_TRUE(out.ok());
    const int lane = find(*out, 3)->lane_index;
    if (i > 0 && lane != last) ++changes;
    last = lane;
  }
  EXPECT_EQ(changes, 0);
}

TEST(VehicleFusion, FusesTheRadarTrackAtThePlacedPointAndNotOneTenMetresAway) {
  const camera::PinholeCamera cam;
  auto fusion = make();
  std::vector<TrackedObject> tracks = {radar_track(5, 3.7 + 0.4, 20.0 + 1.0), radar_track(6, 3.7, 30.0),
                                       radar_track(8, 3.7 + 10.0, 20.0)};
  auto out = fusion->process(frame(0, {image_track(1, box_of_vehicle(cam, 3.7, 20.0))}, straight_lanes()), tracks);
  ASSERT_TRUE(out.ok());
  ASSERT_EQ(out->vehicles.size(), 1u);
  EXPECT_EQ(out->vehicles[0].fused_track_id, 5);
  EXPECT_EQ(out->fused, 1);
  EXPECT_EQ(out->camera_only, 0);
  ASSERT_EQ(tracks.size(), 3u);  // nothing appended
  EXPECT_EQ(tracks[0].lane_index, 1);  // the fused radar track takes the camera lane
  EXPECT_EQ(tracks[1].lane_index, kLaneUnknown);
  EXPECT_EQ(tracks[2].lane_index, kLaneUnknown);

  // Only a track 10 m farther: no fusion, a camera-only track instead.
  std::vector<TrackedObject> far = {radar_track(6, 3.7, 30.0)};
  auto alone = make()->process(frame(0, {image_track(1, box_of_vehicle(cam, 3.7, 20.0))}), far);
  ASSERT_TRUE(alone.ok());
  EXPECT_EQ(alone->vehicles[0].fused_track_id, -1);
  EXPECT_EQ(far.size(), 2u);
}

TEST(VehicleFusion, TheGateGrowsWithDistance) {
  const camera::PinholeCamera cam;
  // 5 m of range disagreement: too much at 10 m, within the monocular error at 50 m.
  for (auto [z, fused] : {std::pair{10.0, false}, std::pair{50.0, true}}) {
    std::vector<TrackedObject> tracks = {radar_track(5, 0.0, z + 5.0)};
    auto out = make()->process(frame(0, {image_track(1, box_of_vehicle(cam, 0.0, z))}), tracks);
    ASSERT_TRUE(out.ok());
    EXPECT_EQ(out->vehicles[0].fused_track_id >= 0, fused) << "z " << z;
  }
}

TEST(VehicleFusion, AssociationIsOneToOne) {
  const camera::PinholeCamera cam;
  std::vector<TrackedObject> tracks = {radar_track(5, 0.0, 20.3)};
  // Two boxes 0.6 m apart overlap by IoU ~0.5: duplicate suppression off, both must reach the association.
  FusionParams p;
  p.duplicate_max_iou = 1.0;
  p.duplicate_max_inside_fraction = 1.0;
  auto out = make(p)->process(
      frame(0, {image_track(1, box_of_vehicle(cam, 0.6, 20.0)), image_track(2, box_of_vehicle(cam, 0.0, 20.0))}),
      tracks);
  ASSERT_TRUE(out.ok());
  ASSERT_NE(find(*out, 1), nullptr);
  ASSERT_NE(find(*out, 2), nullptr);
  EXPECT_EQ(find(*out, 2)->fused_track_id, 5);  // the nearer one
  EXPECT_EQ(find(*out, 1)->fused_track_id, -1);
  EXPECT_EQ(out->fused, 1);
  EXPECT_EQ(out->camera_only, 1);
}

TEST(VehicleFusion, AnUnfusedVehicleBecomesACameraOnlyTrack) {
  const camera::PinholeCamera cam;
  auto fusion = make();
  std::vector<TrackedObject> tracks;
  // Ego at 20 m/s, the car ahead at 25 m/s over ground: it pulls away at 5 m/s.
  FusionOutput out;
  for (int i = 0; i < 10; ++i) {
    tracks.clear();
    auto in = frame(i, {image_track(4, box_of_vehicle(cam, -kLaneWidth, 20.0 + 0.5 * i))}, straight_lanes());
    in.ego_speed = 20.0;
    auto r = fusion->process(in, tracks);
    ASSERT_TRUE(r.ok());
    out = *r;
  }
  ASSERT_EQ(tracks.size(), 1u);
  const TrackedObject& t = tracks[0];
  EXPECT_EQ(t.track_id, kCameraTrackIdBase + 4u);
  EXPECT_TRUE(t.confirmed);
  EXPECT_EQ(t.lane_index, -1);
  EXPECT_NEAR(t.position.x(), -kLaneWidth, 1e-6);
  EXPECT_NEAR(t.position.y(), 24.5 + 0.5 * 4.5, 1e-6);  // the rear face plus half a length
  EXPECT_NEAR(t.velocity.x(), 0.0, 1e-6);
  EXPECT_NEAR(t.velocity.y(), 25.0, 1e-6);
  EXPECT_NEAR(t.width, 1.8, 1e-6);
  EXPECT_EQ(out.camera_only, 1);
  // The covariance is symmetric positive definite, and the range variance grows with distance.
  EXPECT_TRUE(t.covariance.isApprox(t.covariance.transpose()));
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(t.covariance).eigenvalues().minCoeff(), 0.0);
  std::vector<TrackedObject> near, far;
  ASSERT_TRUE(make()->process(frame(0, {image_track(1, box_of_vehicle(cam, 0, 10))}), near).ok());
  ASSERT_TRUE(make()->process(frame(0, {image_track(1, box_of_vehicle(cam, 0, 60))}), far).ok());
  EXPECT_GT(far[0].covariance(2, 2), near[0].covariance(2, 2));
  // Disabled: nothing appended.
  FusionParams off;
  off.publish_camera_tracks = false;
  std::vector<TrackedObject> none;
  ASSERT_TRUE(make(off)->process(frame(0, {image_track(1, box_of_vehicle(cam, 0, 10))}), none).ok());
  EXPECT_TRUE(none.empty());
}

TEST(VehicleFusion, ACoastingTrackIsReportedForAtMostMaxCoastingFrames) {
  const camera::PinholeCamera cam;
  FusionParams p;
  p.max_coasting_frames = 2;
  auto fusion = make(p);
  for (int missed = 0; missed <= 4; ++missed) {
    track::ImageTrack t = image_track(1, box_of_vehicle(cam, 0, 20));
    t.missed_frames = missed;
    std::vector<TrackedObject> tracks;
    auto out = fusion->process(frame(missed, {t}), tracks);
    ASSERT_TRUE(out.ok()) << out.status().to_string();
    EXPECT_EQ(find(*out, 1) != nullptr, missed <= 2) << "missed " << missed;
    EXPECT_EQ(out->rejected_coasting, missed <= 2 ? 0 : 1) << "missed " << missed;
  }
  p.max_coasting_frames = 0;  // only tracks detected this frame
  track::ImageTrack t = image_track(1, box_of_vehicle(cam, 0, 20));
  t.missed_frames = 1;
  std::vector<TrackedObject> tracks;
  auto out = make(p)->process(frame(0, {t}), tracks);
  ASSERT_TRUE(out.ok());
  EXPECT_TRUE(out->vehicles.empty());
}

BoxPx part_box_of(const track::ImageTrack& t) { return {t.left_px, t.top_px, t.width_px, t.height_px}; }

FusionParams with_duplicate_suppression(double max_iou, double max_inside) {
  FusionParams p;
  p.duplicate_max_iou = max_iou;
  p.duplicate_max_inside_fraction = max_inside;
  return p;
}

TEST(VehicleFusion, ASecondTrackOnTheSameVehicleIsSuppressedAndTheOlderOneKept) {
  const camera::PinholeCamera cam;
  track::ImageTrack older = image_track(1, box_of_vehicle(cam, 0.0, 20.0));
  older.age_frames = 30;
  BoxPx shifted = box_of_vehicle(cam, 0.0, 20.0);
  shifted.left_px += 0.1 * shifted.width_px;  // IoU ~0.82 with the older box
  track::ImageTrack younger = image_track(2, shifted);
  younger.age_frames = 4;
  younger.score = 0.99;  // a higher score does not outrank age
  std::vector<TrackedObject> tracks;
  auto out = make()->process(frame(0, {younger, older}), tracks);  // the defaults (0.5, 0.8)
  ASSERT_TRUE(out.ok()) << out.status().to_string();
  ASSERT_EQ(out->vehicles.size(), 1u);
  EXPECT_EQ(out->vehicles[0].track_id, 1);
  EXPECT_EQ(out->rejected_duplicate, 1);
  EXPECT_EQ(tracks.size(), 1u);  // one camera-only track, of the kept vehicle

  // Switched off (1, 1): both reported.
  std::vector<TrackedObject> tracks2;
  auto off = make(with_duplicate_suppression(1.0, 1.0))->process(frame(0, {younger, older}), tracks2);
  ASSERT_TRUE(off.ok());
  EXPECT_EQ(off->vehicles.size(), 2u);
  EXPECT_EQ(off->rejected_duplicate, 0);
}

TEST(VehicleFusion, APartOfAnOlderVehicleIsSuppressedButTheVehicleNextToItKept) {
  const camera::PinholeCamera cam;
  const BoxPx car = box_of_vehicle(cam, 0.0, 15.0);
  track::ImageTrack whole = image_track(1, car);
  whole.age_frames = 40;
  // A window over the car's lower-left part (its bottom edge on the car's, 1.17 m wide on the
  // ground: it passes the size gate): IoU with the car 0.39, 100 % inside it.
  track::ImageTrack part = image_track(2, BoxPx{car.left_px + 2, car.top_px + 0.4 * car.height_px,
                                                0.65 * car.width_px, 0.6 * car.height_px});
  part.age_frames = 10;
  // The vehicle in the next lane, side by side with the car: separate (IoU 0, nothing inside).
  track::ImageTrack neighbour = image_track(3, box_of_vehicle(cam, kLaneWidth, 15.0));
  neighbour.age_frames = 5;
  ASSERT_LT(track::box_iou(part.left_px, part.top_px, part.width_px, part.height_px, car.left_px, car.top_px,
                           car.width_px, car.height_px), 0.5);
  std::vector<TrackedObject> tracks;
  auto out = make(with_duplicate_suppression(0.5, 0.8))->process(frame(0, {whole, part, neighbour}), tracks);
  ASSERT_TRUE(out.ok()) << out.status().to_string();
  EXPECT_NE(find(*out, 1), nullptr);
  EXPECT_EQ(find(*out, 2), nullptr);
  EXPECT_NE(find(*out, 3), nullptr);
  EXPECT_EQ(out->rejected_duplicate, 1) << "size " << out->rejected_by_size << " horizon " << out->rejected_above_horizon;

  // The IoU rule alone does not remove the part (IoU < 0.5).
  std::vector<TrackedObject> tracks2;
  auto iou_only = make(with_duplicate_suppression(0.5, 1.0))->process(frame(0, {whole, part, neighbour}), tracks2);
  ASSERT_TRUE(iou_only.ok());
  EXPECT_EQ(iou_only->vehicles.size(), 3u);
}

TEST(VehicleFusion, AYoungerBoxAroundADetectedVehicleIsSuppressedButNotAroundACoastingOne) {
  const camera::PinholeCamera cam;
  const BoxPx car = box_of_vehicle(cam, 0.0, 15.0);
  track::ImageTrack vehicle = image_track(1, car);
  vehicle.age_frames = 40;
  // A younger box around the car and road beside and above it (1.6 x as wide, 1.5 x as tall, same
  // bottom edge, 2.9 m wide on the ground: it passes the size gate): IoU 0.42, the car 100 % inside it.
  BoxPx around{car.left_px - 0.3 * car.width_px, car.top_px - 0.5 * car.height_px, 1.6 * car.width_px,
               1.5 * car.height_px};
  track::ImageTrack container = image_track(2, around);
  container.age_frames = 6;
  ASSERT_LT(track::box_iou(around.left_px, around.top_px, around.width_px, around.height_px, car.left_px, car.top_px,
                           car.width_px, car.height_px), 0.5);

  std::vector<TrackedObject> tracks;
  auto out = make()->process(frame(0, {container, vehicle}), tracks);  // the defaults
  ASSERT_TRUE(out.ok()) << out.status().to_string();
  EXPECT_NE(find(*out, 1), nullptr);
  EXPECT_EQ(find(*out, 2), nullptr);
  EXPECT_EQ(out->rejected_duplicate, 1) << "size " << out->rejected_by_size << " horizon " << out->rejected_above_horizon;

  // The rule switched off: the inside rule only looks at the younger box's own area (58 % outside).
  FusionParams one_way;
  one_way.duplicate_containing = false;
  std::vector<TrackedObject> tracks2;
  auto off = make(one_way)->process(frame(0, {container, vehicle}), tracks2);
  ASSERT_TRUE(off.ok());
  EXPECT_NE(find(*off, 1), nullptr);
  EXPECT_NE(find(*off, 2), nullptr);

  // The older track coasting (not detected this frame, e.g. hidden by a nearer vehicle whose box
  // is the younger one): it does not suppress the box around it.
  vehicle.missed_frames = 2;
  std::vector<TrackedObject> tracks3;
  auto coasting = make()->process(frame(0, {container, vehicle}), tracks3);
  ASSERT_TRUE(coasting.ok());
  EXPECT_NE(find(*coasting, 1), nullptr);
  EXPECT_NE(find(*coasting, 2), nullptr);
  EXPECT_EQ(coasting->rejected_duplicate, 0);
}

TEST(VehicleFusion, ASuppressedTrackDoesNotSuppressOthersAndIsReportedWhenAlone) {
  const camera::PinholeCamera cam;
  // A (oldest) suppresses B; C overlaps only B, so it stays.
  BoxPx a = box_of_vehicle(cam, 0.0, 20.0);
  BoxPx b = a, c = a;
  b.left_px += 0.3 * a.width_px;  // IoU(a, b) ~0.54
  c.left_px += 0.6 * a.width_px;  // IoU(a, c) ~0.25, IoU(b, c) ~0.54
  track::ImageTrack ta = image_track(1, a), tb = image_track(2, b), tc = image_track(3, c);
  ta.age_frames = 30;
  tb.age_frames = 20;
  tc.age_frames = 10;
  std::vector<TrackedObject> tracks;
  auto fusion = make(with_duplicate_suppression(0.5, 1.0));
  auto out = fusion->process(frame(0, {ta, tb, tc}), tracks);
  ASSERT_TRUE(out.ok());
  EXPECT_NE(find(*out, 1), nullptr);
  EXPECT_EQ(find(*out, 2), nullptr);
  EXPECT_NE(find(*out, 3), nullptr);
  // Once A has ended, B is reported again.
  std::vector<TrackedObject> tracks2;
  auto next = fusion->process(frame(1, {tb}), tracks2);
  ASSERT_TRUE(next.ok());
  EXPECT_NE(find(*next, 2), nullptr);
}

TEST(VehicleFusion, WithStickySuppressionAPartStaysSuppressedAfterTheWholeTrackEnds) {
  const camera::PinholeCamera cam;
  const BoxPx car = box_of_vehicle(cam, 0.0, 15.0);
  track::ImageTrack whole = image_track(1, car);
  whole.age_frames = 40;
  track::ImageTrack part = image_track(2, BoxPx{car.left_px + 2, car.top_px + 0.4 * car.height_px,
                                                0.65 * car.width_px, 0.6 * car.height_px});
  FusionParams p;
  p.duplicate_sticky = true;
  auto fusion = make(p);
  std::vector<TrackedObject> tracks;
  ASSERT_TRUE(fusion->process(frame(0, {whole, part}), tracks).ok());
  tracks.clear();
  auto alone = fusion->process(frame(1, {part}), tracks);  // the whole-car track has ended
  ASSERT_TRUE(alone.ok());
  EXPECT_TRUE(alone->vehicles.empty());
  EXPECT_EQ(alone->rejected_duplicate, 1);
  // A new track (new id) at the same place is reported: the suppression belongs to the track.
  tracks.clear();
  auto fresh = fusion->process(frame(2, {image_track(3, part_box_of(part))}), tracks);
  ASSERT_TRUE(fresh.ok());
  EXPECT_NE(find(*fresh, 3), nullptr);
}

TEST(VehicleFusion, TheVehicleScoreIsTheTrackScore) {
  const camera::PinholeCamera cam;
  track::ImageTrack t = image_track(1, box_of_vehicle(cam, 0, 20));
  t.score = 0.42;
  t.detection_score = 0.9;
  std::vector<TrackedObject> tracks;
  auto out = make()->process(frame(0, {t}), tracks);
  ASSERT_TRUE(out.ok());
  ASSERT_NE(find(*out, 1), nullptr);
  EXPECT_DOUBLE_EQ(find(*out, 1)->score, 0.42);
}

TEST(VehicleFusion, TentativeTracksAreNotVehicles) {
  const camera::PinholeCamera cam;
  std::vector<TrackedObject> tracks;
  auto out = make()->process(frame(0, {image_track(1, box_of_vehicle(cam, 0, 20), false)}), tracks);
  ASSERT_TRUE(out.ok());
  EXPECT_TRUE(out->vehicles.empty());
  EXPECT_TRUE(tracks.empty());
}

TEST(VehicleFusion, WithoutACameraVehiclesHaveNoGroundPosition) {
  const camera::PinholeCamera cam;
  auto in = frame(0, {image_track(1, box_of_vehicle(cam, 0, 20))}, straight_lanes());
  in.camera.reset();
  std::vector<TrackedObject> tracks = {radar_track(5, 0.0, 20.0)};
  auto out = make()->process(in, tracks);
  ASSERT_TRUE(out.ok());
  ASSERT_EQ(out->vehicles.size(), 1u);  // no horizon known: not gated
  EXPECT_FALSE(out->vehicles[0].has_ground_position);
  EXPECT_EQ(out->vehicles[0].lane_index, kLaneUnknown);
  EXPECT_EQ(out->vehicles[0].fused_track_id, -1);
  EXPECT_DOUBLE_EQ(out->horizon_row_px, -1.0);
}

TEST(VehicleFusion, ANaNBoxIsAClearErrorAndLeavesTheStateAlone) {
  const camera::PinholeCamera cam;
  auto fusion = make();
  std::vector<TrackedObject> tracks;
  BoxPx bad = box_of_vehicle(cam, 0, 20);
  bad.width_px = std::nan("");
  auto out = fusion->process(frame(0, {image_track(9, bad)}), tracks);
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(out.status().message().find("image track 9"), std::string::npos) << out.status().message();
  EXPECT_NE(out.status().message().find("NaN"), std::string::npos) << out.status().message();
  // A collapsed box (a coasting prediction can shrink below zero) is no vehicle, but not an error.
  BoxPx flat = box_of_vehicle(cam, 0, 20);
  flat.width_px = -1.5;
  auto collapsed = fusion->process(frame(0, {image_track(9, flat)}), tracks);
  ASSERT_TRUE(collapsed.ok()) << collapsed.status().to_string();
  EXPECT_TRUE(collapsed->vehicles.empty());
  EXPECT_EQ(collapsed->rejected_degenerate, 1);
  // The same timestamp is still accepted afterwards (the failed call did not advance the clock).
  EXPECT_TRUE(fusion->process(frame(0, {image_track(9, box_of_vehicle(cam, 0, 20))}), tracks).ok());
}

TEST(VehicleFusion, TimeGoingBackwardsOrABadLaneChangeIsAnError) {
  auto fusion = make();
  std::vector<TrackedObject> tracks;
  ASSERT_TRUE(fusion->process(frame(5, {}), tracks).ok());
  auto back = fusion->process(frame(4, {}), tracks);
  EXPECT_EQ(back.status().code(), StatusCode::kOutOfRange);
  auto in = frame(6, {});
  in.ego_lane_change = 2;
  EXPECT_EQ(fusion->process(in, tracks).status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace surround::fusion
