// TrackBackfill (offline fixed-lag output) on a real Kalman tracker with seeded synthetic boxes.
#include "surround/track/backfill.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <vector>

#include "support/detections.hpp"

namespace surround::track {
namespace {

constexpr double kFrameStepS = 1.0 / 30.0;  // [s]

ImageDetection box(double left, double top, double width, double height, double score = 0.9) {
  return test_support::detection_box(left, top, width, height, score);
}

std::vector<std::int32_t> confirmed_ids(const std::vector<ImageTrack>& tracks) {
  std::vector<std::int32_t> ids;
  for (const ImageTrack& t : tracks) {
    if (t.confirmed) ids.push_back(t.id);
  }
  return ids;
}

struct BackfillRun {
  std::map<std::int64_t, std::vector<ImageTrack>> tracks;  // per frame, as the tracker returned them
  std::vector<BackfillBox> backfilled;
  std::map<std::int32_t, std::int64_t> first_reported;    // id -> frame
};

// A car from frame 0 (seeded +-1 px jitter), a one-frame false positive on frame 5, reporting
// every confirmed track.
BackfillRun run_car_and_one_frame_fp(std::uint64_t seed) {
  auto tracker = create_image_tracker(ImageTrackerParams{});
  EXPECT_TRUE(tracker.ok());
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> jitter(0.0, 1.0);
  TrackBackfill backfill;
  BackfillRun run;
  for (int k = 0; k < 12; ++k) {
    std::vector<ImageDetection> detections = {
        box(100 + 2.0 * k + jitter(rng), 200 + jitter(rng), 80 + jitter(rng), 60 + jitter(rng))};
    if (k == 5) detections.push_back(box(600, 100, 50, 40, 0.99));
    auto tracks = (*tracker)->update(detections, k * kFrameStepS);
    EXPECT_TRUE(tracks.ok());
    run.tracks[k] = *tracks;
    const std::vector<std::int32_t> reported = confirmed_ids(*tracks);
    for (std::int32_t id : reported) run.first_reported.try_emplace(id, k);
    for (const BackfillBox& b : backfill.update(k, *tracks, reported)) run.backfilled.push_back(b);
  }
  return run;
}

TEST(TrackBackfill, BackfilledBoxesAreExactlyTheTentativeBoxesOfTheEarlierFrames) {
  const BackfillRun run = run_car_and_one_frame_fp(7);
  ASSERT_EQ(run.first_reported.size(), 1u);
  const auto [id, first] = *run.first_reported.begin();
  EXPECT_EQ(first, 2);  // confirmed on its 3rd frame (confirm_frames 3)
  ASSERT_EQ(run.backfilled.size(), 2u);  // frames 0 and 1
  for (std::size_t i = 0; i < run.backfilled.size(); ++i) {
    const BackfillBox& b = run.backfilled[i];
    EXPECT_EQ(b.frame, static_cast<std::int64_t>(i));
    EXPECT_EQ(b.id, id);
    const ImageTrack* tentative = nullptr;
    for (const ImageTrack& t : run.tracks.at(b.frame)) {
      if (t.id == id) tentative = &t;
    }
    ASSERT_NE(tentative, nullptr);
    EXPECT_FALSE(tentative->confirmed);
    EXPECT_EQ(b.left_px, tentative->left_px);
    EXPECT_EQ(b.top_px, tentative->top_px);
    EXPECT_EQ(b.width_px, tentative->width_px);
    EXPECT_EQ(b.height_px, tentative->height_px);
  }
  // The score is the track's on its first reported frame.
  for (const ImageTrack& t : run.tracks.at(first)) {
    if (t.id == id) {
      EXPECT_EQ(run.backfilled[0].score, t.score);
    }
  }
}

TEST(TrackBackfill, AOneFrameFalsePositiveIsNeverBackfilled) {
  const BackfillRun run = run_car_and_one_frame_fp(8);
  bool fp_was_tracked = false;
  for (const ImageTrack& t : run.tracks.at(5)) fp_was_tracked = fp_was_tracked || t.left_px > 500;
  EXPECT_TRUE(fp_was_tracked);  // the tracker did start a tentative track on it
  for (const BackfillBox& b : run.backfilled) {
    EXPECT_LT(b.left_px, 500) << "frame " << b.frame;
    EXPECT_NE(b.frame, 5);
  }
}

TEST(TrackBackfill, AConfirmedTrackThatIsNotReportedGetsNoBoxesUntilItIs) {
  TrackBackfill backfill;
  auto tracker = create_image_tracker(ImageTrackerParams{});
  ASSERT_TRUE(tracker.ok());
  std::vector<BackfillBox> all;
  for (int k = 0; k < 6; ++k) {
    auto tracks = (*tracker)->update({box(100, 200, 80, 60)}, k * kFrameStepS);
    ASSERT_TRUE(tracks.ok());
    // Gated (not reported) until frame 4.
    const std::vector<std::int32_t> reported = k >= 4 ? confirmed_ids(*tracks) : std::vector<std::int32_t>{};
    const auto out = backfill.update(k, *tracks, reported);
    if (k < 4) {
      EXPECT_TRUE(out.empty()) << "frame " << k;
    }
    all.insert(all.end(), out.begin(), out.end());
  }
  // Only the two tentative frames, not frames 2-3 where it was confirmed but not reported.
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].frame, 0);
  EXPECT_EQ(all[1].frame, 1);
}

}  // namespace
}  // namespace surround::track
