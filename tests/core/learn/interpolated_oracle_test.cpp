// The ground-truth oracle on the unannotated frames of an annotated clip (interpolated_truth.hpp):
// conservative FP / TP / uncertain / missed rules on boxes interpolated between the annotated
// neighbours, refusal of the annotated (evaluation) frames and of frames near them, and the charged
// time. Hand-made annotations, hermetic.
#include "surround/learn/interpolated_truth.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "surround/learn/active_learning.hpp"
#include "surround/learn/oracle.hpp"
#include "distinct_times.hpp"
#include "support/detections.hpp"

namespace surround::learn {
namespace {

namespace fs = std::filesystem;

ImageDetection det(double left, double top, double width, double height, double score) {
  return test_support::detection_box(left, top, width, height, score);
}

detect::AnnotatedBox box(int id, double x, double y, double w, double h, bool must = true) {
  return {id, cv::Rect2d(x, y, w, h), must};
}

// Annotated frames 1, 11, 21. Track 1 (must-detect in both 1 and 11) moves 10 px right from 1 to
// 11; track 2 is seen in frame 11 only; track 3 is must-detect in 1 but don't care in 11; track 4
// changes size a lot between 11 and 21 (neighbour IoU < 0.6).
const std::string kClip = "clip.mp4";
detect::Annotations clip_annotations() {
  detect::Annotations a;
  a.frames[1] = {box(1, 100, 100, 80, 60), box(3, 400, 100, 60, 40)};
  a.frames[11] = {box(1, 110, 100, 80, 60), box(2, 600, 300, 50, 40), box(3, 402, 100, 60, 40, false)};
  a.frames[21] = {box(4, 300, 300, 40, 30)};
  a.frames[21].push_back(box(1, 120, 100, 80, 60));
  a.frames[11].push_back(box(4, 300, 300, 100, 75));
  return a;
}

using test_support::distinct_times;

GroundTruthOracle clip_oracle() {
  GroundTruthOracle oracle(distinct_times());
  EXPECT_TRUE(oracle.add_interpolated_clip(kClip, clip_annotations()).ok());
  return oracle;
}

FrameQuery frame_query(int frame, std::vector<ImageDetection> detections) {
  FrameQuery q;
  q.file = kClip;
  q.frame = frame;
  q.image = cv::Mat(720, 1280, CV_8UC3, cv::Scalar(90, 90, 90));
  q.detections = std::move(detections);
  return q;
}

TEST(InterpolatedOracle, DetectionFarFromEveryInterpolatedBoxIsAFalsePositive) {
  auto oracle = clip_oracle();
  // Frame 6: track 1 interpolated at x = 105. A detection 300 px from every box is a FP; one just
  // outside track 1's box but inside its 16 px margin is not (uncertain).
  auto r = oracle.review_frame(frame_query(6, {det(800, 500, 80, 60, 0.9), det(190, 100, 10, 60, 0.8)}));
  ASSERT_TRUE(r.ok()) << r.status().to_string();
  ASSERT_EQ(r->verdicts.size(), 2u);
  EXPECT_EQ(r->verdicts[0], Verdict::kFalsePositive);
  EXPECT_EQ(r->verdicts[1], Verdict::kIgnored);
}

TEST(InterpolatedOracle, DetectionOnABoxPresentInBothNeighboursIsATruePositive) {
  auto oracle = clip_oracle();
  // Track 1 at frame 6 is (105, 100, 80, 60); a detection at IoU ~0.9 with it is a TP, a second
  // detection of the same vehicle is uncertain (not a FP: it lies on a vehicle).
  auto r = oracle.review_frame(frame_query(6, {det(107, 101, 80, 60, 0.9), det(100, 95, 90, 70, 0.6)}));
  ASSERT_TRUE(r.ok()) << r.status().to_string();
  EXPECT_EQ(r->verdicts, (std::vector<Verdict>{Verdict::kTruePositive, Verdict::kIgnored}));
  // Against the interpolated box, not a neighbour's: at frame 16 track 1 is at x = 115.
  auto later = oracle.review_frame(frame_query(16, {det(115, 100, 80, 60, 0.9)}));
  ASSERT_TRUE(later.ok()) << later.status().to_string();
  EXPECT_EQ(later->verdicts[0], Verdict::kTruePositive);
}

TEST(InterpolatedOracle, DetectionOnABoxSeenInOnlyOneNeighbourIsUncertainAndNotArchived) {
  auto oracle = clip_oracle();
  // Track 2 is in frame 11 only, track 3 is don't care in frame 11: both are soft boxes.
  auto r = oracle.review_frame(frame_query(6, {det(600, 300, 50, 40, 0.9), det(401, 100, 60, 40, 0.8)}));
  ASSERT_TRUE(r.ok()) << r.status().to_string();
  EXPECT_EQ(r->verdicts, (std::vector<Verdict>{Verdict::kIgnored, Verdict::kIgnored}));
  // A one-neighbour box's zone is grown by its own size: 60 px right of track 2 is still uncertain,
  // while 60 px right of firm track 1 (margin 16 px only) is a FP.
  auto near = oracle.review_frame(frame_query(6, {det(700, 300, 50, 40, 0.9), det(250, 100, 80, 60, 0.8)}));
  ASSERT_TRUE(near.ok());
  EXPECT_EQ(near->verdicts, (std::vector<Verdict>{Verdict::kIgnored, Verdict::kFalsePositive}));

  // Through a retraining round: a detector that reports exactly the soft box on the clip frame; the
  // archive holds no sample cut there (only the initial set and the firm missed vehicle).
  class Fixed : public detect::VehicleDetector {
   public:
    Result<std::vector<ImageDetection>> detect(const cv::Mat&, const detect::DetectOptions&) override {
      return std::vector<ImageDetection>{det(600, 300, 50, 40, 0.9)};
    }
    std::string name() const override { return "fixed"; }
    cv::Size window_size() const override { return {16, 16}; }
  };
  class FixedTrainer : public DetectorTrainer {
   public:
    Result<std::unique_ptr<detect::VehicleDetector>> train(const std::vector<Sample>&) override {
      return std::unique_ptr<detect::VehicleDetector>(new Fixed);
    }
    std::string family() const override { return "fixed"; }
  } trainer;
  Corpus corpus;
  for (int i = 0; i < 8; ++i) {
    Sample s;
    s.crop = cv::Mat(16, 16, CV_8UC3, cv::Scalar(i * 20));
    s.label = i % 2 ? Label::kPositive : Label::kNegative;
    s.provenance = {"corpus/" + std::to_string(i) + ".png", -1, cv::Rect2d(0, 0, 16, 16)};
    corpus.labelled.push_back(s);
  }
  corpus.independent_frames.push_back(frame_query(6, {}));
  ActiveLearningParams p;
  p.method = QueryMethod::kMisclassification;
  p.samples = 4;
  p.initial_size = 4;
  const fs::path dir = fs::temp_directory_path() / ("surround_interp_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  auto archive = SampleArchive::open(dir.string());
  ASSERT_TRUE(archive.ok());
  auto result = run_active_learning(trainer, corpus, oracle, p, &*archive);
  ASSERT_TRUE(result.ok()) << result.status().to_string();
  ASSERT_EQ(result->rounds.size(), 1u);
  EXPECT_EQ(result->rounds[0].true_positives, 0u);
  EXPECT_EQ(result->rounds[0].false_positives, 0u);
  EXPECT_EQ(result->rounds[0].missed, 1u);  // track 1, firm and defensible, not detected
  int from_clip = 0;
  for (const auto& e : archive->entries()) {
    if (e.sample.provenance.file != kClip) continue;
    ++from_clip;
    EXPECT_EQ(e.sample.decision, Decision::kMissed);
    EXPECT_LT(overlap(e.sample.provenance.box, cv::Rect2d(600, 300, 50, 40)), 0.01) << "the soft box was archived";
  }
  EXPECT_EQ(from_clip, 1);
  fs::remove_all(dir);
}

TEST(InterpolatedOracle, FrameWithinNFramesOfAnAnnotatedFrameIsRefusedSayingWhy) {
  auto oracle = clip_oracle();
  for (const int f : {2, 3, 9, 10, 12, 13, 19, 20}) {
    auto r = oracle.review_frame(frame_query(f, {}));
    ASSERT_FALSE(r.ok()) << "frame " << f;
    EXPECT_EQ(r.status().code(), StatusCode::kFailedPrecondition);
    EXPECT_NE(r.status().message().find("closer than min_gap_frames 3"), std::string::npos) << r.status().message();
    EXPECT_NE(r.status().message().find("frame(s) from annotated (evaluation) frame"), std::string::npos);
  }
  for (const int f : {4, 5, 6, 7, 8, 14, 18}) EXPECT_TRUE(oracle.review_frame(frame_query(f, {})).ok()) << "frame " << f;
  // Beyond the annotated range there is one neighbour only.
  auto after = oracle.review_frame(frame_query(25, {}));
  ASSERT_FALSE(after.ok());
  EXPECT_EQ(after.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(after.status().message().find("after the last annotated frame 21"), std::string::npos);
  // A wider gap is a parameter.
  InterpolationRules wide;
  wide.min_gap_frames = 5;
  EXPECT_EQ(answerable_frames(clip_annotations(), 30, wide), (std::vector<int>{6, 16}));
  EXPECT_EQ(answerable_frames(clip_annotations(), 30, {}), (std::vector<int>{4, 5, 6, 7, 8, 14, 15, 16, 17, 18}));
  // Refused everywhere: crops and pages too, not only frames.
  CropQuery c;
  c.provenance = {kClip, 12, cv::Rect2d(0, 0, 10, 10)};
  EXPECT_EQ(oracle.label_crop(c).status().code(), StatusCode::kFailedPrecondition);
  EXPECT_EQ(oracle.review_crop_page({CropPageItem{c, true}}).status().code(), StatusCode::kFailedPrecondition);
  // Only the 7 accepted frames were charged: a look each, and a drawn box per unmatched firm box
  // (track 1 in frames 4-8; tracks 1 and 4 in frames 14 and 18).
  EXPECT_DOUBLE_EQ(oracle.charged_seconds(), 7 * 1.0 + 7.0 * (5 + 2 * 2));
}

TEST(InterpolatedOracle, AnnotatedEvaluationFrameIsRefused) {
  auto oracle = clip_oracle();
  for (const int f : {1, 11, 21}) {
    auto r = oracle.review_frame(frame_query(f, {det(110, 100, 80, 60, 0.9)}));
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.status().code(), StatusCode::kFailedPrecondition);
    EXPECT_NE(r.status().message().find("is an annotated (evaluation) frame"), std::string::npos) << r.status().message();
    EXPECT_NE(r.status().message().find(kClip), std::string::npos);
    EXPECT_FALSE(oracle.has_truth(kClip, f));
  }
  EXPECT_TRUE(oracle.has_truth(kClip, 5));
  EXPECT_DOUBLE_EQ(oracle.charged_seconds(), 0.0);
}

TEST(InterpolatedOracle, MissedVehicleOnlyWhenBothNeighboursAgreeOnItsBox) {
  auto oracle = clip_oracle();
  // Frame 16: tracks 1 (neighbour IoU 0.78) and 4 (neighbour IoU 0.16) are firm; nothing detected.
  auto r = oracle.review_frame(frame_query(16, {}));
  ASSERT_TRUE(r.ok()) << r.status().to_string();
  ASSERT_EQ(r->missed.size(), 1u);
  EXPECT_NEAR(r->missed[0].x, 115, 1e-9);
  EXPECT_NEAR(r->missed[0].width, 80, 1e-9);
  // A missed box outside the search region is not archived either.
  auto q = frame_query(16, {});
  q.search_region = cv::Rect(0, 380, 1280, 340);
  auto below = oracle.review_frame(q);
  ASSERT_TRUE(below.ok());
  EXPECT_TRUE(below->missed.empty());
  // But a person would still draw both firm boxes: both are charged.
  EXPECT_DOUBLE_EQ(r->seconds, 1.0 + 2 * 7.0);
}

TEST(InterpolatedOracle, ChargedTimeFollowsTheModel) {
  auto oracle = clip_oracle();
  // Frame 6: a TP on track 1, a FP, an uncertain one on track 2: one look and three clicks, nothing
  // missed (track 1 found; tracks 2 and 3 are soft).
  auto r = oracle.review_frame(frame_query(6, {det(105, 100, 80, 60, 0.9), det(900, 600, 50, 40, 0.8),
                                                det(600, 300, 50, 40, 0.7)}));
  ASSERT_TRUE(r.ok()) << r.status().to_string();
  EXPECT_EQ(r->verdicts,
            (std::vector<Verdict>{Verdict::kTruePositive, Verdict::kFalsePositive, Verdict::kIgnored}));
  EXPECT_TRUE(r->missed.empty());
  EXPECT_DOUBLE_EQ(r->seconds, 1.0 + 3 * 2.0);
  // Frame 6, nothing detected: one look and one drawn box (track 1).
  auto empty = oracle.review_frame(frame_query(6, {}));
  ASSERT_TRUE(empty.ok());
  ASSERT_EQ(empty->missed.size(), 1u);
  EXPECT_DOUBLE_EQ(empty->seconds, 1.0 + 7.0);
  // Crops: one decision each, labelled by the same rules (vehicle / none / uncertain).
  auto crop = [&](cv::Rect2d b) {
    CropQuery c;
    c.provenance = {kClip, 6, b};
    return oracle.label_crop(c);
  };
  auto on_firm = crop({105, 100, 80, 60}), far = crop({900, 600, 50, 40}), on_soft = crop({600, 300, 50, 40});
  ASSERT_TRUE(on_firm.ok() && far.ok() && on_soft.ok());
  EXPECT_EQ(on_firm->label, Label::kPositive);
  EXPECT_EQ(far->label, Label::kNegative);
  EXPECT_FALSE(on_soft->label.has_value());
  EXPECT_DOUBLE_EQ(on_soft->seconds, 3.0);
  EXPECT_DOUBLE_EQ(oracle.charged_seconds(), 7.0 + 8.0 + 3 * 3.0);
}

TEST(InterpolatedOracle, PartNegativeOptionLabelsWindowsBesideAFirmBoxButNotBesideAOneSidedOne) {
  InterpolationRules rules;
  rules.part_negative_max_iou = 0.3;
  GroundTruthOracle oracle(distinct_times());
  ASSERT_TRUE(oracle.add_interpolated_clip(kClip, clip_annotations(), rules).ok());
  // Frame 6: the right half of track 1 (105, 100, 80, 60) has IoU 0.5 with it (uncertain), a
  // window over its right edge IoU 0.14 (now a FP); beside one-sided track 2 it stays uncertain.
  auto r = oracle.review_frame(frame_query(6, {det(145, 100, 40, 60, 0.9), det(170, 100, 40, 60, 0.8),
                                                det(630, 300, 50, 40, 0.7)}));
  ASSERT_TRUE(r.ok()) << r.status().to_string();
  EXPECT_EQ(r->verdicts, (std::vector<Verdict>{Verdict::kIgnored, Verdict::kFalsePositive, Verdict::kIgnored}));
  // Off by default: the same window is uncertain.
  auto conservative = clip_oracle().review_frame(frame_query(6, {det(170, 100, 40, 60, 0.8)}));
  ASSERT_TRUE(conservative.ok());
  EXPECT_EQ(conservative->verdicts[0], Verdict::kIgnored);
  rules.part_negative_max_iou = 1.0;
  EXPECT_NE(rules.validate().message().find("interpolation.part_negative_max_iou"), std::string::npos);
}

TEST(InterpolatedOracle, BadRulesNameTheField) {
  GroundTruthOracle oracle;
  InterpolationRules r;
  r.min_gap_frames = 0;
  auto st = oracle.add_interpolated_clip(kClip, clip_annotations(), r);
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(st.message().find("interpolation.min_gap_frames"), std::string::npos) << st.message();
  r = {};
  r.margin_px = -1;
  EXPECT_NE(r.validate().message().find("interpolation.margin_px"), std::string::npos);
  r = {};
  r.min_neighbour_iou = 1.5;
  EXPECT_NE(r.validate().message().find("interpolation.min_neighbour_iou"), std::string::npos);
  EXPECT_EQ(oracle.add_interpolated_clip(kClip, detect::Annotations{}).code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace surround::learn
