#include "surround/lane/ground_homography.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

namespace surround::lane {
namespace {

camera::PinholeCamera test_camera(bool distorted) {
  camera::Intrinsics in;
  if (distorted) {
    in.k1 = -0.2;
    in.k2 = 0.05;
    in.p1 = 0.001;
  }
  camera::Extrinsics ex;
  ex.pitch = 0.04;
  ex.yaw = 0.01;
  ex.roll = 0.005;
  return camera::PinholeCamera(in, ex);
}

TEST(GroundHomography, ImageToGroundToImageRoundTripWithinHalfPixel) {
  const camera::PinholeCamera cam = test_camera(false);
  auto h = GroundHomography::from_camera(cam, IpmParams{});
  ASSERT_TRUE(h.ok()) << h.status().to_string();
  const double horizon = cam.horizon_row_px();
  for (double v = horizon + 5; v < cam.intrinsics().height_px; v += 17) {
    for (double u = 0; u < cam.intrinsics().width_px; u += 23) {
      auto g = h->image_to_ground({u, v});
      ASSERT_TRUE(g.has_value()) << u << "," << v;
      // The homography agrees with the camera's own back-projection ...
      auto g_cam = cam.ground_point(u, v);
      ASSERT_TRUE(g_cam.has_value());
      EXPECT_NEAR((*g - *g_cam).norm() / g_cam->y(), 0.0, 1e-6);
      // ... and maps back onto the same pixel.
      auto back = h->ground_to_image(*g);
      ASSERT_TRUE(back.has_value());
      EXPECT_LT((*back - Eigen::Vector2d(u, v)).norm(), 0.5);
    }
  }
}

TEST(GroundHomography, PixelsAboveTheHorizonHaveNoGroundPoint) {
  const camera::PinholeCamera cam = test_camera(false);
  auto h = GroundHomography::from_camera(cam, IpmParams{});
  ASSERT_TRUE(h.ok());
  EXPECT_FALSE(h->image_to_ground({352, cam.horizon_row_px() - 20}).has_value());
  EXPECT_FALSE(h->ground_to_image({0.0, -20.0}).has_value());  // behind the camera
}

TEST(GroundHomography, DltRecoversAKnownHomographyFromFourPoints) {
  Eigen::Matrix3d H;
  H << 0.02, 0.001, -7.0, 0.0005, -0.03, 20.0, 0.00001, 0.002, 0.1;
  std::vector<Eigen::Vector2d> img = {{10, 400}, {690, 410}, {300, 260}, {420, 250}, {350, 330}};
  std::vector<Eigen::Vector2d> ground;
  for (const auto& p : img) ground.push_back((H * p.homogeneous()).hnormalized());
  auto h = GroundHomography::from_points({img.begin(), img.begin() + 4}, {ground.begin(), ground.begin() + 4});
  ASSERT_TRUE(h.ok()) << h.status().to_string();
  auto g = h->image_to_ground(img[4]);
  ASSERT_TRUE(g.has_value());
  EXPECT_LT((*g - ground[4]).norm(), 1e-8);
}

TEST(GroundHomography, RejectsTooFewOrCollinearPoints) {
  auto few = GroundHomography::from_points({{0, 0}, {1, 0}, {0, 1}}, {{0, 0}, {1, 0}, {0, 1}});
  EXPECT_FALSE(few.ok());
  EXPECT_NE(few.status().message().find("at least 4"), std::string::npos);
  auto line = GroundHomography::from_points({{0, 0}, {1, 1}, {2, 2}, {3, 3}}, {{0, 5}, {1, 6}, {2, 7}, {3, 8}});
  EXPECT_FALSE(line.ok());
}

TEST(IpmMapper, WarpPutsAGroundSpotAtItsCell) {
  for (bool distorted : {false, true}) {
    const camera::PinholeCamera cam = test_camera(distorted);
    IpmParams region;
    auto m = IpmMapper::create(cam, region);
    ASSERT_TRUE(m.ok()) << m.status().to_string();
    // A bright spot at the pixel of the ground point (1.0, 15.0) lands at that cell.
    cv::Mat img = cv::Mat::zeros(cam.intrinsics().height_px, cam.intrinsics().width_px, CV_8U);
    auto uv = cam.project(1.0, 15.0, 0.0);
    ASSERT_TRUE(uv.has_value());
    cv::circle(img, cv::Point(static_cast<int>(std::lround(uv->x())), static_cast<int>(std::lround(uv->y()))), 2,
               cv::Scalar(255), -1);
    cv::Mat ipm;
    m->warp(img, ipm);
    cv::Point best;
    cv::minMaxLoc(ipm, nullptr, nullptr, nullptr, &best);
    EXPECT_NEAR(m->x_of_col(best.x), 1.0, 0.15) << "distorted=" << distorted;
    EXPECT_NEAR(m->z_of_row(best.y), 15.0, 0.6) << "distorted=" << distorted;
  }
}

}  // namespace
}  // namespace surround::lane
