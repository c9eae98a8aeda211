// Eq. 3.5-3.9 with the Eq. 2.2 overlap rule on hand-counted, made-up boxes.
#include "surround/detect/detection_metrics.hpp"

#include <gtest/gtest.h>

#include "support/detections.hpp"

namespace surround::detect {
namespace {

ImageDetection det(double left, double top, double width, double height, double score) {
  return test_support::detection_box(left, top, width, height, score);
}

TruthBox truth(double l, double t, double w, double h, bool must_detect = true) { return {l, t, w, h, must_detect}; }

TEST(DetectionMetrics, HandCountedFrame) {
  EvalFrame f;
  f.truth = {truth(0, 0, 100, 100), truth(200, 0, 100, 100), truth(400, 0, 100, 100), truth(600, 0, 20, 20, false)};
  f.detections = {
      det(5, 5, 100, 100, 0.9),      // hits vehicle 0 (IoU 0.82)
      det(0, 10, 100, 100, 0.8),     // second detection of vehicle 0: false positive
      det(250, 0, 100, 100, 0.7),    // IoU 1/3 with vehicle 1: false positive
      det(600, 0, 20, 20, 0.95),     // on the don't-care box: ignored
      det(1000, 0, 50, 50, 0.6),     // nothing there: false positive
  };
  const DetectionCounts c = count_frame(f);
  EXPECT_EQ(c.frames, 1);
  EXPECT_EQ(c.vehicles, 3);
  EXPECT_EQ(c.true_positives, 1);
  EXPECT_EQ(c.false_positives, 3);
  EXPECT_EQ(c.ignored, 1);
  EXPECT_DOUBLE_EQ(c.tpr(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(c.fdr(), 3.0 / 4.0);
  EXPECT_DOUBLE_EQ(c.fp_per_frame(), 3.0);
  EXPECT_DOUBLE_EQ(c.fp_per_object(), 1.0);
  EXPECT_DOUBLE_EQ(c.tp_per_frame(), 1.0);
}

TEST(DetectionMetrics, IouMustExceedHalf) {
  EvalFrame f;
  f.truth = {truth(0, 0, 30, 10)};
  f.detections = {det(10, 0, 30, 10, 0.9)};  // IoU 20/40 = 0.5 exactly: not a hit
  EXPECT_EQ(count_frame(f).true_positives, 0);
  EXPECT_EQ(count_frame(f).false_positives, 1);
  f.detections = {det(9, 0, 30, 10, 0.9)};  // IoU 21/39 > 0.5
  EXPECT_EQ(count_frame(f).true_positives, 1);
}

TEST(DetectionMetrics, BestScoreClaimsTheVehicleFirst) {
  EvalFrame f;
  f.truth = {truth(0, 0, 100, 100)};
  f.detections = {det(0, 0, 100, 100, 0.3), det(10, 10, 100, 100, 0.9)};
  const auto c = count_frame(f);
  EXPECT_EQ(c.true_positives, 1);
  EXPECT_EQ(c.false_positives, 1);
  // Above 0.3 only the 0.9 one counts, and it still hits.
  const auto high = count_frame(f, 0.5);
  EXPECT_EQ(high.true_positives, 1);
  EXPECT_EQ(high.false_positives, 0);
}

TEST(DetectionMetrics, TwoVehiclesShareOneDetectionNever) {
  EvalFrame f;
  f.truth = {truth(0, 0, 100, 100), truth(10, 0, 100, 100)};
  f.detections = {det(5, 0, 100, 100, 0.9)};
  const auto c = count_frame(f);
  EXPECT_EQ(c.true_positives, 1);
  EXPECT_EQ(c.vehicles, 2);
  EXPECT_DOUBLE_EQ(c.tpr(), 0.5);
}

TEST(DetectionMetrics, DontCareBoxesAreNotVehiclesToFind) {
  EvalFrame f;
  f.truth = {truth(0, 0, 10, 10, false)};
  const auto c = count_frame(f);
  EXPECT_EQ(c.vehicles, 0);
  EXPECT_DOUBLE_EQ(c.tpr(), 0.0);  // no vehicles: ratios are 0, not NaN
  EXPECT_DOUBLE_EQ(c.fdr(), 0.0);
}

TEST(DetectionMetrics, EmptyFrameCountsAsProcessed) {
  const auto c = count_frames({EvalFrame{}, EvalFrame{}});
  EXPECT_EQ(c.frames, 2);
  EXPECT_DOUBLE_EQ(c.fp_per_frame(), 0.0);
}

TEST(DetectionMetrics, CountsAddOverFrames) {
  EvalFrame a;
  a.truth = {truth(0, 0, 50, 50)};
  a.detections = {det(0, 0, 50, 50, 0.9)};
  EvalFrame b;
  b.truth = {truth(0, 0, 50, 50), truth(100, 100, 50, 50)};
  b.detections = {det(300, 300, 50, 50, 0.8)};
  const auto c = count_frames({a, b});
  EXPECT_EQ(c.frames, 2);
  EXPECT_EQ(c.vehicles, 3);
  EXPECT_EQ(c.true_positives, 1);
  EXPECT_EQ(c.false_positives, 1);
  EXPECT_DOUBLE_EQ(c.fp_per_frame(), 0.5);
  EXPECT_DOUBLE_EQ(c.tp_per_frame(), 0.5);
  EXPECT_DOUBLE_EQ(c.fp_per_object(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(c.fdr(), 0.5);
}

TEST(DetectionCurve, HandCountedPointsAndMonotone) {
  EvalFrame f;
  f.truth = {truth(0, 0, 100, 100), truth(200, 0, 100, 100)};
  f.detections = {det(0, 0, 100, 100, 0.9), det(500, 0, 100, 100, 0.7), det(200, 0, 100, 100, 0.6)};
  const auto curve = detection_curve({f});
  ASSERT_EQ(curve.size(), 4u);  // 0, 0.6, 0.7, 0.9
  EXPECT_DOUBLE_EQ(curve[0].score_threshold, 0.0);
  EXPECT_EQ(curve[0].counts.true_positives, 2);
  EXPECT_EQ(curve[0].counts.false_positives, 1);
  EXPECT_DOUBLE_EQ(curve[2].score_threshold, 0.7);
  EXPECT_EQ(curve[2].counts.true_positives, 1);
  EXPECT_EQ(curve[2].counts.false_positives, 1);
  EXPECT_EQ(curve[3].counts.true_positives, 1);
  EXPECT_EQ(curve[3].counts.false_positives, 0);
  for (std::size_t i = 1; i < curve.size(); ++i) {
    EXPECT_GT(curve[i].score_threshold, curve[i - 1].score_threshold);
    EXPECT_LE(curve[i].counts.tpr(), curve[i - 1].counts.tpr());
    EXPECT_LE(curve[i].counts.fp_per_frame(), curve[i - 1].counts.fp_per_frame());
  }
}

// With the containment rule, a part inside the whole vehicle is a false positive only at the
// thresholds where the whole vehicle is not reported.
TEST(DetectionCurve, ContainmentAppliedPerThreshold) {
  EvalFrame f;
  f.truth = {truth(0, 0, 200, 100)};
  f.detections = {det(10, 50, 60, 40, 0.95), det(0, 0, 200, 100, 0.8)};
  const auto plain = detection_curve({f});
  const auto contained = detection_curve({f}, 0.5, 0.7);
  ASSERT_EQ(contained.size(), 3u);  // 0, 0.8, 0.95
  EXPECT_EQ(plain[1].counts.false_positives, 1);
  EXPECT_EQ(contained[1].counts.true_positives, 1);  // p >= 0.8: the part is inside the vehicle
  EXPECT_EQ(contained[1].counts.false_positives, 0);
  EXPECT_EQ(contained[2].counts.true_positives, 0);  // p >= 0.95: the part alone
  EXPECT_EQ(contained[2].counts.false_positives, 1);
}

}  // namespace
}  // namespace surround::detect
