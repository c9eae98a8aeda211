#include "surround/eval/box_tracking_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace surround::eval {
namespace {

EvalBox box(std::int64_t id, double left, double top, double w = 100, double h = 80, bool must = true) {
  return {id, left, top, w, h, must};
}

TEST(BoxIou, IsSymmetricOneForIdenticalAndZeroForDisjointBoxes) {
  const EvalBox a = box(1, 0, 0), b = box(2, 50, 0), c = box(3, 500, 500);
  EXPECT_DOUBLE_EQ(box_iou(a, a), 1.0);
  EXPECT_DOUBLE_EQ(box_iou(a, b), box_iou(b, a));
  EXPECT_NEAR(box_iou(a, b), 4000.0 / 12000.0, 1e-12);
  EXPECT_EQ(box_iou(a, c), 0.0);
  EXPECT_EQ(box_iou(a, box(4, 0, 0, 0, 10)), 0.0);
}

TEST(EvaluateBoxTracking, PerfectTracksGiveMotaAndIdf1OneAndMotpZero) {
  std::vector<BoxFrame> frames;
  for (int k = 0; k < 10; ++k) {
    frames.push_back({k + 1, {box(5, 10.0 * k, 100), box(6, 600, 300)}, {box(1, 10.0 * k, 100), box(2, 600, 300)}});
  }
  const BoxTrackingMetrics m = evaluate_box_tracking(frames, {});
  EXPECT_EQ(m.clear.mota, 1.0);
  EXPECT_EQ(m.clear.motp, 0.0);
  EXPECT_EQ(m.mean_iou, 1.0);
  EXPECT_EQ(m.clear.identity.idf1, 1.0);
  EXPECT_EQ(m.clear.matches, 20);
}

TEST(EvaluateBoxTracking, MatchesAtIouHalfButNotBelowAndMotpIsOneMinusIou) {
  // 90 px wide, shifted by 30 px: IoU = 4800 / 9600 = 0.5 exactly -> a match at distance 0.5.
  const BoxFrame at_half{1, {box(1, 30, 0, 90)}, {box(1, 0, 0, 90)}};
  const BoxTrackingMetrics m = evaluate_box_tracking({at_half}, {});
  EXPECT_EQ(m.clear.matches, 1);
  EXPECT_NEAR(m.clear.motp, 0.5, 1e-9);
  const BoxFrame below{1, {box(1, 31, 0, 90)}, {box(1, 0, 0, 90)}};
  const BoxTrackingMetrics n = evaluate_box_tracking({below}, {});
  EXPECT_EQ(n.clear.matches, 0);
  EXPECT_EQ(n.clear.misses, 1);
  EXPECT_EQ(n.clear.false_positives, 1);
}

TEST(EvaluateBoxTracking, TracksOnDontCareBoxesAreNeitherMatchesNorFalsePositives) {
  // Truth 1 must be detected, truth 2 is don't care (flag 0): track 8 on it is ignored, and the
  // don't-care box is no miss.
  const BoxFrame f{1, {box(7, 0, 0), box(8, 400, 0)}, {box(1, 0, 0), box(2, 400, 0, 100, 80, false)}};
  const BoxTrackingMetrics m = evaluate_box_tracking({f, f}, {});
  EXPECT_EQ(m.clear.ground_truth_count, 2);
  EXPECT_EQ(m.clear.matches, 2);
  EXPECT_EQ(m.clear.misses, 0);
  EXPECT_EQ(m.clear.false_positives, 0);
  EXPECT_EQ(m.ignored_tracks, 2);
  EXPECT_EQ(m.clear.identity.idf1, 1.0);
}

TEST(EvaluateBoxTracking, ATrackOnAVehicleAndADontCareBoxMatchesTheVehicle) {
  const BoxFrame f{1, {box(7, 0, 0)}, {box(2, 0, 0, 100, 80, false), box(1, 5, 0)}};
  const BoxTrackingMetrics m = evaluate_box_tracking({f}, {});
  EXPECT_EQ(m.clear.matches, 1);
  EXPECT_EQ(m.ignored_tracks, 0);
}

TEST(EvaluateBoxTracking, ValidateNamesTheKey) {
  BoxEvalParams p;
  p.min_iou = 0.0;
  const Status st = validate(p);
  EXPECT_FALSE(st.ok());
  EXPECT_NE(st.message().find("min_iou"), std::string::npos);
  EXPECT_TRUE(validate(BoxEvalParams{}).ok());
}

TEST(BoxFramesFromMotchallenge, TakesOnlyListedFramesAndFlagZeroAsDontCare) {
  std::vector<MotRecord> res(2), gt(2);
  res[0] = {1, 3, 10, 20, 30, 40, 0.9};
  res[1] = {5, 3, 10, 20, 30, 40, 0.9};
  gt[0] = {1, 1, 10, 20, 30, 40, 1};
  gt[1] = {1, 2, 100, 20, 30, 40, 0};
  const auto frames = box_frames_from_motchallenge(res, gt, {1, 3});
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].frame, 1);
  EXPECT_EQ(frames[0].tracks.size(), 1u);
  ASSERT_EQ(frames[0].truth.size(), 2u);
  EXPECT_TRUE(frames[0].truth[0].must_detect);
  EXPECT_FALSE(frames[0].truth[1].must_detect);
  EXPECT_EQ(frames[1].frame, 3);
  EXPECT_TRUE(frames[1].tracks.empty());
  EXPECT_EQ(box_frames_from_motchallenge(res, gt, {}).size(), 5u);
}

}  // namespace
}  // namespace surround::eval
