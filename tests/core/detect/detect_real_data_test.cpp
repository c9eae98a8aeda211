// Real data (SURROUND_DATA, default ../shared/data): the shipped default model
// models/hog_svm_vehicle.yml on the hand-boxed udacity frames (udacity-clips/gt/shadow and small1)
// must do no worse than what was measured when it was committed (docs/detection.md), with a margin.
// Also: the udacity gt loads through training_samples and its hard-negative windows touch no box.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <memory>

#include "surround/detect/combined_detector.hpp"
#include "surround/detect/detection_metrics.hpp"
#include "surround/detect/training_samples.hpp"
#include "surround/detect/vehicle_detector.hpp"

#include "support/real_data.hpp"

namespace surround::detect {
namespace {

namespace fs = std::filesystem;

fs::path data_dir() { return test_support::real_data_dir(); }

fs::path shipped_model() { return fs::path(SURROUND_SOURCE_DIR) / "models" / "hog_svm_vehicle.yml"; }

// The operating point of the model card: search rows >= 360 of the 1280x720 frames, p >= 0.86.
constexpr int kHorizonRow = 360;  // [px]
constexpr double kScoreThreshold = 0.86;
// Measured at commit time on both clips together (25 frames, 48 vehicles): TPR 0.750 (36 TP),
// 0.24 FP/frame (6 FP); see models/hog_svm_vehicle.md. The bounds leave a margin of about two
// vehicles and six false positives.
constexpr double kMinTpr = 0.70;
constexpr double kMaxFpPerFrame = 0.50;

// The shipped model on the 25 annotated frames of both clips (rows >= kHorizonRow, p >= kScoreThreshold).
// Empty when the data is absent (*skip says why).
// The horizon row of each clip for the ground gate [px]: the median row of the lanes' vanishing point
// over every frame of the clip (build/bin/surround-lanes --video CLIP --verbose; docs/detection.md),
// not the vehicle boxes.
constexpr double kShadowHorizonRow = 418;  // [px]
constexpr double kSmall1HorizonRow = 423;  // [px]

// With ground_gate_on, extra.ground_gate is enabled with the clip's horizon row. model / threshold:
// another shipped model and its operating point (default: the default model at kScoreThreshold).
std::vector<EvalFrame> detector_frames(VehicleDetector& detector, const DetectOptions& extra, bool ground_gate_on,
                                       double threshold);

std::vector<EvalFrame> shipped_model_frames(const DetectOptions& extra, std::string* skip, bool ground_gate_on = false,
                                            const fs::path& model = shipped_model(), double threshold = kScoreThreshold) {
  const fs::path u = data_dir() / "udacity-clips";
  std::vector<EvalFrame> frames;
  if (!fs::is_directory(u / "gt")) {
    *skip = "no " + (u / "gt").string() + " (set SURROUND_DATA)";
    return frames;
  }
  EXPECT_TRUE(fs::is_regular_file(model)) << model;
  auto detector = load_detector(model.string());
  EXPECT_TRUE(detector.ok()) << detector.status().message();
  if (!detector.ok()) return frames;
  return detector_frames(**detector, extra, ground_gate_on, threshold);
}

// Any detector on the 25 annotated frames (the data must be there: callers check first).
std::vector<EvalFrame> detector_frames(VehicleDetector& detector, const DetectOptions& extra, bool ground_gate_on,
                                       double threshold) {
  const fs::path u = data_dir() / "udacity-clips";
  std::vector<EvalFrame> frames;
  for (const auto& [clip, video] : std::vector<std::pair<std::string, std::string>>{
           {"shadow", "project_video_shadow.mp4"}, {"small1", "test_small1.mp4"}}) {
    auto gt = load_mot_annotations((u / "gt" / clip / "gt.txt").string());
    EXPECT_TRUE(gt.ok()) << gt.status().message();
    if (!gt.ok()) return {};
    std::vector<int> listed;
    for (const auto& [f, boxes] : gt->frames) listed.push_back(f);
    const Status st = for_each_video_frame((u / video).string(), listed, [&](int f, const cv::Mat& image) -> Status {
      DetectOptions o = extra;
      o.search_region = below_horizon(kHorizonRow, image.size());
      if (ground_gate_on) {
        o.ground_gate.enabled = true;
        o.ground_gate.horizon_row_px = clip == "shadow" ? kShadowHorizonRow : kSmall1HorizonRow;
      }
      o.score_threshold = threshold;
      auto dets = detector.detect(image, o);
      if (!dets.ok()) return dets.status();
      EvalFrame e;
      e.detections = *dets;
      for (const auto& b : gt->frames.at(f)) {
        e.truth.push_back({b.box_px.x, b.box_px.y, b.box_px.width, b.box_px.height, b.must_detect});
      }
      frames.push_back(std::move(e));
      return {};
    });
    EXPECT_TRUE(st.ok()) << st.message();
  }
  return frames;
}

TEST(ShippedHogSvmModel, UdacityGtNoWorseThanMeasured) {
  std::string skip;
  const std::vector<EvalFrame> frames = shipped_model_frames(DetectOptions{}, &skip);
  if (!skip.empty()) GTEST_SKIP() << skip;
  const DetectionCounts c = count_frames(frames, kScoreThreshold);
  ASSERT_EQ(c.frames, 25);
  ASSERT_EQ(c.vehicles, 48);
  EXPECT_GE(c.tpr(), kMinTpr) << "TP " << c.true_positives << " of " << c.vehicles;
  EXPECT_LE(c.fp_per_frame(), kMaxFpPerFrame) << "FP " << c.false_positives;
  std::cout << "shipped model on udacity gt: TPR " << c.tpr() << ", FP/frame " << c.fp_per_frame() << "\n";
}

// DetectOptions::max_inside_fraction 0.7 on the same frames: measured 36 TP / 4 FP against 36 / 6
// without it (docs/detection.md; the dropped ones are parts of the white car beside the whole car):
// no vehicle lost, at least one false positive fewer.
TEST(ShippedHogSvmModel, ContainmentRuleDropsPartsButNoVehicle) {
  std::string skip;
  const std::vector<EvalFrame> plain = shipped_model_frames(DetectOptions{}, &skip);
  if (!skip.empty()) GTEST_SKIP() << skip;
  DetectOptions contained;
  contained.max_inside_fraction = 0.7;
  const std::vector<EvalFrame> with_rule = shipped_model_frames(contained, &skip);
  const DetectionCounts a = count_frames(plain, kScoreThreshold), b = count_frames(with_rule, kScoreThreshold);
  ASSERT_EQ(b.vehicles, 48);
  EXPECT_GE(b.true_positives, a.true_positives);
  EXPECT_LE(b.false_positives, a.false_positives - 1);
  std::cout << "with max_inside_fraction 0.7: TP " << b.true_positives << " FP " << b.false_positives << " (without: "
            << a.true_positives << " / " << a.false_positives << ")\n";
}

// The ground gate (default bounds) on the same frames: measured 36 TP / 4 FP against 36 / 6 without
// it (docs/detection.md: the two boxes on the road surface in front, rows 577-686, whose width is
// 0.47-0.48 of their depth below the horizon, far too narrow for a vehicle standing there): no
// vehicle lost, at least one false positive fewer.
TEST(ShippedHogSvmModel, GroundGateDropsFalsePositivesButNoVehicle) {
  std::string skip;
  const std::vector<EvalFrame> plain = shipped_model_frames(DetectOptions{}, &skip);
  if (!skip.empty()) GTEST_SKIP() << skip;
  const std::vector<EvalFrame> gated = shipped_model_frames(DetectOptions{}, &skip, /*ground_gate_on=*/true);
  const DetectionCounts a = count_frames(plain, kScoreThreshold), b = count_frames(gated, kScoreThreshold);
  ASSERT_EQ(b.vehicles, 48);
  EXPECT_GE(b.true_positives, a.true_positives);
  EXPECT_LE(b.false_positives, a.false_positives - 1);
  std::cout << "with the ground gate: TP " << b.true_positives << " FP " << b.false_positives << " (without: "
            << a.true_positives << " / " << a.false_positives << ")\n";
}

TEST(UdacityGt, HardNegativeWindowsTouchNoBox) {
  const fs::path gt_path = data_dir() / "udacity-clips" / "gt" / "shadow" / "gt.txt";
  if (!fs::is_regular_file(gt_path)) GTEST_SKIP() << "no " << gt_path << " (set SURROUND_DATA)";
  auto gt = load_mot_annotations(gt_path.string());
  ASSERT_TRUE(gt.ok()) << gt.status().message();
  EXPECT_EQ(gt->frames.size(), 16u);  // frames.txt: 1, 11, ..., 151
  NegativeWindowOptions o;
  o.margin_px = 0;
  long windows = 0;
  for (const auto& [f, boxes] : gt->frames) {
    for (const auto& r : vehicle_free_windows({1280, 720}, boxes, o)) {
      ++windows;
      for (const auto& b : boxes) ASSERT_EQ((cv::Rect2d(r) & b.box_px).area(), 0.0) << "frame " << f;
    }
  }
  EXPECT_GT(windows, 1000);
}

TEST(UdacityGt, HardNegativeCropsKeepProvenanceAndAvoidEveryBox) {
  const fs::path u = data_dir() / "udacity-clips";
  if (!fs::is_regular_file(u / "gt" / "small1" / "gt.txt")) GTEST_SKIP() << "no " << u / "gt" << " (set SURROUND_DATA)";
  auto gt = load_mot_annotations((u / "gt" / "small1" / "gt.txt").string());
  ASSERT_TRUE(gt.ok()) << gt.status().message();
  HardNegativeOptions o;
  o.frames = {1, 11};
  o.max_per_frame = 20;
  o.windows.margin_px = 4;
  auto crops = hard_negative_crops((u / "test_small1.mp4").string(), *gt, o);
  ASSERT_TRUE(crops.ok()) << crops.status().message();
  ASSERT_EQ(crops->size(), 40u);
  for (const auto& c : *crops) {
    EXPECT_EQ(c.label, -1);
    EXPECT_TRUE(c.frame == 1 || c.frame == 11);
    EXPECT_EQ(c.image.size(), c.box_px.size());
    EXPECT_FALSE(overlaps_any(c.box_px, gt->frames.at(c.frame), 4.0)) << "frame " << c.frame;
  }
}

}  // namespace
}  // namespace surround::detect

