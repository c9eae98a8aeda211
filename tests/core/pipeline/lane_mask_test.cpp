// The lane stage's vehicle mask from radar/lidar object tracks (seed 5.4.1): the image box of a
// track's 3-D box, the new pipeline keys, and a seeded synthetic drive in which only the object
// tracks know the vehicles (no camera detection) and their markings are still removed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "object_image_box.hpp"
#include "stages.hpp"
#include "surround/common/config.hpp"
#include "surround/pipeline/pipeline.hpp"
#include "surround/sim/camera_renderer.hpp"
#include "surround/sim/ground_truth.hpp"
#include "surround/sim/sensors.hpp"
#include "surround/sim/simulator.hpp"

namespace surround::pipeline {
namespace {

TrackedObject object_at(double x, double z, double heading = 0.0) {
  TrackedObject o;
  o.position = {x, z};
  o.width = 1.8;
  o.length = 4.5;
  o.heading = heading;
  o.confirmed = true;
  return o;
}

// Corners (x, z, height) of the object's box, computed here independently of the pipeline.
std::vector<Eigen::Vector3d> corners_of(const TrackedObject& o, double height) {
  const double c = std::cos(o.heading), s = std::sin(o.heading);
  std::vector<Eigen::Vector3d> out;
  for (double along : {-0.5 * o.length, 0.5 * o.length}) {
    for (double across : {-0.5 * o.width, 0.5 * o.width}) {
      // forward (-sin, cos), right (cos, sin) for a CCW heading
      const double x = o.position.x() - along * s + across * c;
      const double z = o.position.y() + along * c + across * s;
      for (double h : {0.0, height}) out.emplace_back(x, z, h);
    }
  }
  return out;
}

bool contains(const cv::Rect2d& box, const Eigen::Vector2d& uv, double tolerance = 1e-6) {
  return uv.x() >= box.x - tolerance && uv.x() <= box.x + box.width + tolerance && uv.y() >= box.y - tolerance &&
         uv.y() <= box.y + box.height + tolerance;
}

TEST(ObjectImageBox, CoversTheImageFootprintOfAHandPlacedObject) {
  const camera::PinholeCamera cam;  // 704 x 480, f = 600 px, 1.3 m high, 1.5 m ahead of the ego origin
  const TrackedObject o = object_at(3.7, 20.0, 0.15);  // right lane, turned a little left
  const auto box = object_image_box(o, 1.5, cam, cv::Size(704, 480));
  ASSERT_TRUE(box.has_value());
  double u_min = 1e9, u_max = -1e9, v_min = 1e9, v_max = -1e9;
  for (const Eigen::Vector3d& c : corners_of(o, 1.5)) {
    const auto uv = cam.project(c.x(), c.y(), c.z());
    ASSERT_TRUE(uv.has_value());
    EXPECT_TRUE(contains(*box, *uv)) << "corner (" << c.transpose() << ") at " << uv->transpose();
    u_min = std::min(u_min, uv->x()), u_max = std::max(u_max, uv->x());
    v_min = std::min(v_min, uv->y()), v_max = std::max(v_max, uv->y());
  }
  // Every corner is in the image, so the box is exactly their bounding rectangle.
  EXPECT_NEAR(box->x, u_min, 1e-6);
  EXPECT_NEAR(box->x + box->width, u_max, 1e-6);
  EXPECT_NEAR(box->y, v_min, 1e-6);
  EXPECT_NEAR(box->y + box->height, v_max, 1e-6);
  // Ground points under the vehicle (its footprint) all fall in the box; ground beside it does not.
  const double c = std::cos(o.heading), s = std::sin(o.heading);
  for (double a = -2.25; a <= 2.25; a += 0.25) {
    for (double b = -0.9; b <= 0.9; b += 0.15) {
      const auto uv = cam.project(o.position.x() - a * s + b * c, o.position.y() + a * c + b * s, 0.0);
      ASSERT_TRUE(uv.has_value());
      EXPECT_TRUE(contains(*box, *uv));
    }
  }
  const auto ego_right_marking = cam.project(1.85, 20.0, 0.0);  // 1.85 m left of the box's near side
  EXPECT_FALSE(contains(*box, *ego_right_marking));
  // A truck's taller box reaches higher in the image and covers the car's box.
  const auto truck = object_image_box(o, 3.5, cam, cv::Size(704, 480));
  ASSERT_TRUE(truck.has_value());
  EXPECT_LT(truck->y, box->y - 10.0);
  EXPECT_NEAR(truck->y + truck->height, box->y + box->height, 1e-6);
}

TEST(ObjectImageBox, AnObjectBehindTheCameraOrOutsideTheImageGivesNone) {
  const camera::PinholeCamera cam;
  const cv::Size size(704, 480);
  EXPECT_FALSE(object_image_box(object_at(0.0, -12.0), 1.5, cam, size).has_value());  // behind the ego
  // Between the ego origin and the near plane 1 m ahead of the camera (z 2.5 m): nothing is ahead.
  EXPECT_FALSE(object_image_box(object_at(3.7, -0.5), 1.5, cam, size).has_value());
  EXPECT_FALSE(object_image_box(object_at(40.0, 10.0), 1.5, cam, size).has_value());  // far right, out of view
}

TEST(ObjectImageBox, AVehicleBesideTheCameraIsClippedToTheImageEdge) {
  const camera::PinholeCamera cam;
  // Close on the right (centre 2.5 m right), its rear 0.75 m and its front 5.25 m ahead of the ego
  // origin: the part beyond the near plane (z >= 2.5 m) covers the image's right edge down to the bottom.
  const auto box = object_image_box(object_at(2.5, 3.0), 1.5, cam, cv::Size(704, 480));
  ASSERT_TRUE(box.has_value());
  EXPECT_NEAR(box->x + box->width, 704.0, 1e-9);
  EXPECT_NEAR(box->y + box->height, 480.0, 1e-9);
  EXPECT_GT(box->x, 352.0);  // only on the right half
}

TEST(ObjectImageBox, ScalesWithAnImageOfAnotherSizeThanTheCalibration) {
  const camera::PinholeCamera cam;
  const TrackedObject o = object_at(-3.7, 15.0);
  const auto full = object_image_box(o, 1.5, cam, cv::Size(704, 480));
  const auto half = object_image_box(o, 1.5, cam, cv::Size(352, 240));
  ASSERT_TRUE(full && half);
  EXPECT_NEAR(half->x, full->x / 2, 1e-9);
  EXPECT_NEAR(half->y, full->y / 2, 1e-9);
  EXPECT_NEAR(half->width, full->width / 2, 1e-9);
  EXPECT_NEAR(half->height, full->height / 2, 1e-9);
}

TEST(PipelineParams, LaneMaskKeysAreReadAndTheirErrorsNameTheKey) {
  auto ok = ConfigReader::from_string(
      "pipeline:\n  lane_mask_object_tracks: false\n  lane_mask_car_height: 1.7\n  lane_mask_truck_height: 4.0\n");
  ASSERT_TRUE(ok.ok());
  auto params = load_pipeline_params(*ok);
  ASSERT_TRUE(params.ok()) << params.status().to_string();
  EXPECT_FALSE(params->lane_mask_object_tracks);
  EXPECT_DOUBLE_EQ(params->lane_mask_car_height, 1.7);
  EXPECT_DOUBLE_EQ(params->lane_mask_truck_height, 4.0);
  EXPECT_TRUE(PipelineParams{}.lane_mask_object_tracks);  // on by default

  for (const char* text : {"pipeline:\n  lane_mask_car_height: 0.1\n", "pipeline:\n  lane_mask_truck_height: 9\n",
                           "pipeline:\n  lane_mask_object_tracks: 3\n"}) {
    auto cfg = ConfigReader::from_string(text);
    ASSERT_TRUE(cfg.ok());
    auto bad = load_pipeline_params(*cfg);
    ASSERT_FALSE(bad.ok()) << text;
    const std::string key = std::string(text).substr(12, std::string(text).find(':', 12) - 12);
    EXPECT_NE(bad.status().message().find(key), std::string::npos) << bad.status().message();
  }
  // Set in code, past the loader: Pipeline::create names the key.
  PipelineParams p;
  p.decode_camera = false;
  p.lane_mask_truck_height = 0.0;
  auto pipe = Pipeline::create(p, std::nullopt);
  ASSERT_FALSE(pipe.ok());
  EXPECT_NE(pipe.status().message().find("pipeline.lane_mask_truck_height"), std::string::npos)
      << pipe.status().message();
}

TEST(LaneStage, ObjectTracksReachTheMaskPredictedToTheFrame) {
  auto shared = std::make_shared<SharedState>(PipelineParams{}, camera::PinholeCamera());
  shared->lanes = std::move(lane::LaneTracker::create(shared->params.lanes, shared->camera)).value();
  // A lidar car 20 m ahead in the right lane, seen in 5 scans at 10 Hz, moving 2 m/s slower than
  // the ego (20 m/s): confirmed, and 0.5 m nearer after 0.25 s.
  for (int k = 0; k < 5; ++k) {
    CanSample c;
    c.timestamp_ns = seconds_to_ns(0.1 * k);
    c.speed = 20.0;
    ASSERT_TRUE(shared->ego.add(c).ok());
    ObjectScan s;
    s.timestamp_ns = c.timestamp_ns;
    s.kind = SensorKind::kLidar;
    s.sensor_id = "lidar_front";
    ObjectMeasurement m;
    m.object_id = 1;
    m.position = {3.7, 20.0 - 0.2 * k};
    m.relative_velocity = Eigen::Vector2d(0.0, -2.0);
    m.width = 1.8;
    m.length = 4.5;
    m.heading = 0.0;
    m.object_class = ObjectClass::kCar;
    s.objects.push_back(m);
    ASSERT_TRUE(shared->tracker.process_scan(s, shared->ego).ok());
  }
  CanSample c;
  c.timestamp_ns = seconds_to_ns(0.65);
  c.speed = 20.0;
  ASSERT_TRUE(shared->ego.add(c).ok());
  const TimestampNs t = seconds_to_ns(0.65);
  const auto before = shared->tracker.tracks_at(t, shared->ego);
  ASSERT_EQ(before.size(), 1u);
  const auto expected = object_image_box(before[0], shared->params.lane_mask_car_height, camera::PinholeCamera(),
                                         cv::Size(704, 480));
  ASSERT_TRUE(expected.has_value());

  auto stage = make_lane_stage(shared);
  FrameInput input;
  input.timestamp_ns = t;
  FrameContext context;
  context.input = &input;
  context.image = cv::Mat(480, 704, CV_8UC3, cv::Scalar(80, 80, 80));
  ASSERT_TRUE(stage->process(context).ok());
  ASSERT_EQ(shared->lane_mask.object_boxes.size(), 1u);
  EXPECT_TRUE(shared->lane_mask.camera_boxes.empty());
  EXPECT_NEAR(shared->lane_mask.object_boxes[0].x, expected->x, 1e-9);
  EXPECT_NEAR(shared->lane_mask.object_boxes[0].y + shared->lane_mask.object_boxes[0].height,
              expected->y + expected->height, 1e-9);
  // Predicting for the mask leaves the tracker as it was.
  const auto after = shared->tracker.tracks_at(t, shared->ego);
  ASSERT_EQ(after.size(), 1u);
  EXPECT_EQ(after[0].position, before[0].position);
  EXPECT_EQ(shared->tracker.time(), std::optional<TimestampNs>(seconds_to_ns(0.4)));

  shared->params.lane_mask_object_tracks = false;
  ASSERT_TRUE(stage->process(context).ok());
  EXPECT_TRUE(shared->lane_mask.object_boxes.empty());
  shared->params.lane_mask_object_tracks = true;
  shared->params.lane_vehicle_mask = false;  // the master switch
  ASSERT_TRUE(stage->process(context).ok());
  EXPECT_TRUE(shared->lane_mask.object_boxes.empty());
}

// Dense synthetic traffic, 4 s at 10 Hz, through the public pipeline with camera detection off:
// only the radar/lidar tracks know the vehicles.
struct MaskRun {
  long object_boxes = 0, camera_boxes = 0, candidates = 0, removed = 0;
  double truth_area = 0, truth_area_covered = 0;  // [px] of visible truth boxes below the horizon
};

MaskRun run_dense_drive(bool object_tracks) {
  MaskRun run;
  auto config = sim::preset("dense", 5);
  EXPECT_TRUE(config.ok());
  auto sim = sim::Simulator::create(*config);
  EXPECT_TRUE(sim.ok());
  const camera::PinholeCamera cam(config->camera_intrinsics, config->camera_extrinsics);
  auto renderer = sim::CameraRenderer::create(cam, config->camera_render, 5);
  auto sensors = sim::SensorSuite::create(config->sensors, 5, sim->now());
  EXPECT_TRUE(renderer.ok() && sensors.ok());
  PipelineParams params;
  params.enable_map = false;
  params.enable_detection = false;
  params.lane_mask_object_tracks = object_tracks;
  auto pipe = Pipeline::create(params, cam);
  EXPECT_TRUE(pipe.ok()) << pipe.status().to_string();
  if (!pipe.ok()) return run;
  const double horizon = cam.horizon_row_px();
  const int steps_per_frame = static_cast<int>(std::lround(0.1 / config->step));
  for (int f = 0; f < 40; ++f) {
    FrameInput in;
    for (int s = 0; s < steps_per_frame; ++s) {
      sim->step();
      sensors->sample(sim->world(), in.can, in.scans);
    }
    in.frame_index = static_cast<std::uint64_t>(f);
    in.timestamp_ns = sim->now();
    std::vector<sim::RenderedVehicle> rendered;
    in.camera = CameraInput{"front", {}, renderer->render(sim->world(), &rendered)};
    auto result = (*pipe)->process(in);
    EXPECT_TRUE(result.ok()) << result.status().to_string();
    if (!result.ok()) return run;
    const LaneMaskReport mask = (*pipe)->last_lane_mask();
    run.object_boxes += static_cast<long>(mask.object_boxes.size());
    run.camera_boxes += static_cast<long>(mask.camera_boxes.size());
    run.candidates += mask.candidates;
    run.removed += mask.candidates_on_vehicles;
    if (f < 10) continue;  // tracks need a few scans to be confirmed
    cv::Mat covered = cv::Mat::zeros(480, 704, CV_8UC1), truth = cv::Mat::zeros(480, 704, CV_8UC1);
    for (const cv::Rect2d& b : mask.object_boxes) covered(cv::Rect(b) & cv::Rect(0, 0, 704, 480)).setTo(255);
    for (const sim::RenderedVehicle& v : rendered) {
      if (v.box.visible_fraction < 0.5) continue;
      truth(cv::Rect(cv::Rect2d(v.box.left_px, v.box.top_px, v.box.width_px, v.box.height_px)) &
            cv::Rect(0, 0, 704, 480))
          .setTo(255);
    }
    truth.rowRange(0, static_cast<int>(std::ceil(horizon))).setTo(0);  // markings lie below the horizon
    cv::Mat both;
    cv::bitwise_and(truth, covered, both);
    run.truth_area += cv::countNonZero(truth);
    run.truth_area_covered += cv::countNonZero(both);
  }
  return run;
}

TEST(LaneMaskScenario, MarkingsUnderVehiclesKnownOnlyToTheObjectTrackerAreRemoved) {
  const MaskRun off = run_dense_drive(false);
  const MaskRun on = run_dense_drive(true);
  std::printf("dense seed 5, 40 frames, no camera detection: %ld object boxes, %ld of %ld candidates removed; "
              "%.0f %% of the visible truth boxes' area below the horizon covered\n",
              on.object_boxes, on.removed, on.candidates, 100.0 * on.truth_area_covered / std::max(on.truth_area, 1.0));
  EXPECT_EQ(on.camera_boxes, 0);
  EXPECT_GT(on.object_boxes, 40);          // more than one vehicle per frame on average
  EXPECT_GT(on.removed, on.candidates / 50);  // > 2 % of the candidates were on vehicles
  EXPECT_GT(on.truth_area, 0.0);
  EXPECT_GT(on.truth_area_covered / on.truth_area, 0.8);
  EXPECT_EQ(off.object_boxes, 0);
  EXPECT_EQ(off.removed, 0);
}

}  // namespace
}  // namespace surround::pipeline
