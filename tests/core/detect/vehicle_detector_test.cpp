// The detector interface on the peer Haar cascade (SURROUND_DATA, default ../shared/data) and the
// pure helpers (Eq. 4.3, IoU, non-maximum suppression, option checks) on known answers.
#include "surround/detect/vehicle_detector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <unistd.h>

#include "support/detections.hpp"
#include "support/real_data.hpp"

namespace surround::detect {
namespace {

namespace fs = std::filesystem;

fs::path data_dir() { return test_support::real_data_dir(); }

ImageDetection box(double left, double top, double width, double height, double score = 1.0) {
  return test_support::detection_box(left, top, width, height, score);
}

fs::path temp_file(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("surround_detect_test_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p;
}

// Frame `index` (0-based) of a video, empty when it cannot be read.
cv::Mat video_frame(const fs::path& path, int index) {
  cv::VideoCapture cap(path.string());
  cv::Mat frame;
  for (int i = 0; i <= index; ++i) {
    if (!cap.read(frame)) return {};
  }
  return frame;
}

TEST(BoostedConfidence, IsEq43Logistic) {
  EXPECT_DOUBLE_EQ(boosted_confidence(0.0), 0.5);
  EXPECT_NEAR(boosted_confidence(1.0), 1.0 / (1.0 + std::exp(-2.0)), 1e-15);
  EXPECT_NEAR(boosted_confidence(-1.0) + boosted_confidence(1.0), 1.0, 1e-15);
  EXPECT_EQ(boosted_confidence(1e6), 1.0);
  EXPECT_EQ(boosted_confidence(-1e6), 0.0);
  double previous = 0.0;
  for (double h = -5.0; h <= 5.0; h += 0.25) {
    const double p = boosted_confidence(h);
    EXPECT_GT(p, previous);
    previous = p;
  }
}

TEST(BoxIou, KnownAnswers) {
  EXPECT_DOUBLE_EQ(box_iou(box(0, 0, 10, 10), box(0, 0, 10, 10)), 1.0);
  EXPECT_DOUBLE_EQ(box_iou(box(0, 0, 10, 10), box(5, 0, 10, 10)), 50.0 / 150.0);
  EXPECT_DOUBLE_EQ(box_iou(box(0, 0, 10, 10), box(10, 0, 10, 10)), 0.0);
  EXPECT_DOUBLE_EQ(box_iou(box(0, 0, 0, 10), box(0, 0, 10, 10)), 0.0);
  EXPECT_DOUBLE_EQ(box_iou(box(0, 0, 4, 4), box(1, 1, 2, 2)), 4.0 / 16.0);
}

TEST(NonMaxSuppression, KeepsBestOfOverlappingAndSortsByScore) {
  const auto kept = non_max_suppression(
      {box(0, 0, 10, 10, 0.6), box(1, 0, 10, 10, 0.9), box(50, 50, 10, 10, 0.7), box(0, 2, 10, 10, 0.8)}, 0.3);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_DOUBLE_EQ(kept[0].score, 0.9);
  EXPECT_DOUBLE_EQ(kept[0].left_px, 1.0);
  EXPECT_DOUBLE_EQ(kept[1].score, 0.7);
}

TEST(NonMaxSuppression, KeepsBoxesOverlappingAtMostTheLimit) {
  // IoU 1/3 exactly: kept at max_iou 1/3, dropped below.
  EXPECT_EQ(non_max_suppression({box(0, 0, 10, 10, 0.9), box(5, 0, 10, 10, 0.8)}, 0.5).size(), 2u);
  EXPECT_EQ(non_max_suppression({box(0, 0, 10, 10, 0.9), box(5, 0, 10, 10, 0.8)}, 0.2).size(), 1u);
}

TEST(SuppressContained, DropsAPartInsideALargerBoxWhateverItsScore) {
  // The part (0.99) lies fully inside the whole vehicle (0.9); the far box is elsewhere; the box
  // only 40 % inside the vehicle stays.
  const std::vector<ImageDetection> in{box(100, 100, 200, 100, 0.90), box(110, 150, 60, 40, 0.99),
                                       box(500, 100, 40, 30, 0.95), box(280, 120, 50, 40, 0.97)};
  const auto out = suppress_contained(in, 0.7);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_DOUBLE_EQ(out[0].score, 0.90);
  EXPECT_DOUBLE_EQ(out[1].score, 0.95);
  EXPECT_DOUBLE_EQ(out[2].score, 0.97);
  EXPECT_EQ(suppress_contained(in, 1.0).size(), 4u) << "1 = off";
  // The same boxes in another order give the same survivors.
  const std::vector<ImageDetection> reversed(in.rbegin(), in.rend());
  EXPECT_EQ(suppress_contained(reversed, 0.7).size(), 3u);
}

TEST(AtScoreThreshold, ContainerBelowTheThresholdDoesNotSuppress) {
  const std::vector<ImageDetection> in{box(110, 150, 60, 40, 0.99), box(100, 100, 200, 100, 0.60)};
  EXPECT_EQ(at_score_threshold(in, 0.5, 0.7).size(), 1u);
  const auto high = at_score_threshold(in, 0.8, 0.7);
  ASSERT_EQ(high.size(), 1u);
  EXPECT_DOUBLE_EQ(high[0].score, 0.99);
}

TEST(DetectOptions, DefaultsAreValidAndBadFieldsAreNamed) {
  EXPECT_TRUE(validate(DetectOptions{}).ok());
  DetectOptions o;
  o.scale_factor = 1.0;
  EXPECT_NE(validate(o).message().find("scale_factor"), std::string::npos);
  o = {};
  o.score_threshold = 1.5;
  EXPECT_NE(validate(o).message().find("score_threshold"), std::string::npos);
  o = {};
  o.min_width_px = 40;
  o.max_width_px = 30;
  EXPECT_NE(validate(o).message().find("max_width_px"), std::string::npos);
  o = {};
  o.nms_iou = std::nan("");
  EXPECT_EQ(validate(o).code(), StatusCode::kInvalidArgument);
  o = {};
  o.upsample_region = cv::Rect(0, 300, 640, -5);
  EXPECT_NE(validate(o).message().find("upsample_region"), std::string::npos);
  o.upsample_region = cv::Rect(-1, 300, 640, 50);
  EXPECT_NE(validate(o).message().find("upsample_region"), std::string::npos);
  o.upsample_region = cv::Rect(0, 300, 640, 50);
  EXPECT_TRUE(validate(o).ok());
  o = {};
  o.max_inside_fraction = 0.0;
  EXPECT_NE(validate(o).message().find("max_inside_fraction"), std::string::npos);
  o.max_inside_fraction = 1.2;
  EXPECT_NE(validate(o).message().find("max_inside_fraction"), std::string::npos);
}

TEST(BelowHorizon, CoversRowsFromHorizonToBottom) {
  EXPECT_EQ(below_horizon(100, cv::Size(640, 480)), cv::Rect(0, 100, 640, 380));
  EXPECT_EQ(below_horizon(-5, cv::Size(640, 480)), cv::Rect(0, 0, 640, 480));
  EXPECT_EQ(below_horizon(900, cv::Size(640, 480)).area(), 0);
}

TEST(LoadDetector, MissingFileIsNotFound) {
  const auto d = load_detector("/nonexistent/cascade.xml");
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.status().code(), StatusCode::kNotFound);
  EXPECT_NE(d.status().message().find("/nonexistent/cascade.xml"), std::string::npos);
}

TEST(LoadDetector, XmlThatIsNotACascadeIsDataLoss) {
  const fs::path p = temp_file("not_cascade.xml", "<?xml version=\"1.0\"?>\n<opencv_storage>\n<foo>1</foo>\n</opencv_storage>\n");
  const auto d = load_detector(p.string());
  fs::remove(p);
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.status().code(), StatusCode::kDataLoss);
  EXPECT_NE(d.status().message().find("not an OpenCV Haar cascade"), std::string::npos);
}

TEST(LoadDetector, TextFileIsDataLoss) {
  const fs::path p = temp_file("garbage.xml", "this is not a model\n");
  const auto d = load_detector(p.string());
  fs::remove(p);
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.status().code(), StatusCode::kDataLoss);
}

