// A dashcam video as a Surround drive (docs/drive_format.md): the video becomes the drive's camera,
// one frame line per decoded frame, timestamps from the frame rate. What the video does not carry is
// not made up: without a speed the drive has no CAN samples (the pipeline then runs without ego
// motion); with one, every frame gets a CAN sample at that constant speed, straight ahead.
#pragma once

#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "surround/camera/pinhole_camera.hpp"
#include "surround/common/status.hpp"

namespace surround::drive {

struct VideoImportOptions {
  std::string video_path;                   // .mp4 or .avi, any codec the installed OpenCV decodes
  std::string out_directory;                // created; must not hold a drive already
  std::string name;                         // drive.json name; "" = the video's file name
  double fps = 0.0;                         // [1/s] frame rate, (0, 1000]; 0 = the container's
  std::optional<double> constant_speed;     // [m/s] CAN speed for every frame, [0, 100]; none = no CAN samples
  std::optional<camera::PinholeCamera> camera;  // written as calibration.yaml when given
  bool link = false;                        // link to the video instead of copying it
};

struct VideoImportSummary {
  int frames = 0;         // frames decoded and listed
  double fps = 0.0;       // [1/s] frame rate used
  double duration = 0.0;  // [s] frames / fps
  cv::Size size;          // [px] frame size
};

// Counts the video's frames by decoding it (container frame counts are not always right), writes the
// drive and reads it back with read_drive(). Errors: INVALID_ARGUMENT naming the bad option;
// NOT_FOUND / DATA_LOSS for a video that cannot be opened or holds no frame (nothing is written);
// FAILED_PRECONDITION when out_directory already holds a drive.
Result<VideoImportSummary> import_video(const VideoImportOptions& options);

}  // namespace surround::drive
