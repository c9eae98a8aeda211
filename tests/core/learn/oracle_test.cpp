// Oracles: the ground-truth oracle answers from annotations and charges the documented time per
// decision; the command-line oracle parses answers, re-prompts on bad ones and times them.
#include "surround/learn/oracle.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "distinct_times.hpp"
#include "support/detections.hpp"

namespace surround::learn {
namespace {

namespace fs = std::filesystem;

ImageDetection det(double left, double top, double width, double height, double score) {
  return test_support::detection_box(left, top, width, height, score);
}

using test_support::distinct_times;

TEST(GroundTruthOracle, ReviewFrameMarksDetectionsAndChargesLookClicksAndBoxes) {
  GroundTruthOracle oracle(distinct_times());
  oracle.add_frame_truth("clip.mp4", 5, {{0, 0, 10, 10, true}, {100, 0, 10, 10, true}, {200, 0, 10, 10, false}});
  FrameQuery q;
  q.file = "clip.mp4";
  q.frame = 5;
  q.detections = {det(1, 0, 10, 10, 0.9), det(50, 50, 10, 10, 0.8), det(200, 0, 10, 10, 0.7)};
  auto r = oracle.review_frame(q);
  ASSERT_TRUE(r.ok()) << r.status().to_string();
  EXPECT_EQ(r->verdicts, (std::vector<Verdict>{Verdict::kTruePositive, Verdict::kFalsePositive, Verdict::kIgnored}));
  ASSERT_EQ(r->missed.size(), 1u);
  EXPECT_EQ(r->missed[0], cv::Rect2d(100, 0, 10, 10));
  EXPECT_DOUBLE_EQ(r->seconds, 1.0 + 3 * 2.0 + 1 * 7.0);  // one look, three clicks, one drawn box
  q.detections.clear();
  auto empty = oracle.review_frame(q);
  ASSERT_TRUE(empty.ok());
  EXPECT_DOUBLE_EQ(empty->seconds, 1.0 + 2 * 7.0);
  EXPECT_DOUBLE_EQ(oracle.charged_seconds(), 14.0 + 15.0);
}

TEST(GroundTruthOracle, LabelsCropsByTheOverlapRuleAndChargesOneDecisionEach) {
  GroundTruthOracle oracle(distinct_times());
  oracle.add_crop("vehicles/1.png", Label::kPositive, {64, 64});
  oracle.add_crop("non-vehicles/1.png", Label::kNegative, {64, 64});
  oracle.add_frame_truth("scene.pgm", -1, {{10, 10, 40, 20, true}, {100, 10, 40, 20, false}});
  auto ask = [&](const std::string& file, cv::Rect2d box) {
    CropQuery q;
    q.provenance = {file, -1, box};
    auto a = oracle.label_crop(q);
    EXPECT_TRUE(a.ok()) << a.status().to_string();
    EXPECT_DOUBLE_EQ(a->seconds, 3.0);
    return a->label;
  };
  EXPECT_EQ(ask("vehicles/1.png", {0, 0, 64, 64}), Label::kPositive);
  EXPECT_EQ(ask("vehicles/1.png", {40, 40, 24, 24}), Label::kNegative);  // a corner is not the vehicle
  EXPECT_EQ(ask("non-vehicles/1.png", {0, 0, 64, 64}), Label::kNegative);
  EXPECT_EQ(ask("scene.pgm", {12, 10, 40, 20}), Label::kPositive);
  EXPECT_EQ(ask("scene.pgm", {101, 10, 40, 20}), std::nullopt);  // don't care: skipped
  EXPECT_EQ(ask("scene.pgm", {60, 60, 40, 20}), Label::kNegative);
  EXPECT_DOUBLE_EQ(oracle.charged_seconds(), 6 * 3.0);
}

TEST(GroundTruthOracle, CropPageChargesClicksForDetectionsAndMarksForMissedOnly) {
  GroundTruthOracle oracle(distinct_times());
  oracle.add_crop("p1.png", Label::kPositive, {16, 16});
  oracle.add_crop("p2.png", Label::kPositive, {16, 16});
  oracle.add_crop("n1.png", Label::kNegative, {16, 16});
  oracle.add_crop("n2.png", Label::kNegative, {16, 16});
  auto item = [](const std::string& f, bool detected) {
    CropPageItem i;
    i.query.provenance = {f, -1, cv::Rect2d(0, 0, 16, 16)};
    i.detected = detected;
    return i;
  };
  auto r = oracle.review_crop_page({item("p1.png", true), item("p2.png", false), item("n1.png", true), item("n2.png", false)});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->verdicts, (std::vector<Verdict>{Verdict::kTruePositive, Verdict::kTruePositive, Verdict::kFalsePositive,
                                               Verdict::kIgnored}));
  EXPECT_DOUBLE_EQ(r->seconds, 1.0 + 2 * 2.0 + 1 * 0.5);
}

TEST(GroundTruthOracle, UnannotatedFrameIsNotFound) {
  GroundTruthOracle oracle;
  oracle.add_frame_truth("clip.mp4", 1, {});
  FrameQuery q;
  q.file = "clip.mp4";
  q.frame = 2;
  auto r = oracle.review_frame(q);
  EXPECT_EQ(r.status().code(), StatusCode::kNotFound);
  EXPECT_NE(r.status().message().find("frame 2"), std::string::npos);
  EXPECT_DOUBLE_EQ(oracle.charged_seconds(), 0.0);
}

TEST(GroundTruthOracle, ReadsMotChallengeFramesIncludingEmptyOnes) {
  const fs::path gt = fs::temp_directory_path() / ("surround_learn_gt_" + std::to_string(::getpid()) + ".txt");
  std::ofstream(gt) << "1,1,10,10,20,20,1,3,1\n1,2,100,10,8,8,0,3,1\n11,1,30,30,20,20,1,3,1\n21,1,0,0,5,5,1,3,1\n";
  GroundTruthOracle oracle(distinct_times());
  ASSERT_TRUE(oracle.add_motchallenge("clip.mp4", gt.string(), {1, 11, 16}).ok());
  fs::remove(gt);
  EXPECT_TRUE(oracle.has_truth("clip.mp4", 16));   // listed, no lines: annotated as empty
  EXPECT_FALSE(oracle.has_truth("clip.mp4", 21));  // has lines but is not listed
  FrameQuery q;
  q.file = "clip.mp4";
  q.frame = 1;
  q.detections = {det(100, 10, 8, 8, 0.9)};  // on the don't-care box
  auto r = oracle.review_frame(q);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->verdicts[0], Verdict::kIgnored);
  ASSERT_EQ(r->missed.size(), 1u);
  EXPECT_EQ(r->missed[0], cv::Rect2d(10, 10, 20, 20));
  EXPECT_FALSE(oracle.add_motchallenge("clip.mp4", "/nonexistent/gt.txt", {1}).ok());
}

