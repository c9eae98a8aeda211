#include "surround/pipeline/pipeline.hpp"
#include "surround/detect/ground_gate.hpp"
#include "surround/sim/camera_renderer.hpp"
#include "surround/sim/simulator.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

namespace surround::pipeline {
namespace {

FrameInput frame_at(std::uint64_t index, double t, double speed = 20.0) {
  FrameInput f;
  f.frame_index = index;
  f.timestamp_ns = seconds_to_ns(t);
  CanSample c;
  c.timestamp_ns = f.timestamp_ns;
  c.speed = speed;
  f.can.push_back(c);
  ObjectScan s;
  s.timestamp_ns = f.timestamp_ns;
  s.kind = SensorKind::kLidar;
  s.sensor_id = "lidar_front";
  ObjectMeasurement m;
  m.object_id = 1;
  m.position = {3.7, 30.0};
  s.objects.push_back(m);
  f.scans.push_back(s);
  return f;
}

TEST(ValidateFrame, AcceptsAWellFormedFrame) { EXPECT_TRUE(validate_frame(frame_at(0, 1.0), std::nullopt).ok()); }

TEST(ValidateFrame, RejectsNonFiniteAndOutOfRangeValuesNamingTheField) {
  auto f = frame_at(3, 1.0);
  f.can[0].yaw_rate = std::nan("");
  Status s = validate_frame(f, std::nullopt);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("frame 3: can[0]"), std::string::npos) << s.message();

  f = frame_at(3, 1.0);
  f.can[0].speed = -1;
  s = validate_frame(f, std::nullopt);
  EXPECT_NE(s.message().find("speed"), std::string::npos) << s.message();

  f = frame_at(3, 1.0);
  f.scans[0].objects[0].width = -2.0;
  s = validate_frame(f, std::nullopt);
  EXPECT_NE(s.message().find("objects[0].width"), std::string::npos) << s.message();

  f = frame_at(3, 1.0);
  f.scans[0].objects[0].position_covariance = Eigen::Matrix2d{{1.0, 2.0}, {2.0, 1.0}};  // not PD
  s = validate_frame(f, std::nullopt);
  EXPECT_NE(s.message().find("not positive definite"), std::string::npos) << s.message();
}

TEST(ValidateFrame, RejectsTimeGoingBackwardsAndMeasurementsFromTheFuture) {
  Status back = validate_frame(frame_at(1, 1.0), seconds_to_ns(2.0));
  EXPECT_EQ(back.code(), StatusCode::kOutOfRange);
  auto f = frame_at(1, 1.0);
  f.scans[0].timestamp_ns = seconds_to_ns(1.5);
  Status future = validate_frame(f, std::nullopt);
  EXPECT_EQ(future.code(), StatusCode::kOutOfRange);
  EXPECT_NE(future.message().find("later than the frame"), std::string::npos);
}

TEST(Pipeline, RunsEveryStageAndReportsItsTiming) {
  auto p = Pipeline::create(PipelineParams{}, std::nullopt);
  ASSERT_TRUE(p.ok()) << p.status().to_string();
  auto r = (*p)->process(frame_at(0, 1.0));
  ASSERT_TRUE(r.ok()) << r.status().to_string();
  std::vector<std::string> names;
  for (const auto& t : r->timings) {
    names.push_back(t.stage);
    EXPECT_GE(t.duration, 0.0);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"camera_decode", "ego_motion", "lanes", "tracking", "drivability_map", "recommender"}));
  EXPECT_TRUE(r->ego_motion_valid);
  EXPECT_DOUBLE_EQ(r->ego_speed, 20.0);
}

