// Retraining rounds with the nearest-mean test double on seeded synthetic crops and frames
// (hermetic): every query method trains on the requested number of samples, charges the oracle as
// documented, archives what it trained on, and a round of querying improves the validation error.
#include "surround/learn/active_learning.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/learn/test_double.hpp"
#include "support/detections.hpp"

namespace surround::learn {
namespace {

namespace fs = std::filesystem;
using testing::NearestMeanTrainer;

struct World {
  Corpus corpus;
  GroundTruthOracle oracle;
  std::vector<Sample> validation;
};

// Labelled corpus, independent crops and frames with their truth in the oracle, and a validation set.
World make_world(std::uint64_t seed) {
  World w;
  std::mt19937_64 rng(seed);
  w.corpus.labelled = testing::synthetic_samples(150, 150, rng, "labelled");
  for (auto& s : testing::synthetic_samples(100, 100, rng, "independent")) {
    w.oracle.add_crop(s.provenance.file, s.label, s.crop.size());
    CropQuery q;
    q.crop = s.crop;
    q.provenance = s.provenance;
    w.corpus.independent_crops.push_back(std::move(q));
  }
  for (int f = 0; f < 20; ++f) {
    std::vector<detect::TruthBox> truth;
    FrameQuery q;
    q.image = testing::synthetic_frame(1 + f % 3, rng, truth);
    q.file = "frames.mp4";
    q.frame = f + 1;
    w.oracle.add_frame_truth(q.file, q.frame, truth);
    w.corpus.independent_frames.push_back(std::move(q));
  }
  w.validation = testing::synthetic_samples(300, 300, rng, "validation");
  return w;
}

ActiveLearningParams params(QueryMethod method) {
  ActiveLearningParams p;
  p.method = method;
  p.samples = 60;
  p.initial_size = 4;
  p.rounds = 1;
  p.windows_per_crop = 5;
  p.windows_per_frame = 20;
  p.page_size = 10;
  p.confidence.epsilon = 0.5;
  p.seed = 3;
  return p;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("surround_al_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

TEST(ActiveLearning, PassiveTrainsOnBalancedRandomSamplesAtProjectedCost) {
  World w = make_world(1);
  NearestMeanTrainer trainer;
  const fs::path dir = fresh_dir("passive");
  auto archive = SampleArchive::open(dir.string());
  ASSERT_TRUE(archive.ok());
  auto r = run_active_learning(trainer, w.corpus, w.oracle, params(QueryMethod::kPassive), &*archive);
  ASSERT_TRUE(r.ok()) << r.status().to_string();
  EXPECT_EQ(r->positives, 30u);
  EXPECT_EQ(r->negatives, 30u);
  EXPECT_EQ(r->initial_size, 0u);
  EXPECT_DOUBLE_EQ(r->corpus_labelling_time, 60 * 10.0);
  EXPECT_DOUBLE_EQ(r->query_labelling_time, 0.0);
  EXPECT_DOUBLE_EQ(w.oracle.charged_seconds(), 0.0);
  EXPECT_EQ(trainer.trainings, 1);
  EXPECT_EQ(archive->size(), 60u);
  for (const auto& e : archive->entries()) EXPECT_EQ(e.sample.method, QueryMethod::kPassive);
  fs::remove_all(dir);
}

TEST(ActiveLearning, RetrainingRoundOfQueryByMisclassificationImprovesValidationError) {
  World w = make_world(2);
  NearestMeanTrainer trainer;
  const fs::path dir = fresh_dir("qbm");
  auto archive = SampleArchive::open(dir.string());
  ASSERT_TRUE(archive.ok());
  ActiveLearningParams p = params(QueryMethod::kMisclassification);
  p.rounds = 2;
  auto r = run_active_learning(trainer, w.corpus, w.oracle, p, &*archive);
  ASSERT_TRUE(r.ok()) << r.status().to_string();
  ASSERT_EQ(r->rounds.size(), 2u);
  EXPECT_EQ(trainer.trainings, 3);  // initial, after round 1, final
  EXPECT_EQ(r->positives + r->negatives, 60u);
  const auto& round1 = r->rounds[0];
  EXPECT_GT(round1.true_positives + round1.missed, 0u);
  EXPECT_GT(round1.labelling_time, 0.0);
  EXPECT_NEAR(r->query_labelling_time, w.oracle.charged_seconds(), 1e-9);
  // The initial detector, rebuilt from the archive's round-0 samples, against the final one.
  auto all = archive->load_all();
  ASSERT_TRUE(all.ok());
  std::vector<Sample> initial;
  std::size_t queried = 0;
  for (auto& s : *all) {
    if (s.round == 0) initial.push_back(s);
    if (s.method == QueryMethod::kMisclassification) {
      ++queried;
      EXPECT_TRUE(s.decision == Decision::kTruePositive || s.decision == Decision::kFalsePositive ||
                  s.decision == Decision::kMissed);
      EXPECT_EQ(s.label == Label::kPositive, s.decision != Decision::kFalsePositive);
      EXPECT_GT(s.annotation_time, 0.0);
    }
  }
  ASSERT_EQ(initial.size(), 4u);
  EXPECT_GT(queried, 0u);
  NearestMeanTrainer again;
  auto first = again.train(initial);
  ASSERT_TRUE(first.ok());
  const double before = testing::validation_error(**first, w.validation);
  const double after = testing::validation_error(*r->detector, w.validation);
  EXPECT_LT(after, before) << "initial " << before << " final " << after;
  fs::remove_all(dir);
}

TEST(ActiveLearning, ConfidenceOnLabelledDataQueriesNearTheBoundaryAtNoOracleTime) {
  World w = make_world(3);
  NearestMeanTrainer trainer;
  ActiveLearningParams p = params(QueryMethod::kConfidenceLabelled);
  p.confidence.epsilon = 0.3;
  auto r = run_active_learning(trainer, w.corpus, w.oracle, p);
  ASSERT_TRUE(r.ok()) << r.status().to_string();
  EXPECT_DOUBLE_EQ(w.oracle.charged_seconds(), 0.0);
  EXPECT_DOUBLE_EQ(r->query_labelling_time, 0.0);
  EXPECT_EQ(r->positives + r->negatives, 60u);
  const auto& round = r->rounds.at(0);
  EXPECT_GT(round.positives + round.negatives, 0u);
  EXPECT_LT(round.effective_epsilon, 0.3);  // Eq. 4.5 held for every kept sample
  for (const auto& s : r->training_set) {
    if (s.method == QueryMethod::kConfidenceLabelled) {
      EXPECT_DOUBLE_EQ(s.annotation_time, 0.0);
    }
  }
}

TEST(ActiveLearning, ConfidenceOnUnlabelledDataChargesOneDecisionPerQueriedCrop) {
  World w = make_world(4);
  NearestMeanTrainer trainer;
  auto r = run_active_learning(trainer, w.corpus, w.oracle, params(QueryMethod::kConfidenceUnlabelled));
  ASSERT_TRUE(r.ok()) << r.status().to_string();
  const auto& round = r->rounds.at(0);
  EXPECT_GT(round.positives + round.negatives, 0u);
  EXPECT_GT(r->query_labelling_time, 0.0);
  // Every oracle decision costs crop_decision seconds, kept or not.
  const double decisions = r->query_labelling_time / AnnotationTimeModel{}.crop_decision;
  EXPECT_NEAR(decisions, std::round(decisions), 1e-9);
  EXPECT_GE(decisions, double(round.positives + round.negatives));
  EXPECT_EQ(r->positives + r->negatives, 60u);
}

TEST(ActiveLearning, SameSeedSameTrainingSet) {
  World a = make_world(5), b = make_world(5);
  NearestMeanTrainer ta, tb;
  auto ra = run_active_learning(ta, a.corpus, a.oracle, params(QueryMethod::kMisclassification));
  auto rb = run_active_learning(tb, b.corpus, b.oracle, params(QueryMethod::kMisclassification));
  ASSERT_TRUE(ra.ok() && rb.ok());
  ASSERT_EQ(ra->training_set.size(), rb->training_set.size());
  for (std::size_t i = 0; i < ra->training_set.size(); ++i) {
    EXPECT_EQ(ra->training_set[i].provenance.file, rb->training_set[i].provenance.file);
    EXPECT_EQ(ra->training_set[i].provenance.box, rb->training_set[i].provenance.box);
  }
}

TEST(ActiveLearning, ParamsValidationNamesTheField) {
  ActiveLearningParams p;
  p.rounds = 0;
  EXPECT_NE(p.validate().message().find("rounds"), std::string::npos);
  p = {};
  p.confidence.epsilon = 0.9;
  EXPECT_NE(p.validate().message().find("confidence.epsilon"), std::string::npos);
  p = {};
  p.detect.nms_iou = 2;
  EXPECT_NE(p.validate().message().find("nms_iou"), std::string::npos);
  World w = make_world(6);
  NearestMeanTrainer trainer;
  w.corpus.labelled.resize(1);
  EXPECT_EQ(run_active_learning(trainer, w.corpus, w.oracle, params(QueryMethod::kPassive)).status().code(),
            StatusCode::kInvalidArgument);
}

// A detector that reports ten boxes on every frame, scores 0.05, 0.15, ..., 0.95 (in that order),
// for the surplus and review-threshold tests.
class LadderDetector : public detect::VehicleDetector {
 public:
  Result<std::vector<ImageDetection>> detect(const cv::Mat&, const detect::DetectOptions& o) override {
    std::vector<ImageDetection> out;
    for (int k = 0; k < 10; ++k) {
      const double score = 0.05 + 0.1 * k;
      if (score >= o.score_threshold) out.push_back(test_support::detection_box(20.0 * k, 0, 16, 16, score));
    }
    return out;
  }
  std::string name() const override { return "ladder"; }
  cv::Size window_size() const override { return {16, 16}; }
};

class LadderTrainer : public DetectorTrainer {
 public:
  Result<std::unique_ptr<detect::VehicleDetector>> train(const std::vector<Sample>&) override {
    return std::unique_ptr<detect::VehicleDetector>(new LadderDetector);
  }
  std::string family() const override { return "ladder"; }
};

// The left edges [px] of the false positives query by misclassification trained on.
std::vector<double> kept_false_positives(SurplusRule rule, double review_min_score, std::size_t* reviewed = nullptr) {
  std::mt19937_64 rng(5);
  Corpus corpus;
  corpus.labelled = testing::synthetic_samples(10, 10, rng, "labelled");
  GroundTruthOracle oracle;
  FrameQuery f;
  f.image = cv::Mat(32, 220, CV_8UC3, cv::Scalar(100, 100, 100));
  f.file = "empty.png";  // no vehicle: every detection is a false positive
  oracle.add_frame_truth(f.file, -1, {});
  corpus.independent_frames.push_back(f);
  ActiveLearningParams p = params(QueryMethod::kMisclassification);
  p.samples = 6;  // 3 negatives
  p.initial_size = 4;
  p.surplus = rule;
  p.review_min_score = review_min_score;
  LadderTrainer trainer;
  auto r = run_active_learning(trainer, corpus, oracle, p);
  EXPECT_TRUE(r.ok()) << r.status().to_string();
  if (!r.ok()) return {};
  if (reviewed) *reviewed = r->rounds.at(0).false_positives;
  std::vector<double> left;
  for (const auto& s : r->training_set) {
    if (s.decision == Decision::kFalsePositive) left.push_back(s.provenance.box.x);
  }
  std::sort(left.begin(), left.end());
  return left;
}

TEST(ActiveLearning, HardestSurplusKeepsTheMostConfidentFalsePositives) {
  std::size_t reviewed = 0;
  EXPECT_EQ(kept_false_positives(SurplusRule::kFirst, 0.0, &reviewed), (std::vector<double>{0, 20, 40}));
  EXPECT_EQ(reviewed, 10u);
  EXPECT_EQ(kept_false_positives(SurplusRule::kHardest, 0.0), (std::vector<double>{140, 160, 180}));  // scores 0.75-0.95
  const auto random = kept_false_positives(SurplusRule::kRandom, 0.0);
  EXPECT_EQ(random.size(), 3u);
  EXPECT_EQ(random, kept_false_positives(SurplusRule::kRandom, 0.0));  // seeded
}

TEST(ActiveLearning, ReviewThresholdShowsTheOracleOnlyTheDetectorsDecisions) {
  std::size_t reviewed = 0;
  const auto kept = kept_false_positives(SurplusRule::kFirst, 0.5, &reviewed);
  EXPECT_EQ(reviewed, 5u);  // scores 0.55 ... 0.95
  EXPECT_EQ(kept, (std::vector<double>{100, 120, 140}));
  ActiveLearningParams p;
  p.review_min_score = 1.5;
  EXPECT_NE(p.validate().message().find("review_min_score"), std::string::npos);
  EXPECT_EQ(parse_surplus_rule("hardest").value(), SurplusRule::kHardest);
  EXPECT_NE(parse_surplus_rule("best").status().message().find("first, random, hardest"), std::string::npos);
}

TEST(WindowConfidence, UsesTheScorerWhenTheDetectorHasOne) {
  std::mt19937_64 rng(9);
  auto samples = testing::synthetic_samples(20, 20, rng);
  NearestMeanTrainer trainer;
  auto d = trainer.train(samples);
  ASSERT_TRUE(d.ok());
  const auto* scorer = dynamic_cast<const WindowScorer*>(d->get());
  ASSERT_NE(scorer, nullptr);
  EXPECT_DOUBLE_EQ(*window_confidence(**d, samples[0].crop), scorer->window_confidence(samples[0].crop));
  EXPECT_FALSE(window_confidence(**d, cv::Mat()).ok());
}

}  // namespace
}  // namespace surround::learn
