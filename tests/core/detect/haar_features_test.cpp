// The Haar feature pool (size in closed form, geometry) and its OpenCV-style evaluation.
#include "surround/detect/haar_features.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace surround::detect {
namespace {

cv::Mat random_image(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  cv::Mat img(h, w, CV_8UC1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img.at<uint8_t>(y, x) = static_cast<uint8_t>(rng() % 256);
  return img;
}

TEST(HaarFeatures, PoolSizeMatchesClosedFormForSmallWindows) {
  for (const cv::Size win : {cv::Size(6, 5), cv::Size(8, 8), cv::Size(9, 4), cv::Size(24, 18)}) {
    const std::vector<HaarFeature> pool = haar_feature_pool(win);
    EXPECT_EQ(pool.size(), haar_feature_count(win)) << win;
    // Per kind, against a brute count of placements of a x b cells.
    for (int k = 0; k < kHaarKindCount; ++k) {
      const auto kind = static_cast<HaarKind>(k);
      const cv::Size c = haar_kind_cells(kind);
      std::size_t brute = 0;
      for (int w = c.width; w <= win.width; w += c.width)
        for (int h = c.height; h <= win.height; h += c.height) brute += (win.width - w + 1) * (win.height - h + 1);
      EXPECT_EQ(haar_feature_count(win, kind), brute) << haar_kind_name(kind) << " " << win;
    }
  }
  EXPECT_EQ(haar_feature_count({24, 18}), 118398u);
}

TEST(HaarFeatures, EveryFeatureLiesInTheWindowAndIsZeroOnFlatImages) {
  const cv::Size win(10, 8);
  const cv::Rect whole({0, 0}, win);
  const Result<IntegralImage> flat = IntegralImage::compute(cv::Mat(win, CV_8UC1, cv::Scalar(77)));
  ASSERT_TRUE(flat.ok());
  for (const HaarFeature& f : haar_feature_pool(win)) {
    ASSERT_GE(f.num_rects, 2);
    EXPECT_EQ(f.rects[0].weight, -1.0f);
    for (int r = 0; r < f.num_rects; ++r) EXPECT_EQ(f.rects[r].rect_px & whole, f.rects[r].rect_px);
    EXPECT_EQ(haar_raw_value(f, *flat, {0, 0}), 0.0f);
  }
}

TEST(HaarFeatures, EdgeFeatureMeasuresRightMinusLeft) {
  cv::Mat img(4, 4, CV_8UC1, cv::Scalar(10));
  img(cv::Rect(2, 0, 2, 4)).setTo(110);
  const Result<IntegralImage> ii = IntegralImage::compute(img);
  ASSERT_TRUE(ii.ok());
  const HaarFeature f = make_haar_feature(HaarKind::kEdgeHorizontal, {0, 0}, {2, 4});
  EXPECT_EQ(haar_raw_value(f, *ii, {0, 0}), 8.0f * 110 - 8.0f * 10);
  const HaarFeature four = make_haar_feature(HaarKind::kFourRectangle, {0, 0}, {2, 2});
  EXPECT_EQ(haar_raw_value(four, *ii, {0, 0}), 0.0f);  // top-left + bottom-right = top-right + bottom-left
}

TEST(HaarFeatures, NormalisationIsOneOverAreaTimesStdDevOfTheInnerWindow) {
  const cv::Mat img = random_image(30, 20, 3);
  const Result<IntegralImage> ii = IntegralImage::compute(img);
  ASSERT_TRUE(ii.ok());
  const cv::Size win(12, 9);
  const WindowNormalisation n = window_normalisation(*ii, {5, 4}, win);
  cv::Scalar mean, sd;
  cv::meanStdDev(img(cv::Rect(6, 5, 10, 7)), mean, sd);
  EXPECT_TRUE(n.accepted);  // uniform noise has std-dev ~74
  EXPECT_NEAR(n.factor * 70.0 * sd[0], 1.0, 1e-5);
  const Result<IntegralImage> flat = IntegralImage::compute(cv::Mat(win, CV_8UC1, cv::Scalar(5)));
  EXPECT_FALSE(window_normalisation(*flat, {0, 0}, win).accepted);
}

TEST(HaarFeatures, CompiledFeaturesGiveTheSameValues) {
  const cv::Mat img = random_image(24, 18, 11);
  const Result<IntegralImage> ii = IntegralImage::compute(img);
  ASSERT_TRUE(ii.ok());
  for (const HaarFeature& f : haar_feature_pool({24, 18})) {
    const CompiledHaarFeature c = compile_haar_feature(f, ii->stride());
    ASSERT_EQ(c.raw(ii->sum_data()), haar_raw_value(f, *ii, {0, 0}));
  }
}

}  // namespace
}  // namespace surround::detect