TEST(Pipeline, WithoutEgoMotionTheMapIsBuiltButNoRecommendationIsGiven) {
  auto p = Pipeline::create(PipelineParams{}, std::nullopt);
  ASSERT_TRUE(p.ok()) << p.status().to_string();
  auto no_can = frame_at(0, 1.0);
  no_can.can.clear();
  auto r = (*p)->process(no_can);
  ASSERT_TRUE(r.ok()) << r.status().to_string();
  EXPECT_FALSE(r->ego_motion_valid);
  EXPECT_TRUE(r->map_valid);
  EXPECT_FALSE(r->recommendations_valid);
  EXPECT_TRUE(r->recommendations.empty());
  // Once the CAN speed arrives, the recommender advises again, for both sides.
  r = (*p)->process(frame_at(1, 1.1));
  ASSERT_TRUE(r.ok()) << r.status().to_string();
  EXPECT_TRUE(r->ego_motion_valid);
  EXPECT_TRUE(r->recommendations_valid);
  EXPECT_EQ(r->recommendations.size(), 2u);
}

TEST(Pipeline, ConfirmedTrackGetsTheLaneOfItsLateralPosition) {
  auto p = Pipeline::create(PipelineParams{}, std::nullopt);
  ASSERT_TRUE(p.ok()) << p.status().to_string();
  PerceptionResult last;
  for (int i = 0; i < 10; ++i) {
    auto f = frame_at(i, 1.0 + 0.1 * i, 0.0);
    auto r = (*p)->process(f);
    ASSERT_TRUE(r.ok());
    last = *r;
  }
  ASSERT_EQ(last.tracks.size(), 1u);
  EXPECT_EQ(last.tracks[0].lane_index, 1);  // x = 3.7 m: the right adjacent lane
}

TEST(Pipeline, UndecodableImageIsAnErrorAndThePipelineCarriesOn) {
  auto p = Pipeline::create(PipelineParams{}, std::nullopt);
  ASSERT_TRUE(p.ok()) << p.status().to_string();
  auto bad = frame_at(0, 1.0);
  bad.camera = CameraInput{"front", {1, 2, 3, 4}, {}};
  auto r = (*p)->process(bad);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("could not be decoded"), std::string::npos);
  cv::Mat img(48, 64, CV_8UC3, cv::Scalar(10, 20, 30));
  std::vector<std::uint8_t> png;
  cv::imencode(".png", img, png);
  auto good = frame_at(1, 1.1);
  good.camera = CameraInput{"front", png, {}};
  auto ok = (*p)->process(good);
  ASSERT_TRUE(ok.ok()) << ok.status().to_string();
  EXPECT_EQ((*p)->last_image().cols, 64);
}

TEST(Pipeline, DetectionStageRunsTheConfiguredModelOnFramesWithAnImage) {
  PipelineParams params;
  params.enable_detection = true;
  params.detection_model = std::string(SURROUND_SOURCE_DIR) + "/models/hog_svm_vehicle.yml";
  auto p = Pipeline::create(params, std::nullopt);
  ASSERT_TRUE(p.ok()) << p.status().to_string();
  // Without an image the stage has nothing to do and says so (detections not valid).
  auto no_image = (*p)->process(frame_at(0, 1.0));
  ASSERT_TRUE(no_image.ok()) << no_image.status().to_string();
  EXPECT_FALSE(no_image->detections_valid);
  cv::Mat img(480, 704, CV_8UC3);
  cv::randu(img, cv::Scalar::all(0), cv::Scalar::all(255));
  std::vector<std::uint8_t> jpeg;
  cv::imencode(".jpg", img, jpeg);
  auto f = frame_at(1, 1.1);
  f.camera = CameraInput{"front", jpeg, {}};
  auto r = (*p)->process(f);
  ASSERT_TRUE(r.ok()) << r.status().to_string();
  EXPECT_TRUE(r->detections_valid);
  std::vector<std::string> names;
  for (const auto& t : r->timings) names.push_back(t.stage);
  EXPECT_EQ(names, (std::vector<std::string>{"camera_decode", "ego_motion", "lanes", "vehicle_detection",
                                             "image_tracking", "tracking", "integration", "drivability_map",
                                             "recommender"}));
  EXPECT_TRUE(r->vehicles_valid);  // the integration stage ran on this frame's (possibly no) image tracks
  for (const ImageDetection& d : r->detections) {
    EXPECT_GE(d.score, params.detection_score_threshold);
    EXPECT_GE(d.width_px, params.detection_min_width_px);
    EXPECT_GE(d.left_px, -1.0);
    EXPECT_LE(d.left_px + d.width_px, img.cols + 1.0);
  }
}

