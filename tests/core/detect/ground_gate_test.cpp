// The ground-plane size gate (ground_gate.hpp): boxes of the right size for their bottom row pass,
// parts of vehicles, boxes above the horizon and boxes too wide for their row do not, boxes cut by
// the image border are judged by their height, the detectors apply it before NMS, and bad
// parameters name their key.
#include "surround/detect/ground_gate.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <opencv2/core.hpp>

#include "surround/detect/hog_svm_detector.hpp"
#include "support/detections.hpp"
#include "surround/detect/vehicle_detector.hpp"

namespace surround::detect {
namespace {

constexpr int kImageWidth = 1280;  // [px]

ImageDetection box(double left, double top, double width, double height, double score = 0.9) {
  return test_support::detection_box(left, top, width, height, score);
}

GroundGateParams gate_at(double horizon_row_px) {
  GroundGateParams p;
  p.enabled = true;
  p.horizon_row_px = horizon_row_px;
  return p;
}

// A 1.8 m wide car seen by a camera 1.4 m high: w = 1.8 / 1.4 (v_b - v_h).
ImageDetection car_with_bottom_at(double bottom_row_px, double horizon_row_px, double centre_px = 640) {
  const double w = 1.8 / 1.4 * (bottom_row_px - horizon_row_px);
  const double h = 0.6 * w;
  return box(centre_px - w / 2, bottom_row_px - h, w, h);
}

TEST(GroundGate, KeepsAVehicleOfTheRightWidthForItsRow) {
  const GroundGateParams p = gate_at(414);
  for (double bottom : {440.0, 460.0, 520.0, 650.0}) {
    EXPECT_TRUE(passes_ground_gate(car_with_bottom_at(bottom, 414), p, kImageWidth)) << "bottom " << bottom;
  }
  // Ratios just inside the band (0.7 and 2.8 with 10 px of horizon tolerance) pass too.
  EXPECT_TRUE(passes_ground_gate(box(600, 460, 0.7 * (500 - 424) + 0.5, 40), p, kImageWidth));
  EXPECT_TRUE(passes_ground_gate(box(600, 460, 2.8 * (500 - 404) - 0.5, 40), p, kImageWidth));
}

TEST(GroundGate, RejectsAPartOfANearVehicle) {
  const GroundGateParams p = gate_at(414);
  // A 44x25 tail-lamp box whose bottom is at row 600: a whole vehicle there is >= 0.7 * (600 - 424)
  // = 123 px wide.
  EXPECT_FALSE(passes_ground_gate(box(700, 575, 44, 25), p, kImageWidth));
  // Just below the lower bound.
  EXPECT_FALSE(passes_ground_gate(box(600, 460, 0.7 * (500 - 424) - 0.5, 40), p, kImageWidth));
}

TEST(GroundGate, RejectsABoxTooWideForItsRow) {
  const GroundGateParams p = gate_at(414);
  // 300 px wide with its bottom 40 px below the horizon: > 2.8 * (40 + 10) = 140 px.
  EXPECT_FALSE(passes_ground_gate(box(500, 400, 300, 54), p, kImageWidth));
  EXPECT_FALSE(passes_ground_gate(box(600, 460, 2.8 * (500 - 404) + 0.5, 40), p, kImageWidth));
}

TEST(GroundGate, RejectsABoxAboveTheHorizon) {
  const GroundGateParams p = gate_at(414);
  EXPECT_FALSE(passes_ground_gate(box(600, 350, 30, 20), p, kImageWidth));  // bottom 370, 44 px above
  // Within the tolerance of the horizon a (narrow) box may still be a far vehicle.
  // (bottom 406: at most 2.8 * (406 - 404) = 5.6 px wide).
  EXPECT_TRUE(passes_ground_gate(box(600, 401, 4, 5), p, kImageWidth));
  EXPECT_FALSE(passes_ground_gate(box(600, 401, 8, 5), p, kImageWidth));
  EXPECT_FALSE(passes_ground_gate(box(600, 398, 4, 6), p, kImageWidth));  // bottom 404 = v_h - tol
}

TEST(GroundGate, HorizonOnlyKeepsAnyWidthBelowTheHorizonAndStillRejectsAboveIt) {
  GroundGateParams p = gate_at(448);
  p.horizon_tolerance_px = 5;
  p.min_width_per_row = 1.08;
  // The upper part of an oncoming car over a median barrier (challenge_video_cut frame 96): 84x32,
  // bottom row 462, 14 px below the horizon: wider than 2.8 * (14 + 5) = 53 px, so the whole gate
  // rejects it; a headlamp-sized box at the same row passes either way.
  const ImageDetection car = box(154, 430, 84, 32);
  EXPECT_FALSE(passes_ground_gate(car, p, kImageWidth));
  p.horizon_only = true;
  EXPECT_TRUE(passes_ground_gate(car, p, kImageWidth));
  EXPECT_TRUE(passes_ground_gate(box(157, 432, 45, 22), p, kImageWidth));
  // Bottom at row 425, above the horizon less its tolerance: rejected, as by the whole gate.
  EXPECT_FALSE(passes_ground_gate(box(42, 398, 55, 27), p, kImageWidth));
  EXPECT_FALSE(passes_ground_gate(box(600, 400, 10, 43), p, kImageWidth));  // bottom 443 = v_h - tol
  EXPECT_TRUE(passes_ground_gate(box(600, 400, 10, 44), p, kImageWidth));
  p.enabled = false;
  EXPECT_TRUE(passes_ground_gate(box(42, 398, 55, 27), p, kImageWidth));
}

TEST(GroundGate, JudgesABoxCutByTheImageBorderByItsHeight) {
  const GroundGateParams p = gate_at(414);
  // A car at the right edge with its bottom at row 600 (needs >= 0.7 * 176 = 123 px of width
  // inside the image), of which 60 px are visible; its box is still 120 px tall (>= 0.5 * 176).
  const ImageDetection cut = box(kImageWidth - 60, 480, 60, 120);
  EXPECT_TRUE(passes_ground_gate(cut, p, kImageWidth));
  EXPECT_FALSE(passes_ground_gate(box(kImageWidth - 60 - 50, 480, 60, 120), p, kImageWidth))
      << "the same box away from the border is too narrow for its row";
  // Left edge too; but a box at the border still too short for its row is a part.
  EXPECT_TRUE(passes_ground_gate(box(0, 480, 60, 120), p, kImageWidth));
  EXPECT_FALSE(passes_ground_gate(box(0, 570, 60, 30), p, kImageWidth));
  // The upper width bound holds at the border as well (a truncated box is never wider).
  EXPECT_FALSE(passes_ground_gate(box(0, 400, 300, 54), p, kImageWidth));
}

TEST(GroundGate, OffByDefaultKeepsEveryBox) {
  GroundGateParams p;
  EXPECT_FALSE(p.enabled);
  std::vector<ImageDetection> dets{box(600, 350, 30, 20), box(700, 575, 44, 25)};
  EXPECT_EQ(apply_ground_gate(dets, p, kImageWidth).size(), 2u);
  p.enabled = true;
  p.horizon_row_px = 414;
  EXPECT_TRUE(apply_ground_gate(dets, p, kImageWidth).empty());
}

TEST(GroundGate, ValidationNamesTheKey) {
  auto message = [](GroundGateParams p) { return validate(p).message(); };
  GroundGateParams p = gate_at(414);
  EXPECT_TRUE(validate(p).ok());
  p.min_width_per_row = 0;
  EXPECT_NE(message(p).find("ground_gate.min_width_per_row"), std::string::npos) << message(p);
  p = gate_at(414);
  p.max_width_per_row = 0.5;  // below min_width_per_row
  EXPECT_NE(message(p).find("ground_gate.max_width_per_row"), std::string::npos) << message(p);
  p = gate_at(414);
  p.horizon_tolerance_px = -1;
  EXPECT_NE(message(p).find("ground_gate.horizon_tolerance_px"), std::string::npos) << message(p);
  p = gate_at(std::numeric_limits<double>::quiet_NaN());
  EXPECT_NE(message(p).find("ground_gate.horizon_row_px"), std::string::npos) << message(p);
  p = gate_at(414);
  p.min_height_per_row = -0.1;
  EXPECT_NE(message(p).find("ground_gate.min_height_per_row"), std::string::npos) << message(p);
  p = gate_at(414);
  p.border_margin_px = -2;
  EXPECT_NE(message(p).find("ground_gate.border_margin_px"), std::string::npos) << message(p);
  // Through DetectOptions as well.
  DetectOptions o;
  o.ground_gate.max_width_per_row = -1;
  EXPECT_NE(validate(o).message().find("DetectOptions.ground_gate.max_width_per_row"), std::string::npos)
      << validate(o).message();
}

TEST(GroundGate, LoadsFromConfigAndNamesTheFullKey) {
  auto cfg = ConfigReader::from_string(
      "detection:\n  ground_gate:\n    enabled: true\n    horizon_row_px: 414\n    max_width_per_row: 3.0\n");
  ASSERT_TRUE(cfg.ok()) << cfg.status().message();
  auto p = load_ground_gate_params(cfg->section("detection").section("ground_gate"));
  ASSERT_TRUE(p.ok()) << p.status().message();
  EXPECT_TRUE(p->enabled);
  EXPECT_DOUBLE_EQ(p->horizon_row_px, 414);
  EXPECT_DOUBLE_EQ(p->max_width_per_row, 3.0);
  EXPECT_DOUBLE_EQ(p->min_width_per_row, 0.7);

  auto bad = ConfigReader::from_string("detection:\n  ground_gate:\n    min_width_per_row: 4\n");
  ASSERT_TRUE(bad.ok());
  auto q = load_ground_gate_params(bad->section("detection").section("ground_gate"));
  ASSERT_FALSE(q.ok());
  EXPECT_NE(q.status().message().find("detection.ground_gate.max_width_per_row"), std::string::npos)
      << q.status().message();
}

// A HOG-SVM model whose every window scores the same (zero weights, bias only): detect() then
// reports every window of the pyramid, so the gate's effect on detect() is visible.
HogSvmModel constant_model() {
  HogSvmModel m;
  m.svm.weights.assign(static_cast<std::size_t>(hog_descriptor_size(m.hog)), 0.0f);
  m.svm.bias = 1.0;
  m.platt.a = -2.0;
  m.platt.b = 0.0;
  m.box = {0.0, 0.0, 1.0, 1.0};
  return m;
}

TEST(GroundGate, DetectorAppliesItBeforeNonMaxSuppression) {
  auto detector = create_hog_svm_detector(constant_model());
  const cv::Mat image(480, 640, CV_8UC3, cv::Scalar(90, 90, 90));
  DetectOptions o;
  o.scale_factor = 1.2;
  o.nms_iou = 1.0;  // keep every window: the test checks the gate, not NMS
  auto all = detector->detect(image, o);
  ASSERT_TRUE(all.ok()) << all.status().message();
  o.ground_gate = gate_at(200);
  auto gated = detector->detect(image, o);
  ASSERT_TRUE(gated.ok()) << gated.status().message();
  ASSERT_FALSE(all->empty());
  EXPECT_LT(gated->size(), all->size());
  EXPECT_FALSE(gated->empty());
  for (const auto& d : *gated) EXPECT_TRUE(passes_ground_gate(d, o.ground_gate, image.cols));
  std::size_t passing = 0;
  for (const auto& d : *all) passing += passes_ground_gate(d, o.ground_gate, image.cols) ? 1 : 0;
  EXPECT_EQ(gated->size(), passing);
  // With NMS on, a rejected box suppresses nothing: the gated NMS output equals NMS of the passing boxes.
  o.nms_iou = 0.3;
  auto gated_nms = detector->detect(image, o);
  ASSERT_TRUE(gated_nms.ok());
  const auto expected = non_max_suppression(apply_ground_gate(*all, o.ground_gate, image.cols), 0.3);
  ASSERT_EQ(gated_nms->size(), expected.size());
}

}  // namespace
}  // namespace surround::detect
