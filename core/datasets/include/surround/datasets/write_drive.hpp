// Writes a whole in-memory drive (an imported log) to a drive directory with drive::DriveWriter.
#pragma once

#include <string>

#include "surround/common/status.hpp"
#include "surround/drive/drive.hpp"

namespace surround::datasets {

struct DriveCounts {
  std::size_t can = 0, scans = 0, objects = 0, ground_truth = 0;
};

// CAN samples, scans and ground-truth frames of `drive` (no camera frames), then close() with
// drive.info.duration. Errors name the directory (the writer refuses one that already holds a drive).
Result<DriveCounts> write_drive(const drive::Drive& drive, const std::string& directory);

}  // namespace surround::datasets
