// Runs a scenario and writes it as a drive (docs/drive_format.md) through drive::DriveWriter:
// camera frames, CAN samples, radar/lidar scans, ground truth, calibration and drive.json.
#pragma once

#include <functional>
#include <string>

#include "surround/common/status.hpp"
#include "surround/sim/ground_truth.hpp"
#include "surround/sim/scenario.hpp"

namespace surround::sim {

struct DriveOptions {
  double duration = 20.0;        // [s] (0, 3600]
  bool camera = true;            // render and write camera frames
  double ground_truth_rate_hz = 25.0;  // [Hz] used when the camera is off; otherwise one per frame
  std::string name;              // drive.json name; empty = "<preset> seed <seed>"
  GroundTruthParams ground_truth;
};

struct DriveSummary {
  std::string directory;
  double duration = 0.0;  // [s]
  int camera_frames = 0;
  int can_samples = 0;
  int scans = 0;
  int ground_truth_frames = 0;
};

// Called with the fraction done in [0, 1], about once per simulated second and at the end.
using ProgressCallback = std::function<void(double fraction)>;

// Deterministic: the same config (seed included) and options give byte-identical files.
// Fails if out_dir already holds a drive or cannot be written.
Result<DriveSummary> write_drive(const ScenarioConfig& config, const DriveOptions& options, const std::string& out_dir,
                                 const ProgressCallback& progress = {});

}  // namespace surround::sim
