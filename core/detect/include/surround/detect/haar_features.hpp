// Haar-like features (Viola-Jones; Lienhart's upright set) for a detection window of any size, and
// their evaluation with the same window normalisation as OpenCV's cascade detector, so a cascade we
// train decides exactly as cv::CascadeClassifier does on the same window.
//
// Every feature is at most three weighted rectangles, the first the whole feature area with weight
// -1 (OpenCV's form): value = sum_r weight_r * sum(rect_r) / (std-dev * area of the window's inner
// rectangle). The pool holds every position and every integer scale of each prototype:
//   edge         2x1 and 1x2 cells   (dark|light)
//   line         3x1, 1x3, 4x1, 1x4  (light|dark|light, centre weighted 3 or 2)
//   centre-surround 3x3              (centre weighted 9)
//   four-rectangle 2x2               (the two diagonal cells weighted 2)
#pragma once

#include <array>
#include <cstddef>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "surround/detect/integral_image.hpp"

namespace surround::detect {

enum class HaarKind {
  kEdgeHorizontal,   // 2x1 cells: left vs right
  kEdgeVertical,     // 1x2 cells: top vs bottom
  kLine3Horizontal,  // 3x1 cells
  kLine3Vertical,    // 1x3 cells
  kLine4Horizontal,  // 4x1 cells, centre two cells
  kLine4Vertical,    // 1x4 cells
  kCentreSurround,   // 3x3 cells, centre cell
  kFourRectangle,    // 2x2 cells, diagonal cells
};
constexpr int kHaarKindCount = 8;

const char* haar_kind_name(HaarKind kind);
// Cells of a prototype (columns, rows), e.g. {2, 1} for kEdgeHorizontal.
cv::Size haar_kind_cells(HaarKind kind);

struct WeightedRect {
  cv::Rect rect_px;     // [px] relative to the window's top-left corner
  float weight = 0.0f;  // multiplies the rectangle's pixel sum
};

struct HaarFeature {
  HaarKind kind = HaarKind::kEdgeHorizontal;
  int num_rects = 0;                  // 2 or 3
  std::array<WeightedRect, 3> rects;  // rects[0] is the whole feature with weight -1
};

// The feature of `kind` whose cells are cell_px big, with its top-left corner at origin_px.
HaarFeature make_haar_feature(HaarKind kind, cv::Point origin_px, cv::Size cell_px);

// Every feature of every kind inside a window of `window` px (kind, then x, y, cell width, cell
// height), in a fixed order; 118398 features for 24x18.
std::vector<HaarFeature> haar_feature_pool(cv::Size window);

// Closed form of the pool size: for a prototype of a x b cells, with X = W / a and Y = H / b,
// count = (X (W + 1) - a X (X + 1) / 2) * (Y (H + 1) - b Y (Y + 1) / 2), summed over the kinds.
std::size_t haar_feature_count(cv::Size window);
std::size_t haar_feature_count(cv::Size window, HaarKind kind);

// OpenCV's variance normalisation of a window (HaarEvaluator::setWindow): over the inner rectangle
// (1, 1, W - 2, H - 2), factor = 1 / sqrt(area * sum(p^2) - sum(p)^2) = 1 / (area * std-dev).
// OpenCV rejects every window whose std-dev is not above 10 grey levels (area * factor >= 0.1)
// before any stage runs; `accepted` says whether this window passes that test.
struct WindowNormalisation {
  float factor = 1.0f;  // [1/grey level] multiplies raw feature values
  bool accepted = false;
};
WindowNormalisation window_normalisation(const IntegralImage& ii, cv::Point window_origin_px, cv::Size window);

// Raw (unnormalised) value of a feature at a window origin, in OpenCV's float arithmetic.
float haar_raw_value(const HaarFeature& feature, const IntegralImage& ii, cv::Point window_origin_px);
// Normalised value: raw * normalisation.factor, as cv::CascadeClassifier computes it.
inline float haar_value(const HaarFeature& feature, const IntegralImage& ii, cv::Point window_origin_px,
                        const WindowNormalisation& norm) {
  return haar_raw_value(feature, ii, window_origin_px) * norm.factor;
}

// A feature turned into offsets into an integral image of a given stride, for fast evaluation of
// many windows (training): value = raw(sum_data + window offset) * factor.
struct CompiledHaarFeature {
  int offsets[3][4];  // per rectangle: top-left, top-right, bottom-left, bottom-right entries
  float weights[3];   // 0 for an unused third rectangle
  float raw(const int32_t* window_sum) const {
    const auto rs = [window_sum](const int* o) {
      return window_sum[o[3]] - window_sum[o[2]] - window_sum[o[1]] + window_sum[o[0]];
    };
    float v = weights[0] * static_cast<float>(rs(offsets[0])) + weights[1] * static_cast<float>(rs(offsets[1]));
    if (weights[2] != 0.0f) v += weights[2] * static_cast<float>(rs(offsets[2]));
    return v;
  }
};
CompiledHaarFeature compile_haar_feature(const HaarFeature& feature, int stride);

}  // namespace surround::detect
