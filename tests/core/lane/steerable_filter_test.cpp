#include "surround/lane/steerable_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace surround::lane {
namespace {

// A bright stripe through the centre whose direction is theta (CCW from +x as seen in the image),
// with a smooth (Gaussian) cross profile so that the pixel grid does not bias its angle.
cv::Mat stripe_image(double theta, double width_px = 3.0) {
  cv::Mat img(81, 81, CV_32F, cv::Scalar(50));
  const double c = std::cos(theta), s = -std::sin(theta);  // direction in (col, row)
  for (int r = 0; r < img.rows; ++r) {
    for (int col = 0; col < img.cols; ++col) {
      const double dx = col - 40.0, dy = r - 40.0;
      const double dist = std::abs(-s * dx + c * dy);  // distance from the line through the centre
      const double sd = 0.5 * width_px;
      img.at<float>(r, col) = static_cast<float>(50.0 + 150.0 * std::exp(-0.5 * dist * dist / (sd * sd)));
    }
  }
  return img;
}

double angle_difference(double a, double b) {
  double d = std::fmod(a - b, M_PI);
  if (d > M_PI / 2) d -= M_PI;
  if (d < -M_PI / 2) d += M_PI;
  return std::abs(d);
}

TEST(SteerableFilter, ResponseAlongARotatedStripePeaksAtItsAngle) {
  SteerableFilterBank bank(1.5);
  for (double deg = -80; deg <= 90; deg += 10) {
    const double theta = deg * M_PI / 180.0;
    SteerableResponses r;
    bank.apply(stripe_image(theta), r);
    const float gxx = r.gxx.at<float>(40, 40), gyy = r.gyy.at<float>(40, 40), gxy = r.gxy.at<float>(40, 40);
    // Brute force over theta: the stripe direction has the largest G2, across it the smallest.
    double best = -1e9, best_theta = 0, worst = 1e9;
    for (double t = -M_PI / 2; t < M_PI / 2; t += M_PI / 720) {
      const double g = SteerableFilterBank::response(gxx, gyy, gxy, t);
      if (g > best) {
        best = g;
        best_theta = t;
      }
      worst = std::min(worst, g);
    }
    EXPECT_LT(angle_difference(best_theta, theta), 2.0 * M_PI / 180) << deg;
    EXPECT_LT(angle_difference(SteerableFilterBank::max_response_angle(gxx, gyy, gxy), theta), 2.0 * M_PI / 180)
        << deg;
    double mn = 0, mx = 0;
    SteerableFilterBank::extremes(gxx, gyy, gxy, mn, mx);
    EXPECT_NEAR(mn, worst, 1e-3 * std::abs(worst));
    EXPECT_NEAR(mx, best, 1e-3 * std::abs(worst));
    EXPECT_LT(mn, -10.0) << "a bright stripe gives a strongly negative response across it";
  }
}

TEST(SteerableFilter, ClosedFormExtremesMatchEq54) {
  // Eq. 5.4 as printed: G2(theta_min/max) = Gyy - 2 Gxy^2 / (Gxx - Gyy -/+ B).
  const double gxx = -12.0, gyy = 3.0, gxy = 4.5;
  const double B = std::sqrt(gxx * gxx - 2 * gxx * gyy + gyy * gyy + 4 * gxy * gxy);
  double mn = 0, mx = 0;
  SteerableFilterBank::extremes(gxx, gyy, gxy, mn, mx);
  EXPECT_NEAR(mx, gyy - 2 * gxy * gxy / (gxx - gyy - B), 1e-9);
  EXPECT_NEAR(mn, gyy - 2 * gxy * gxy / (gxx - gyy + B), 1e-9);
}

TEST(SteerableFilter, ConstantImageHasNoResponse) {
  SteerableFilterBank bank(2.0);
  SteerableResponses r;
  bank.apply(cv::Mat(40, 40, CV_8U, cv::Scalar(90)), r);
  cv::Mat strength;
  SteerableFilterBank::ridge_strength(r, strength);
  double mx = 0;
  cv::minMaxLoc(strength, nullptr, &mx);
  EXPECT_LT(mx, 1e-3);
}

}  // namespace
}  // namespace surround::lane