// Seed 5.4 in the pipeline: with pipeline.detection_ground_gate on, every reported detection fits a
// vehicle standing on the ground below the horizon the pipeline knows (here the calibrated camera's;
// the lane tracker is off so no vanishing point replaces it), and the same frames without the gate
// report boxes that do not (so the gate, not the images, makes the difference). Rendered dense
// traffic and the synthetic model, every score kept.
TEST(Pipeline, GroundGateUsesThePipelinesHorizonAndDropsBoxesThatCannotStandOnTheRoad) {
  auto config = sim::preset("dense", 3);
  ASSERT_TRUE(config.ok());
  auto sim = sim::Simulator::create(*config);
  ASSERT_TRUE(sim.ok());
  const camera::PinholeCamera camera(config->camera_intrinsics, config->camera_extrinsics);
  auto renderer = sim::CameraRenderer::create(camera, config->camera_render, 3);
  ASSERT_TRUE(renderer.ok());
  std::vector<std::vector<std::uint8_t>> images;
  for (int f = 0; f < 4; ++f) {
    for (int s = 0; s < 50; ++s) sim->step();
    std::vector<std::uint8_t> png;
    cv::imencode(".png", renderer->render(sim->world(), nullptr), png);
    images.push_back(std::move(png));
  }
  auto run = [&](bool gate) {
    PipelineParams params;
    params.enable_lanes = false;
    params.enable_detection = true;
    params.detection_score_threshold = 0.0;
    params.detection_min_width_px = 24;
    params.detection_model = std::string(SURROUND_SOURCE_DIR) + "/models/hog_svm_synthetic.yml";
    params.detection_ground_gate.enabled = gate;
    params.detection_ground_gate.horizon_row_px = -5000.0;  // replaced by the pipeline's horizon
    std::vector<ImageDetection> all;
    auto p = Pipeline::create(params, camera);
    EXPECT_TRUE(p.ok()) << p.status().to_string();
    if (!p.ok()) return all;
    for (std::size_t i = 0; i < images.size(); ++i) {
      auto f = frame_at(static_cast<int>(i), 1.0 + 0.1 * static_cast<double>(i));
      f.camera = CameraInput{"front", images[i], {}};
      auto r = (*p)->process(f);
      EXPECT_TRUE(r.ok()) << r.status().to_string();
      if (r.ok()) all.insert(all.end(), r->detections.begin(), r->detections.end());
    }
    return all;
  };
  detect::GroundGateParams check;
  check.enabled = true;
  check.horizon_row_px = camera.horizon_row_px();
  const int width = camera.intrinsics().width_px;
  const std::vector<ImageDetection> ungated = run(false);
  const std::vector<ImageDetection> gated = run(true);
  int ungated_failing = 0;
  for (const ImageDetection& d : ungated) ungated_failing += detect::passes_ground_gate(d, check, width) ? 0 : 1;
  EXPECT_GT(ungated_failing, 0) << ungated.size() << " detections without the gate";
  EXPECT_FALSE(gated.empty());
  for (const ImageDetection& d : gated) {
    EXPECT_TRUE(detect::passes_ground_gate(d, check, width))
        << d.left_px << "," << d.top_px << " " << d.width_px << "x" << d.height_px;
  }
}

