// Vehicle detection in one camera image: one interface for every detector family (Haar-AdaBoost
// cascade, HOG-SVM) and a factory that loads a model file.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "surround/common/perception_result.hpp"
#include "surround/common/status.hpp"
#include "surround/detect/ground_gate.hpp"

namespace surround::detect {

// What to look for in one call to VehicleDetector::detect.
struct DetectOptions {
  // Only windows inside this region are searched [px]; an empty rectangle means the whole image.
  // A region that leaves the image is clipped to it. Use below_horizon() for "rows below v".
  cv::Rect search_region;
  int min_width_px = 24;         // [px] narrowest window searched (HOG-SVM: never below the model's
                                 // width outside upsample_region)
  int max_width_px = 0;          // [px] widest window searched; 0 = no limit
  double scale_factor = 1.1;     // window growth between pyramid levels, > 1
  int min_neighbors = 3;         // raw windows needed to keep a group (Haar only: OpenCV grouping); 0 = none
  double nms_iou = 0.3;          // non-maximum suppression: drop a box overlapping a better one by more
  double score_threshold = 0.0;  // keep detections with score >= this, in [0, 1]
  // HOG-SVM only: windows narrower than the model's window (down to min_width_px, at most 4x
  // upsampling) are searched inside this region [px], on upsampled copies of it, so vehicles
  // smaller than the window can be found (e.g. the band of rows near the horizon). Clipped to the
  // search region. Empty (the default) = the pyramid never upsamples. Haar cascades ignore it.
  cv::Rect upsample_region;
  // After NMS, a detection whose box lies inside the box of a larger detection by more than this
  // share of its own area is dropped (a part of a vehicle reported beside the whole vehicle; see
  // suppress_contained). In (0, 1]; 1 (the default) = off.
  double max_inside_fraction = 1.0;
  // Before NMS, a detection whose box cannot be a whole vehicle standing on the ground (too narrow
  // or too wide for its bottom row, or above the horizon; see ground_gate.hpp) is dropped, so a
  // part of a near vehicle cannot suppress the vehicle itself. Off by default (enabled = false).
  GroundGateParams ground_gate;
  // HOG-SVM only: where the search region touches the left or right image edge, every pyramid level
  // is padded (edge pixels repeated) by this share of the model's window width, so a window may reach
  // that far past the edge and a vehicle cut by the edge can still fill one; boxes are clipped to the
  // image afterwards. In [0, 1]; 0 = no window leaves the image. Haar cascades ignore it.
  double edge_pad_fraction = 0.35;  // [window widths]
};

// The region of the rows from horizon_row_px to the bottom of an image of that size.
cv::Rect below_horizon(int horizon_row_px, cv::Size image_size);

// Checks every field of the options; the message names the field and its allowed range.
Status validate(const DetectOptions& options);

class VehicleDetector {
 public:
  virtual ~VehicleDetector() = default;
  // Detections in a BGR (or grey) 8-bit image, best score first, every score in [0, 1].
  virtual Result<std::vector<ImageDetection>> detect(const cv::Mat& bgr, const DetectOptions& options) = 0;
  // Short name written into ImageDetection::detector, e.g. "haar".
  virtual std::string name() const = 0;
  // The model's window size [px] (width, height).
  virtual cv::Size window_size() const = 0;
};

// Loads a detector from a model file, by its content: a FileStorage document with a top-level
// "format" key is one of our models ("surround-hog-svm": HOG + linear SVM + Platt, see
// hog_svm_detector.hpp); anything else must be an OpenCV Haar cascade XML (old
// "opencv-haar-classifier" or the new "BOOST"/"HAAR" format). Errors: kNotFound for a missing
// file, kDataLoss for a malformed model (the message names the bad key) or a file of neither kind.
Result<std::unique_ptr<VehicleDetector>> load_detector(const std::string& model_path);

// Eq. 4.3: p(y = 1 | x) = 1 / (1 + exp(-2 H(x))), H the boosted sum (here its margin over the
// last stage threshold).
double boosted_confidence(double boosted_sum);

// Intersection over union of two boxes (0 when either is empty).
double box_iou(const ImageDetection& a, const ImageDetection& b);

// Greedy non-maximum suppression: best score first; a box is dropped when its IoU with a kept box
// exceeds max_iou. The result is sorted by descending score.
std::vector<ImageDetection> non_max_suppression(std::vector<ImageDetection> detections, double max_iou);

// Drops every detection whose box lies inside the box of a larger (by area) detection of the same
// list by more than max_inside_fraction of its own area (intersection / own area). All at once:
// the survivors do not depend on the order; the order of the survivors is kept. max_inside_fraction
// >= 1 returns the list unchanged.
std::vector<ImageDetection> suppress_contained(std::vector<ImageDetection> detections, double max_inside_fraction);

// The detector's post-processing for one score threshold: NMS-kept detections (as detect() returns
// them) with score >= score_threshold, then suppress_contained. Greedy NMS commutes with a score
// threshold, so applying this to the output of a low-threshold detect() gives exactly what
// detect() returns at score_threshold (used to sweep thresholds from one run).
std::vector<ImageDetection> at_score_threshold(const std::vector<ImageDetection>& detections, double score_threshold,
                                               double max_inside_fraction);

}  // namespace surround::detect
