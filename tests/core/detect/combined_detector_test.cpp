// Two models as one detector (combined_detector.hpp): the big model answers for windows at least
// its own width, the small model only for narrower ones (and only in its band of rows), the union
// goes through NMS and the containment rule, the merged list commutes with a score threshold, and
// bad parameters name the field.
#include "surround/detect/combined_detector.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "support/detections.hpp"
#include "surround/detect/vehicle_detector.hpp"

namespace surround::detect {
namespace {

ImageDetection box(double left, double top, double width, double height, double score, const std::string& who = "") {
  ImageDetection d = test_support::detection_box(left, top, width, height, score);
  d.detector = who;
  return d;
}

// A stand-in for a sliding-window model: it "sees" a fixed list of boxes and reports those its scan
// would reach with these options: width in [max(min_width, window), max_width], inside the search
// region, score >= the threshold; then NMS, as the real detectors do. It records the options.
class FakeWindowDetector final : public VehicleDetector {
 public:
  FakeWindowDetector(std::string name, cv::Size window, std::vector<ImageDetection> boxes, DetectOptions* seen)
      : name_(std::move(name)), window_(window), boxes_(std::move(boxes)), seen_(seen) {}
  Result<std::vector<ImageDetection>> detect(const cv::Mat& bgr, const DetectOptions& o) override {
    if (seen_) *seen_ = o;
    const cv::Rect whole(0, 0, bgr.cols, bgr.rows);
    const cv::Rect region = o.search_region.area() > 0 ? (o.search_region & whole) : whole;
    std::vector<ImageDetection> out;
    for (ImageDetection d : boxes_) {
      const bool wide_enough = d.width_px >= std::max<double>(o.min_width_px, window_.width);
      const bool narrow_enough = o.max_width_px == 0 || d.width_px <= o.max_width_px;
      const bool inside = d.left_px >= region.x && d.top_px >= region.y &&
                          d.left_px + d.width_px <= region.x + region.width && d.top_px + d.height_px <= region.y + region.height;
      if (wide_enough && narrow_enough && inside && d.score >= o.score_threshold) {
        d.detector = name_;
        out.push_back(d);
      }
    }
    return non_max_suppression(std::move(out), o.nms_iou);
  }
  std::string name() const override { return name_; }
  cv::Size window_size() const override { return window_; }