namespace surround::detect {
namespace {

// models/hog_svm_vehicle_views.yml (a 2-component view mixture, format_version 2) with the ground
// gate at its card's best point (p >= 0.6916 rounded; 0.691557): measured 38 TP / 3 FP on the 25 frames (models/
// hog_svm_vehicle_views.md). Bounds with a margin of two vehicles and four false positives.
TEST(ShippedViewMixture, UdacityGtNoWorseThanMeasured) {
  std::string skip;
  const fs::path model = fs::path(SURROUND_SOURCE_DIR) / "models" / "hog_svm_vehicle_views.yml";
  constexpr double kViewsThreshold = 0.6915;  // the curve's point is p >= 0.691557
  const std::vector<EvalFrame> frames = shipped_model_frames(DetectOptions{}, &skip, true, model, kViewsThreshold);
  if (!skip.empty()) GTEST_SKIP() << skip;
  const DetectionCounts c = count_frames(frames, kViewsThreshold);
  ASSERT_EQ(c.frames, 25);
  ASSERT_EQ(c.vehicles, 48);
  EXPECT_GE(c.true_positives, 36);
  EXPECT_LE(c.false_positives, 7);
  std::cout << "view mixture on udacity gt, gated: TP " << c.true_positives << ", FP " << c.false_positives << "\n";
}

// models/hog_svm_vehicle_v3.yml + models/hog_svm_vehicle_small_front.yml (session 7) as chosen on the
// validation frames: small model in rows 380-500 and columns < 640, no floor, the gate with the
// camera's width band (1.08-2.8) and 5 px tolerance, p >= 0.7207 (the curve's point 0.720709):
// measured 41 TP / 9 FP on the 25 frames (models/hog_svm_vehicle_small_front.md). Bounds with a
// margin of two vehicles and four false positives; and the column limit must matter: without it the
// same combination has more false positives.
TEST(ShippedSmallFrontModel, WithV3OnTheOncomingSideNoWorseThanMeasured) {
  const fs::path u = data_dir() / "udacity-clips";
  if (!fs::is_directory(u / "gt")) GTEST_SKIP() << "no " << (u / "gt").string() << " (set SURROUND_DATA)";
  const fs::path models = fs::path(SURROUND_SOURCE_DIR) / "models";
  auto make = [&](int max_x) -> std::unique_ptr<VehicleDetector> {
    auto big = load_detector((models / "hog_svm_vehicle_v3.yml").string());
    auto small = load_detector((models / "hog_svm_vehicle_small_front.yml").string());
    EXPECT_TRUE(big.ok() && small.ok());
    if (!big.ok() || !small.ok()) return nullptr;
    CombinedDetectorParams p;
    p.small_region = cv::Rect(0, 380, 1, 120);
    p.small_max_x_px = max_x;
    auto c = create_combined_detector(std::move(*big), std::move(*small), p);
    EXPECT_TRUE(c.ok()) << c.status().message();
    return c.ok() ? std::move(*c) : nullptr;
  };
  constexpr double kThreshold = 0.7207;
  DetectOptions o;
  o.ground_gate.min_width_per_row = 1.08;
  o.ground_gate.horizon_tolerance_px = 5.0;
  auto left_only = make(640);
  auto everywhere = make(0);
  ASSERT_TRUE(left_only && everywhere);
  const DetectionCounts c = count_frames(detector_frames(*left_only, o, true, kThreshold), kThreshold);
  const DetectionCounts all = count_frames(detector_frames(*everywhere, o, true, kThreshold), kThreshold);
  ASSERT_EQ(c.frames, 25);
  ASSERT_EQ(c.vehicles, 48);
  EXPECT_GE(c.true_positives, 39);
  EXPECT_LE(c.false_positives, 13);
  EXPECT_GT(all.false_positives, c.false_positives);
  std::cout << "v3 + small front model, columns < 640, gated: TP " << c.true_positives << ", FP " << c.false_positives
            << " (every column: " << all.true_positives << " / " << all.false_positives << ")\n";
}

}  // namespace
}  // namespace surround::detect
