#include "surround/detect/haar_features.hpp"

#include <cmath>

namespace surround::detect {

namespace {
constexpr HaarKind kAllKinds[kHaarKindCount] = {
    HaarKind::kEdgeHorizontal,  HaarKind::kEdgeVertical,  HaarKind::kLine3Horizontal, HaarKind::kLine3Vertical,
    HaarKind::kLine4Horizontal, HaarKind::kLine4Vertical, HaarKind::kCentreSurround,  HaarKind::kFourRectangle,
};
}  // namespace

const char* haar_kind_name(HaarKind kind) {
  switch (kind) {
    case HaarKind::kEdgeHorizontal:
      return "edge_x2";
    case HaarKind::kEdgeVertical:
      return "edge_y2";
    case HaarKind::kLine3Horizontal:
      return "line_x3";
    case HaarKind::kLine3Vertical:
      return "line_y3";
    case HaarKind::kLine4Horizontal:
      return "line_x4";
    case HaarKind::kLine4Vertical:
      return "line_y4";
    case HaarKind::kCentreSurround:
      return "centre_surround";
    case HaarKind::kFourRectangle:
      return "four_rect";
  }
  return "?";
}

cv::Size haar_kind_cells(HaarKind kind) {
  switch (kind) {
    case HaarKind::kEdgeHorizontal:
      return {2, 1};
    case HaarKind::kEdgeVertical:
      return {1, 2};
    case HaarKind::kLine3Horizontal:
      return {3, 1};
    case HaarKind::kLine3Vertical:
      return {1, 3};
    case HaarKind::kLine4Horizontal:
      return {4, 1};
    case HaarKind::kLine4Vertical:
      return {1, 4};
    case HaarKind::kCentreSurround:
      return {3, 3};
    case HaarKind::kFourRectangle:
      return {2, 2};
  }
  return {1, 1};
}

HaarFeature make_haar_feature(HaarKind kind, cv::Point o, cv::Size c) {
  HaarFeature f;
  f.kind = kind;
  const cv::Size cells = haar_kind_cells(kind);
  f.rects[0] = {cv::Rect(o.x, o.y, c.width * cells.width, c.height * cells.height), -1.0f};
  f.num_rects = 2;
  switch (kind) {
    case HaarKind::kEdgeHorizontal:
      f.rects[1] = {cv::Rect(o.x + c.width, o.y, c.width, c.height), 2.0f};
      break;
    case HaarKind::kEdgeVertical:
      f.rects[1] = {cv::Rect(o.x, o.y + c.height, c.width, c.height), 2.0f};
      break;
    case HaarKind::kLine3Horizontal:
      f.rects[1] = {cv::Rect(o.x + c.width, o.y, c.width, c.height), 3.0f};
      break;
    case HaarKind::kLine3Vertical:
      f.rects[1] = {cv::Rect(o.x, o.y + c.height, c.width, c.height), 3.0f};
      break;
    case HaarKind::kLine4Horizontal:
      f.rects[1] = {cv::Rect(o.x + c.width, o.y, 2 * c.width, c.height), 2.0f};
      break;
    case HaarKind::kLine4Vertical:
      f.rects[1] = {cv::Rect(o.x, o.y + c.height, c.width, 2 * c.height), 2.0f};
      break;
    case HaarKind::kCentreSurround:
      f.rects[1] = {cv::Rect(o.x + c.width, o.y + c.height, c.width, c.height), 9.0f};
      break;
    case HaarKind::kFourRectangle:
      f.rects[1] = {cv::Rect(o.x, o.y, c.width, c.height), 2.0f};
      f.rects[2] = {cv::Rect(o.x + c.width, o.y + c.height, c.width, c.height), 2.0f};
      f.num_rects = 3;
      break;
  }
  return f;
}

std::vector<HaarFeature> haar_feature_pool(cv::Size window) {
  std::vector<HaarFeature> pool;
  pool.reserve(haar_feature_count(window));
  for (const HaarKind kind : kAllKinds) {
    const cv::Size cells = haar_kind_cells(kind);
    for (int x = 0; x < window.width; ++x) {
      for (int y = 0; y < window.height; ++y) {
        for (int dx = 1; x + dx * cells.width <= window.width; ++dx) {
          for (int dy = 1; y + dy * cells.height <= window.height; ++dy) {
            pool.push_back(make_haar_feature(kind, {x, y}, {dx, dy}));
          }
        }
      }
    }
  }
  return pool;
}

std::size_t haar_feature_count(cv::Size window, HaarKind kind) {
  const cv::Size cells = haar_kind_cells(kind);
  const long W = window.width, H = window.height, a = cells.width, b = cells.height;
  const long X = W / a, Y = H / b;
  const long nx = X * (W + 1) - a * X * (X + 1) / 2;
  const long ny = Y * (H + 1) - b * Y * (Y + 1) / 2;
  return static_cast<std::size_t>(nx * ny);
}

std::size_t haar_feature_count(cv::Size window) {
  std::size_t n = 0;
  for (const HaarKind kind : kAllKinds) n += haar_feature_count(window, kind);
  return n;
}

WindowNormalisation window_normalisation(const IntegralImage& ii, cv::Point o, cv::Size window) {
  const cv::Rect inner(o.x + 1, o.y + 1, window.width - 2, window.height - 2);
  const int valsum = ii.sum(inner);
  // OpenCV keeps the squared sums in 32 bits; a window's true value fits, so this is the same.
  const auto valsqsum = static_cast<unsigned>(ii.squared_sum(inner));
  const double area = inner.area();
  double nf = area * valsqsum - static_cast<double>(valsum) * valsum;
  WindowNormalisation n;
  if (nf > 0.0) {
    nf = std::sqrt(nf);
    n.factor = static_cast<float>(1.0 / nf);
    n.accepted = area * n.factor < 1e-1;
  } else {
    n.factor = 1.0f;
    n.accepted = false;
  }
  return n;
}

float haar_raw_value(const HaarFeature& f, const IntegralImage& ii, cv::Point o) {
  const auto rs = [&](int i) {
    const cv::Rect r = f.rects[i].rect_px + o;
    return static_cast<float>(ii.sum(r));
  };
  float v = f.rects[0].weight * rs(0) + f.rects[1].weight * rs(1);
  if (f.num_rects > 2 && f.rects[2].weight != 0.0f) v += f.rects[2].weight * rs(2);
  return v;
}

CompiledHaarFeature compile_haar_feature(const HaarFeature& f, int stride) {
  CompiledHaarFeature c{};
  for (int i = 0; i < 3; ++i) {
    if (i >= f.num_rects) {
      c.weights[i] = 0.0f;
      for (int& o : c.offsets[i]) o = 0;
      continue;
    }
    const cv::Rect& r = f.rects[i].rect_px;
    c.weights[i] = f.rects[i].weight;
    c.offsets[i][0] = r.y * stride + r.x;
    c.offsets[i][1] = r.y * stride + r.x + r.width;
    c.offsets[i][2] = (r.y + r.height) * stride + r.x;
    c.offsets[i][3] = (r.y + r.height) * stride + r.x + r.width;
  }
  return c;
}

}  // namespace surround::detect
