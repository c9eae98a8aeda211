// A bank of steerable filters: the three basis second derivatives of a Gaussian (Section 5.3.1).
//
//   G2(theta) = Gxx cos^2 theta + Gyy sin^2 theta - 2 Gxy cos theta sin theta         (Eq. 5.4)
//   G2(theta_min/max) = Gyy - 2 Gxy^2 / (Gxx - Gyy -/+ B),
//   B = sqrt(Gxx^2 - 2 Gxx Gyy + Gyy^2 + 4 Gxy^2)
// theta is counter-clockwise from the image x axis with image rows growing downward, i.e. the
// direction (cos theta, -sin theta) in (column, row); Gxx, Gxy, Gyy are derivatives in (column, row). The responses are scale-normalised (times
// sigma^2), so they read in grey levels. A bright stripe has its most negative response across it,
// at theta_min; the stripe runs along theta_max = theta_min + pi/2.
#pragma once

#include <opencv2/core.hpp>

namespace surround::lane {

struct SteerableResponses {
  cv::Mat gxx, gyy, gxy;  // CV_32F, same size as the input
};

class SteerableFilterBank {
 public:
  explicit SteerableFilterBank(double sigma_px);

  // The three separable basis responses of a single-channel image (any depth).
  void apply(const cv::Mat& image, SteerableResponses& out) const;

  // Eq. 5.4, steered to theta [rad].
  static double response(double gxx, double gyy, double gxy, double theta);
  // The two extreme responses over theta: min <= max.
  static void extremes(double gxx, double gyy, double gxy, double& min_response, double& max_response);
  // Angle of the maximum response theta_max in (-pi/2, pi/2]; theta_min = theta_max + pi/2.
  static double max_response_angle(double gxx, double gyy, double gxy);
  // Dense ridge strength -G2(theta_min), clamped at 0 (bright stripes and dots are positive), CV_32F.
  static void ridge_strength(const SteerableResponses& r, cv::Mat& strength);

  double sigma_px() const { return sigma_px_; }

 private:
  double sigma_px_;
  cv::Mat g0_, g1_, g2_;  // Gaussian and its first and second derivatives (column vectors, CV_32F)
};

}  // namespace surround::lane
