#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "sim_test_helpers.hpp"
#include "surround/sim/camera_renderer.hpp"

namespace surround::sim {
namespace {

using testing::add_vehicle;
using testing::empty_world;

CameraRenderer quiet_renderer() {
  CameraRenderParams p;
  p.pixel_noise = 0.0;
  p.brightness_jitter = 0.0;
  p.contrast_jitter = 0.0;
  p.shadow_probability = 0.0;
  const camera::PinholeCamera cam = camera::PinholeCamera::create({}, {}).value();
  return CameraRenderer::create(cam, p, 1).value();
}

double brightness(const cv::Mat& bgr, const Eigen::Vector2d& uv) {
  const cv::Vec3b px = bgr.at<cv::Vec3b>(static_cast<int>(std::lround(uv.y())), static_cast<int>(std::lround(uv.x())));
  return (px[0] + px[1] + px[2]) / 3.0;
}

TEST(CameraRenderer, MarkingsAppearWhereTheCameraProjectsThem) {
  World world = empty_world(3);
  CameraRenderer renderer = quiet_renderer();
  const cv::Mat image = renderer.render(world);
  ASSERT_EQ(image.cols, 704);
  ASSERT_EQ(image.rows, 480);
  const Road& road = *world.road;
  const int lane = world.ego_lane();
  int checked = 0;
  for (int boundary : {lane, lane + 1}) {
    for (const PaintPiece& piece : road.paint(boundary, world.ego().station + 8.0, world.ego().station + 30.0)) {
      if (piece.type == MarkingType::kBottsDots) continue;
      const double s = 0.5 * (piece.start + piece.end);
      const Eigen::Vector2d on_line = world.to_ego_frame(road.point(s, road.boundary_offset(boundary, s)));
      const Eigen::Vector2d in_lane = world.to_ego_frame(road.point(s, road.lane_center(lane, s)));
      const auto uv_line = renderer.camera().project(on_line.x(), on_line.y(), 0.0);
      const auto uv_lane = renderer.camera().project(in_lane.x(), in_lane.y(), 0.0);
      ASSERT_TRUE(uv_line && uv_lane);
      EXPECT_GT(brightness(image, *uv_line), 180.0) << "boundary " << boundary << " s " << s;
      EXPECT_LT(brightness(image, *uv_lane), 130.0);
      ++checked;
    }
  }
  EXPECT_GE(checked, 2);
}

TEST(CameraRenderer, VehiclesAppearInsideTheirProjectedBoxes) {
  World world = empty_world(3);
  World with_car = world;
  add_vehicle(with_car, 1, world.ego_lane(), 25.0, world.ego().speed);
  CameraRenderer renderer = quiet_renderer();
  const cv::Mat empty = renderer.render(world);
  const cv::Mat image = renderer.render(with_car);
  const EgoFrameVehicle car = with_car.vehicles_in_ego_frame(150.0).front();
  // Rear face centre and the projected box of the whole vehicle.
  const double rear_z = car.position.y() - 0.5 * car.length;
  const auto rear_centre = renderer.camera().project(car.position.x(), rear_z, 0.5 * car.height);
  ASSERT_TRUE(rear_centre);
  EXPECT_GT(cv::norm(image.at<cv::Vec3b>(cv::Point(rear_centre->x(), rear_centre->y())) -
                     empty.at<cv::Vec3b>(cv::Point(rear_centre->x(), rear_centre->y()))),
            30.0);
  double u_min = 1e9, u_max = -1e9, v_min = 1e9, v_max = -1e9;
  for (double dz : {-0.5, 0.5}) {
    for (double dx : {-0.5, 0.5}) {
      for (double h : {0.0, car.height}) {
        const auto uv = renderer.camera().project(car.position.x() + dx * (car.width + 0.5),
                                                  car.position.y() + dz * (car.length + 0.7), h);
        ASSERT_TRUE(uv);
        u_min = std::min(u_min, uv->x());
        u_max = std::max(u_max, uv->x());
        v_min = std::min(v_min, uv->y());
        v_max = std::max(v_max, uv->y());
      }
    }
  }
  cv::Mat diff;
  cv::absdiff(image, empty, diff);
  cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
  int changed_outside = 0, changed_inside = 0;
  for (int v = 0; v < diff.rows; ++v) {
    for (int u = 0; u < diff.cols; ++u) {
      if (diff.at<std::uint8_t>(v, u) == 0) continue;
      const bool inside = u >= u_min - 2 && u <= u_max + 2 && v >= v_min - 2 && v <= v_max + 2;
      inside ? ++changed_inside : ++changed_outside;
    }
  }
  EXPECT_GT(changed_inside, 100);
  EXPECT_EQ(changed_outside, 0);
}

TEST(CameraRenderer, SameSeedRendersIdenticalNoisyFrames) {
  const World world = empty_world(5);
  const camera::PinholeCamera cam = camera::PinholeCamera::create({}, {}).value();
  CameraRenderer a = CameraRenderer::create(cam, CameraRenderParams{}, 7).value();
  CameraRenderer b = CameraRenderer::create(cam, CameraRenderParams{}, 7).value();
  CameraRenderer c = CameraRenderer::create(cam, CameraRenderParams{}, 8).value();
  const cv::Mat ia = a.render(world), ib = b.render(world), ic = c.render(world);
  EXPECT_EQ(cv::norm(ia, ib, cv::NORM_L1), 0.0);
  EXPECT_GT(cv::norm(ia, ic, cv::NORM_L1), 0.0);
}

TEST(CameraRenderer, SkyIsAboveTheHorizonAndRoadBelow) {
  const World world = empty_world(2);
  CameraRenderer renderer = quiet_renderer();
  const cv::Mat image = renderer.render(world);
  const double horizon = renderer.camera().horizon_row_px();
  const cv::Vec3b sky = image.at<cv::Vec3b>(static_cast<int>(horizon) - 40, 352);
  EXPECT_GT(sky[0], sky[2]);  // blue over red
  const cv::Vec3b road = image.at<cv::Vec3b>(470, 352);
  EXPECT_NEAR(road[0], road[2], 12);  // grey
}

}  // namespace
}  // namespace surround::sim
