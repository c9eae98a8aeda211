// Training crops from rendered frames (what surround-train-hog --synthetic-drives does): the
// renderer's image boxes cut with positive_crops() hold the vehicle, and the vehicle-free windows
// never touch a rendered vehicle.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "sim_test_helpers.hpp"
#include "surround/detect/training_samples.hpp"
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
  return CameraRenderer::create(camera::PinholeCamera::create({}, {}).value(), p, 1).value();
}

std::vector<detect::AnnotatedBox> annotated(const std::vector<RenderedVehicle>& rendered) {
  std::vector<detect::AnnotatedBox> boxes;
  for (const RenderedVehicle& r : rendered) {
    boxes.push_back({r.id, cv::Rect2d(r.box.left_px, r.box.top_px, r.box.width_px, r.box.height_px),
                     r.box.visible_fraction >= 0.7});
  }
  return boxes;
}

TEST(SyntheticCrops, PositiveCropsOfRenderedVehiclesHoldTheVehicle) {
  World empty = empty_world(3);
  World world = empty;
  const int lane = world.ego_lane();
  add_vehicle(world, 1, lane, 20.0, world.ego().speed);
  add_vehicle(world, 2, lane + 1, 35.0, world.ego().speed, ObjectClass::kTruck);
  CameraRenderer renderer = quiet_renderer();
  const cv::Mat background = renderer.render(empty);
  std::vector<RenderedVehicle> rendered;
  const cv::Mat image = renderer.render(world, &rendered);
  ASSERT_EQ(rendered.size(), 2u);

  detect::PositiveCropOptions options;
  options.window_px = {32, 24};
  const auto crops = detect::positive_crops(image, annotated(rendered), options, "frame", 1, "test");
  ASSERT_EQ(crops.size(), 2u);
  cv::Mat changed;
  cv::absdiff(image, background, changed);
  cv::cvtColor(changed, changed, cv::COLOR_BGR2GRAY);
  for (const auto& c : crops) {
    // Most of the crop is vehicle (or its shadow): pixels that differ from the empty road.
    const double vehicle_share = cv::countNonZero(changed(c.box_px) > 10) / static_cast<double>(c.box_px.area());
    EXPECT_GT(vehicle_share, 0.6) << "crop " << c.box_px;
  }
}

TEST(SyntheticCrops, VehicleFreeWindowsNeverTouchARenderedVehicle) {
  World empty = empty_world(3);
  World world = empty;
  const int lane = world.ego_lane();
  add_vehicle(world, 1, lane, 20.0, world.ego().speed);
  add_vehicle(world, 2, lane - 1, 28.0, world.ego().speed);
  add_vehicle(world, 3, lane + 1, 50.0, world.ego().speed, ObjectClass::kTruck);
  CameraRenderer renderer = quiet_renderer();
  const cv::Mat background = renderer.render(empty);
  std::vector<RenderedVehicle> rendered;
  const cv::Mat image = renderer.render(world, &rendered);
  cv::Mat changed;
  cv::absdiff(image, background, changed);
  cv::cvtColor(changed, changed, cv::COLOR_BGR2GRAY);
  detect::NegativeWindowOptions options;
  options.window_px = {32, 24};
  options.margin_px = 2.0;
  const auto windows = detect::vehicle_free_windows(image.size(), annotated(rendered), options);
  ASSERT_GT(windows.size(), 50u);
  int touching = 0;
  for (const cv::Rect& w : windows) touching += cv::countNonZero(changed(w) > 10) > 0;
  // Only the vehicles' ground shadows reach past the boxes (0.3 m beyond the body).
  EXPECT_LT(touching, static_cast<int>(windows.size() / 20)) << "of " << windows.size();
}

}  // namespace
}  // namespace surround::sim
