#include "surround/lane/steerable_filter.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace surround::lane {

SteerableFilterBank::SteerableFilterBank(double sigma_px) : sigma_px_(sigma_px) {
  const int radius = std::max(1, static_cast<int>(std::ceil(3.0 * sigma_px)));
  const int n = 2 * radius + 1;
  g0_.create(n, 1, CV_32F);
  g1_.create(n, 1, CV_32F);
  g2_.create(n, 1, CV_32F);
  const double s2 = sigma_px * sigma_px;
  double sum = 0;
  for (int k = -radius; k <= radius; ++k) sum += std::exp(-0.5 * k * k / s2);
  for (int k = -radius; k <= radius; ++k) {
    const double g = std::exp(-0.5 * k * k / s2) / sum;
    g0_.at<float>(k + radius) = static_cast<float>(g);
    // Scale-normalised: sigma * g' and sigma^2 * g'' (so responses read in grey levels).
    g1_.at<float>(k + radius) = static_cast<float>(-k / s2 * g * sigma_px);
    g2_.at<float>(k + radius) = static_cast<float>((k * k / s2 - 1.0) / s2 * g * s2);
  }
  // The discrete second derivative must not respond to a constant image.
  const double mean2 = cv::mean(g2_)[0];
  g2_ -= static_cast<float>(mean2);
}

void SteerableFilterBank::apply(const cv::Mat& image, SteerableResponses& out) const {
  // sepFilter2D correlates; g1 is odd, so flip its sign to get a convolution (a true derivative).
  cv::Mat g1_conv = -g1_;
  cv::sepFilter2D(image, out.gxx, CV_32F, g2_, g0_, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
  cv::sepFilter2D(image, out.gyy, CV_32F, g0_, g2_, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
  // Gxy in (column, row) coordinates: Eq. 5.4's -2 Gxy cos sin term is the directional derivative
  // along (cos theta, -sin theta), i.e. theta counter-clockwise as seen in the image.
  cv::sepFilter2D(image, out.gxy, CV_32F, g1_conv, g1_conv, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
}

double SteerableFilterBank::response(double gxx, double gyy, double gxy, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  return gxx * c * c + gyy * s * s - 2.0 * gxy * c * s;
}

void SteerableFilterBank::extremes(double gxx, double gyy, double gxy, double& min_response, double& max_response) {
  // Same values as Eq. 5.4's closed form (the eigenvalues of the Hessian), without its 0/0 at Gxy = 0.
  const double B = std::sqrt((gxx - gyy) * (gxx - gyy) + 4.0 * gxy * gxy);
  min_response = 0.5 * (gxx + gyy - B);
  max_response = 0.5 * (gxx + gyy + B);
}

double SteerableFilterBank::max_response_angle(double gxx, double gyy, double gxy) {
  // G2(theta) = (Gxx + Gyy)/2 + (Gxx - Gyy)/2 cos 2theta - Gxy sin 2theta.
  double theta = -0.5 * std::atan2(2.0 * gxy, gxx - gyy);
  if (theta <= -M_PI / 2) theta += M_PI;
  return theta;
}

void SteerableFilterBank::ridge_strength(const SteerableResponses& r, cv::Mat& strength) {
  strength.create(r.gxx.size(), CV_32F);
  for (int j = 0; j < r.gxx.rows; ++j) {
    const float* xx = r.gxx.ptr<float>(j);
    const float* yy = r.gyy.ptr<float>(j);
    const float* xy = r.gxy.ptr<float>(j);
    float* out = strength.ptr<float>(j);
    for (int i = 0; i < r.gxx.cols; ++i) {
      const float d = xx[i] - yy[i];
      const float B = std::sqrt(d * d + 4.0f * xy[i] * xy[i]);
      const float min_response = 0.5f * (xx[i] + yy[i] - B);
      out[i] = min_response < 0 ? -min_response : 0.0f;
    }
  }
}

}  // namespace surround::lane
