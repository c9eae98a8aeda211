// Trains a Haar-AdaBoost cascade (Viola-Jones attentional cascade; Table 4.8 of the seed: 15
// stages, 0.5 false alarms per stage, 24x18 samples) and writes it in OpenCV's cascade XML.
//
// Each stage boosts stumps (adaboost.hpp) on the positives the cascade so far still accepts and on
// hard negatives bootstrapped from the negative images with that partial cascade, until the stage
// keeps min_hit_rate of its positives and passes at most max_false_alarm of its negatives. The
// negative windows of a stage are the lowest-priority windows (a seeded hash of where they are) that
// the partial cascade accepts, so a stage's negatives are a pure function of the cascade so far and
// the seed: resuming from a work directory gives the same cascade as an uninterrupted run.
#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "surround/common/status.hpp"
#include "surround/detect/adaboost.hpp"
#include "surround/detect/cascade_xml.hpp"

namespace surround::detect {

struct CascadeTrainerParams {
  cv::Size window_px{24, 18};    // [px] training sample size (width, height), Table 4.8
  int num_stages = 15;           // stages to train, Table 4.8
  double min_hit_rate = 0.995;   // per stage: share of its positives a stage must keep
  double max_false_alarm = 0.5;  // per stage: largest share of its negatives it may pass, Table 4.8
  BoostType boost_type = BoostType::kGentle;
  double weight_trim_rate = 0.95;  // AdaBoost weight trimming, (0, 1]
  int max_weak_per_stage = 100;    // stumps per stage at most
  int num_negatives = 0;           // negatives per stage; 0 = as many as positives
  int min_negatives = 100;         // stop (cleanly) when fewer negative windows pass the cascade
  int max_features = 0;            // 0 = the whole feature pool; else a seeded random subset
  int num_threads = 2;             // std::thread workers (features, scanning)
  unsigned seed = 1;               // negative-window priorities and the feature subset
  double scan_scale_step = 1.25;   // bootstrapping scan: window growth between scales, > 1
  int scan_stride_px = 4;          // [px] step between windows, in the scaled image
  double vehicle_margin_px = 4.0;  // [px] vehicle boxes grow by this before windows must avoid them
};

// Every field; the message names the key ("cascade_trainer.<key>") and its range.
Status validate(const CascadeTrainerParams& params);

// An image to cut negative windows from; windows touching a vehicle box are never used.
struct NegativeImage {
  cv::Mat grey;                       // 8-bit grey
  std::vector<cv::Rect> vehicles_px;  // [px] boxes to avoid (empty for a negative-only image)
  std::string name;                   // provenance, for messages
};

struct CascadeTrainingSet {
  std::vector<cv::Mat> positives;  // 8-bit grey, exactly window_px
  std::vector<NegativeImage> negatives;
};

struct StageReport {
  int stage = 0;
  int num_weak = 0;
  int num_positives = 0;      // positives the stage trained on (accepted by the stages before)
  int num_negatives = 0;      // negatives it trained on
  double hit_rate = 0.0;      // on its positives, with the written threshold
  double false_alarm = 0.0;   // on its negatives
  long windows_scanned = 0;   // negative windows looked at while bootstrapping
  long windows_accepted = 0;  // of those, accepted by the stages before
  double seconds = 0.0;       // [s] wall time of the stage
};

struct CascadeTrainingResult {
  HaarCascade cascade;
  std::vector<StageReport> stages;         // the stages trained in this call (not the resumed ones)
  int resumed_stages = 0;                  // stages read from the work directory
  std::string stop_reason;                 // "" when num_stages were trained
  int positives_rejected_by_variance = 0;  // positives OpenCV could never accept (std-dev <= 10)
};

using ProgressFn = std::function<void(const std::string& line)>;

// Trains the cascade. With a non-empty work_dir, after every stage the cascade so far
// (cascade.xml) and the params (params.yml) are saved there, and a later call with the same
// work_dir continues after the last saved stage (num_stages and num_threads may change; any other
// key that differs is kFailedPrecondition naming it). Stops cleanly, with stop_reason, when fewer
// than min_negatives windows pass the cascade or a stage cannot reach its targets.
Result<CascadeTrainingResult> train_cascade(const CascadeTrainingSet& data, const CascadeTrainerParams& params,
                                            const std::string& work_dir = "", const ProgressFn& progress = {});

// Share of `windows` (grey, window-sized) that the cascade accepts, with the in-house evaluator.
double acceptance_rate(const CascadeEvaluator& evaluator, const std::vector<cv::Mat>& windows);

}  // namespace surround::detect
