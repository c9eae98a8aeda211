#include "surround/detect/vehicle_detector.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace surround::detect {

cv::Rect below_horizon(int horizon_row_px, cv::Size image_size) {
  const int top = std::clamp(horizon_row_px, 0, image_size.height);
  return {0, top, image_size.width, image_size.height - top};
}

Status validate(const DetectOptions& o) {
  auto bad = [](const std::string& key, const std::string& range, double value) {
    std::ostringstream m;
    m << "DetectOptions." << key << " = " << value << " is out of range; it must be " << range;
    return invalid_argument(m.str());
  };
  if (o.search_region.width < 0 || o.search_region.height < 0) {
    return bad("search_region", "a rectangle with width >= 0 and height >= 0",
               std::min(o.search_region.width, o.search_region.height));
  }
  if (o.min_width_px < 1) return bad("min_width_px", ">= 1", o.min_width_px);
  if (o.upsample_region.width < 0 || o.upsample_region.height < 0 || o.upsample_region.x < 0 ||
      o.upsample_region.y < 0) {
    return bad("upsample_region", "a rectangle with x, y, width, height >= 0 (empty = no upsampling)",
               std::min({o.upsample_region.x, o.upsample_region.y, o.upsample_region.width, o.upsample_region.height}));
  }
  if (o.max_width_px < 0) return bad("max_width_px", ">= 0 (0 = no limit)", o.max_width_px);
  if (o.max_width_px > 0 && o.max_width_px < o.min_width_px) {
    return bad("max_width_px", ">= min_width_px (" + std::to_string(o.min_width_px) + ") or 0", o.max_width_px);
  }
  if (!(o.scale_factor > 1.0 && o.scale_factor <= 4.0)) return bad("scale_factor", "in (1, 4]", o.scale_factor);
  if (o.min_neighbors < 0) return bad("min_neighbors", ">= 0", o.min_neighbors);
  if (!(o.nms_iou >= 0.0 && o.nms_iou <= 1.0)) return bad("nms_iou", "in [0, 1]", o.nms_iou);
  if (!(o.score_threshold >= 0.0 && o.score_threshold <= 1.0)) {
    return bad("score_threshold", "in [0, 1]", o.score_threshold);
  }
  if (!(o.max_inside_fraction > 0.0 && o.max_inside_fraction <= 1.0)) {
    return bad("max_inside_fraction", "in (0, 1] (1 = off)", o.max_inside_fraction);
  }
  if (!(o.edge_pad_fraction >= 0.0 && o.edge_pad_fraction <= 1.0)) {
    return bad("edge_pad_fraction", "in [0, 1] (0 = no padding)", o.edge_pad_fraction);
  }
  if (const Status st = validate(o.ground_gate); !st.ok()) return invalid_argument("DetectOptions." + st.message());
  return {};
}

double boosted_confidence(double boosted_sum) {
  // Eq. 4.3 of the seed; written with exp of a non-positive argument so it cannot overflow.
  const double z = 2.0 * boosted_sum;
  if (z >= 0) return 1.0 / (1.0 + std::exp(-z));
  const double e = std::exp(z);
  return e / (1.0 + e);
}

double box_iou(const ImageDetection& a, const ImageDetection& b) {
  if (a.width_px <= 0 || a.height_px <= 0 || b.width_px <= 0 || b.height_px <= 0) return 0.0;
  const double ix = std::min(a.left_px + a.width_px, b.left_px + b.width_px) - std::max(a.left_px, b.left_px);
  const double iy = std::min(a.top_px + a.height_px, b.top_px + b.height_px) - std::max(a.top_px, b.top_px);
  if (ix <= 0 || iy <= 0) return 0.0;
  const double inter = ix * iy;
  return inter / (a.width_px * a.height_px + b.width_px * b.height_px - inter);
}

std::vector<ImageDetection> non_max_suppression(std::vector<ImageDetection> detections, double max_iou) {
  std::stable_sort(detections.begin(), detections.end(),
                   [](const ImageDetection& a, const ImageDetection& b) { return a.score > b.score; });
  std::vector<ImageDetection> kept;
  for (auto& d : detections) {
    const bool suppressed =
        std::any_of(kept.begin(), kept.end(), [&](const ImageDetection& k) { return box_iou(d, k) > max_iou; });
    if (!suppressed) kept.push_back(std::move(d));
  }
  return kept;
}

std::vector<ImageDetection> suppress_contained(std::vector<ImageDetection> detections, double max_inside_fraction) {
  if (max_inside_fraction >= 1.0) return detections;
  auto area = [](const ImageDetection& d) { return std::max(0.0, d.width_px) * std::max(0.0, d.height_px); };
  std::vector<char> drop(detections.size(), 0);
  for (std::size_t i = 0; i < detections.size(); ++i) {
    const ImageDetection& a = detections[i];
    const double own = area(a);
    if (own <= 0) continue;
    for (std::size_t j = 0; j < detections.size() && !drop[i]; ++j) {
      const ImageDetection& b = detections[j];
      if (j == i || area(b) <= own) continue;
      const double ix = std::min(a.left_px + a.width_px, b.left_px + b.width_px) - std::max(a.left_px, b.left_px);
      const double iy = std::min(a.top_px + a.height_px, b.top_px + b.height_px) - std::max(a.top_px, b.top_px);
      if (ix > 0 && iy > 0 && ix * iy > max_inside_fraction * own) drop[i] = 1;
    }
  }
  std::vector<ImageDetection> kept;
  kept.reserve(detections.size());
  for (std::size_t i = 0; i < detections.size(); ++i) {
    if (!drop[i]) kept.push_back(std::move(detections[i]));
  }
  return kept;
}

std::vector<ImageDetection> at_score_threshold(const std::vector<ImageDetection>& detections, double score_threshold,
                                               double max_inside_fraction) {
  std::vector<ImageDetection> above;
  for (const auto& d : detections) {
    if (d.score >= score_threshold) above.push_back(d);
  }
  return suppress_contained(std::move(above), max_inside_fraction);
}

}  // namespace surround::detect
