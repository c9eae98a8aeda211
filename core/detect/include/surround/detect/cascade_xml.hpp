// A boosted Haar cascade of decision stumps in OpenCV's cascade XML (stageType BOOST, featureType
// HAAR, untilted features, maxDepth 1), the format cv::CascadeClassifier loads (the one
// opencv_traincascade wrote before OpenCV 4 dropped it): writing, reading back (our own files, for
// resuming a training), and an in-house evaluator that decides exactly as cv::CascadeClassifier.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "surround/common/status.hpp"
#include "surround/detect/adaboost.hpp"
#include "surround/detect/haar_features.hpp"
#include "surround/detect/integral_image.hpp"

namespace surround::detect {

struct CascadeStage {
  std::vector<Stump> stumps;  // Stump::feature indexes HaarCascade::features
  float threshold = 0.0f;     // as written; OpenCV decides with threshold - 1e-5 (see effective_threshold)
  // OpenCV's THRESHOLD_EPS, applied in float arithmetic when it loads a stage.
  float effective_threshold() const { return threshold - 1e-5f; }
};

struct HaarCascade {
  cv::Size window_px{24, 18};  // [px] (width, height)
  BoostType boost_type = BoostType::kGentle;
  double min_hit_rate = 0.995;  // training parameters, recorded in <stageParams>
  double max_false_alarm = 0.5;
  double weight_trim_rate = 0.95;
  int max_weak_count = 100;
  std::vector<HaarFeature> features;
  std::vector<CascadeStage> stages;
};

// Writes the cascade (floats with 9 significant digits, so they read back bit-exact). Errors:
// kInvalidArgument for a stump naming a missing feature, kUnavailable when the file cannot be written.
Status write_cascade_xml(const HaarCascade& cascade, const std::string& path);

// Reads a new-format HAAR stump cascade (as written above). kNotFound for a missing file, kDataLoss
// for anything else (old format, trees deeper than stumps, tilted features), naming what is wrong.
Result<HaarCascade> read_cascade_xml(const std::string& path);

// Evaluates a cascade on windows of an integral image at scale 1, in cv::CascadeClassifier's
// arithmetic: variance rejection, float feature values, stage sums in double, `sum < threshold`
// rejects. Eq. 4.3 on `last_margin` gives the detector's confidence.
class CascadeEvaluator {
 public:
  explicit CascadeEvaluator(HaarCascade cascade);

  struct Decision {
    bool accepted = false;     // passed the variance test and every stage
    bool variance_ok = false;  // OpenCV's low-contrast test (std-dev > 10 grey levels)
    int stages_passed = 0;
    double last_sum = 0.0;     // boosted sum of the last stage evaluated (Eq. 4.2)
    double last_margin = 0.0;  // last_sum minus that stage's effective threshold
  };

  // The window of cascade().window_px with its top-left corner at origin (must lie inside ii).
  Decision evaluate(const IntegralImage& ii, cv::Point origin_px) const;
  // The same for the first `num_stages` stages only (a partial cascade).
  Decision evaluate(const IntegralImage& ii, cv::Point origin_px, int num_stages) const;

  const HaarCascade& cascade() const { return cascade_; }

 private:
  HaarCascade cascade_;
};

}  // namespace surround::detect
