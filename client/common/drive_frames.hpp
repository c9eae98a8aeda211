// Turns a drive on disk into the SensorFrames a client streams: one frame per camera image
// (or per fixed period when the drive has no camera), holding the CAN samples and scans since
// the previous frame.
#pragma once

#include <string>
#include <vector>

#include "surround/drive/drive.hpp"
#include "surround/v1/perception_service.pb.h"

namespace surround::client {

class DriveFrames {
 public:
  // frame_period [s] is used only when the drive has no camera frames.
  static Result<DriveFrames> create(drive::Drive drive, double frame_period = 0.04);

  std::size_t size() const { return times_.size(); }
  TimestampNs timestamp(std::size_t i) const { return times_[i]; }
  // Builds frame i, reading its image from disk; an unreadable image is an error naming the file.
  // Reading the frames in order decodes a video-backed drive once per frame. Not thread-safe.
  Result<v1::SensorFrame> frame(std::size_t i) const;
  const drive::Drive& drive() const { return drive_; }
  // The SessionStart for this drive (calibration included when the drive has one).
  v1::SessionStart session_start(v1::SessionMode mode, const std::string& session_id) const;

 private:
  drive::Drive drive_;
  mutable drive::CameraImageReader images_;  // keeps a video open between frame() calls
  std::vector<TimestampNs> times_;
  std::vector<int> camera_index_;                       // per frame, -1 if none
  std::vector<std::pair<std::size_t, std::size_t>> can_range_, scan_range_;  // [begin, end)
};

}  // namespace surround::client
