#include "surround/detect/integral_image.hpp"

#include <string>

namespace surround::detect {

Result<IntegralImage> IntegralImage::compute(const cv::Mat& grey) {
  if (grey.empty()) return invalid_argument("IntegralImage: the image is empty");
  if (grey.type() != CV_8UC1) {
    return invalid_argument("IntegralImage: the image must be 8-bit single-channel, got type " +
                            std::to_string(grey.type()));
  }
  if (static_cast<double>(grey.total()) * 255.0 > 2147483647.0) {
    return invalid_argument("IntegralImage: the image is too large (" + std::to_string(grey.cols) + "x" +
                            std::to_string(grey.rows) + "); its pixel sum would overflow 32 bits");
  }
  IntegralImage ii;
  ii.width_ = grey.cols;
  ii.height_ = grey.rows;
  const int st = grey.cols + 1;
  ii.sum_.assign(static_cast<std::size_t>(st) * (grey.rows + 1), 0);
  ii.sqsum_.assign(ii.sum_.size(), 0);
  for (int y = 0; y < grey.rows; ++y) {
    const uint8_t* row = grey.ptr<uint8_t>(y);
    int32_t run = 0;
    uint64_t run_sq = 0;
    int32_t* s = ii.sum_.data() + static_cast<std::size_t>(y + 1) * st;
    const int32_t* above = s - st;
    uint64_t* q = ii.sqsum_.data() + static_cast<std::size_t>(y + 1) * st;
    const uint64_t* q_above = q - st;
    for (int x = 0; x < grey.cols; ++x) {
      run += row[x];
      run_sq += static_cast<uint64_t>(row[x]) * row[x];
      s[x + 1] = above[x + 1] + run;
      q[x + 1] = q_above[x + 1] + run_sq;
    }
  }
  return ii;
}

}  // namespace surround::detect
