#include <opencv2/core.hpp>
#include <sstream>

#include "surround/detect/platt.hpp"
#include "surround/learn/trainers.hpp"

namespace surround::learn {

Status HogTrainerOptions::validate() const {
  SURROUND_RETURN_IF_ERROR(detect::validate(hog));
  SURROUND_RETURN_IF_ERROR(detect::validate(svm));
  if (holdout_every < 2 || holdout_every > 1000) {
    std::ostringstream m;
    m << "hog.holdout_every = " << holdout_every << " is out of range; it must be in [2, 1000]";
    return invalid_argument(m.str());
  }
  return {};
}

namespace {

class ScoredHog : public detect::VehicleDetector, public WindowScorer {
 public:
  explicit ScoredHog(detect::HogSvmModel model) : model_(model), detector_(detect::create_hog_svm_detector(std::move(model))) {}

  Result<std::vector<ImageDetection>> detect(const cv::Mat& bgr, const detect::DetectOptions& options) override {
    return detector_->detect(bgr, options);
  }
  std::string name() const override { return detector_->name(); }
  cv::Size window_size() const override { return model_.hog.window_px; }

  double window_confidence(const cv::Mat& window) const override {
    auto x = detect::hog_descriptor(window, model_.hog);
    if (!x.ok()) return 0.0;
    return model_.platt.probability(model_.svm.decision_value(x->data()));  // Eq. 4.4
  }

 private:
  detect::HogSvmModel model_;
  std::unique_ptr<detect::VehicleDetector> detector_;
};

class HogTrainer : public DetectorTrainer {
 public:
  explicit HogTrainer(HogTrainerOptions o) : o_(std::move(o)) {}

  Result<std::unique_ptr<detect::VehicleDetector>> train(const std::vector<Sample>& samples) override {
    SURROUND_RETURN_IF_ERROR(o_.validate());
    const int d = detect::hog_descriptor_size(o_.hog);
    std::vector<int> rows;
    for (int i = 0; i < int(samples.size()); ++i) {
      if (!samples[i].crop.empty()) rows.push_back(i);
    }
    cv::Mat x(int(rows.size()), d, CV_32F);
    std::vector<int> labels(rows.size());
    std::vector<Status> errors(rows.size());
    cv::parallel_for_(cv::Range(0, int(rows.size())), [&](const cv::Range& r) {
      for (int k = r.start; k < r.end; ++k) {
        auto v = detect::hog_descriptor(samples[rows[k]].crop, o_.hog);
        if (!v.ok()) {
          errors[k] = v.status();
          continue;
        }
        std::copy(v->begin(), v->end(), x.ptr<float>(k));
      }
    });
    for (const auto& e : errors) SURROUND_RETURN_IF_ERROR(e);
    int pos = 0;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      labels[k] = samples[rows[k]].label == Label::kPositive ? 1 : -1;
      pos += labels[k] == 1;
    }
    if (pos == 0 || pos == int(rows.size())) return invalid_argument("hog trainer needs positives and negatives");
    // Platt's sigmoid on held-out decision values.
    cv::Mat x_fit, x_out;
    std::vector<int> y_fit, y_out;
    for (int k = 0; k < x.rows; ++k) {
      const bool out = k % o_.holdout_every == o_.holdout_every - 1;
      (out ? x_out : x_fit).push_back(x.row(k));
      (out ? y_out : y_fit).push_back(labels[k]);
    }
    detect::HogSvmModel model;
    model.hog = o_.hog;
    detect::PlattSigmoid platt;
    bool fitted = false;
    if (!x_out.empty() && !x_fit.empty()) {
      auto first = detect::train_linear_svm(x_fit, y_fit, o_.svm);
      if (first.ok()) {
        std::vector<double> f(std::size_t(x_out.rows));
        for (int k = 0; k < x_out.rows; ++k) f[std::size_t(k)] = first->decision_value(x_out.ptr<float>(k));
        auto p = detect::fit_platt(f, y_out);
        if (p.ok()) {
          platt = *p;
          fitted = true;
        }
      }
    }
    auto svm = detect::train_linear_svm(x, labels, o_.svm);
    if (!svm.ok()) return svm.status();
    model.svm = std::move(*svm);
    if (!fitted) {  // a held-out part without both classes: fit on the training values instead
      std::vector<double> f(std::size_t(x.rows));
      for (int k = 0; k < x.rows; ++k) f[std::size_t(k)] = model.svm.decision_value(x.ptr<float>(k));
      auto p = detect::fit_platt(f, labels);
      if (!p.ok()) return p.status();
      platt = *p;
    }
    model.platt = platt;
    model.provenance = "core/learn hog trainer, " + std::to_string(rows.size()) + " samples";
    return std::unique_ptr<detect::VehicleDetector>(new ScoredHog(std::move(model)));
  }

  std::string family() const override { return "hog"; }

 private:
  HogTrainerOptions o_;
};

}  // namespace

std::unique_ptr<DetectorTrainer> create_hog_trainer(HogTrainerOptions options) {
  return std::make_unique<HogTrainer>(std::move(options));
}

}  // namespace surround::learn
