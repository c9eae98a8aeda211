#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "sim_test_helpers.hpp"
#include "surround/drive/mot_ground_truth.hpp"
#include "surround/sim/camera_renderer.hpp"
#include "surround/sim/drive_export.hpp"
#include "surround/sim/ground_truth.hpp"

namespace surround::sim {
namespace {

using testing::add_vehicle;
using testing::empty_world;

CameraRenderer renderer_for_boxes() {
  const camera::PinholeCamera cam = camera::PinholeCamera::create({}, {}).value();
  return CameraRenderer::create(cam, CameraRenderParams{}, 1).value();
}

const RenderedVehicle* find(const std::vector<RenderedVehicle>& rendered, std::int32_t id) {
  for (const RenderedVehicle& r : rendered) {
    if (r.id == id) return &r;
  }
  return nullptr;
}

bool contains(const drive::ImageBoxTruth& b, const Eigen::Vector2d& uv) {
  return uv.x() >= b.left_px && uv.x() <= b.left_px + b.width_px && uv.y() >= b.top_px &&
         uv.y() <= b.top_px + b.height_px;
}

TEST(ImageBoxes, BoxContainsTheProjectionOfTheVehiclesCentreBottom) {
  World world = empty_world(3);
  const int lane = world.ego_lane();
  add_vehicle(world, 1, lane, 25.0, world.ego().speed);
  add_vehicle(world, 2, lane + 1, 12.0, world.ego().speed);
  add_vehicle(world, 3, lane - 1, 60.0, world.ego().speed, ObjectClass::kTruck);
  CameraRenderer renderer = renderer_for_boxes();
  std::vector<RenderedVehicle> rendered;
  const cv::Mat image = renderer.render(world, &rendered);
  ASSERT_EQ(rendered.size(), 3u);
  for (const EgoFrameVehicle& v : world.vehicles_in_ego_frame(150.0)) {
    const RenderedVehicle* r = find(rendered, v.id);
    ASSERT_NE(r, nullptr) << "vehicle " << v.id;
    const auto centre_bottom = renderer.camera().project(v.position.x(), v.position.y(), 0.0);
    ASSERT_TRUE(centre_bottom);
    EXPECT_TRUE(contains(r->box, *centre_bottom)) << "vehicle " << v.id;
    EXPECT_GE(r->box.left_px, 0.0);
    EXPECT_GE(r->box.top_px, 0.0);
    EXPECT_LE(r->box.left_px + r->box.width_px, image.cols);
    EXPECT_LE(r->box.top_px + r->box.height_px, image.rows);
    // Box height ~ f * height / distance of the rear face, to within the box's depth.
    const double rear_z = v.position.y() - 0.5 * v.length - renderer.camera().extrinsics().forward_offset;
    EXPECT_GT(r->box.height_px, 0.9 * renderer.camera().intrinsics().fy_px * v.height / (rear_z + v.length));
    EXPECT_LT(r->box.height_px, 1.1 * renderer.camera().intrinsics().fy_px * v.height / rear_z);
    EXPECT_GT(r->box.visible_fraction, 0.95) << "nothing is in front of vehicle " << v.id;
  }
}

TEST(ImageBoxes, VehicleHiddenBehindANearerTruckHasVisibleFractionNearZero) {
  World world = empty_world(3);
  const int lane = world.ego_lane();
  add_vehicle(world, 1, lane, 15.0, world.ego().speed, ObjectClass::kTruck);
  add_vehicle(world, 2, lane, 40.0, world.ego().speed);
  CameraRenderer renderer = renderer_for_boxes();
  std::vector<RenderedVehicle> rendered;
  renderer.render(world, &rendered);
  const RenderedVehicle* truck = find(rendered, 1);
  const RenderedVehicle* hidden = find(rendered, 2);
  ASSERT_NE(truck, nullptr);
  ASSERT_NE(hidden, nullptr);
  EXPECT_GT(hidden->silhouette_pixels, 200);
  EXPECT_LT(hidden->box.visible_fraction, 0.02);
  EXPECT_GT(truck->box.visible_fraction, 0.98);
  // Far to near: the hidden car is listed before the truck that covers it.
  EXPECT_EQ(rendered.front().id, 2);
}

TEST(ImageBoxes, PartlyCoveredVehicleHasAnIntermediateFraction) {
  World world = empty_world(3);
  const int lane = world.ego_lane();
  add_vehicle(world, 1, lane, 15.0, world.ego().speed);
  add_vehicle(world, 2, lane + 1, 30.0, world.ego().speed, ObjectClass::kTruck);
  CameraRenderer renderer = renderer_for_boxes();
  std::vector<RenderedVehicle> rendered;
  renderer.render(world, &rendered);
  const RenderedVehicle* far = find(rendered, 2);
  ASSERT_NE(far, nullptr);
  EXPECT_LE(far->box.visible_fraction, 1.0);
  EXPECT_GT(far->box.visible_fraction, 0.3);
}

TEST(ImageBoxes, VehicleCutByTheImageEdgeCountsThePartOutsideAsHidden) {
  World world = empty_world(3);
  add_vehicle(world, 1, world.ego_lane() + 1, 6.0, world.ego().speed);
  CameraRenderer renderer = renderer_for_boxes();
  std::vector<RenderedVehicle> rendered;
  const cv::Mat image = renderer.render(world, &rendered);
  ASSERT_EQ(rendered.size(), 1u);
  const RenderedVehicle& r = rendered.front();
  EXPECT_NEAR(r.box.left_px + r.box.width_px, image.cols, 1e-9) << "the box is clipped at the right edge";
  EXPECT_LT(r.in_image_fraction, 0.9);
  EXPECT_GT(r.in_image_fraction, 0.05);
  // Nothing covers it: what is hidden is what lies outside the image.
  EXPECT_NEAR(r.box.visible_fraction, r.in_image_fraction, 0.03);
}

TEST(ImageBoxes, VehiclesBehindTheCameraGetNoBoxAndTheImageIsUnchanged) {
  World world = empty_world(3);
  add_vehicle(world, 1, world.ego_lane(), -20.0, world.ego().speed);
  add_vehicle(world, 2, world.ego_lane(), 30.0, world.ego().speed);
  CameraRenderer a = renderer_for_boxes(), b = renderer_for_boxes();
  std::vector<RenderedVehicle> rendered;
  const cv::Mat with_boxes = a.render(world, &rendered);
  const cv::Mat plain = b.render(world);
  EXPECT_EQ(cv::norm(with_boxes, plain, cv::NORM_INF), 0.0);
  ASSERT_EQ(rendered.size(), 1u);
  EXPECT_EQ(rendered.front().id, 2);
}

TEST(ImageBoxes, WrittenDriveCarriesBoxesThatBecomeMotGroundTruth) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / ("surround_sim_boxes_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  DriveOptions options;
  options.duration = 0.4;
  ASSERT_TRUE(write_drive(preset("dense", 3).value(), options, dir.string()).ok());
  Result<drive::Drive> drive = drive::read_drive(dir.string());
  ASSERT_TRUE(drive.ok()) << drive.status().to_string();
  const camera::Intrinsics& in = drive->camera->intrinsics();
  int boxes = 0, without = 0;
  for (const drive::GroundTruthFrame& frame : drive->ground_truth) {
    for (const drive::VehicleTruth& v : frame.vehicles) {
      if (!v.image_box) {
        ++without;
        continue;
      }
      ++boxes;
      EXPECT_GE(v.image_box->left_px, 0.0);
      EXPECT_LE(v.image_box->left_px + v.image_box->width_px, in.width_px + 1e-9);
      EXPECT_LE(v.image_box->top_px + v.image_box->height_px, in.height_px + 1e-9);
      EXPECT_GE(v.image_box->visible_fraction, 0.0);
      EXPECT_LE(v.image_box->visible_fraction, 1.0);
    }
  }
  EXPECT_GT(boxes, 0);
  EXPECT_GT(without, 0) << "dense traffic has vehicles behind or beside the camera";
  Result<std::vector<drive::MotGroundTruthLine>> lines = drive::mot_ground_truth(*drive);
  ASSERT_TRUE(lines.ok()) << lines.status().to_string();
  EXPECT_EQ(static_cast<int>(lines->size()), boxes);
  for (const drive::MotGroundTruthLine& l : *lines) {
    EXPECT_GE(l.frame, 1);
    EXPECT_LE(l.frame, static_cast<int>(drive->camera_frames.size()));
    EXPECT_EQ(l.must_detect, l.box.visible_fraction >= 0.5 && l.box.height_px >= 20.0);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace surround::sim
