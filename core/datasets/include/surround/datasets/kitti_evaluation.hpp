// Runs the perception pipeline in process over a converted KITTI tracking sequence and scores its
// confirmed tracks against the labels with CLEAR-MOT (core/eval), fairly:
//   - only Car/Van/Truck labels are ground truth (the lidar objects come from the same labels);
//   - the region of interest is what KITTI labelled: the left colour camera's horizontal field of
//     view (a point's projection with P2 inside [0, image_width_px)) within max_range of the ego;
//     truth outside it is not scored and tracks outside it are not false positives (a track that
//     coasts out of the camera's view is not an error);
//   - a track whose centre projects into a DontCare box and has no truth within the match gate is
//     dropped before scoring (KITTI: "objects tracked in DontCare regions are ignored");
//   - a track matches a truth object within match_gate (2 m by default) in the ground plane.
//
//   auto kd = convert_kitti_sequence(*seq, import_params);
//   auto ev = evaluate_kitti_sequence(*kd, pipeline_params, KittiEvalParams{});
//   eval::TrackingMetrics all = pool_tracking_metrics({ev->metrics, ...});
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "surround/common/perception_result.hpp"
#include "surround/common/status.hpp"
#include "surround/datasets/kitti_convert.hpp"
#include "surround/eval/tracking_metrics.hpp"
#include "surround/pipeline/pipeline.hpp"

namespace surround::datasets {

struct KittiEvalParams {
  double match_gate = 2.0;        // [m] CLEAR-MOT match distance in the ground plane
  double max_range = 110.0;       // [m] from the ego origin (the farthest KITTI vehicle label is 100.9 m away)
  double image_width_px = 1242.0; // [px] of the left colour image (KITTI tracking: 1224-1242)
  double object_camera_y = 0.9;   // [m] camera-frame y (down) of a vehicle's centre: the camera is
                                  // 1.65 m above the road, a car's centre ~0.75 m
  double settle_time = 0.0;       // [s] the first seconds of each sequence are not scored

  // OK, or the first field out of range, named.
  Status validate() const;
};

// Whether ego point p [m] is inside the labels' region (camera field of view and range).
bool in_kitti_label_region(const KittiEgoTransform& transform, const KittiEvalParams& params, const Eigen::Vector2d& p);

struct KittiSequenceEvaluation {
  int frames = 0;                          // frames run
  eval::TrackingMetrics metrics;           // over the scored frames
  int tracks_ignored_in_dont_care = 0;     // track instances dropped by the DontCare rule
  int confirmed_tracks = 0;                // distinct confirmed track ids output
  // The baseline: the lidar objects themselves (noise only) against their labels, same region.
  double measurement_rmse = 0.0;           // [m]
  int measurements_scored = 0;
  std::vector<eval::EvalFrame> eval_frames;  // what was scored (after the DontCare rule)
};

// Pipeline params for object-level KITTI input: no camera stages, the map on, and (no markings
// being known) undetected markings do not block lane changes.
pipeline::PipelineParams kitti_pipeline_params(const tracking::TrackerParams& tracker);

// One pipeline frame per KITTI frame (t = frame * 0.1 s). on_result, when set, sees each frame's
// index and result. Fails when the pipeline rejects a frame (the message names it).
Result<KittiSequenceEvaluation> evaluate_kitti_sequence(
    const KittiDrive& kitti, const pipeline::PipelineParams& pipeline_params, const KittiEvalParams& params,
    const std::function<void(int, const PerceptionResult&)>& on_result = {});

// CLEAR-MOT over several sequences at once from their per-sequence counts (every CLEAR-MOT count
// is a sum over frames, so this equals scoring the sequences as one): RMSE, MOTP, MOTA, recall,
// precision recomputed from the summed matches, misses, false positives, switches and distances.
eval::TrackingMetrics pool_tracking_metrics(const std::vector<eval::TrackingMetrics>& parts);

// The number of ground-truth vehicles of a frame inside the map's extent (|x| <= half_width,
// z in [z_min, z_max]) [m].
int vehicles_in_extent(const drive::GroundTruthFrame& truth, double half_width, double z_min, double z_max);

}  // namespace surround::datasets
