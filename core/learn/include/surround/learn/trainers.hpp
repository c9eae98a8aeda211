// Adapters from core/detect's trainers to DetectorTrainer, so the retraining rounds and surround-al
// run every detector family the same way.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "surround/detect/cascade_trainer.hpp"
#include "surround/detect/hog_svm_detector.hpp"
#include "surround/learn/active_learning.hpp"

namespace surround::learn {

// A crop as a model window: cut to the window's aspect around its centre, 8-bit grey, resized to
// the window (INTER_AREA).
cv::Mat crop_to_window(const cv::Mat& crop, cv::Size window);

struct HaarTrainerOptions {
  detect::CascadeTrainerParams cascade;  // Table 4.8 defaults; surround-al shortens them for speed
  // Negative samples are images the cascade trainer scans for windows; each is scaled (keeping its
  // aspect) so its shorter side is at least this many windows, so a queried false positive of any
  // size gives windows at the detector's scales.
  double negative_min_windows = 2.0;  // [window sizes] >= 1
  std::string model_path;             // where each trained cascade XML is written; "" = a temporary file
  Status validate() const;            // names the bad key
};

// Haar-AdaBoost cascade (detect::train_cascade): positives resized to the window, negatives
// scanned. The detector is cv::CascadeClassifier on the written XML (as load_detector); it is also a
// WindowScorer: Eq. 4.3 on the margin of the last stage a window reached, so windows the cascade
// rejects score below 0.5 and query by confidence sees both sides of the boundary.
std::unique_ptr<DetectorTrainer> create_haar_trainer(HaarTrainerOptions options);

struct HogTrainerOptions {
  detect::HogParams hog;           // Table 4.4: 96x72 window, 4 orientations, 8x8 cells
  detect::LinearSvmOptions svm;    // linear kernel, C
  // Platt's sigmoid (Eq. 4.4) is fitted on every holdout_every-th sample, held out from a first SVM;
  // the final SVM is then trained on all samples and keeps that sigmoid.
  int holdout_every = 5;           // >= 2
  Status validate() const;         // names the bad key
};

// HOG + linear SVM + Platt (detect::hog_svm_detector): descriptors of the crops as they are
// (hog_descriptor resizes to the window). The detector is detect::create_hog_svm_detector; it is also
// a WindowScorer: Eq. 4.4 on the SVM decision value of one window.
std::unique_ptr<DetectorTrainer> create_hog_trainer(HogTrainerOptions options);

}  // namespace surround::learn
