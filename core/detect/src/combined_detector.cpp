#include "surround/detect/combined_detector.hpp"

#include <algorithm>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace surround::detect {
namespace {

class CombinedDetector final : public VehicleDetector {
 public:
  CombinedDetector(std::unique_ptr<VehicleDetector> big, std::unique_ptr<VehicleDetector> small, CombinedDetectorParams p)
      : big_(std::move(big)), small_(std::move(small)), params_(p) {
    if (params_.small_max_width_px == 0) params_.small_max_width_px = big_->window_size().width - 1;
  }

  Result<std::vector<ImageDetection>> detect(const cv::Mat& bgr, const DetectOptions& options) override {
    SURROUND_RETURN_IF_ERROR(validate(options));
    DetectOptions big_options = options;
    big_options.max_inside_fraction = 1.0;
    auto found = big_->detect(bgr, big_options);
    if (!found.ok()) return found.status();
    std::vector<ImageDetection> all = std::move(*found);

    DetectOptions small_options = options;
    small_options.max_inside_fraction = 1.0;
    small_options.score_threshold = std::max(options.score_threshold, params_.small_min_score);
    small_options.upsample_region = cv::Rect();
    if (params_.small_ground_gate == CombinedDetectorParams::SmallGate::kOff) small_options.ground_gate.enabled = false;
    if (params_.small_ground_gate == CombinedDetectorParams::SmallGate::kHorizonOnly) small_options.ground_gate.horizon_only = true;
    small_options.max_width_px = options.max_width_px > 0 ? std::min(options.max_width_px, params_.small_max_width_px)
                                                          : params_.small_max_width_px;
    const cv::Rect whole(0, 0, bgr.cols, bgr.rows);
    cv::Rect region = options.search_region.area() > 0 ? (options.search_region & whole) : whole;
    if (params_.small_region.height > 0) {
      region &= cv::Rect(0, params_.small_region.y, bgr.cols, params_.small_region.height);
    }
    if (params_.small_max_x_px > 0) region &= cv::Rect(0, 0, params_.small_max_x_px, bgr.rows);
    // A small model that cannot run here (region too small, or min_width_px above its limit) adds nothing.
    if (region.area() > 0 && small_options.min_width_px <= small_options.max_width_px) {
      small_options.search_region = region;
      auto small_found = small_->detect(bgr, small_options);
      if (!small_found.ok()) return small_found.status();
      all.insert(all.end(), small_found->begin(), small_found->end());
    }
    return suppress_contained(non_max_suppression(std::move(all), options.nms_iou), options.max_inside_fraction);
  }

  std::string name() const override { return big_->name() + "+" + small_->name(); }
  cv::Size window_size() const override { return big_->window_size(); }

 private:
  std::unique_ptr<VehicleDetector> big_, small_;
  CombinedDetectorParams params_;
};

}  // namespace

Status validate(const CombinedDetectorParams& p, cv::Size big_window_px, cv::Size small_window_px) {
  if (p.small_max_width_px < 0 || (p.small_max_width_px > 0 && p.small_max_width_px < small_window_px.width)) {
    std::ostringstream m;
    m << "CombinedDetectorParams.small_max_width_px = " << p.small_max_width_px
      << " is out of range; it must be 0 (= the big model's window width - 1, " << big_window_px.width - 1
      << " px) or >= the small model's window width (" << small_window_px.width << " px)";
    return invalid_argument(m.str());
  }
  if (p.small_max_width_px == 0 && big_window_px.width - 1 < small_window_px.width) {
    std::ostringstream m;
    m << "CombinedDetectorParams.small_max_width_px = 0 means " << big_window_px.width - 1
      << " px, narrower than the small model's " << small_window_px.width
      << " px window: the small model's window must be narrower than the big one's";
    return invalid_argument(m.str());
  }
  if (!(p.small_min_score >= 0.0 && p.small_min_score <= 1.0)) {
    std::ostringstream m;
    m << "CombinedDetectorParams.small_min_score = " << p.small_min_score << " is out of range; it must be in [0, 1]";
    return invalid_argument(m.str());
  }
  if (p.small_region.y < 0 || p.small_region.height < 0) {
    std::ostringstream m;
    m << "CombinedDetectorParams.small_region rows must have y >= 0 and height >= 0 (empty = the whole search "
         "region), got y "
      << p.small_region.y << ", height " << p.small_region.height;
    return invalid_argument(m.str());
  }
  if (p.small_max_x_px < 0) {
    std::ostringstream m;
    m << "CombinedDetectorParams.small_max_x_px = " << p.small_max_x_px
      << " is out of range; it must be >= 0 (0 = every column)";
    return invalid_argument(m.str());
  }
  return {};
}

Result<std::unique_ptr<VehicleDetector>> create_combined_detector(std::unique_ptr<VehicleDetector> big,
                                                                   std::unique_ptr<VehicleDetector> small,
                                                                   const CombinedDetectorParams& params) {
  if (!big || !small) return invalid_argument("create_combined_detector: the big and the small detector must both be given");
  SURROUND_RETURN_IF_ERROR(validate(params, big->window_size(), small->window_size()));
  return std::unique_ptr<VehicleDetector>(std::make_unique<CombinedDetector>(std::move(big), std::move(small), params));
}

}  // namespace surround::detect
