// VehicleDetector on an OpenCV Haar cascade (cv::CascadeClassifier). The confidence of a window is
// Eq. 4.3 applied to its last stage's boosted sum minus that stage's threshold (the margin by which
// it passed the cascade), so every reported window scores >= 0.5.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "surround/detect/hog_svm_detector.hpp"
#include "surround/detect/vehicle_detector.hpp"

namespace surround::detect {
namespace {

// The threshold of the cascade's last stage, from either XML format; NaN when absent.
double last_stage_threshold(const cv::FileNode& root) {
  const cv::FileNode stages = root["stages"];
  if (stages.empty() || !stages.isSeq() || stages.size() == 0) return std::nan("");
  const cv::FileNode last = stages[static_cast<int>(stages.size()) - 1];
  for (const char* key : {"stageThreshold", "stage_threshold"}) {
    if (!last[key].empty() && last[key].isReal()) return static_cast<double>(last[key]);
  }
  return std::nan("");
}

class HaarCascadeDetector final : public VehicleDetector {
 public:
  HaarCascadeDetector(cv::CascadeClassifier cascade, double last_threshold)
      : cascade_(std::move(cascade)), last_threshold_(last_threshold) {}

  Result<std::vector<ImageDetection>> detect(const cv::Mat& bgr, const DetectOptions& options) override {
    SURROUND_RETURN_IF_ERROR(validate(options));
    if (bgr.empty()) return invalid_argument("detect: the image is empty");
    if (bgr.depth() != CV_8U || (bgr.channels() != 1 && bgr.channels() != 3)) {
      return invalid_argument("detect: the image must be 8-bit BGR or grey, got type " + std::to_string(bgr.type()));
    }
    const cv::Rect whole(0, 0, bgr.cols, bgr.rows);
    const cv::Rect region = options.search_region.area() > 0 ? (options.search_region & whole) : whole;
    std::vector<ImageDetection> out;
    if (region.area() == 0) return out;

    cv::Mat grey;
    if (bgr.channels() == 3) {
      cv::cvtColor(bgr(region), grey, cv::COLOR_BGR2GRAY);
    } else {
      grey = bgr(region);
    }
    const cv::Size window = window_size();
    const double aspect = static_cast<double>(window.height) / window.width;
    const int min_w = std::max(options.min_width_px, window.width);
    const cv::Size min_size(min_w, static_cast<int>(std::lround(min_w * aspect)));
    const cv::Size max_size = options.max_width_px > 0
                                  ? cv::Size(options.max_width_px, static_cast<int>(std::lround(options.max_width_px * aspect)))
                                  : cv::Size();
    std::vector<cv::Rect> boxes;
    std::vector<int> reject_levels;
    std::vector<double> level_weights;
    cascade_.detectMultiScale(grey, boxes, reject_levels, level_weights, options.scale_factor, options.min_neighbors,
                              0, min_size, max_size, /*outputRejectLevels=*/true);
    out.reserve(boxes.size());
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const double weight = i < level_weights.size() ? level_weights[i] : 0.0;
      ImageDetection d;
      d.left_px = boxes[i].x + region.x;
      d.top_px = boxes[i].y + region.y;
      d.width_px = boxes[i].width;
      d.height_px = boxes[i].height;
      d.score = boosted_confidence(weight - last_threshold_);
      d.object_class = ObjectClass::kCar;
      d.detector = name();
      if (d.score >= options.score_threshold) out.push_back(std::move(d));
    }
    out = apply_ground_gate(std::move(out), options.ground_gate, bgr.cols);
    return suppress_contained(non_max_suppression(std::move(out), options.nms_iou), options.max_inside_fraction);
  }

  std::string name() const override { return "haar"; }
  cv::Size window_size() const override { return cascade_.getOriginalWindowSize(); }

 private:
  cv::CascadeClassifier cascade_;
  double last_threshold_;
};

}  // namespace

Result<std::unique_ptr<VehicleDetector>> load_detector(const std::string& model_path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (model_path.empty()) return invalid_argument("load_detector: no model path given");
  if (!fs::is_regular_file(model_path, ec)) {
    return not_found("load_detector: no model file at '" + model_path +
                     "'; pass one of our HOG-SVM models (models/*.yml) or an OpenCV Haar cascade XML");
  }
  double last_threshold = std::nan("");
  bool has_format_tag = false;  // our own model files carry a top-level "format" string
  try {
    cv::FileStorage fs(model_path, cv::FileStorage::READ);
    if (fs.isOpened()) {
      has_format_tag = fs["format"].isString();
      if (!has_format_tag) last_threshold = last_stage_threshold(fs.getFirstTopLevelNode());
    }
  } catch (const cv::Exception&) {
    // Not XML/YAML/JSON at all: reported below.
  }
  if (!has_format_tag) {
    // A model of ours that FileStorage cannot parse (e.g. no "%YAML:1.0" line): say so, not "no cascade".
    std::ifstream in(model_path);
    std::string head(4096, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    has_format_tag = head.find("surround-hog-svm") != std::string::npos;
  }
  if (has_format_tag) {
    auto model = load_hog_svm_model(model_path);
    if (!model.ok()) return Status(model.status().code(), "load_detector: " + model.status().message());
    return create_hog_svm_detector(std::move(model).value());
  }
  cv::CascadeClassifier cascade;
  bool loaded = false;
  try {
    loaded = cascade.load(model_path);
  } catch (const cv::Exception&) {
    loaded = false;
  }
  if (!loaded || cascade.empty() || std::isnan(last_threshold)) {
    return data_loss("load_detector: '" + model_path +
                     "' is not one of our models (a YAML file with a 'format' key) and not an OpenCV Haar cascade "
                     "(an XML file with <stages> as written by opencv_traincascade or the old "
                     "opencv-haar-classifier format)");
  }
  return std::unique_ptr<VehicleDetector>(std::make_unique<HaarCascadeDetector>(std::move(cascade), last_threshold));
}

}  // namespace surround::detect
