#include "surround/eval/tracking_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace surround::eval {
namespace {

// Two truth objects driving side by side, 10 m apart laterally, for `n` frames.
std::vector<EvalFrame> two_lane_truth(int n) {
  std::vector<EvalFrame> frames(n);
  for (int k = 0; k < n; ++k) {
    frames[k].timestamp_ns = seconds_to_ns(0.1 * k);
    frames[k].truth = {{1, {-5.0, 20.0 + k}}, {2, {5.0, 20.0 + k}}};
  }
  return frames;
}

TEST(EvaluateTracking, PerfectTracksGiveZeroErrorAndMotaOne) {
  auto frames = two_lane_truth(20);
  for (auto& f : frames) f.tracks = {{10, f.truth[0].position}, {11, f.truth[1].position}};
  const TrackingMetrics m = evaluate_tracking(frames, {});
  EXPECT_EQ(m.position_rmse, 0.0);
  EXPECT_EQ(m.motp, 0.0);
  EXPECT_EQ(m.mota, 1.0);
  EXPECT_EQ(m.identity_switches, 0);
  EXPECT_EQ(m.fragmentations, 0);
  EXPECT_EQ(m.matches, 40);
  EXPECT_EQ(m.ground_truth_count, 40);
  EXPECT_EQ(m.recall, 1.0);
  EXPECT_EQ(m.precision, 1.0);
}

TEST(EvaluateTracking, ConstantOffsetGivesThatRmseAndMotp) {
  auto frames = two_lane_truth(10);
  const Eigen::Vector2d offset(0.3, -0.4);  // 0.5 m
  for (auto& f : frames) f.tracks = {{1, f.truth[0].position + offset}, {2, f.truth[1].position + offset}};
  const TrackingMetrics m = evaluate_tracking(frames, {});
  EXPECT_NEAR(m.position_rmse, 0.5, 1e-12);
  EXPECT_NEAR(m.motp, 0.5, 1e-12);
  EXPECT_EQ(m.mota, 1.0);
}

TEST(EvaluateTracking, SwappedIdsMidSequenceGiveTwoIdentitySwitches) {
  auto frames = two_lane_truth(20);
  for (int k = 0; k < 20; ++k) {
    const bool swapped = k >= 10;  // from frame 10 on, track 1 follows truth 2 and vice versa
    frames[k].tracks = {{swapped ? 2 : 1, frames[k].truth[0].position}, {swapped ? 1 : 2, frames[k].truth[1].position}};
  }
  const TrackingMetrics m = evaluate_tracking(frames, {});
  EXPECT_EQ(m.identity_switches, 2);  // each truth object changes its track once
  EXPECT_EQ(m.matches, 40);
  EXPECT_NEAR(m.mota, 1.0 - 2.0 / 40.0, 1e-12);
}

TEST(EvaluateTracking, ATrackReplacedByANewIdIsOneIdentitySwitch) {
  auto frames = two_lane_truth(20);
  for (int k = 0; k < 20; ++k) frames[k].tracks = {{k < 12 ? 1 : 7, frames[k].truth[0].position}, {2, frames[k].truth[1].position}};
  EXPECT_EQ(evaluate_tracking(frames, {}).identity_switches, 1);
}

TEST(EvaluateTracking, KeepsAnExistingMatchWhileItStaysWithinTheGate) {
  // Track 1 follows truth 1 at 1.5 m; from frame 5 track 9 sits exactly on truth 1. A per-frame
  // optimal assignment would switch to track 9; CLEAR-MOT keeps track 1 (still within 2 m).
  std::vector<EvalFrame> frames(10);
  for (int k = 0; k < 10; ++k) {
    frames[k].truth = {{1, {0.0, 30.0}}};
    frames[k].tracks = {{1, {1.5, 30.0}}};
    if (k >= 5) frames[k].tracks.push_back({9, {0.0, 30.0}});
  }
  const TrackingMetrics m = evaluate_tracking(frames, {});
  EXPECT_EQ(m.identity_switches, 0);
  EXPECT_EQ(m.false_positives, 5);  // track 9
  EXPECT_NEAR(m.position_rmse, 1.5, 1e-12);
  // Once track 1 leaves the gate, track 9 takes over: one switch.
  frames[7].tracks[0].position = {2.5, 30.0};
  EXPECT_EQ(evaluate_tracking(frames, {}).identity_switches, 1);
}

TEST(EvaluateTracking, CountsMissesFalsePositivesAndFragmentationsExactly) {
  auto frames = two_lane_truth(10);
  for (int k = 0; k < 10; ++k) {
    auto& f = frames[k];
    if (k != 3 && k != 4) f.tracks.push_back({1, f.truth[0].position});  // truth 1 missed in frames 3, 4
    if (k < 6) f.tracks.push_back({2, f.truth[1].position});             // truth 2 missed from frame 6
    if (k % 3 == 0) f.tracks.push_back({50, {0.0, 60.0}});               // clutter in frames 0, 3, 6, 9
    f.tracks.push_back({2, {5.0, 20.0 + k + 2.5}});                      // 2.5 m off truth 2: beyond the gate
  }
  const TrackingMetrics m = evaluate_tracking(frames, {});
  EXPECT_EQ(m.ground_truth_count, 20);
  EXPECT_EQ(m.misses, 2 + 4);
  EXPECT_EQ(m.matches, 14);
  EXPECT_EQ(m.false_positives, 4 + 10);
  EXPECT_EQ(m.fragmentations, 1);  // truth 1 is tracked again after its gap
  EXPECT_EQ(m.identity_switches, 0);
  EXPECT_NEAR(m.mota, 1.0 - (6.0 + 14.0) / 20.0, 1e-12);
  EXPECT_NEAR(m.recall, 14.0 / 20.0, 1e-12);
  EXPECT_NEAR(m.precision, 14.0 / 28.0, 1e-12);
}

TEST(EvaluateTracking, RegionOfInterestExcludesTruthAndIgnoresUnmatchedTracksOutsideIt) {
  std::vector<EvalFrame> frames(4);
  for (auto& f : frames) {
    f.truth = {{1, {0.0, 30.0}}, {2, {0.0, 120.0}}, {3, {0.0, -20.0}}};
    f.tracks = {{1, {0.0, 30.0}}, {5, {0.0, 150.0}}};  // truth 2 and 3 untracked; track 5 far away
  }
  EvalParams params;
  params.max_range = 100.0;                                                // excludes truth 2, track 5
  params.in_coverage = [](const Eigen::Vector2d& p) { return p.y() > 0; };  // front sensors only: excludes truth 3
  const TrackingMetrics m = evaluate_tracking(frames, params);
  EXPECT_EQ(m.ground_truth_count, 4);
  EXPECT_EQ(m.misses, 0);
  EXPECT_EQ(m.false_positives, 0);
  EXPECT_EQ(m.mota, 1.0);
  const TrackingMetrics all = evaluate_tracking(frames, {});
  EXPECT_EQ(all.misses, 8);
  EXPECT_EQ(all.false_positives, 4);
}

TEST(EvaluateTracking, IdentityMetricsCreditEachTruthObjectToOneTrackId) {
  // Ids swap at frame 10 of 20: each truth object is covered by its assigned track for 10 frames.
  auto frames = two_lane_truth(20);
  for (int k = 0; k < 20; ++k) {
    const bool swapped = k >= 10;
    frames[k].tracks = {{swapped ? 2 : 1, frames[k].truth[0].position}, {swapped ? 1 : 2, frames[k].truth[1].position}};
  }
  const TrackingMetrics m = evaluate_tracking(frames, {});
  EXPECT_EQ(m.identity.true_positives, 20);
  EXPECT_NEAR(m.identity.idf1, 0.5, 1e-12);
  EXPECT_NEAR(m.identity.idp, 0.5, 1e-12);
  EXPECT_NEAR(m.identity.idr, 0.5, 1e-12);
  for (auto& f : frames) f.tracks = {{1, f.truth[0].position}, {2, f.truth[1].position}};
  EXPECT_EQ(evaluate_tracking(frames, {}).identity.idf1, 1.0);
}

TEST(EvaluateTracking, RatiosAreNanWithoutGroundTruth) {
  std::vector<EvalFrame> frames(3);
  const TrackingMetrics m = evaluate_tracking(frames, {});
  EXPECT_TRUE(std::isnan(m.mota));
  EXPECT_TRUE(std::isnan(m.recall));
  EXPECT_EQ(m.ground_truth_count, 0);
}

TEST(EvaluateTracking, MakeEvalFrameTakesIdsAndPositionsOfTrackedObjects) {
  TrackedObject t;
  t.track_id = 42;
  t.position = {1.0, 2.0};
  const EvalFrame f = make_eval_frame(5, {t}, {{7, {1.0, 2.0}}});
  ASSERT_EQ(f.tracks.size(), 1u);
  EXPECT_EQ(f.tracks[0].id, 42);
  EXPECT_EQ(f.tracks[0].position, Eigen::Vector2d(1.0, 2.0));
  EXPECT_EQ(evaluate_tracking({f}, {}).matches, 1);
}

}  // namespace
}  // namespace surround::eval
