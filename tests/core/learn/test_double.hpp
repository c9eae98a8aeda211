// Test doubles for the active-learning tests: tiny synthetic crops and frames, and a nearest-mean
// "detector family" with a trainer. Not product code.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "surround/learn/active_learning.hpp"

namespace surround::learn::testing {

constexpr int kCrop = 16;  // [px] synthetic crop side

// A "vehicle": a bright block over a dark bumper band; a "background": a flat grey level. Both
// with heavy pixel noise, and a share of hard backgrounds that carry half the vehicle pattern.
inline cv::Mat synthetic_crop(bool vehicle, std::mt19937_64& rng, double noise = 60.0) {
  std::normal_distribution<double> n(0.0, noise);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  cv::Mat crop(kCrop, kCrop, CV_8UC3);
  const bool hard = !vehicle && u(rng) < 0.3;
  const double base = 60 + 100 * u(rng);
  for (int y = 0; y < kCrop; ++y) {
    for (int x = 0; x < kCrop; ++x) {
      double v = base;
      if (vehicle || hard) {
        const bool body = y >= 3 && y < 10 && x >= 2 && x < 14;
        const bool bumper = y >= 11 && y < 14 && x >= 2 && x < 14;
        if (body) v = vehicle ? 220 : 200;
        if (bumper && vehicle) v = 20;
      }
      const auto px = static_cast<unsigned char>(std::clamp(v + n(rng), 0.0, 255.0));
      crop.at<cv::Vec3b>(y, x) = {px, px, px};
    }
  }
  return crop;
}

inline std::vector<Sample> synthetic_samples(int positives, int negatives, std::mt19937_64& rng,
                                             const std::string& prefix = "crop") {
  std::vector<Sample> out;
  for (int i = 0; i < positives + negatives; ++i) {
    Sample s;
    s.label = i < positives ? Label::kPositive : Label::kNegative;
    s.crop = synthetic_crop(s.label == Label::kPositive, rng);
    s.provenance.file = prefix + "/" + std::to_string(i) + ".png";
    s.provenance.box = cv::Rect2d(0, 0, kCrop, kCrop);
    out.push_back(std::move(s));
  }
  return out;
}

// A frame of background noise with vehicles pasted at the returned boxes.
inline cv::Mat synthetic_frame(int vehicles, std::mt19937_64& rng, std::vector<detect::TruthBox>& truth) {
  cv::Mat frame(64, 128, CV_8UC3);
  std::normal_distribution<double> n(110.0, 40.0);
  for (int y = 0; y < frame.rows; ++y) {
    for (int x = 0; x < frame.cols; ++x) {
      const auto px = static_cast<unsigned char>(std::clamp(n(rng), 0.0, 255.0));
      frame.at<cv::Vec3b>(y, x) = {px, px, px};
    }
  }
  for (int v = 0; v < vehicles; ++v) {
    const int x = 4 + v * 40, y = 8 + (v % 2) * 24;
    synthetic_crop(true, rng).copyTo(frame(cv::Rect(x, y, kCrop, kCrop)));
    truth.push_back({double(x), double(y), double(kCrop), double(kCrop), true});
  }
  return frame;
}

// Nearest class mean on 8x8 grey thumbnails; p = logistic(d_neg - d_pos), both distances per pixel.
class NearestMeanDetector : public detect::VehicleDetector, public WindowScorer {
 public:
  NearestMeanDetector(cv::Mat pos_mean, cv::Mat neg_mean) : pos_(std::move(pos_mean)), neg_(std::move(neg_mean)) {}

  static cv::Mat thumbnail(const cv::Mat& window) {
    cv::Mat grey, small, f;
    if (window.channels() == 3) cv::cvtColor(window, grey, cv::COLOR_BGR2GRAY);
    else grey = window;
    cv::resize(grey, small, {8, 8}, 0, 0, cv::INTER_AREA);
    small.convertTo(f, CV_64F, 1.0 / 255.0);
    return f;
  }

  double window_confidence(const cv::Mat& window) const override {
    const cv::Mat t = thumbnail(window);
    const double dp = cv::norm(t, pos_, cv::NORM_L2SQR) / 64.0, dn = cv::norm(t, neg_, cv::NORM_L2SQR) / 64.0;
    return 1.0 / (1.0 + std::exp(-20.0 * (dn - dp)));
  }

  Result<std::vector<ImageDetection>> detect(const cv::Mat& bgr, const detect::DetectOptions& o) override {
    std::vector<ImageDetection> found;
    for (int y = 0; y + kCrop <= bgr.rows; y += 2) {
      for (int x = 0; x + kCrop <= bgr.cols; x += 2) {
        const double p = window_confidence(bgr(cv::Rect(x, y, kCrop, kCrop)));
        if (p >= 0.5 && p >= o.score_threshold) {
          ImageDetection d;
          d.left_px = x;
          d.top_px = y;
          d.width_px = kCrop;
          d.height_px = kCrop;
          d.score = p;
          d.detector = "nearest-mean";
          found.push_back(d);
        }
      }
    }
    return detect::non_max_suppression(std::move(found), o.nms_iou);
  }
  std::string name() const override { return "nearest-mean"; }
  cv::Size window_size() const override { return {kCrop, kCrop}; }

 private:
  cv::Mat pos_, neg_;
};

class NearestMeanTrainer : public DetectorTrainer {
 public:
  Result<std::unique_ptr<detect::VehicleDetector>> train(const std::vector<Sample>& samples) override {
    cv::Mat pos = cv::Mat::zeros(8, 8, CV_64F), neg = cv::Mat::zeros(8, 8, CV_64F);
    int np = 0, nn = 0;
    for (const auto& s : samples) {
      const cv::Mat t = NearestMeanDetector::thumbnail(s.crop);
      if (s.label == Label::kPositive) { pos += t; ++np; } else { neg += t; ++nn; }
    }
    if (np == 0 || nn == 0) return invalid_argument("nearest-mean trainer needs both classes");
    ++trainings;
    return std::unique_ptr<detect::VehicleDetector>(new NearestMeanDetector(pos / np, neg / nn));
  }
  std::string family() const override { return "nearest-mean"; }
  int trainings = 0;
};

// Share of samples the detector's window confidence gets wrong (p >= 0.5 is "vehicle").
inline double validation_error(detect::VehicleDetector& detector, const std::vector<Sample>& samples) {
  int wrong = 0;
  for (const auto& s : samples) {
    const double p = *window_confidence(detector, s.crop);
    wrong += (p >= 0.5) != (s.label == Label::kPositive);
  }
  return double(wrong) / double(samples.size());
}

}  // namespace surround::learn::testing
