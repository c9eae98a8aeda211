// Part observations of the Kalman image tracker (ImageTrackerParams::part_observations, seed
// chapter 6: a part of a vehicle is evidence of the vehicle), on hand-made boxes.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <random>
#include <vector>

#include "support/detections.hpp"
#include "surround/track/image_tracker.hpp"

namespace surround::track {
namespace {

constexpr double kFrameStepS = 1.0 / 30.0;  // [s] 30 Hz camera
constexpr double kCarWidthPx = 200, kCarHeightPx = 100;  // [px] the whole car
constexpr double kPartWidthPx = 90, kPartHeightPx = 50;  // [px] its lower-left part (area ratio 0.225)

ImageDetection box(double left, double top, double width, double height, double score = 0.9) {
  return test_support::detection_box(left, top, width, height, score);
}

// The car's whole box and its part window at a left edge [px].
ImageDetection whole_at(double left) { return box(left, 300, kCarWidthPx, kCarHeightPx); }
ImageDetection part_at(double left) { return box(left + 10, 340, kPartWidthPx, kPartHeightPx); }

ImageTrackerParams part_params() {
  ImageTrackerParams p;
  p.part_observations = true;
  return p;
}

ImageTrackerParams no_part_params() {
  ImageTrackerParams p;
  p.part_observations = false;
  return p;
}

std::unique_ptr<ImageTracker> make(const ImageTrackerParams& p) {
  auto tracker = create_image_tracker(p);
  EXPECT_TRUE(tracker.ok()) << tracker.status().to_string();
  return tracker.ok() ? std::move(tracker).value() : nullptr;
}

std::optional<ImageTrack> find(const std::vector<ImageTrack>& tracks, std::int32_t id) {
  for (const ImageTrack& t : tracks) {
    if (t.id == id) return t;
  }
  return std::nullopt;
}

// Runs `frames` frames of the car moving right at speed_px_per_s from left0, detected whole for the
// first whole_frames frames and by its part alone afterwards (the part stops moving from frame
// stop_frame on, if given). Returns each frame's tracks.
std::vector<std::vector<ImageTrack>> run(ImageTracker& tracker, int frames, int whole_frames, double left0,
                                         double speed_px_per_s, int stop_frame = -1) {
  std::vector<std::vector<ImageTrack>> out;
  double left = left0;
  for (int k = 0; k < frames; ++k) {
    if (k > 0 && (stop_frame < 0 || k < stop_frame)) left += speed_px_per_s * kFrameStepS;
    const std::vector<ImageDetection> detections = {k < whole_frames ? whole_at(left) : part_at(left)};
    auto tracks = tracker.update(detections, k * kFrameStepS);
    EXPECT_TRUE(tracks.ok()) << tracks.status().to_string();
    out.push_back(tracks.ok() ? *tracks : std::vector<ImageTrack>{});
  }
  return out;
}

TEST(PartObservations, APartInsideAConfirmedTrackKeepsItAliveAndConfirmedAndStartsNoTrack) {
  ImageTrackerParams p = part_params();
  p.part_max_frames = 100;  // the limit is another test's
  auto tracker = make(p);
  const auto frames = run(*tracker, 30, 6, 300, 60);
  ASSERT_EQ(frames[5].size(), 1u);
  const std::int32_t id = frames[5][0].id;
  ASSERT_TRUE(frames[5][0].confirmed);
  for (int k = 6; k < 30; ++k) {
    ASSERT_EQ(frames[k].size(), 1u) << "frame " << k << ": no track is born on the part";
    const ImageTrack& t = frames[k][0];
    EXPECT_EQ(t.id, id) << "frame " << k;
    EXPECT_TRUE(t.confirmed) << "frame " << k;
    EXPECT_EQ(t.missed_frames, 0) << "frame " << k;
    EXPECT_EQ(t.part_frames, k - 5) << "frame " << k;
    EXPECT_NEAR(t.width_px, kCarWidthPx, 10) << "frame " << k << ": the size is the vehicle's, not the part's";
  }

  // Without part observations the part is a whole box: the car's track ends or shrinks onto it,
  // and the part gets a track of its own.
  auto plain = make(no_part_params());
  const auto without = run(*plain, 30, 6, 300, 60);
  bool other_track = false;
  for (const ImageTrack& t : without.back()) other_track = other_track || t.id != id;
  const std::optional<ImageTrack> car = find(without.back(), id);
  EXPECT_TRUE(other_track || !car || car->width_px < 0.7 * kCarWidthPx);
}

TEST(PartObservations, TheTrackBoxFollowsThePartsDisplacementNotThePrediction) {
  // The car moves right at 90 px/s, then only its part is seen, and from frame 12 the part (the
  // car) stops. The box must stop with it: a coasting prediction would run on at 90 px/s.
  ImageTrackerParams p = part_params();
  p.part_max_frames = 100;
  auto tracker = make(p);
  const double speed = 90;
  const auto frames = run(*tracker, 40, 8, 300, speed, 12);
  const double car_left_stopped = 300 + speed * kFrameStepS * 11;  // moved on frames 1..11
  ASSERT_EQ(frames.back().size(), 1u);
  const ImageTrack& t = frames.back()[0];
  EXPECT_EQ(t.missed_frames, 0);
  EXPECT_NEAR(t.left_px, car_left_stopped, 4.0);
  EXPECT_NEAR(t.top_px, 300, 4.0);
  EXPECT_NEAR(t.width_px, kCarWidthPx, 4.0);
  EXPECT_NEAR(t.height_px, kCarHeightPx, 4.0);
  // Frame 11, still moving on parts: the box moved with the part, 3 frames of part-only motion.
  const ImageTrack& moving = frames[11][0];
  EXPECT_NEAR(moving.left_px + 0.5 * moving.width_px, 300 + speed * kFrameStepS * 11 + 0.5 * kCarWidthPx, 3.0);
}

TEST(PartObservations, TheFollowedBoxIsClippedToTheImage) {
  // A car at the right image edge moving out of it: the box follows the part and ends at the edge.
  ImageTrackerParams p = part_params();
  p.image_width_px = 640;
  p.image_height_px = 480;
  auto tracker = make(p);
  std::vector<ImageTrack> last;
  double left = 440;  // the whole box ends at 640 on the first frame
  for (int k = 0; k < 30; ++k) {
    if (k > 0) left += 60 * kFrameStepS;
    std::vector<ImageDetection> d;
    if (k < 6) {
      d.push_back(box(left, 300, 640 - left, kCarHeightPx));  // the detector's box is inside the image
    } else {
      d.push_back(part_at(left));
    }
    auto tracks = tracker->update(d, k * kFrameStepS);
    ASSERT_TRUE(tracks.ok());
    last = *tracks;
    if (k >= 6) {
      ASSERT_EQ(last.size(), 1u) << "frame " << k;
      EXPECT_LE(last[0].left_px + last[0].width_px, 640 + 1e-9) << "frame " << k;
      EXPECT_GE(last[0].left_px + last[0].width_px, 640 - 2) << "frame " << k << ": the box reaches the edge";
    }
  }
  EXPECT_NEAR(last[0].left_px, left, 4.0) << "the left edge moves with the part";
  EXPECT_EQ(last[0].part_frames, 24);
}

TEST(PartObservations, APartOnlyTrackEndsAfterTheLimitButNotAtTheImageBorder) {
  ImageTrackerParams p = part_params();
  p.part_max_frames = 10;
  p.max_missed_frames = 5;
  auto tracker = make(p);
  const auto frames = run(*tracker, 40, 6, 300, 30);
  const std::int32_t id = frames[5][0].id;
  // Frames 6..15 on parts, then missed from frame 16; dropped on the 5th miss (frame 20).
  EXPECT_TRUE(find(frames[15], id).has_value());
  EXPECT_EQ(find(frames[15], id)->missed_frames, 0);
  ASSERT_TRUE(find(frames[16], id).has_value());
  EXPECT_EQ(find(frames[16], id)->missed_frames, 1);
  EXPECT_FALSE(find(frames[20], id).has_value());
  for (const auto& f : frames) {
    for (const ImageTrack& t : f) EXPECT_LE(t.part_frames, 10);
  }
  // Once the car's track is gone the part is an ordinary detection again and starts its own track.
  EXPECT_FALSE(frames.back().empty());

  // The same at the right border of a 640 px image: no limit.
  ImageTrackerParams q = p;
  q.image_width_px = 640;
  q.image_height_px = 480;
  auto border = make(q);
  const auto at_border = run(*border, 40, 6, 640 - kCarWidthPx, 0.0);
  const std::int32_t border_id = at_border[5][0].id;
  ASSERT_TRUE(find(at_border.back(), border_id).has_value());
  EXPECT_EQ(find(at_border.back(), border_id)->part_frames, 34);
  EXPECT_EQ(at_border.back().size(), 1u);
}

TEST(PartObservations, ATrackBornOnThePartFeedsTheVehiclesTrackInsteadOfReplacingIt) {
  // Car and part detected from the first frame: both get confirmed tracks. Then only the part is
  // detected: it is the part track's whole-box match and also the car's part, so the car's track
  // lives on with the car's size.
  ImageTrackerParams p = part_params();
  p.part_max_frames = 100;
  auto tracker = make(p);
  double left = 300;
  std::int32_t car_id = -1;
  for (int k = 0; k < 30; ++k) {
    left += 30 * kFrameStepS;
    std::vector<ImageDetection> d = {part_at(left)};
    if (k < 5) d.insert(d.begin(), whole_at(left));
    auto tracks = tracker->update(d, k * kFrameStepS);
    ASSERT_TRUE(tracks.ok());
    if (k == 4) {
      ASSERT_EQ(tracks->size(), 2u);
      for (const ImageTrack& t : *tracks) {
        ASSERT_TRUE(t.confirmed);
        if (t.width_px > 150) car_id = t.id;
      }
      ASSERT_GE(car_id, 0);
    }
    if (k > 4) {
      const std::optional<ImageTrack> car = find(*tracks, car_id);
      ASSERT_TRUE(car.has_value()) << "frame " << k;
      EXPECT_EQ(car->missed_frames, 0) << "frame " << k;
      EXPECT_EQ(car->part_frames, k - 4) << "frame " << k;
      EXPECT_NEAR(car->width_px, kCarWidthPx, 1e-6) << "frame " << k;
      EXPECT_NEAR(car->left_px, left, 3.0) << "frame " << k;
    }
  }
}

TEST(PartObservations, AMuchSmallerBoxStickingOutOfAConfirmedTrackIsNotItsWholeBox) {
  // A confirmed 200 x 100 car; then only a 90 x 50 window over its lower edge (60 % inside): not a
  // part (inside < 0.8) and too small to be the car's box, so the car coasts at its size instead of
  // shrinking onto the window (which starts a tentative track of its own).
  auto tracker = make(part_params());
  std::vector<ImageTrack> tracks;
  for (int k = 0; k < 6; ++k) {
    auto r = tracker->update({whole_at(300)}, k * kFrameStepS);
    ASSERT_TRUE(r.ok());
    tracks = *r;
  }
  const std::int32_t id = tracks[0].id;
  auto r = tracker->update({box(320, 370, kPartWidthPx, kPartHeightPx)}, 6 * kFrameStepS);
  ASSERT_TRUE(r.ok());
  const std::optional<ImageTrack> car = find(*r, id);
  ASSERT_TRUE(car.has_value());
  EXPECT_EQ(car->missed_frames, 1);
  EXPECT_NEAR(car->width_px, kCarWidthPx, 1.0);
  EXPECT_EQ(r->size(), 2u);

  // Without part observations the window is the car's whole-box match (IoU 0.14 >= gate 0.1).
  auto plain = make(no_part_params());
  for (int k = 0; k < 6; ++k) ASSERT_TRUE(plain->update({whole_at(300)}, k * kFrameStepS).ok());
  auto q = plain->update({box(320, 370, kPartWidthPx, kPartHeightPx)}, 6 * kFrameStepS);
  ASSERT_TRUE(q.ok());
  ASSERT_EQ(q->size(), 1u);
  EXPECT_EQ((*q)[0].missed_frames, 0);
  EXPECT_LT((*q)[0].width_px, 0.9 * kCarWidthPx);
}

TEST(PartObservations, ADetectionInsideTwoTracksIsAPartOfNeither) {
  // Two confirmed, overlapping cars; then only a small box in their overlap, too far from either
  // centre and too small for the association gates: neither track is kept by it, and it starts a
  // (tentative) track of its own.
  auto tracker = make(part_params());
  std::vector<ImageTrack> tracks;
  for (int k = 0; k < 6; ++k) {
    auto r = tracker->update({box(0, 0, 200, 100), box(120, 0, 200, 100)}, k * kFrameStepS);
    ASSERT_TRUE(r.ok());
    tracks = *r;
  }
  ASSERT_EQ(tracks.size(), 2u);
  ASSERT_TRUE(tracks[0].confirmed && tracks[1].confirmed);
  auto r = tracker->update({box(140, 40, 40, 30)}, 6 * kFrameStepS);
  ASSERT_TRUE(r.ok());
  int coasting = 0, fresh = 0;
  for (const ImageTrack& t : *r) {
    if (t.id == tracks[0].id || t.id == tracks[1].id) {
      coasting += t.missed_frames == 1 && t.part_frames == 0;
    } else {
      fresh += !t.confirmed && t.age_frames == 1;
    }
  }
  EXPECT_EQ(coasting, 2);
  EXPECT_EQ(fresh, 1);

  // Control: the same box inside one track only is a part of it.
  auto single = make(part_params());
  std::vector<ImageTrack> one;
  for (int k = 0; k < 6; ++k) {
    auto s = single->update({box(0, 0, 200, 100)}, k * kFrameStepS);
    ASSERT_TRUE(s.ok());
    one = *s;
  }
  auto s = single->update({box(100, 40, 40, 30)}, 6 * kFrameStepS);
  ASSERT_TRUE(s.ok());
  ASSERT_EQ(s->size(), 1u);
  EXPECT_EQ((*s)[0].part_frames, 1);
  EXPECT_EQ((*s)[0].missed_frames, 0);
}

TEST(PartObservations, AOneFrameFalsePositiveStillNeverBecomesAConfirmedTrack) {
  // A confirmed car detected whole every frame, plus each frame one false positive at a fresh
  // random place: inside the car (a part while the car is matched: dropped) or elsewhere.
  auto tracker = make(part_params());
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  std::int32_t car_id = -1;
  for (int k = 0; k < 60; ++k) {
    const double left = 300 + 30 * k * kFrameStepS;
    std::vector<ImageDetection> d = {whole_at(left)};
    if (k % 2 == 0) {
      d.push_back(box(left + 20 + 60 * u(rng), 310 + 30 * u(rng), 60, 40));  // inside the car
    } else {
      d.push_back(box(700 + 400 * u(rng), 50 + 300 * u(rng), 60, 40));  // elsewhere, never twice in one place
    }
    auto tracks = tracker->update(d, k * kFrameStepS);
    ASSERT_TRUE(tracks.ok());
    for (const ImageTrack& t : *tracks) {
      if (!t.confirmed) continue;
      if (car_id < 0) car_id = t.id;
      EXPECT_EQ(t.id, car_id) << "frame " << k << ": only the car is ever confirmed";
    }
  }
  EXPECT_GE(car_id, 0);
}

TEST(PartObservations, OnByDefaultAndBadValuesAreRejectedNamingTheKey) {
  EXPECT_TRUE(ImageTrackerParams{}.part_observations);
  auto cfg = ConfigReader::from_string(
      "image_tracker:\n  part_observations: true\n  part_max_frames: 20\n  part_max_area_ratio: 0.4\n");
  ASSERT_TRUE(cfg.ok());
  auto p = load_image_tracker_params(cfg->section("image_tracker"));
  ASSERT_TRUE(p.ok()) << p.status().to_string();
  EXPECT_TRUE(p->part_observations);
  EXPECT_EQ(p->part_max_frames, 20);
  EXPECT_DOUBLE_EQ(p->part_max_area_ratio, 0.4);
  EXPECT_TRUE(cfg->finish().ok());

  const char* bad[][2] = {{"part_max_frames", "-1"},         {"part_max_area_ratio", "1.0"},
                          {"part_min_inside_fraction", "0"}, {"part_border_margin_px", "-3"},
                          {"image_width_px", "-640"},        {"image_height_px", "1e9"}};
  for (const auto& b : bad) {
    auto c = ConfigReader::from_string(std::string("image_tracker:\n  ") + b[0] + ": " + b[1] + "\n");
    ASSERT_TRUE(c.ok());
    auto q = load_image_tracker_params(c->section("image_tracker"));
    ASSERT_FALSE(q.ok()) << b[0];
    EXPECT_EQ(q.status().code(), StatusCode::kInvalidArgument) << b[0];
    EXPECT_NE(q.status().message().find(std::string("image_tracker.") + b[0]), std::string::npos)
        << q.status().message();
  }
  auto typo = ConfigReader::from_string("image_tracker:\n  part_observation: true\n");
  ASSERT_TRUE(typo.ok());
  ASSERT_TRUE(load_image_tracker_params(typo->section("image_tracker")).ok());
  EXPECT_FALSE(typo->finish().ok());
}

}  // namespace
}  // namespace surround::track