TEST(PipelineParams, GroundGateSectionIsReadAndItsErrorsNameTheKey) {
  auto cfg = ConfigReader::from_string(
      "pipeline:\n  detection_ground_gate:\n    enabled: true\n    max_width_per_row: 2.5\n");
  ASSERT_TRUE(cfg.ok());
  auto params = load_pipeline_params(*cfg);
  ASSERT_TRUE(params.ok()) << params.status().to_string();
  EXPECT_TRUE(params->detection_ground_gate.enabled);
  EXPECT_DOUBLE_EQ(params->detection_ground_gate.max_width_per_row, 2.5);
  EXPECT_FALSE(PipelineParams{}.detection_ground_gate.enabled);  // off by default

  auto bad = ConfigReader::from_string("pipeline:\n  detection_ground_gate:\n    min_width_per_row: -1\n");
  ASSERT_TRUE(bad.ok());
  auto rejected = load_pipeline_params(*bad);
  ASSERT_FALSE(rejected.ok());
  EXPECT_NE(rejected.status().message().find("pipeline.detection_ground_gate.min_width_per_row"), std::string::npos)
      << rejected.status().message();

  PipelineParams direct;
  direct.detection_ground_gate.max_width_per_row = 0.1;  // below min_width_per_row
  auto p = Pipeline::create(direct, std::nullopt);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.status().message().find("pipeline.detection_ground_gate.max_width_per_row"), std::string::npos)
      << p.status().to_string();
}

TEST(Pipeline, AMissingOrUnnamedDetectionModelIsAClearError) {
  PipelineParams params;
  params.enable_detection = true;
  auto unnamed = Pipeline::create(params, std::nullopt);
  ASSERT_FALSE(unnamed.ok());
  EXPECT_NE(unnamed.status().message().find("pipeline.detection_model"), std::string::npos);
  params.detection_model = "/no/such/model.yml";
  auto missing = Pipeline::create(params, std::nullopt);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("pipeline.detection_model"), std::string::npos);
  EXPECT_NE(missing.status().message().find("/no/such/model.yml"), std::string::npos) << missing.status().to_string();
}

TEST(Pipeline, AnUnknownImageTrackerMethodIsAClearError) {
  PipelineParams params;
  params.enable_detection = true;
  params.detection_model = std::string(SURROUND_SOURCE_DIR) + "/models/hog_svm_vehicle.yml";
  params.image_tracker.method = "magic";
  auto p = Pipeline::create(params, std::nullopt);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.status().message().find("pipeline.image_tracker"), std::string::npos) << p.status().to_string();
  EXPECT_NE(p.status().message().find("magic"), std::string::npos) << p.status().to_string();
  params.enable_image_tracking = false;  // not built, so not checked
  EXPECT_TRUE(Pipeline::create(params, std::nullopt).ok());
}