TEST(AnnotationTimeModel, ValidationNamesTheField) {
  EXPECT_TRUE(AnnotationTimeModel{}.validate().ok());
  AnnotationTimeModel m;
  m.draw_box = -1;
  EXPECT_NE(m.validate().message().find("time_model.draw_box"), std::string::npos);
}

// A clock that advances 1.5 s per reading.
std::function<double()> stepping_clock() {
  auto t = std::make_shared<double>(0.0);
  return [t] { return *t += 1.5; };
}

TEST(CommandLineOracle, ParsesCropAnswersAndChargesTheTimeTheyTook) {
  std::istringstream in("y\nN\n s \n");
  std::ostringstream out;
  CommandLineOracle oracle(in, out, stepping_clock());
  CropQuery q;
  q.provenance = {"frames/1.png", -1, cv::Rect2d(1, 2, 3, 4)};
  q.confidence = 0.51;
  auto a = oracle.label_crop(q);
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->label, Label::kPositive);
  EXPECT_DOUBLE_EQ(a->seconds, 1.5);
  EXPECT_EQ(oracle.label_crop(q)->label, Label::kNegative);
  EXPECT_EQ(oracle.label_crop(q)->label, std::nullopt);
  EXPECT_NE(out.str().find("frames/1.png"), std::string::npos);
  EXPECT_NE(out.str().find("0.51"), std::string::npos);
}

TEST(CommandLineOracle, BadAnswerIsRejectedWithAReprompt) {
  std::istringstream in("maybe\n\nyes\nn\n");
  std::ostringstream out;
  CommandLineOracle oracle(in, out, stepping_clock());
  auto a = oracle.label_crop(CropQuery{});
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->label, Label::kNegative);
  const std::string text = out.str();
  std::size_t prompts = 0;
  for (std::size_t at = text.find("vehicle?"); at != std::string::npos; at = text.find("vehicle?", at + 1)) ++prompts;
  EXPECT_EQ(prompts, 4u);
  EXPECT_NE(text.find("please answer one of y, n, s"), std::string::npos);
}

TEST(CommandLineOracle, ReviewFrameReadsVerdictsAndMissedBoxes) {
  std::istringstream in("t\nx\nf\n10 20 30 40\n1 2 -3 4\n1 2 3\n5 5 8 8\n\n");
  std::ostringstream out;
  CommandLineOracle oracle(in, out, stepping_clock());
  FrameQuery q;
  q.file = "clip.mp4";
  q.frame = 3;
  q.detections = {det(0, 0, 10, 10, 0.9), det(50, 0, 10, 10, 0.6)};
  auto r = oracle.review_frame(q);
  ASSERT_TRUE(r.ok()) << r.status().to_string();
  EXPECT_EQ(r->verdicts, (std::vector<Verdict>{Verdict::kTruePositive, Verdict::kFalsePositive}));
  EXPECT_EQ(r->missed, (std::vector<cv::Rect2d>{{10, 20, 30, 40}, {5, 5, 8, 8}}));
  EXPECT_GT(r->seconds, 0.0);
  EXPECT_NE(out.str().find("please give four numbers"), std::string::npos);
  EXPECT_NE(out.str().find("please answer one of t, f, s"), std::string::npos);
}

TEST(CommandLineOracle, EndOfInputIsUnavailable) {
  std::istringstream in("t\n");
  std::ostringstream out;
  CommandLineOracle oracle(in, out, stepping_clock());
  FrameQuery q;
  q.detections = {det(0, 0, 10, 10, 0.9)};
  EXPECT_EQ(oracle.review_frame(q).status().code(), StatusCode::kUnavailable);
  std::istringstream none("");
  CommandLineOracle quiet(none, out);
  EXPECT_EQ(quiet.label_crop(CropQuery{}).status().code(), StatusCode::kUnavailable);
}

TEST(CommandLineOracle, CropPageAsksTrueFalseForDetectedAndYesNoForTheRest) {
  std::istringstream in("f\ny\nt\nn\n");
  std::ostringstream out;
  CommandLineOracle oracle(in, out, stepping_clock());
  std::vector<CropPageItem> page(4);
  page[0].detected = true;
  page[2].detected = true;
  auto r = oracle.review_crop_page(page);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->verdicts, (std::vector<Verdict>{Verdict::kFalsePositive, Verdict::kTruePositive, Verdict::kTruePositive,
                                               Verdict::kIgnored}));
}

}  // namespace
}  // namespace surround::learn
