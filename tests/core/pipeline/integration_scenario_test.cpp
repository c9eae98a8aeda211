// The camera chain on a seeded synthetic drive, stage by stage: rendered images -> the lane
// tracker (its lanes and vanishing-point horizon) -> image tracking of the renderer's true boxes
// (standing in for the detector: the HOG-SVM model finds nothing on rendered cars) -> tracking ->
// integration -> drivability map. Checks that the reported vehicles are in their true lanes and
// reach the map as camera-only tracks.
#include <gtest/gtest.h>

#include <cstdio>

#include "surround/fusion/vehicle_fusion.hpp"
#include "stages.hpp"
#include "surround/pipeline/pipeline.hpp"
#include "surround/sim/camera_renderer.hpp"
#include "surround/sim/ground_truth.hpp"
#include "surround/sim/simulator.hpp"
#include "surround/track/image_tracker.hpp"

namespace surround::pipeline {
namespace {

TEST(IntegrationScenario, VehiclesOnRealLaneEstimatesAreInTheirTrueLanesAndReachTheMap) {
  auto config = sim::preset("dense", 3);
  ASSERT_TRUE(config.ok());
  auto sim = sim::Simulator::create(*config);
  ASSERT_TRUE(sim.ok());
  const camera::PinholeCamera cam(config->camera_intrinsics, config->camera_extrinsics);
  auto renderer = sim::CameraRenderer::create(cam, config->camera_render, 3);
  ASSERT_TRUE(renderer.ok());

  auto shared = std::make_shared<SharedState>(PipelineParams{}, cam);
  shared->lanes = std::move(lane::LaneTracker::create(shared->params.lanes, cam)).value();
  shared->image_tracker = std::move(track::create_image_tracker(shared->params.image_tracker)).value();
  shared->fusion = std::move(fusion::VehicleFusion::create(shared->params.fusion)).value();
  shared->map = std::move(dpdm::DrivabilityMap::create(shared->params.map)).value();
  std::vector<std::unique_ptr<Stage>> stages;
  stages.push_back(make_ego_motion_stage(shared));
  stages.push_back(make_lane_stage(shared));
  stages.push_back(make_image_tracking_stage(shared));
  stages.push_back(make_tracking_stage(shared));
  stages.push_back(make_integration_stage(shared));
  stages.push_back(make_map_stage(shared));

  constexpr double kFrameRate = 10.0;  // [Hz]
  const int steps_per_frame = static_cast<int>(std::lround(1.0 / (kFrameRate * config->step)));
  int reported = 0, compared = 0, right_lane = 0, in_map = 0, lane_frames = 0;
  for (int f = 0; f < 100; ++f) {
    for (int s = 0; s < steps_per_frame; ++s) sim->step();
    std::vector<sim::RenderedVehicle> rendered;
    FrameInput in;
    in.frame_index = static_cast<std::uint64_t>(f);
    in.timestamp_ns = sim->now();
    FrameContext context;
    context.input = &in;
    context.image = renderer->render(sim->world(), &rendered);
    drive::GroundTruthFrame truth = sim::ground_truth(sim->world());
    sim::attach_image_boxes(rendered, truth);
    CanSample can;
    can.timestamp_ns = in.timestamp_ns;
    can.speed = truth.ego.speed;
    can.yaw_rate = truth.ego.yaw_rate;
    in.can.push_back(can);
    for (const auto& t : truth.vehicles) {  // the detector's stand-in
      if (!t.image_box || t.image_box->visible_fraction < 0.6) continue;
      ImageDetection d;
      d.left_px = t.image_box->left_px;
      d.top_px = t.image_box->top_px;
      d.width_px = t.image_box->width_px;
      d.height_px = t.image_box->height_px;
      d.score = 1.0;
      context.result.detections.push_back(d);
    }
    context.result.detections_valid = true;
    for (auto& stage : stages) ASSERT_TRUE(stage->process(context).ok()) << stage->name();
    const PerceptionResult& r = context.result;
    ASSERT_TRUE(r.vehicles_valid);
    lane_frames += r.lanes_valid;
    for (const ImageVehicle& v : r.vehicles) {
      ++reported;
      const drive::VehicleTruth* best = nullptr;
      double best_iou = 0.5;
      for (const auto& t : truth.vehicles) {
        if (!t.image_box) continue;
        const double iou = track::box_iou(v.left_px, v.top_px, v.width_px, v.height_px, t.image_box->left_px,
                                          t.image_box->top_px, t.image_box->width_px, t.image_box->height_px);
        if (iou > best_iou) {
          best_iou = iou;
          best = &t;
        }
      }
      const double rear_z = best ? best->position.y() - best->length / 2 : 0.0;
      if (best && v.lane_index != kLaneUnknown && rear_z > 5.0 && rear_z < 40.0) {
        ++compared;
        right_lane += v.lane_index == best->lane_index;
      }
      for (const DrivabilityCell& c : r.cells) {
        for (std::uint32_t id : c.occupant_track_ids) {
          in_map += id == fusion::kCameraTrackIdBase + static_cast<std::uint32_t>(v.track_id);
        }
      }
    }
  }
  std::printf("dense seed 3, 100 frames at 10 Hz, lanes from the lane tracker in %d frames: %d vehicles reported, "
              "%d with a lane index 5-40 m ahead, %d right; %d map-cell occupancies by camera-only tracks\n",
              lane_frames, reported, compared, right_lane, in_map);
  ASSERT_GT(lane_frames, 50);
  ASSERT_GT(compared, 100);
  EXPECT_GE(static_cast<double>(right_lane) / compared, 0.85);
  EXPECT_GT(in_map, 0);
}

}  // namespace
}  // namespace surround::pipeline
