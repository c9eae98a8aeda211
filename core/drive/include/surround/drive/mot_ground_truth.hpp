// A synthetic drive's ground-truth image boxes as MOTChallenge-17 ground truth,
//   frame,id,left,top,width,height,flag,class,visibility
// the form of the hand-made boxes in udacity-clips/gt/, so the detection and tracking evaluators
// read synthetic truth and real truth the same way.
#pragma once

#include <string>
#include <vector>

#include "surround/common/status.hpp"
#include "surround/drive/drive.hpp"

namespace surround::drive {

struct MotGroundTruthParams {
  double min_visible_fraction = 0.5;  // [-] flag 1 (must be detected) needs at least this visible share
  double min_height_px = 20.0;        // [px] and at least this box height; otherwise flag 0 (don't care)
  int object_class = 3;               // MOTChallenge class written for every vehicle (3 = vehicle)
};

Status validate(const MotGroundTruthParams& params);

struct MotGroundTruthLine {
  int frame = 1;                  // 1-based index of the camera frame (the order of camera_frames)
  std::int32_t id = 0;            // the vehicle's ground-truth id
  ImageBoxTruth box;
  bool must_detect = false;       // flag 1
  int object_class = 3;
};

// One line per vehicle with an image box, for every ground-truth frame whose timestamp equals a
// camera frame's; frames in camera order, vehicles in ground-truth order. Fails when the drive
// has no camera frames or no ground truth.
Result<std::vector<MotGroundTruthLine>> mot_ground_truth(const Drive& drive, const MotGroundTruthParams& params = {});

// "frame,id,left,top,width,height,flag,class,visibility" (box to 0.01 px, visibility to 0.001).
std::string mot_ground_truth_text(const std::vector<MotGroundTruthLine>& lines);

// Writes the lines to path and, beside it, frames.txt listing every camera frame (1-based) as the
// annotated frames, so frames without vehicles count for false positives.
Status write_mot_ground_truth(const Drive& drive, const std::string& path, const MotGroundTruthParams& params = {});

}  // namespace surround::drive