TEST(PipelineParams, LoadsTheFusionSectionAndNamesItsBadKeys) {
  auto cfg = ConfigReader::from_string("fusion:\n  gate_lateral: 2.5\n  enable_size_gate: false\n");
  ASSERT_TRUE(cfg.ok());
  auto params = load_pipeline_params(*cfg);
  ASSERT_TRUE(params.ok()) << params.status().to_string();
  EXPECT_DOUBLE_EQ(params->fusion.gate_lateral, 2.5);
  EXPECT_FALSE(params->fusion.enable_size_gate);
  auto bad = ConfigReader::from_string("fusion:\n  lane_hold_frames: -2\n");
  ASSERT_TRUE(bad.ok());
  auto rejected = load_pipeline_params(*bad);
  ASSERT_FALSE(rejected.ok());
  EXPECT_EQ(rejected.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(rejected.status().message().find("fusion.lane_hold_frames"), std::string::npos)
      << rejected.status().message();
}

TEST(PipelineParams, LoadsTheImageTrackerSectionAndNamesItsBadKeys) {
  auto cfg = ConfigReader::from_string("image_tracker:\n  confirm_frames: 5\n  track_score_gain: 0.5\n");
  ASSERT_TRUE(cfg.ok());
  auto params = load_pipeline_params(*cfg);
  ASSERT_TRUE(params.ok()) << params.status().to_string();
  EXPECT_EQ(params->image_tracker.confirm_frames, 5);
  EXPECT_DOUBLE_EQ(params->image_tracker.track_score_gain, 0.5);
  EXPECT_EQ(params->image_tracker.method, "kalman");

  // The older pipeline.image_tracker_method still picks the method over the section's.
  auto both = ConfigReader::from_string("pipeline:\n  image_tracker_method: particle\nimage_tracker:\n  method: kalman\n");
  ASSERT_TRUE(both.ok());
  auto overridden = load_pipeline_params(*both);
  ASSERT_TRUE(overridden.ok()) << overridden.status().to_string();
  EXPECT_EQ(overridden->image_tracker.method, "particle");

  for (const char* yaml : {"image_tracker:\n  track_score_gain: 2\n", "image_tracker:\n  confirm_frames: 0\n"}) {
    auto bad = ConfigReader::from_string(yaml);
    ASSERT_TRUE(bad.ok());
    auto rejected = load_pipeline_params(*bad);
    ASSERT_FALSE(rejected.ok()) << yaml;
    EXPECT_NE(rejected.status().message().find("image_tracker."), std::string::npos) << rejected.status().message();
  }
  auto unknown = ConfigReader::from_string("image_tracker:\n  confirm_frame: 3\n");
  ASSERT_TRUE(unknown.ok());
  auto loaded = load_pipeline_params(*unknown);
  const Status finished = loaded.ok() ? unknown->finish() : loaded.status();
  EXPECT_FALSE(finished.ok());
  EXPECT_NE(finished.message().find("confirm_frame"), std::string::npos) << finished.message();
}

TEST(PipelineParams, DetectionMaxInsideFractionIsReadAndRangeChecked) {
  auto cfg = ConfigReader::from_string("pipeline:\n  detection_max_inside_fraction: 0.7\n");
  ASSERT_TRUE(cfg.ok());
  auto params = load_pipeline_params(*cfg);
  ASSERT_TRUE(params.ok()) << params.status().to_string();
  EXPECT_DOUBLE_EQ(params->detection_max_inside_fraction, 0.7);
  EXPECT_DOUBLE_EQ(PipelineParams{}.detection_max_inside_fraction, 1.0);  // off by default

  auto bad = ConfigReader::from_string("pipeline:\n  detection_max_inside_fraction: 0\n");
  ASSERT_TRUE(bad.ok());
  auto rejected = load_pipeline_params(*bad);
  ASSERT_FALSE(rejected.ok());
  EXPECT_NE(rejected.status().message().find("pipeline.detection_max_inside_fraction"), std::string::npos)
      << rejected.status().message();

  PipelineParams direct;
  direct.detection_max_inside_fraction = 1.5;
  auto p = Pipeline::create(direct, std::nullopt);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.status().message().find("pipeline.detection_max_inside_fraction"), std::string::npos)
      << p.status().to_string();
}

TEST(Pipeline, BadFusionParamsAreAClearError) {
  PipelineParams params;
  params.fusion.max_vehicle_width = 0.5;  // below min_vehicle_width
  auto p = Pipeline::create(params, std::nullopt);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(p.status().message().find("fusion.max_vehicle_width"), std::string::npos) << p.status().to_string();
}

TEST(PipelineParams, LoadsFromConfigAndNamesBadKeys) {
  auto cfg = ConfigReader::from_string("pipeline:\n  nominal_lane_width: 9\n");
  ASSERT_TRUE(cfg.ok());
  auto params = load_pipeline_params(*cfg);
  ASSERT_FALSE(params.ok());
  EXPECT_NE(params.status().message().find("pipeline.nominal_lane_width"), std::string::npos);
}

}  // namespace
}  // namespace surround::pipeline
