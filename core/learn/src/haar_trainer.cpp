#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <unistd.h>

#include "surround/detect/cascade_xml.hpp"
#include "surround/detect/integral_image.hpp"
#include "surround/detect/vehicle_detector.hpp"
#include "surround/learn/trainers.hpp"

namespace surround::learn {

namespace fs = std::filesystem;

cv::Mat crop_to_window(const cv::Mat& crop, cv::Size window) {
  cv::Mat grey;
  if (crop.channels() == 3) cv::cvtColor(crop, grey, cv::COLOR_BGR2GRAY);
  else if (crop.channels() == 4) cv::cvtColor(crop, grey, cv::COLOR_BGRA2GRAY);
  else grey = crop;
  const double aspect = double(window.width) / window.height;
  cv::Rect r(0, 0, grey.cols, grey.rows);
  if (double(grey.cols) / grey.rows > aspect) {
    r.width = std::max(1, int(std::lround(grey.rows * aspect)));
    r.x = (grey.cols - r.width) / 2;
  } else {
    r.height = std::max(1, int(std::lround(grey.cols / aspect)));
    r.y = (grey.rows - r.height) / 2;
  }
  cv::Mat out;
  cv::resize(grey(r), out, window, 0, 0, cv::INTER_AREA);
  return out;
}

Status HaarTrainerOptions::validate() const {
  SURROUND_RETURN_IF_ERROR(detect::validate(cascade));
  if (!(negative_min_windows >= 1.0 && negative_min_windows <= 100.0)) {
    std::ostringstream m;
    m << "haar.negative_min_windows = " << negative_min_windows << " is out of range; it must be in [1, 100]";
    return invalid_argument(m.str());
  }
  return {};
}

namespace {

// cv::CascadeClassifier for detect(), our evaluator for the confidence of single windows.
class ScoredCascade : public detect::VehicleDetector, public WindowScorer {
 public:
  ScoredCascade(std::unique_ptr<detect::VehicleDetector> opencv, detect::HaarCascade cascade)
      : opencv_(std::move(opencv)), evaluator_(std::move(cascade)) {}

  Result<std::vector<ImageDetection>> detect(const cv::Mat& bgr, const detect::DetectOptions& options) override {
    return opencv_->detect(bgr, options);
  }
  std::string name() const override { return opencv_->name(); }
  cv::Size window_size() const override { return evaluator_.cascade().window_px; }

  double window_confidence(const cv::Mat& window) const override {
    const cv::Mat w = crop_to_window(window, evaluator_.cascade().window_px);
    auto ii = detect::IntegralImage::compute(w);
    if (!ii.ok()) return 0.0;
    const auto d = evaluator_.evaluate(*ii, {0, 0});
    if (!d.variance_ok) return 0.0;  // OpenCV never accepts a flat window
    return detect::boosted_confidence(d.last_margin);  // Eq. 4.3
  }

 private:
  std::unique_ptr<detect::VehicleDetector> opencv_;
  detect::CascadeEvaluator evaluator_;
};

class HaarTrainer : public DetectorTrainer {
 public:
  explicit HaarTrainer(HaarTrainerOptions o) : o_(std::move(o)) {}

  Result<std::unique_ptr<detect::VehicleDetector>> train(const std::vector<Sample>& samples) override {
    SURROUND_RETURN_IF_ERROR(o_.validate());
    const cv::Size win = o_.cascade.window_px;
    detect::CascadeTrainingSet data;
    for (const auto& s : samples) {
      if (s.crop.empty()) continue;
      if (s.label == Label::kPositive) {
        data.positives.push_back(crop_to_window(s.crop, win));
        continue;
      }
      detect::NegativeImage n;
      cv::Mat grey = crop_to_window(s.crop, cv::Size(s.crop.cols, s.crop.rows));  // grey, same size
      const double need = o_.negative_min_windows * std::max(double(win.width) / grey.cols, double(win.height) / grey.rows);
      if (need > 1.0) cv::resize(grey, grey, cv::Size(), need, need, cv::INTER_LINEAR);
      n.grey = grey;
      n.name = s.provenance.file;
      data.negatives.push_back(std::move(n));
    }
    if (data.positives.empty() || data.negatives.empty()) {
      return invalid_argument("haar trainer needs positives and negatives (got " + std::to_string(data.positives.size()) +
                              " and " + std::to_string(data.negatives.size()) + ")");
    }
    detect::CascadeTrainerParams params = o_.cascade;
    // A stage asks for as many negative windows as positives; with small sets the default floor of
    // 100 would stop the training before its first stage.
    params.min_negatives = std::min(params.min_negatives, std::max(1, int(data.positives.size()) / 2));
    auto trained = detect::train_cascade(data, params);
    if (!trained.ok()) return trained.status();
    if (trained->cascade.stages.empty()) return failed_precondition("haar trainer: no stage trained (" + trained->stop_reason + ")");
    static std::atomic<int> counter{0};
    const std::string path = o_.model_path.empty()
                                 ? (fs::temp_directory_path() / ("surround_learn_haar_" + std::to_string(::getpid()) + "_" +
                                                                 std::to_string(counter++) + ".xml"))
                                       .string()
                                 : o_.model_path;
    SURROUND_RETURN_IF_ERROR(detect::write_cascade_xml(trained->cascade, path));
    auto opencv = detect::load_detector(path);
    if (o_.model_path.empty()) fs::remove(path);
    if (!opencv.ok()) return opencv.status();
    return std::unique_ptr<detect::VehicleDetector>(new ScoredCascade(std::move(*opencv), std::move(trained->cascade)));
  }

  std::string family() const override { return "haar"; }

 private:
  HaarTrainerOptions o_;
};

}  // namespace

std::unique_ptr<DetectorTrainer> create_haar_trainer(HaarTrainerOptions options) {
  return std::make_unique<HaarTrainer>(std::move(options));
}

}  // namespace surround::learn
