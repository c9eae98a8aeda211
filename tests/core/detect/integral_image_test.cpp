// Integral images against brute-force rectangle sums on seeded random images.
#include "surround/detect/integral_image.hpp"

#include <gtest/gtest.h>

#include <random>

namespace surround::detect {
namespace {

TEST(IntegralImage, RectangleSumsEqualBruteForceOnRandomImages) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 60), h = 1 + static_cast<int>(rng() % 40);
    cv::Mat img(h, w, CV_8UC1);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) img.at<uint8_t>(y, x) = static_cast<uint8_t>(rng() % 256);
    const Result<IntegralImage> ii = IntegralImage::compute(img);
    ASSERT_TRUE(ii.ok()) << ii.status().to_string();
    EXPECT_EQ(ii->width(), w);
    EXPECT_EQ(ii->height(), h);
    for (int k = 0; k < 50; ++k) {
      const int x = static_cast<int>(rng() % w), y = static_cast<int>(rng() % h);
      const cv::Rect r(x, y, 1 + static_cast<int>(rng() % (w - x)), 1 + static_cast<int>(rng() % (h - y)));
      long s = 0;
      unsigned long long q = 0;
      for (int yy = r.y; yy < r.y + r.height; ++yy)
        for (int xx = r.x; xx < r.x + r.width; ++xx) {
          s += img.at<uint8_t>(yy, xx);
          q += static_cast<unsigned long long>(img.at<uint8_t>(yy, xx)) * img.at<uint8_t>(yy, xx);
        }
      EXPECT_EQ(ii->sum(r), s);
      EXPECT_EQ(ii->squared_sum(r), q);
    }
    EXPECT_EQ(ii->sum(cv::Rect(0, 0, 0, 0)), 0);
  }
}

TEST(IntegralImage, RejectsColourAndEmptyImages) {
  EXPECT_EQ(IntegralImage::compute(cv::Mat()).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(IntegralImage::compute(cv::Mat(4, 4, CV_8UC3, cv::Scalar::all(1))).status().code(),
            StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace surround::detect