class PeerCascade : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = data_dir() / "peer-haar" / "cars.xml";
    video_ = data_dir() / "peer-haar" / "video1.avi";
    if (!fs::is_regular_file(model_) || !fs::is_regular_file(video_)) {
      GTEST_SKIP() << "no peer Haar cascade/video at " << model_.parent_path() << " (set SURROUND_DATA)";
    }
    auto d = load_detector(model_.string());
    ASSERT_TRUE(d.ok()) << d.status().to_string();
    detector_ = std::move(d).value();
    frame_ = video_frame(video_, 30);
    ASSERT_FALSE(frame_.empty()) << "cannot read frame 31 of " << video_;
  }
  fs::path model_, video_;
  std::unique_ptr<VehicleDetector> detector_;
  cv::Mat frame_;
};

TEST_F(PeerCascade, LoadsWithItsWindowSize) {
  EXPECT_EQ(detector_->window_size(), cv::Size(20, 20));
  EXPECT_EQ(detector_->name(), "haar");
}

TEST_F(PeerCascade, DetectsOnAVideoFrameWithScoresInUnitInterval) {
  const auto dets = detector_->detect(frame_, DetectOptions{});
  ASSERT_TRUE(dets.ok()) << dets.status().to_string();
  ASSERT_FALSE(dets->empty());
  for (std::size_t i = 0; i < dets->size(); ++i) {
    const auto& d = (*dets)[i];
    EXPECT_GE(d.score, 0.0);
    EXPECT_LE(d.score, 1.0);
    EXPECT_GE(d.left_px, 0);
    EXPECT_GE(d.top_px, 0);
    EXPECT_LE(d.left_px + d.width_px, frame_.cols);
    EXPECT_LE(d.top_px + d.height_px, frame_.rows);
    EXPECT_GE(d.width_px, 24);
    EXPECT_EQ(d.detector, "haar");
    if (i > 0) {
      EXPECT_LE(d.score, (*dets)[i - 1].score);
    }
    for (std::size_t j = 0; j < i; ++j) EXPECT_LE(box_iou(d, (*dets)[j]), DetectOptions{}.nms_iou);
  }
}

