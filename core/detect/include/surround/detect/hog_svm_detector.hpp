// HOG features + a linear SVM + Platt's sigmoid: the seed's HOG-SVM vehicle detector (Table 4.4:
// 96x72 window, 4 orientations, 8x8 cells, linear kernel; Eq. 4.1-4.2 decision value, Eq. 4.4
// probability). Our own HOG (not cv::HOGDescriptor) so that a frame's features are computed once
// per pyramid level and every window is scored from that one feature map with the exact code that
// made the training descriptors; our own linear SVM solver (dual coordinate descent, as LIBLINEAR)
// because cv::ml::SVM's SMO is slow on tens of thousands of samples and is not seeded.
//
// Model file: OpenCV FileStorage YAML with format "surround-hog-svm", loaded by load_detector().
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "surround/common/status.hpp"
#include "surround/detect/platt.hpp"
#include "surround/detect/vehicle_detector.hpp"

namespace surround::detect {

// Dalal-Triggs style HOG on the grey image: [-1 0 1] gradients, unsigned orientation (0-180 deg)
// voted into orientation_bins with linear interpolation between the two nearest bins, cells of
// cell_size_px summed without spatial weighting, blocks of 2x2 cells with a stride of one cell,
// L2-Hys normalised (clipped at block_clip).
struct HogParams {
  cv::Size window_px{96, 72};  // [px] detection window (width, height), multiples of cell_size_px
  int cell_size_px = 8;        // [px] square cell side
  int block_cells = 2;         // cells per block side
  int orientation_bins = 4;    // bins over 0-180 deg
  double block_clip = 0.2;     // L2-Hys clip of the normalised block vector
};

Status validate(const HogParams& params);

// Length of one window's descriptor (1408 for the defaults: 11 x 8 blocks x 16).
int hog_descriptor_size(const HogParams& params);

// The descriptor of one crop (8-bit grey or BGR), resized to window_px first (bilinear).
Result<std::vector<float>> hog_descriptor(const cv::Mat& crop, const HogParams& params);

// The linear SVM of Eq. 4.2: H(x) = w . x + bias.
struct LinearSvm {
  std::vector<float> weights;  // one per descriptor element
  double bias = 0;
  double decision_value(const float* x) const;
};

struct LinearSvmOptions {
  double c = 0.01;              // soft-margin cost C (hinge loss), > 0
  double positive_weight = 1.0; // C of the positives = c * positive_weight (class imbalance), > 0
  int max_epochs = 300;         // passes over the data
  double tolerance = 0.05;      // stop when the projected-gradient spread falls below this
  unsigned seed = 1;            // order of the coordinate passes
};

Status validate(const LinearSvmOptions& options);

// L1-loss (hinge) linear SVM by dual coordinate descent (Hsieh et al. 2008), bias as a constant
// feature 1. features: one CV_32F row per sample; labels +1 / -1. Deterministic given the seed.
Result<LinearSvm> train_linear_svm(const cv::Mat& features, const std::vector<int>& labels,
                                   const LinearSvmOptions& options = {});

// Detection box from window: left = x + left * w, top = y + top * h, width = width * w,
// height = height * h (fractions of the window, fitted by the trainer on training frames).
struct BoxCalibration {
  double left = 0, top = 0, width = 1, height = 1;  // [window widths / heights]
};

// The detection box of a window: the calibration applied, clipped to the image (empty if outside).
cv::Rect2d calibrated_box(const cv::Rect2d& window_px, const BoxCalibration& calibration, cv::Size image_size);

// One linear template of a view mixture (deformable-parts-model style "components": one linear
// model per viewpoint on the same HOG): its SVM and the Platt sigmoid fitted on its own scores.
struct HogSvmComponent {
  LinearSvm svm;
  PlattSigmoid platt;  // Eq. 4.4 on svm.decision_value
};

struct HogSvmModel {
  HogParams hog;
  LinearSvm svm;
  PlattSigmoid platt;     // Eq. 4.4 on svm.decision_value
  BoxCalibration box;
  std::string provenance; // free text: data and command that produced the model
  // Components 2..K of a view mixture, on the same HOG and box calibration; empty (the default) =
  // one linear model, as every version-1 file. With components, a window's probability is the max
  // over (svm, platt) and these of platt_k(svm_k(x)); its decision value is the best component's.
  std::vector<HogSvmComponent> extra_components;
};

// The number of linear templates: 1 + extra_components.size().
int component_count(const HogSvmModel& model);

// The probability of one descriptor (hog_descriptor_size floats): the max over the model's
// components of Platt(SVM(x)); for a one-component model platt.probability(svm.decision_value(x)).
// best_component, when given, receives the index of the component that gave it (0 = svm/platt).
double descriptor_probability(const HogSvmModel& model, const float* descriptor, int* best_component = nullptr);

// Writes the model as YAML (format "surround-hog-svm"): version 1 (unchanged layout) for a
// one-component model, version 2 for a view mixture (header keys as version 1, then a sequence
// "components" of maps with bias, weights, platt_a, platt_b). Errors: kInvalidArgument for an
// inconsistent model, kDataLoss when the file cannot be written.
Status save_hog_svm_model(const HogSvmModel& model, const std::string& path);

// Reads a model written by save_hog_svm_model (version 1 or 2). Errors name the missing or bad key
// (kDataLoss; in version 2, e.g. "components[1].weights") or the missing file (kNotFound).
Result<HogSvmModel> load_hog_svm_model(const std::string& path);

// True when the file is a FileStorage document whose "format" is "surround-hog-svm".
bool is_hog_svm_model_file(const std::string& path);

// One scored window before box calibration and NMS.
struct ScoredWindow {
  cv::Rect2d window_px;     // [px] in the image
  double decision_value = 0;
  double probability = 0;   // Platt, Eq. 4.4
};

// Every window of the multi-scale scan (see DetectOptions: search region, min/max width, scale
// factor, upsample region) whose probability is >= min_probability. Window widths from
// max(min_width_px, model width) up, plus, when DetectOptions::upsample_region is set, the widths
// model width / scale_factor^k down to min_width_px on upsampled copies of that region (bilinear;
// kInvalidArgument naming min_width_px if that needs more than 4x). Features once per pyramid level, levels in
// parallel (cv::parallel_for_). Windows step one cell on every level. Where the region touches the
// left or right image edge, windows may reach DetectOptions::edge_pad_fraction (default 35 %) of the
// window width past it (edge pixels repeated), so a vehicle cut by the image edge can still be found.
Result<std::vector<ScoredWindow>> scan_windows(const HogSvmModel& model, const cv::Mat& image,
                                               const DetectOptions& options, double min_probability);

// A VehicleDetector on the model: scan_windows with min_probability = max(score_threshold, 0.01),
// box calibration, greedy NMS (DetectOptions::nms_iou); score = Platt probability; name "hog-svm".
// DetectOptions::min_neighbors is not used (Haar grouping only).
std::unique_ptr<VehicleDetector> create_hog_svm_detector(HogSvmModel model);

}  // namespace surround::detect
