// Retraining rounds (Section 3.3.2, 3.4, 4.3): an initial passively trained detector, a query
// function, an oracle, the archive, and retraining, for any detector family that has a trainer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "surround/common/status.hpp"
#include "surround/detect/vehicle_detector.hpp"
#include "surround/learn/oracle.hpp"
#include "surround/learn/query.hpp"
#include "surround/learn/sample_archive.hpp"

namespace surround::learn {

// Trains one detector family from labelled crops. Each crop is a whole positive (a vehicle filling
// it) or negative window; the trainer resizes it to its model window.
class DetectorTrainer {
 public:
  virtual ~DetectorTrainer() = default;
  virtual Result<std::unique_ptr<detect::VehicleDetector>> train(const std::vector<Sample>& samples) = 0;
  virtual std::string family() const = 0;  // "hog", "haar", ...
};

// Optional second interface of a detector: the confidence of any one window, also of windows the
// detector would reject (Eq. 4.3 for boosting, Eq. 4.4 for the SVM). Query by confidence needs it
// to see both sides of the decision boundary.
class WindowScorer {
 public:
  virtual ~WindowScorer() = default;
  virtual double window_confidence(const cv::Mat& window) const = 0;  // p(y = 1 | x) in [0, 1]
};

// p(y = 1 | x) of one window: the detector's WindowScorer when it has one, else the best score of
// detect() on the window resized to the model window (0 when it finds nothing, so only the upper
// side of the boundary is seen).
Result<double> window_confidence(detect::VehicleDetector& detector, const cv::Mat& window);

// The data the rounds draw from.
struct Corpus {
  std::vector<Sample> labelled;                 // labelled crops: the passive pool and the initial set
  std::vector<CropQuery> independent_crops;     // independent crops; their labels only the oracle knows
  std::vector<FrameQuery> independent_frames;   // independent frames (detections empty); same
};

// Which reviewed samples of query by misclassification enter the training set when there are more
// of a class than it takes:
enum class SurplusRule {
  kFirst,    // the first in review order (shuffled frames, then crop pages): the behaviour before session 6
  kRandom,   // a seeded random subset of all reviewed ones (negatives from every reviewed frame)
  kHardest,  // the most confident mistakes: false positives by the detector's score, highest first;
             // positives by score, lowest first (missed vehicles, score 0, before weak detections)
};
const char* surplus_rule_name(SurplusRule rule);            // "first", "random", "hardest"
Result<SurplusRule> parse_surplus_rule(const std::string& name);  // kInvalidArgument naming the choices

struct ActiveLearningParams {
  QueryMethod method = QueryMethod::kMisclassification;
  std::size_t samples = 1000;       // [samples] training-set size of the final detector ("Data Samples")
  std::size_t initial_size = 1000;  // [samples] initial passive set, half positives (query methods only)
  int rounds = 1;                   // retraining rounds; round r queries about samples / rounds more
  // Training set of each retraining: the queried samples, topped up with random labelled samples of
  // the corpus to samples/2 per class when a query returns fewer (so every method trains on the same
  // number of samples, as in Tables 4.5-4.7).
  LabelledQueryParams confidence;   // Eq. 4.5-4.7 (epsilon also bounds the unlabelled query)
  int windows_per_crop = 9;         // jittered windows scored per labelled crop (Eq. 4.7), >= 1
  int windows_per_frame = 100;      // random windows scored per independent frame (unlabelled query), >= 0
  std::size_t page_size = 48;       // crops per page in query by misclassification on crops, >= 1
  detect::DetectOptions detect;     // detector options on independent frames
  // Query by misclassification: only detections with p(y = 1 | x) >= this are shown to the oracle
  // on a frame, in [0, 1] (0.5 = the classifier's decision: a misclassification is a window the
  // detector calls a vehicle; 0 = every reported window, the behaviour before session 6).
  double review_min_score = 0.0;
  // Query by misclassification: when the reviewed frames and pages give more samples of a class than
  // the training set takes, which are kept (see SurplusRule).
  SurplusRule surplus = SurplusRule::kFirst;
  double corpus_label_time = 10.0;  // [s] projected labelling time of one corpus sample (Table 4.7)
  std::uint64_t seed = 1;
  Status validate() const;          // names the bad field and its range
};

struct RoundReport {
  int round = 0;                 // 1-based
  std::size_t candidates = 0;    // samples the query function returned (before the per-class caps)
  std::size_t positives = 0;     // queried positives kept for training
  std::size_t negatives = 0;     // queried negatives kept for training
  std::size_t topped_up = 0;     // random corpus samples added to reach the class sizes
  std::size_t true_positives = 0, false_positives = 0, missed = 0;  // query by misclassification
  double labelling_time = 0.0;   // [s] oracle time charged in this round
  double effective_epsilon = 0;  // largest |p - 0.5| among the kept confidence-queried samples
};

struct ActiveLearningResult {
  std::unique_ptr<detect::VehicleDetector> detector;  // the final detector
  std::vector<Sample> training_set;                   // what it was trained on
  std::size_t positives = 0, negatives = 0;           // in training_set
  std::size_t initial_size = 0;                       // samples of the initial set (0 for passive)
  double corpus_labelling_time = 0.0;  // [s] projected time of the labelled samples used (initial set, or all for passive)
  double query_labelling_time = 0.0;   // [s] oracle time of all rounds (0 for labelled-data queries)
  std::vector<RoundReport> rounds;
};

// Runs one experiment arm. Passive: `samples` random labelled samples, half positives, one training.
// Otherwise: train on a random initial set, then each round query with the method, label with the
// oracle, archive, retrain. Every sample that enters a training set is appended to `archive` when
// it is not null. Progress lines go to `progress` when it is not null.
Result<ActiveLearningResult> run_active_learning(DetectorTrainer& trainer, const Corpus& corpus, Oracle& oracle,
                                                 const ActiveLearningParams& params, SampleArchive* archive = nullptr,
                                                 std::ostream* progress = nullptr);

}  // namespace surround::learn
