// The renderer's diagnostic keys (issue 6): vehicles as pure occluders, paint over the vehicles, no
// shadow patch. Each test renders the same world with the same seed in two modes and compares pixels.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include <opencv2/imgproc.hpp>

#include "sim_test_helpers.hpp"
#include "surround/common/config.hpp"
#include "surround/sim/camera_renderer.hpp"
#include "surround/sim/scenario.hpp"

namespace surround::sim {
namespace {

using testing::add_vehicle;
using testing::empty_world;
using testing::make_simulator;

CameraRenderParams quiet_params() {
  CameraRenderParams p;
  p.pixel_noise = 0.0;
  p.brightness_jitter = 0.0;
  p.contrast_jitter = 0.0;
  p.shadow_probability = 0.0;
  return p;
}

cv::Mat render_with(const World& world, const CameraRenderParams& p, std::vector<RenderedVehicle>* boxes = nullptr) {
  const camera::PinholeCamera cam = camera::PinholeCamera::create({}, {}).value();
  CameraRenderer renderer = CameraRenderer::create(cam, p, 1).value();
  return renderer.render(world, boxes);
}

double brightness(const cv::Vec3b& px) { return (px[0] + px[1] + px[2]) / 3.0; }

std::uint64_t fnv1a(const cv::Mat& image) {
  std::uint64_t h = 1469598103934665603ull;
  for (int row = 0; row < image.rows; ++row) {
    const std::uint8_t* p = image.ptr<std::uint8_t>(row);
    for (std::size_t k = 0; k < image.cols * image.elemSize(); ++k) h = (h ^ p[k]) * 1099511628211ull;
  }
  return h;
}

// A car ahead in the ego lane hides the ego lines behind it; one in the right lane stands beside them.
World world_with_cars() {
  World world = empty_world(3);
  add_vehicle(world, 1, world.ego_lane(), 14.0, world.ego().speed);
  add_vehicle(world, 2, world.ego_lane() + 1, 11.0, world.ego().speed);
  return world;
}

// The default render of a dense scene (shadow bands, noise, trucks) must stay byte for byte what it was
// before the diagnostic keys existed (2c9d8f1; the same drives, dense 7 and denser 9, were also written with
// both renderers and compared byte for byte). A deliberate change of the renderer updates the checksum.
TEST(RenderDiagnostics, DefaultRenderIsUnchanged) {
  Simulator sim = make_simulator("dense", 7);
  for (int i = 0; i < 200; ++i) sim.step();
  const camera::PinholeCamera cam = camera::PinholeCamera::create({}, {}).value();
  CameraRenderParams p;
  p.shadow_probability = 1.0;  // a shadow band in every stretch
  CameraRenderer renderer = CameraRenderer::create(cam, p, 11).value();
  std::vector<RenderedVehicle> boxes;
  const cv::Mat image = renderer.render(sim.world(), &boxes);
  ASSERT_GE(boxes.size(), 3u);
  EXPECT_EQ(fnv1a(image), 0xb51e25337d23a9e9ull) << std::hex << fnv1a(image);
}

// The empty road with its markings, without them (paint in the asphalt's grey) and with a paint 10 grey
// levels darker: a pixel where the first two differ has paint on it; one where the first and the last differ
// by 10 in every channel is wholly paint (no anti-aliased edge).
struct EmptyRoad {
  cv::Mat painted, bare, darker_paint;
  bool paint_at(int v, int u) const { return painted.at<cv::Vec3b>(v, u) != bare.at<cv::Vec3b>(v, u); }
  bool full_paint_at(int v, int u) const {
    const cv::Vec3b a = painted.at<cv::Vec3b>(v, u), b = darker_paint.at<cv::Vec3b>(v, u);
    return a[0] - b[0] == 10 && a[1] - b[1] == 10 && a[2] - b[2] == 10;
  }
};

EmptyRoad empty_road() {
  const World empty = empty_world(3);
  CameraRenderParams unpainted = quiet_params(), darker = quiet_params();
  unpainted.marking_grey = unpainted.asphalt_grey;
  darker.marking_grey -= 10.0;
  return {render_with(empty, quiet_params()), render_with(empty, unpainted), render_with(empty, darker)};
}

TEST(RenderDiagnostics, OccluderVehiclesOnlyHideThePaint) {
  const EmptyRoad road = empty_road();
  const World world = world_with_cars();
  CameraRenderParams p = quiet_params();
  p.diagnostic_occluder_vehicles = true;
  const cv::Mat occluded = render_with(world, p);
  const cv::Mat normal = render_with(world, quiet_params());
  // A pixel the occluders change had paint on the empty road; it is now darker (the road without it).
  int changed = 0, changed_normal = 0;
  for (int v = 0; v < occluded.rows; ++v) {
    for (int u = 0; u < occluded.cols; ++u) {
      const cv::Vec3b a = road.painted.at<cv::Vec3b>(v, u), b = occluded.at<cv::Vec3b>(v, u);
      if (normal.at<cv::Vec3b>(v, u) != a) ++changed_normal;
      if (a == b) continue;
      ++changed;
      EXPECT_TRUE(road.paint_at(v, u)) << "at " << u << ", " << v;
      EXPECT_LT(brightness(b), brightness(a)) << "at " << u << ", " << v;  // the paint is gone
    }
  }
  EXPECT_GT(changed, 20);                   // the ego lines behind the car ahead are gone
  EXPECT_GT(changed_normal, 20 * changed);  // the normal vehicles change far more
}

TEST(RenderDiagnostics, PaintOverVehiclesKeepsTheHiddenMarkings) {
  const EmptyRoad road = empty_road();
  const World world = world_with_cars();
  const cv::Mat normal = render_with(world, quiet_params());
  CameraRenderParams p = quiet_params();
  p.diagnostic_paint_over_vehicles = true;
  const cv::Mat painted = render_with(world, p);
  int hidden = 0, shown = 0, off_paint_changed = 0;
  for (int v = 0; v < normal.rows; ++v) {
    for (int u = 0; u < normal.cols; ++u) {
      const cv::Vec3b r = road.painted.at<cv::Vec3b>(v, u), n = normal.at<cv::Vec3b>(v, u), q = painted.at<cv::Vec3b>(v, u);
      if (!road.paint_at(v, u)) {
        // Off the paint the image is the normal one (up to rounding where a faint edge rounds away).
        off_paint_changed += cv::norm(q, n, cv::NORM_INF) > 1.0;
      } else if (road.full_paint_at(v, u) && cv::norm(n, r, cv::NORM_INF) > 30.0) {
        ++hidden;  // paint a vehicle hides is back, as on the empty road (to a tenth of the vehicle's change)
        shown += std::abs(brightness(q) - brightness(r)) < 0.1 * std::abs(brightness(n) - brightness(r)) + 1.5;
      }
    }
  }
  EXPECT_LE(off_paint_changed, 2);  // a few anti-aliased edge pixels, blended twice on the image
  EXPECT_GT(hidden, 20);
  EXPECT_GE(shown, 0.99 * hidden);
}

TEST(RenderDiagnostics, NoVehicleShadowLeavesTheGroundBesideAVehicle) {
  const World empty = empty_world(3);
  World world = empty_world(3);
  add_vehicle(world, 2, world.ego_lane() + 1, 11.0, world.ego().speed);
  const EgoFrameVehicle car = world.vehicles_in_ego_frame(150.0).front();
  const camera::PinholeCamera cam = camera::PinholeCamera::create({}, {}).value();
  // 0.1 m beyond the car's left side (towards the camera), at its middle: in the shadow patch, seen.
  const auto uv = cam.project(car.position.x() - 0.5 * car.width - 0.1, car.position.y(), 0.0);
  ASSERT_TRUE(uv);
  const cv::Point px(static_cast<int>(std::lround(uv->x())), static_cast<int>(std::lround(uv->y())));
  CameraRenderParams p = quiet_params();
  p.diagnostic_vehicle_shadow = false;
  const cv::Vec3b with_shadow = render_with(world, quiet_params()).at<cv::Vec3b>(px);
  const cv::Vec3b without = render_with(world, p).at<cv::Vec3b>(px);
  const cv::Vec3b road = render_with(empty, quiet_params()).at<cv::Vec3b>(px);
  EXPECT_LT(brightness(with_shadow), 60.0);
  EXPECT_EQ(without, road);
}

TEST(RenderDiagnostics, TheGroundTruthBoxesAreTheSameInEveryMode) {
  const World world = world_with_cars();
  std::vector<RenderedVehicle> normal, occluded, painted, unshadowed;
  render_with(world, quiet_params(), &normal);
  CameraRenderParams p = quiet_params();
  p.diagnostic_occluder_vehicles = true;
  render_with(world, p, &occluded);
  p = quiet_params();
  p.diagnostic_paint_over_vehicles = true;
  render_with(world, p, &painted);
  p = quiet_params();
  p.diagnostic_vehicle_shadow = false;
  render_with(world, p, &unshadowed);
  ASSERT_EQ(normal.size(), 2u);
  for (const auto* other : {&occluded, &painted, &unshadowed}) {
    ASSERT_EQ(other->size(), normal.size());
    for (std::size_t k = 0; k < normal.size(); ++k) {
      EXPECT_EQ((*other)[k].id, normal[k].id);
      EXPECT_EQ((*other)[k].box.left_px, normal[k].box.left_px);
      EXPECT_EQ((*other)[k].box.height_px, normal[k].box.height_px);
      EXPECT_EQ((*other)[k].box.visible_fraction, normal[k].box.visible_fraction);
    }
  }
}

TEST(RenderDiagnostics, KeysAreReadFromTheCameraRenderSection) {
  ScenarioConfig config = preset("dense", 1).value();
  EXPECT_FALSE(config.camera_render.diagnostic_occluder_vehicles);
  EXPECT_FALSE(config.camera_render.diagnostic_paint_over_vehicles);
  EXPECT_TRUE(config.camera_render.diagnostic_vehicle_shadow);
  auto reader = ConfigReader::from_string(
      "camera_render:\n  diagnostic_occluder_vehicles: true\n  diagnostic_paint_over_vehicles: true\n"
      "  diagnostic_vehicle_shadow: false\n");
  ASSERT_TRUE(reader.ok());
  ASSERT_TRUE(apply_config(*reader, config).ok());
  EXPECT_TRUE(config.camera_render.diagnostic_occluder_vehicles);
  EXPECT_TRUE(config.camera_render.diagnostic_paint_over_vehicles);
  EXPECT_FALSE(config.camera_render.diagnostic_vehicle_shadow);
  auto bad = ConfigReader::from_string("camera_render:\n  diagnostic_vehicle_shadow: 3\n");
  ASSERT_TRUE(bad.ok());
  const Status st = apply_config(*bad, config);
  EXPECT_FALSE(st.ok());
  EXPECT_NE(st.message().find("camera_render.diagnostic_vehicle_shadow"), std::string::npos) << st.message();
}

}  // namespace
}  // namespace surround::sim
