// Behaviour both trackers share, run for "kalman" and "particle" on seeded synthetic boxes.
#include "surround/track/image_tracker.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "support/detections.hpp"

namespace surround::track {
namespace {

constexpr double kFrameStepS = 1.0 / 30.0;  // [s] 30 Hz camera

ImageDetection box(double left, double top, double width, double height, double score = 1.0) {
  return test_support::detection_box(left, top, width, height, score);
}

// A car moving right at 60 px/s from (100, 200), 80 x 60 px, with seeded +-1 px detector jitter.
class SyntheticCar {
 public:
  explicit SyntheticCar(std::uint64_t seed, double left0 = 100, double top0 = 200) : rng_(seed), left0_(left0), top0_(top0) {}
  ImageDetection at(int frame) {
    std::normal_distribution<double> jitter(0.0, 1.0);
    return box(left0_ + 60.0 * frame * kFrameStepS + jitter(rng_), top0_ + jitter(rng_), 80 + jitter(rng_),
               60 + jitter(rng_));
  }

 private:
  std::mt19937_64 rng_;
  double left0_, top0_;
};

int confirmed_count(const std::vector<ImageTrack>& tracks) {
  int n = 0;
  for (const ImageTrack& t : tracks) n += t.confirmed ? 1 : 0;
  return n;
}

class BothTrackers : public ::testing::TestWithParam<std::string> {
 protected:
  ImageTrackerParams params() const {
    ImageTrackerParams p;
    p.method = GetParam();
    p.seed = 7;
    return p;
  }
  std::unique_ptr<ImageTracker> make(const ImageTrackerParams& p) const {
    auto tracker = create_image_tracker(p);
    EXPECT_TRUE(tracker.ok()) << tracker.status().to_string();
    return tracker.ok() ? std::move(tracker).value() : nullptr;
  }
};

TEST_P(BothTrackers, ConfirmsExactlyOnTheThirdConsecutiveFrame) {
  auto tracker = make(params());
  ASSERT_NE(tracker, nullptr);
  SyntheticCar car(11);
  for (int frame = 0; frame < 3; ++frame) {
    auto tracks = tracker->update({car.at(frame)}, frame * kFrameStepS);
    ASSERT_TRUE(tracks.ok()) << tracks.status().to_string();
    ASSERT_EQ(tracks->size(), 1u) << "frame " << frame;
    EXPECT_EQ((*tracks)[0].age_frames, frame + 1);
    EXPECT_EQ((*tracks)[0].confirmed, frame == 2) << "frame " << frame;
  }
}

TEST_P(BothTrackers, FollowsAMovingCarWithAStableIdAndVelocity) {
  auto tracker = make(params());
  ASSERT_NE(tracker, nullptr);
  SyntheticCar car(12);
  std::int32_t id = -1;
  std::vector<ImageTrack> last;
  for (int frame = 0; frame < 60; ++frame) {
    auto tracks = tracker->update({car.at(frame)}, frame * kFrameStepS);
    ASSERT_TRUE(tracks.ok()) << tracks.status().to_string();
    ASSERT_EQ(tracks->size(), 1u) << "frame " << frame;
    if (frame == 0) id = (*tracks)[0].id;
    EXPECT_EQ((*tracks)[0].id, id) << "frame " << frame;
    last = *tracks;
  }
  const double true_left = 100 + 60.0 * 59 * kFrameStepS;  // [px]
  EXPECT_NEAR(last[0].left_px, true_left, 4.0);
  EXPECT_NEAR(last[0].top_px, 200.0, 4.0);
  EXPECT_NEAR(last[0].width_px, 80.0, 4.0);
  // The Kalman filter estimates the rate directly; the particle filter only through diffusion.
  EXPECT_NEAR(last[0].velocity_u_px_per_s, 60.0, GetParam() == "kalman" ? 10.0 : 30.0);
  EXPECT_NEAR(last[0].velocity_v_px_per_s, 0.0, GetParam() == "kalman" ? 10.0 : 30.0);
  EXPECT_TRUE(last[0].confirmed);
}

TEST_P(BothTrackers, OneMissedFrameKeepsTheTrackAndItsIdentity) {
  auto tracker = make(params());
  ASSERT_NE(tracker, nullptr);
  SyntheticCar car(13);
  std::int32_t id = -1;
  for (int frame = 0; frame < 20; ++frame) {
    std::vector<ImageDetection> detections;
    if (frame != 10) detections.push_back(car.at(frame));
    auto tracks = tracker->update(detections, frame * kFrameStepS);
    ASSERT_TRUE(tracks.ok()) << tracks.status().to_string();
    ASSERT_EQ(tracks->size(), 1u) << "frame " << frame;
    const ImageTrack& t = (*tracks)[0];
    if (frame == 0) id = t.id;
    EXPECT_EQ(t.id, id) << "frame " << frame;
    EXPECT_EQ(t.missed_frames, frame == 10 ? 1 : 0) << "frame " << frame;
    if (frame >= 2) {
      EXPECT_TRUE(t.confirmed) << "frame " << frame;
    }
    if (frame == 10) {  // coasting: predicted near where the car is
      EXPECT_NEAR(t.left_px, 100 + 60.0 * 10 * kFrameStepS, 6.0);
    }
  }
}

TEST_P(BothTrackers, AOneFrameFalsePositiveNeverBecomesConfirmed) {
  auto tracker = make(params());
  ASSERT_NE(tracker, nullptr);
  SyntheticCar car(14);
  for (int frame = 0; frame < 15; ++frame) {
    std::vector<ImageDetection> detections{car.at(frame)};
    if (frame == 5) detections.push_back(box(500, 50, 40, 30, 0.4));  // far from the car
    auto tracks = tracker->update(detections, frame * kFrameStepS);
    ASSERT_TRUE(tracks.ok()) << tracks.status().to_string();
    EXPECT_LE(confirmed_count(*tracks), 1) << "frame " << frame;
    for (const ImageTrack& t : *tracks) {
      if (t.left_px > 300) {
        EXPECT_FALSE(t.confirmed) << "frame " << frame;
      }
    }
    if (frame > 5) {
      EXPECT_EQ(tracks->size(), 1u) << "the false positive was not dropped, frame " << frame;
    }
  }
}

TEST_P(BothTrackers, InstantConfirmationConfirmsAConfidentNewTrackAndDropsItOnAnEarlyMiss) {
  ImageTrackerParams p = params();
  p.instant_confirm_score = 0.97;
  auto tracker = make(p);
  ASSERT_NE(tracker, nullptr);
  // Frame 0: a confident box (confirmed at once) and a weaker one (tentative).
  auto first = tracker->update({box(100, 200, 80, 60, 0.98), box(500, 50, 40, 30, 0.9)}, 0.0);
  ASSERT_TRUE(first.ok()) << first.status().to_string();
  ASSERT_EQ(first->size(), 2u);
  for (const ImageTrack& t : *first) EXPECT_EQ(t.confirmed, t.left_px < 300) << "left " << t.left_px;
  // Frame 1: neither is seen again: the instantly confirmed track does not coast, it is dropped.
  auto second = tracker->update({}, kFrameStepS);
  ASSERT_TRUE(second.ok());
  EXPECT_TRUE(second->empty());
  // Off (the default): the same confident box is tentative.
  auto off = make(params());
  ASSERT_NE(off, nullptr);
  auto tracks = off->update({box(100, 200, 80, 60, 0.98)}, 0.0);
  ASSERT_TRUE(tracks.ok());
  ASSERT_EQ(tracks->size(), 1u);
  EXPECT_FALSE((*tracks)[0].confirmed);
}

TEST_P(BothTrackers, TrackScoreRisesForAPersistentVehicleAndFallsWhileItCoasts) {
  ImageTrackerParams p = params();
  p.track_score_gain = 0.3;
  p.max_missed_frames = 10;
  auto tracker = make(p);
  ASSERT_NE(tracker, nullptr);
  SyntheticCar car(21);
  double previous = 0;
  int frame = 0;
  for (; frame < 20; ++frame) {
    ImageDetection d = car.at(frame);
    d.score = 0.6;  // a middling detector score, every frame
    auto tracks = tracker->update({d}, frame * kFrameStepS);
    ASSERT_TRUE(tracks.ok()) << tracks.status().to_string();
    ASSERT_EQ(tracks->size(), 1u);
    const ImageTrack& t = (*tracks)[0];
    // s_n = p (1 - (1 - g)^n): strictly rising towards the detector score, never above it.
    EXPECT_NEAR(t.score, 0.6 * (1.0 - std::pow(0.7, frame + 1)), 1e-9) << "frame " << frame;
    EXPECT_GT(t.score, previous) << "frame " << frame;
    EXPECT_LE(t.score, 0.6);
    EXPECT_DOUBLE_EQ(t.detection_score, 0.6);
    previous = t.score;
  }
  EXPECT_GT(previous, 0.59);
  for (int miss = 1; miss <= 3; ++miss, ++frame) {  // no detection: no evidence
    auto tracks = tracker->update({}, frame * kFrameStepS);
    ASSERT_TRUE(tracks.ok());
    ASSERT_EQ(tracks->size(), 1u);
    EXPECT_NEAR((*tracks)[0].score, previous * 0.7, 1e-9) << "miss " << miss;
    EXPECT_DOUBLE_EQ((*tracks)[0].detection_score, 0.6) << "the last detection's score is kept";
    previous = (*tracks)[0].score;
  }
}

TEST_P(BothTrackers, AOneFrameFalsePositiveNeverReachesAConfirmedTrackWhateverItsScore) {
  ImageTrackerParams p = params();
  p.track_score_gain = 0.3;
  auto tracker = make(p);
  ASSERT_NE(tracker, nullptr);
  SyntheticCar car(22);
  double best_car_score = 0;
  for (int frame = 0; frame < 30; ++frame) {
    ImageDetection d = car.at(frame);
    d.score = 0.5;
    std::vector<ImageDetection> detections{d};
    // A confident one-frame false positive every 4th frame, each somewhere else.
    if (frame % 4 == 1) detections.push_back(box(400 + 20 * frame, 40, 40, 30, 0.99));
    auto tracks = tracker->update(detections, frame * kFrameStepS);
    ASSERT_TRUE(tracks.ok()) << tracks.status().to_string();
    for (const ImageTrack& t : *tracks) {
      if (t.left_px > 300) {
        EXPECT_FALSE(t.confirmed) << "frame " << frame;
        EXPECT_LT(t.score, 0.31) << "one frame of evidence is g p at most, frame " << frame;
      } else if (t.confirmed) {
        best_car_score = std::max(best_car_score, t.score);
      }
    }
  }
  // The persistent vehicle of lower detector score ends above every false positive.
  EXPECT_GT(best_car_score, 0.45);
}

TEST_P(BothTrackers, TrackScoreGainOneIsTheLastDetectionsScore) {
  ImageTrackerParams p = params();
  p.track_score_gain = 1.0;
  auto tracker = make(p);
  ASSERT_NE(tracker, nullptr);
  SyntheticCar car(23);
  const double scores[] = {0.9, 0.4, 0.7, 0.55};
  for (int frame = 0; frame < 4; ++frame) {
    ImageDetection d = car.at(frame);
    d.score = scores[frame];
    auto tracks = tracker->update({d}, frame * kFrameStepS);
    ASSERT_TRUE(tracks.ok());
    ASSERT_EQ(tracks->size(), 1u);
    EXPECT_DOUBLE_EQ((*tracks)[0].score, scores[frame]);
  }
}

TEST_P(BothTrackers, DropsAConfirmedTrackAfterMaxMissedFrames) {
  ImageTrackerParams p = params();
  p.max_missed_frames = 5;
  auto tracker = make(p);
  ASSERT_NE(tracker, nullptr);
  SyntheticCar car(15);
  int frame = 0;
  for (; frame < 6; ++frame) ASSERT_TRUE(tracker->update({car.at(frame)}, frame * kFrameStepS).ok());
  for (int miss = 1; miss <= 5; ++miss, ++frame) {
    auto tracks = tracker->update({}, frame * kFrameStepS);
    ASSERT_TRUE(tracks.ok()) << tracks.status().to_string();
    if (miss < 5) {
      ASSERT_EQ(tracks->size(), 1u) << "miss " << miss;
      EXPECT_EQ((*tracks)[0].missed_frames, miss);
      EXPECT_TRUE((*tracks)[0].confirmed);
    } else {
      EXPECT_TRUE(tracks->empty()) << "still tracked after " << miss << " misses";
    }
  }
}

TEST_P(BothTrackers, AShrinkingBoxThatStopsBeingDetectedNeverReportsANonPositiveSize) {
  // A car leaving the image: its box narrows by 15 px a frame (450 px/s), then detections stop.
  // Coasting on that rate, the prediction would reach a negative width within two frames.
  ImageTrackerParams p = params();
  p.max_missed_frames = 30;
  auto tracker = make(p);
  ASSERT_NE(tracker, nullptr);
  int frame = 0;
  for (; frame < 8; ++frame) {
    const double width = 130.0 - 15.0 * frame;
    ASSERT_TRUE(tracker->update({box(600 - width, 200, width, 60)}, frame * kFrameStepS).ok());
  }
  for (int miss = 0; miss < 30; ++miss, ++frame) {
    auto tracks = tracker->update({}, frame * kFrameStepS);
    ASSERT_TRUE(tracks.ok()) << tracks.status().to_string();
    for (const ImageTrack& t : *tracks) {
      EXPECT_GE(t.width_px, 1.0) << "miss " << miss;
      EXPECT_GE(t.height_px, 1.0) << "miss " << miss;
    }
  }
}

TEST_P(BothTrackers, TwoCarsFarApartKeepTwoDistinctConfirmedTracks) {
  auto tracker = make(params());
  ASSERT_NE(tracker, nullptr);
  SyntheticCar left_car(16, 100, 200), right_car(17, 900, 250);
  std::vector<ImageTrack> last;
  for (int frame = 0; frame < 30; ++frame) {
    auto tracks = tracker->update({left_car.at(frame), right_car.at(frame)}, frame * kFrameStepS);
    ASSERT_TRUE(tracks.ok()) << tracks.status().to_string();
    ASSERT_EQ(tracks->size(), 2u) << "frame " << frame;
    last = *tracks;
  }
  EXPECT_EQ(confirmed_count(last), 2);
  EXPECT_NE(last[0].id, last[1].id);
  const bool first_is_left = last[0].left_px < last[1].left_px;
  const ImageTrack& left = first_is_left ? last[0] : last[1];
  const ImageTrack& right = first_is_left ? last[1] : last[0];
  EXPECT_NEAR(left.left_px, 100 + 60.0 * 29 * kFrameStepS, 4.0);
  EXPECT_NEAR(right.left_px, 900 + 60.0 * 29 * kFrameStepS, 4.0);
}

TEST_P(BothTrackers, ANewCarGetsANewIdAndIdsAreNeverReused) {
  ImageTrackerParams p = params();
  p.max_missed_frames = 2;
  auto tracker = make(p);
  ASSERT_NE(tracker, nullptr);
  SyntheticCar first(18, 100, 200), second(19, 700, 300);
  std::vector<std::int32_t> ids_seen;
  std::int32_t first_id = -1;
  for (int frame = 0; frame < 30; ++frame) {
    std::vector<ImageDetection> detections;
    if (frame < 15) detections.push_back(first.at(frame));  // leaves at frame 15
    if (frame >= 10) detections.push_back(second.at(frame));  // enters at frame 10
    auto tracks = tracker->update(detections, frame * kFrameStepS);
    ASSERT_TRUE(tracks.ok()) << tracks.status().to_string();
    for (const ImageTrack& t : *tracks) {
      if (frame == 0) first_id = t.id;
      if (t.age_frames == 1) ids_seen.push_back(t.id);
      if (frame > 0 && frame < 15 && t.left_px < 400) {
        EXPECT_EQ(t.id, first_id) << "frame " << frame;
      }
    }
  }
  ASSERT_EQ(ids_seen.size(), 2u);
  EXPECT_NE(ids_seen[0], ids_seen[1]);
}

TEST_P(BothTrackers, RejectsTimestampsThatDoNotIncreaseAndBadBoxes) {
  auto tracker = make(params());
  ASSERT_NE(tracker, nullptr);
  ASSERT_TRUE(tracker->update({box(0, 0, 10, 10)}, 1.0).ok());
  auto same_time = tracker->update({box(0, 0, 10, 10)}, 1.0);
  ASSERT_FALSE(same_time.ok());
  EXPECT_EQ(same_time.status().code(), StatusCode::kOutOfRange);
  auto empty_box = tracker->update({box(0, 0, 0, 10)}, 2.0);
  ASSERT_FALSE(empty_box.ok());
  EXPECT_EQ(empty_box.status().code(), StatusCode::kInvalidArgument);
}

INSTANTIATE_TEST_SUITE_P(Methods, BothTrackers, ::testing::Values("kalman", "particle"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

// Each bad field gives INVALID_ARGUMENT whose message names that field.
TEST(ImageTrackerParams, BadValuesNameTheField) {
  struct Case {
    const char* field;
    void (*spoil)(ImageTrackerParams&);
  };
  const Case cases[] = {
      {"method", [](ImageTrackerParams& p) { p.method = "meanshift"; }},
      {"confirm_frames", [](ImageTrackerParams& p) { p.confirm_frames = 0; }},
      {"max_missed_frames", [](ImageTrackerParams& p) { p.max_missed_frames = 0; }},
      {"instant_confirm_score", [](ImageTrackerParams& p) { p.instant_confirm_score = 1.5; }},
      {"gate_min_iou", [](ImageTrackerParams& p) { p.gate_min_iou = 1.5; }},
      {"gate_max_center_distance_px", [](ImageTrackerParams& p) { p.gate_max_center_distance_px = -1; }},
      {"track_score_gain", [](ImageTrackerParams& p) { p.track_score_gain = 0; }},
      {"track_score_miss_evidence", [](ImageTrackerParams& p) { p.track_score_miss_evidence = 1.5; }},
      {"part_min_inside_fraction", [](ImageTrackerParams& p) { p.part_min_inside_fraction = 0; }},
      {"part_max_area_ratio", [](ImageTrackerParams& p) { p.part_max_area_ratio = 1.0; }},
      {"part_max_frames", [](ImageTrackerParams& p) { p.part_max_frames = -1; }},
      {"part_border_margin_px", [](ImageTrackerParams& p) { p.part_border_margin_px = -1; }},
      {"image_width_px", [](ImageTrackerParams& p) { p.image_width_px = -1; }},
      {"image_height_px", [](ImageTrackerParams& p) { p.image_height_px = std::numeric_limits<double>::infinity(); }},
      {"kalman_process_noise_px_per_s2", [](ImageTrackerParams& p) { p.kalman_process_noise_px_per_s2 = 0; }},
      {"kalman_measurement_noise_px", [](ImageTrackerParams& p) { p.kalman_measurement_noise_px = -2; }},
      {"kalman_initial_velocity_sigma_px_per_s",
       [](ImageTrackerParams& p) { p.kalman_initial_velocity_sigma_px_per_s = 0; }},
      {"particle_count", [](ImageTrackerParams& p) { p.particle_count = 5; }},
      {"particle_gamma", [](ImageTrackerParams& p) { p.particle_gamma = 1.0; }},
      {"particle_position_noise_px", [](ImageTrackerParams& p) { p.particle_position_noise_px = -1; }},
      {"particle_size_noise_px", [](ImageTrackerParams& p) { p.particle_size_noise_px = -1; }},
      {"particle_velocity_noise_px_per_s", [](ImageTrackerParams& p) { p.particle_velocity_noise_px_per_s = -1; }},
      {"particle_init_spread_px", [](ImageTrackerParams& p) { p.particle_init_spread_px = 0; }},
      {"particle_likelihood_sigma_px",
       [](ImageTrackerParams& p) { p.particle_likelihood_sigma_px = std::numeric_limits<double>::quiet_NaN(); }},
  };
  EXPECT_TRUE(validate_image_tracker_params(ImageTrackerParams{}).ok());
  for (const Case& c : cases) {
    ImageTrackerParams p;
    c.spoil(p);
    const Status status = validate_image_tracker_params(p);
    ASSERT_FALSE(status.ok()) << c.field;
    EXPECT_EQ(status.code(), StatusCode::kInvalidArgument) << c.field;
    EXPECT_EQ(status.message().rfind(c.field, 0), 0u) << "message \"" << status.message() << "\" for " << c.field;
    auto tracker = create_image_tracker(p);
    EXPECT_FALSE(tracker.ok()) << c.field;
  }
}

TEST(ImageTrackerParams, RangeIsInTheMessage) {
  ImageTrackerParams p;
  p.particle_gamma = 0;
  const Status status = validate_image_tracker_params(p);
  EXPECT_EQ(status.message(), "particle_gamma must be in (0, 1), got 0");
}

TEST(ImageTrackerParams, LoadsFromConfigAndErrorsNameTheDottedKey) {
  auto cfg = ConfigReader::from_string(
      "image_tracker:\n  method: particle\n  track_score_gain: 0.4\n  kalman_measurement_noise_px: 2.5\n"
      "  confirm_frames: 4\n");
  ASSERT_TRUE(cfg.ok());
  auto p = load_image_tracker_params(cfg->section("image_tracker"));
  ASSERT_TRUE(p.ok()) << p.status().to_string();
  EXPECT_EQ(p->method, "particle");
  EXPECT_DOUBLE_EQ(p->track_score_gain, 0.4);
  EXPECT_DOUBLE_EQ(p->kalman_measurement_noise_px, 2.5);
  EXPECT_EQ(p->confirm_frames, 4);
  EXPECT_EQ(p->max_missed_frames, ImageTrackerParams{}.max_missed_frames) << "absent keys keep the default";
  EXPECT_TRUE(cfg->finish().ok());

  auto bad = ConfigReader::from_string("image_tracker:\n  track_score_gain: 1.5\n");
  ASSERT_TRUE(bad.ok());
  auto q = load_image_tracker_params(bad->section("image_tracker"));
  ASSERT_FALSE(q.ok());
  EXPECT_EQ(q.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(q.status().message().find("image_tracker.track_score_gain"), std::string::npos) << q.status().message();

  auto typo = ConfigReader::from_string("image_tracker:\n  track_score_gian: 0.5\n");
  ASSERT_TRUE(typo.ok());
  ASSERT_TRUE(load_image_tracker_params(typo->section("image_tracker")).ok());
  const Status unknown = typo->finish();
  EXPECT_FALSE(unknown.ok());
  EXPECT_NE(unknown.message().find("track_score_gian"), std::string::npos) << unknown.message();
}

TEST(BoxIou, KnownOverlaps) {
  EXPECT_DOUBLE_EQ(box_iou(0, 0, 10, 10, 0, 0, 10, 10), 1.0);
  EXPECT_DOUBLE_EQ(box_iou(0, 0, 10, 10, 5, 0, 10, 10), 50.0 / 150.0);
  EXPECT_DOUBLE_EQ(box_iou(0, 0, 10, 10, 20, 20, 10, 10), 0.0);
}

TEST(BoxInsideFraction, IsTheShareOfTheFirstBoxCoveredByTheSecond) {
  EXPECT_DOUBLE_EQ(box_inside_fraction(2, 2, 4, 4, 0, 0, 10, 10), 1.0);  // wholly inside
  EXPECT_DOUBLE_EQ(box_inside_fraction(0, 0, 10, 10, 2, 2, 4, 4), 0.16);  // the larger box, 16 of 100 px^2
  EXPECT_DOUBLE_EQ(box_inside_fraction(0, 0, 10, 10, 5, 0, 10, 10), 0.5);
  EXPECT_DOUBLE_EQ(box_inside_fraction(0, 0, 10, 10, 10, 0, 10, 10), 0.0);  // touching edges share nothing
}

}  // namespace
}  // namespace surround::track