 private:
  std::string name_;
  cv::Size window_;
  std::vector<ImageDetection> boxes_;
  DetectOptions* seen_;
};

const cv::Mat kImage(720, 1280, CV_8UC3, cv::Scalar::all(0));

// Both fakes see the same scene: a near car (200 px), a mid car (100 px) and two small oncoming cars
// (50 px, 40 px). Each model would also report the others if nothing restricted its widths.
std::vector<ImageDetection> scene() {
  return {box(600, 450, 200, 150, 0.9), box(300, 420, 100, 60, 0.8), box(200, 415, 50, 24, 0.7),
          box(100, 420, 40, 20, 0.6)};
}

std::unique_ptr<VehicleDetector> make(DetectOptions* big_seen = nullptr, DetectOptions* small_seen = nullptr,
                                      CombinedDetectorParams p = {}) {
  auto big = std::make_unique<FakeWindowDetector>("big", cv::Size(96, 72), scene(), big_seen);
  auto small = std::make_unique<FakeWindowDetector>("small", cv::Size(32, 24), scene(), small_seen);
  auto c = create_combined_detector(std::move(big), std::move(small), p);
  EXPECT_TRUE(c.ok()) << c.status().message();
  return c.ok() ? std::move(*c) : nullptr;
}

TEST(CombinedDetector, BigModelAnswersForWideWindowsAndSmallModelForNarrowOnes) {
  DetectOptions big_seen, small_seen;
  auto d = make(&big_seen, &small_seen);
  DetectOptions o;
  o.search_region = below_horizon(360, kImage.size());
  auto found = d->detect(kImage, o);
  ASSERT_TRUE(found.ok()) << found.status().message();
  ASSERT_EQ(found->size(), 4u);
  for (const auto& f : *found) {
    EXPECT_EQ(f.detector, f.width_px >= 96 ? "big" : "small") << "box " << f.width_px << " px wide";
  }
  EXPECT_EQ(small_seen.max_width_px, 95);  // one pixel less than the big window
  EXPECT_EQ(big_seen.max_width_px, 0);     // the big model's options are the caller's
  EXPECT_EQ(big_seen.search_region, o.search_region);
  EXPECT_EQ(d->name(), "big+small");
  EXPECT_EQ(d->window_size(), cv::Size(96, 72));
}

TEST(CombinedDetector, OverlappingDetectionsOfBothModelsAreMergedByNms) {
  // The big model reports a 100 px box at 0.8; the small model (limit raised to 120 px) reports the
  // same box and a slightly shifted one at higher scores: NMS keeps the best of each overlapping group.
  auto big = std::make_unique<FakeWindowDetector>("big", cv::Size(96, 72), std::vector{box(300, 420, 100, 60, 0.8)}, nullptr);
  auto small = std::make_unique<FakeWindowDetector>(
      "small", cv::Size(32, 24), std::vector{box(305, 422, 100, 60, 0.95), box(700, 420, 50, 24, 0.5)}, nullptr);
  CombinedDetectorParams p;
  p.small_max_width_px = 120;
  auto c = create_combined_detector(std::move(big), std::move(small), p);
  ASSERT_TRUE(c.ok()) << c.status().message();
  auto found = (*c)->detect(kImage, DetectOptions{});
  ASSERT_TRUE(found.ok());
  ASSERT_EQ(found->size(), 2u);
  EXPECT_EQ((*found)[0].detector, "small");
  EXPECT_DOUBLE_EQ((*found)[0].score, 0.95);
  EXPECT_DOUBLE_EQ((*found)[1].left_px, 700);
}

TEST(CombinedDetector, SmallModelSearchesOnlyItsRows) {
  CombinedDetectorParams p;
  p.small_region = cv::Rect(0, 410, 1, 29);  // rows [410, 439): the 50 px car (rows 415-438) only
  DetectOptions small_seen;
  auto d = make(nullptr, &small_seen, p);
  DetectOptions o;
  o.search_region = below_horizon(360, kImage.size());
  auto found = d->detect(kImage, o);
  ASSERT_TRUE(found.ok());
  ASSERT_EQ(found->size(), 3u);  // the 40 px car (rows 420-439) is not found
  for (const auto& f : *found) EXPECT_NE(f.width_px, 40);
  EXPECT_EQ(small_seen.search_region, cv::Rect(0, 410, 1280, 29));
}

TEST(CombinedDetector, SmallModelSearchesOnlyColumnsLeftOfSmallMaxX) {
  CombinedDetectorParams p;
  p.small_max_x_px = 160;  // the 40 px car (columns 100-139) only, not the 50 px one (200-249)
  DetectOptions small_seen;
  auto d = make(nullptr, &small_seen, p);
  DetectOptions o;
  o.search_region = below_horizon(360, kImage.size());
  auto found = d->detect(kImage, o);
  ASSERT_TRUE(found.ok());
  ASSERT_EQ(found->size(), 3u);
  for (const auto& f : *found) EXPECT_NE(f.width_px, 50);
  EXPECT_EQ(small_seen.search_region, cv::Rect(0, 360, 160, 360));
  // The big model still searches every column: the 200 px and 100 px cars right of 160 are found.
  EXPECT_EQ(std::count_if(found->begin(), found->end(), [](const ImageDetection& f) { return f.width_px >= 96; }), 2);
  p.small_max_x_px = -1;
  auto bad = create_combined_detector(std::make_unique<FakeWindowDetector>("big", cv::Size(96, 72), scene(), nullptr),
                                      std::make_unique<FakeWindowDetector>("small", cv::Size(32, 24), scene(), nullptr), p);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("small_max_x_px"), std::string::npos) << bad.status().message();
}

TEST(CombinedDetector, SmallGroundGateOffOrHorizonOnlyLeavesTheWholeGateToTheBigModel) {
  DetectOptions o;
  o.ground_gate.enabled = true;
  o.ground_gate.horizon_row_px = 448;
  DetectOptions big_seen, small_seen;
  auto as_before = make(&big_seen, &small_seen);
  ASSERT_TRUE(as_before->detect(kImage, o).ok());
  EXPECT_TRUE(big_seen.ground_gate.enabled);
  EXPECT_TRUE(small_seen.ground_gate.enabled);  // the default: both models gated
  EXPECT_FALSE(small_seen.ground_gate.horizon_only);
  CombinedDetectorParams p;
  p.small_ground_gate = CombinedDetectorParams::SmallGate::kOff;
  auto d = make(&big_seen, &small_seen, p);
  ASSERT_TRUE(d->detect(kImage, o).ok());
  EXPECT_TRUE(big_seen.ground_gate.enabled);
  EXPECT_DOUBLE_EQ(big_seen.ground_gate.horizon_row_px, 448);
  EXPECT_FALSE(small_seen.ground_gate.enabled);
  p.small_ground_gate = CombinedDetectorParams::SmallGate::kHorizonOnly;
  auto h = make(&big_seen, &small_seen, p);
  ASSERT_TRUE(h->detect(kImage, o).ok());
  EXPECT_FALSE(big_seen.ground_gate.horizon_only);  // the big model keeps the whole gate
  EXPECT_TRUE(small_seen.ground_gate.enabled);
  EXPECT_TRUE(small_seen.ground_gate.horizon_only);
}

TEST(CombinedDetector, CallerMaxWidthAndUpsamplingAreRespected) {
  DetectOptions big_seen, small_seen;
  auto d = make(&big_seen, &small_seen);
  DetectOptions o;
  o.max_width_px = 45;
  o.upsample_region = cv::Rect(0, 380, 1280, 120);
  auto found = d->detect(kImage, o);
  ASSERT_TRUE(found.ok());
  ASSERT_EQ(found->size(), 1u);
  EXPECT_DOUBLE_EQ((*found)[0].width_px, 40);
  EXPECT_EQ(small_seen.max_width_px, 45);
  EXPECT_EQ(small_seen.upsample_region.area(), 0);  // the small model never upsamples
  EXPECT_EQ(big_seen.upsample_region, o.upsample_region);
}

TEST(CombinedDetector, MergedListCommutesWithTheScoreThreshold) {
  auto d = make();
  DetectOptions low;
  low.score_threshold = 0.01;
  auto all = d->detect(kImage, low);
  ASSERT_TRUE(all.ok());
  for (double t : {0.55, 0.65, 0.75, 0.85}) {
    DetectOptions at = low;
    at.score_threshold = t;
    auto direct = d->detect(kImage, at);
    ASSERT_TRUE(direct.ok());
    const auto swept = at_score_threshold(*all, t, 1.0);
    ASSERT_EQ(direct->size(), swept.size()) << "threshold " << t;
    for (std::size_t i = 0; i < swept.size(); ++i) EXPECT_DOUBLE_EQ((*direct)[i].score, swept[i].score);
  }
}

TEST(CombinedDetector, SmallModelHasItsOwnScoreFloor) {
  CombinedDetectorParams p;
  p.small_min_score = 0.65;  // drops the small model's 0.6 (40 px) car, keeps its 0.7 (50 px) one
  auto d = make(nullptr, nullptr, p);
  auto found = d->detect(kImage, DetectOptions{});
  ASSERT_TRUE(found.ok());
  ASSERT_EQ(found->size(), 3u);
  for (const auto& f : *found) EXPECT_GE(f.score, 0.65);
  // The floor also commutes with the common threshold.
  DetectOptions at;
  at.score_threshold = 0.75;
  EXPECT_EQ(d->detect(kImage, at)->size(), at_score_threshold(*found, 0.75, 1.0).size());
}

TEST(CombinedDetector, ContainmentRuleIsAppliedAfterTheMerge) {
  // A small-model part (40x20) inside a big-model car (200x150): only the merge can see both.
  auto big = std::make_unique<FakeWindowDetector>("big", cv::Size(96, 72), std::vector{box(600, 450, 200, 150, 0.9)}, nullptr);
  auto small = std::make_unique<FakeWindowDetector>("small", cv::Size(32, 24), std::vector{box(620, 520, 40, 20, 0.95)}, nullptr);
  auto c = create_combined_detector(std::move(big), std::move(small));
  ASSERT_TRUE(c.ok());
  DetectOptions o;
  EXPECT_EQ((*c)->detect(kImage, o)->size(), 2u);
  o.max_inside_fraction = 0.7;
  auto found = (*c)->detect(kImage, o);
  ASSERT_EQ(found->size(), 1u);
  EXPECT_EQ((*found)[0].detector, "big");
}

TEST(CombinedDetector, BadParametersNameTheField) {
  CombinedDetectorParams p;
  p.small_max_width_px = 20;  // narrower than the small 32 px window
  Status st = validate(p, cv::Size(96, 72), cv::Size(32, 24));
  EXPECT_FALSE(st.ok());
  EXPECT_NE(st.message().find("small_max_width_px"), std::string::npos) << st.message();
  p.small_max_width_px = -1;
  EXPECT_NE(validate(p, cv::Size(96, 72), cv::Size(32, 24)).message().find("small_max_width_px"), std::string::npos);
  p.small_max_width_px = 0;
  st = validate(p, cv::Size(32, 24), cv::Size(96, 72));  // "small" wider than "big"
  EXPECT_NE(st.message().find("small_max_width_px"), std::string::npos) << st.message();
  p.small_min_score = 1.5;
  st = validate(p, cv::Size(96, 72), cv::Size(32, 24));
  EXPECT_NE(st.message().find("small_min_score"), std::string::npos) << st.message();
  p.small_min_score = 0;
  p.small_region = cv::Rect(0, -5, 1, 10);
  st = validate(p, cv::Size(96, 72), cv::Size(32, 24));
  EXPECT_NE(st.message().find("small_region"), std::string::npos) << st.message();
  EXPECT_TRUE(validate(CombinedDetectorParams{}, cv::Size(96, 72), cv::Size(32, 24)).ok());
  auto none = create_combined_detector(nullptr, nullptr);
  EXPECT_FALSE(none.ok());
  DetectOptions bad;
  bad.nms_iou = 2;
  auto d = make();
  auto r = d->detect(kImage, bad);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("nms_iou"), std::string::npos) << r.status().message();
}

}  // namespace
}  // namespace surround::detect
