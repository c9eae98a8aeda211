// A seeded synthetic drive (core/sim): the renderer's true image boxes go through the real image
// tracker (core/track) and the fusion with the true lane boundaries; lane indices and ground
// placement are compared with the ground truth. Measures the geometry chain of 5.4.2-5.4.3 on
// vehicles seen at an angle (the boxes are projected 3D boxes), through the ego's own lane changes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>

#include "surround/fusion/vehicle_fusion.hpp"
#include "surround/sim/camera_renderer.hpp"
#include "surround/sim/ground_truth.hpp"
#include "surround/sim/simulator.hpp"
#include "surround/track/image_tracker.hpp"

namespace surround::fusion {
namespace {

double iou(const ImageVehicle& v, const drive::ImageBoxTruth& b) {
  return track::box_iou(v.left_px, v.top_px, v.width_px, v.height_px, b.left_px, b.top_px, b.width_px, b.height_px);
}

struct Counts {
  int compared = 0, right = 0;  // vehicle-frames with a known lane index, 5..60 m ahead
  int unknown = 0;              // ... with no lane index
  int ego_lane_changes = 0;
  int index_changes = 0, truth_changes = 0;  // per matched vehicle, frame to frame
  std::vector<double> range_errors;          // [m] |placed z - true rear z|, relative
  int fused = 0, fused_right = 0;            // vehicles fused with a radar track, with the right one
  int fusable = 0;                           // matched vehicles whose true vehicle had a radar track
};

constexpr std::uint32_t kRadarIdOffset = 1000;  // radar track id = true id + this

Counts run_drive(const std::string& preset, std::uint64_t seed, double seconds) {
  auto config = sim::preset(preset, seed);
  EXPECT_TRUE(config.ok());
  auto sim = sim::Simulator::create(*config);
  EXPECT_TRUE(sim.ok());
  const camera::PinholeCamera cam(config->camera_intrinsics, config->camera_extrinsics);
  auto renderer = sim::CameraRenderer::create(cam, config->camera_render, seed);
  EXPECT_TRUE(renderer.ok());
  track::ImageTrackerParams tp;
  auto tracker = track::create_image_tracker(tp);
  auto fusion = VehicleFusion::create(FusionParams{});
  EXPECT_TRUE(tracker.ok() && fusion.ok());

  Counts c;
  constexpr double kFrameRate = 10.0;  // [Hz] of the camera here (rendering is the test's cost)
  const int steps_per_frame = static_cast<int>(std::lround(1.0 / (kFrameRate * config->step)));
  const int frames = static_cast<int>(seconds * kFrameRate);
  std::optional<int> ego_lane;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.3);  // [m]
  std::map<std::int32_t, std::pair<int, int>> last;  // image id -> (reported, true) lane
  for (int f = 0; f < frames; ++f) {
    // The ego changes lane: left a third of the way in, back right at two thirds.
    if (f == frames / 3 || f == 2 * frames / 3) {
      sim::EgoCommand command;
      command.lane_change = f == frames / 3 ? sim::LaneChangeRequest::kLeft : sim::LaneChangeRequest::kRight;
      sim->set_ego_override(command);
    }
    for (int s = 0; s < steps_per_frame; ++s) sim->step();
    std::vector<sim::RenderedVehicle> rendered;
    renderer->render(sim->world(), &rendered);
    drive::GroundTruthFrame truth = sim::ground_truth(sim->world());
    sim::attach_image_boxes(rendered, truth);
    std::vector<ImageDetection> detections;
    for (const auto& v : truth.vehicles) {
      if (!v.image_box || v.image_box->visible_fraction < 0.6) continue;
      ImageDetection d;
      d.left_px = v.image_box->left_px;
      d.top_px = v.image_box->top_px;
      d.width_px = v.image_box->width_px;
      d.height_px = v.image_box->height_px;
      d.score = 1.0;
      detections.push_back(d);
    }
    auto tracks = (*tracker)->update(detections, ns_to_seconds(truth.timestamp_ns));
    EXPECT_TRUE(tracks.ok());
    FusionInput in;
    in.timestamp_ns = truth.timestamp_ns;
    in.image_tracks = *tracks;
    in.camera = cam;
    for (const LaneBoundary& b : truth.boundaries) in.lanes.push_back({b, {}});
    if (ego_lane && truth.ego.lane != *ego_lane) {
      in.ego_lane_change = truth.ego.lane < *ego_lane ? -1 : 1;  // lane 0 is the leftmost
      ++c.ego_lane_changes;
    }
    ego_lane = truth.ego.lane;
    in.ego_speed = truth.ego.speed;
    in.ego_yaw_rate = truth.ego.yaw_rate;
    // Radar tracks: every true vehicle within 80 m, centre with 0.3 m noise (x and z).
    std::vector<TrackedObject> objects;
    for (const auto& t : truth.vehicles) {
      if (t.position.norm() > 80.0) continue;
      TrackedObject o;
      o.track_id = static_cast<std::uint32_t>(t.id) + kRadarIdOffset;
      o.position = t.position + Eigen::Vector2d(noise(rng), noise(rng));
      o.heading = t.heading;
      o.length = t.length;
      o.width = t.width;
      o.confirmed = true;
      objects.push_back(o);
    }
    auto out = (*fusion)->process(in, objects);
    EXPECT_TRUE(out.ok()) << out.status().to_string();
    for (const ImageVehicle& v : out->vehicles) {
      const drive::VehicleTruth* best = nullptr;
      double best_iou = 0.5;
      for (const auto& t : truth.vehicles) {
        if (t.image_box && iou(v, *t.image_box) > best_iou) {
          best_iou = iou(v, *t.image_box);
          best = &t;
        }
      }
      if (!best || !v.has_ground_position) continue;
      const double rear_z = best->position.y() - best->length / 2;
      if (rear_z < 5.0 || rear_z > 60.0) continue;
      if (v.lane_index == kLaneUnknown) {
        ++c.unknown;
      } else {
        ++c.compared;
        c.right += v.lane_index == best->lane_index;
      }
      c.range_errors.push_back(std::abs(v.ground_position.y() - rear_z) / rear_z);
      c.fusable += best->position.norm() <= 80.0;
      if (v.fused_track_id >= 0) {
        ++c.fused;
        c.fused_right += v.fused_track_id == best->id + kRadarIdOffset;
      }
      auto it = last.find(v.track_id);
      if (it != last.end()) {
        c.index_changes += it->second.first != v.lane_index;
        c.truth_changes += it->second.second != best->lane_index;
      }
      last[v.track_id] = {v.lane_index, best->lane_index};
    }
  }
  return c;
}

TEST(FusionScenario, LaneIndicesOfSimulatedTrafficMatchTheTruth) {
  const Counts c = run_drive("dense", 7, 30.0);
  ASSERT_GT(c.compared, 500);
  ASSERT_GE(c.ego_lane_changes, 1);  // the drive exercises the renumbering
  std::sort(const_cast<std::vector<double>&>(c.range_errors).begin(),
            const_cast<std::vector<double>&>(c.range_errors).end());
  const double accuracy = static_cast<double>(c.right) / c.compared;
  const double median_range_error = c.range_errors[c.range_errors.size() / 2];
  const double p90_range_error = c.range_errors[c.range_errors.size() * 9 / 10];
  std::printf("dense seed 7, 30 s at 10 Hz: %d vehicle-frames 5-60 m, lane index right %.3f, unknown %d, "
              "relative range error median %.3f p90 %.3f, ego lane changes %d, index changes %d (truth %d)\n",
              c.compared, accuracy, c.unknown, median_range_error, p90_range_error, c.ego_lane_changes,
              c.index_changes, c.truth_changes);
  std::printf("fusion with noisy radar tracks of every vehicle within 80 m: %d of %d fused, %d with the right track\n",
              c.fused, c.fusable, c.fused_right);
  EXPECT_GE(accuracy, 0.9);
  EXPECT_GE(static_cast<double>(c.fused) / c.fusable, 0.9);
  EXPECT_GE(static_cast<double>(c.fused_right) / c.fused, 0.95);
  EXPECT_LE(median_range_error, 0.1);
  EXPECT_LE(c.index_changes, c.truth_changes + 5);  // hysteresis: no flicker beyond the real changes
}

}  // namespace
}  // namespace surround::fusion
