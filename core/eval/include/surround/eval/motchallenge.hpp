// MOTChallenge text files: one object per line,
//   frame,id,bb_left,bb_top,bb_width,bb_height,conf,x,y,z
// (the MOT 2D format with world coordinates, as in MOT15 and the 3D-world variant; -1 = unknown).
// Surround writes tracks in the ground plane: bounding box -1 (no image box), x = ego x (right) [m],
// y = ego z (forward) [m], z = -1 (height unknown).
#pragma once

#include <string>
#include <vector>

#include "surround/common/status.hpp"
#include "surround/common/types.hpp"
#include "surround/eval/tracking_metrics.hpp"

namespace surround::eval {

struct MotRecord {
  int frame = 1;            // 1-based frame number
  int id = -1;              // track or truth id; -1 for a detection without identity
  double bb_left = -1;      // [px]
  double bb_top = -1;       // [px]
  double bb_width = -1;     // [px]
  double bb_height = -1;    // [px]
  double confidence = -1;   // detector/track confidence (ground truth: 1 = evaluate, 0 = ignore)
  double x = -1, y = -1, z = -1;  // [m] world coordinates
};

// "frame,id,left,top,width,height,conf,x,y,z" with the shortest text that reads back exactly.
std::string motchallenge_line(int frame_1based, int id, double bb_left, double bb_top, double bb_width,
                              double bb_height, double confidence, double x, double y, double z);
std::string motchallenge_line(const MotRecord& record);

// A tracker output as a record (ground-plane convention above, confidence 1).
MotRecord motchallenge_record(int frame_1based, const TrackedObject& track);

// Parses a results or ground-truth file's text. Lines have 6 to 10 comma-separated fields (missing
// trailing fields read as -1); blank lines are skipped. Errors name the origin, line and field.
Result<std::vector<MotRecord>> parse_motchallenge(const std::string& text, const std::string& origin = "<string>");
Result<std::vector<MotRecord>> read_motchallenge_file(const std::string& path);
// Writes the records, one line each, in the order given.
Status write_motchallenge_file(const std::string& path, const std::vector<MotRecord>& records);

// Evaluation frames from results and ground truth (positions from (x, y)); frame f gets the
// timestamp (f - 1) * frame_period [s]. Frames 1 .. the last frame of either file, gaps included.
// Ground-truth lines with confidence 0 (MOTChallenge: ignore) and records with frame < 1 are dropped.
std::vector<EvalFrame> eval_frames_from_motchallenge(const std::vector<MotRecord>& results,
                                                     const std::vector<MotRecord>& ground_truth,
                                                     double frame_period);

}  // namespace surround::eval