TEST_F(PeerCascade, HonoursSearchRegionSizeAndScoreLimits) {
  DetectOptions o;
  o.search_region = below_horizon(frame_.rows / 2, frame_.size());
  o.min_width_px = 30;
  o.max_width_px = 120;
  o.score_threshold = 0.6;
  const auto dets = detector_->detect(frame_, o);
  ASSERT_TRUE(dets.ok()) << dets.status().to_string();
  for (const auto& d : *dets) {
    EXPECT_GE(d.top_px, frame_.rows / 2);
    EXPECT_GE(d.width_px, 30);
    EXPECT_LE(d.width_px, 120);
    EXPECT_GE(d.score, 0.6);
  }
}

TEST_F(PeerCascade, RejectsEmptyImageAndBadOptions) {
  EXPECT_EQ(detector_->detect(cv::Mat(), DetectOptions{}).status().code(), StatusCode::kInvalidArgument);
  DetectOptions o;
  o.min_neighbors = -1;
  EXPECT_EQ(detector_->detect(frame_, o).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(detector_->detect(cv::Mat(10, 10, CV_32FC1), DetectOptions{}).status().code(),
            StatusCode::kInvalidArgument);
}

TEST_F(PeerCascade, GreyAndBgrGiveTheSameDetections) {
  cv::Mat grey;
  cv::cvtColor(frame_, grey, cv::COLOR_BGR2GRAY);
  const auto a = detector_->detect(frame_, DetectOptions{});
  const auto b = detector_->detect(grey, DetectOptions{});
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->size(), b->size());
  for (std::size_t i = 0; i < a->size(); ++i) EXPECT_DOUBLE_EQ((*a)[i].score, (*b)[i].score);
}

}  // namespace
}  // namespace surround::detect
