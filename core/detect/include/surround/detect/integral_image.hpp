// Integral images (summed-area tables) of an 8-bit grey image: the sum and the squared sum of any
// rectangle in four look-ups. The layout matches cv::integral (one extra leading row and column of
// zeros), so a rectangle sum is S(x+w, y+h) - S(x, y+h) - S(x+w, y) + S(x, y).
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "surround/common/status.hpp"

namespace surround::detect {

class IntegralImage {
 public:
  IntegralImage() = default;

  // Integral image of an 8-bit single-channel image. The pixel sum must fit in 32 bits (images up
  // to 8.4 M pixels); errors: kInvalidArgument for an empty, non-8-bit-grey or too large image.
  static Result<IntegralImage> compute(const cv::Mat& grey);

  int width() const { return width_; }       // [px] of the source image
  int height() const { return height_; }     // [px] of the source image
  int stride() const { return width_ + 1; }  // entries per row of sum_data()

  // Sum of the pixels of r (r must lie inside the image).
  int32_t sum(const cv::Rect& r) const {
    const int32_t* s = sum_.data();
    const int st = stride();
    return s[(r.y + r.height) * st + r.x + r.width] - s[(r.y + r.height) * st + r.x] - s[r.y * st + r.x + r.width] +
           s[r.y * st + r.x];
  }
  // Sum of the squared pixels of r (r must lie inside the image).
  uint64_t squared_sum(const cv::Rect& r) const {
    const uint64_t* s = sqsum_.data();
    const int st = stride();
    return s[(r.y + r.height) * st + r.x + r.width] - s[(r.y + r.height) * st + r.x] - s[r.y * st + r.x + r.width] +
           s[r.y * st + r.x];
  }
  // (height+1) x (width+1) row-major sums; entry (y, x) is the sum of pixels above and left of it.
  const int32_t* sum_data() const { return sum_.data(); }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<int32_t> sum_;
  std::vector<uint64_t> sqsum_;
};

}  // namespace surround::detect
