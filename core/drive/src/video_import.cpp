#include "surround/drive/video_import.hpp"

#include <cmath>
#include <filesystem>

#include <opencv2/videoio.hpp>

#include "surround/drive/drive.hpp"

namespace surround::drive {
namespace {

constexpr double kMaxFps = 1000.0;    // [1/s]
constexpr double kMaxSpeed = 100.0;   // [m/s]

Status validate(const VideoImportOptions& o) {
  if (o.video_path.empty()) return invalid_argument("video_path is empty");
  if (o.out_directory.empty()) return invalid_argument("out_directory is empty");
  // Checked before anything is written (set_video checks it again, after the drive exists).
  if (auto name = drive_video_name(o.video_path); !name.ok()) return invalid_argument("video " + name.status().message());
  if (!std::isfinite(o.fps) || o.fps < 0.0 || o.fps > kMaxFps) {
    return invalid_argument("fps = " + std::to_string(o.fps) + " is out of range: allowed (0, 1000], or 0 for the video's own rate");
  }
  if (o.constant_speed && (!std::isfinite(*o.constant_speed) || *o.constant_speed < 0.0 || *o.constant_speed > kMaxSpeed)) {
    return invalid_argument("speed = " + std::to_string(*o.constant_speed) + " m/s is out of range: allowed [0, 100]");
  }
  return Status::ok_status();
}

}  // namespace

Result<VideoImportSummary> import_video(const VideoImportOptions& options) {
  SURROUND_RETURN_IF_ERROR(validate(options));
  std::error_code ec;
  if (!std::filesystem::is_regular_file(options.video_path, ec)) {
    return not_found("video '" + options.video_path + "' does not exist or is not a file");
  }
  VideoImportSummary summary;
  {
    cv::VideoCapture capture(options.video_path);
    if (!capture.isOpened()) return data_loss("cannot open video '" + options.video_path + "' (not a video OpenCV can decode?)");
    summary.fps = options.fps > 0.0 ? options.fps : capture.get(cv::CAP_PROP_FPS);
    if (!std::isfinite(summary.fps) || summary.fps <= 0.0 || summary.fps > kMaxFps) {
      return invalid_argument("video '" + options.video_path + "' reports no usable frame rate (" +
                              std::to_string(summary.fps) + "); give one with fps");
    }
    cv::Mat first;
    if (!capture.read(first) || first.empty()) return data_loss("video '" + options.video_path + "' holds no decodable frame");
    summary.size = first.size();
    summary.frames = 1;
    while (capture.grab()) ++summary.frames;
  }
  DriveInfo info;
  info.source = "recorded";
  info.name = options.name.empty() ? std::filesystem::path(options.video_path).filename().string() : options.name;
  auto writer = DriveWriter::create(options.out_directory, info, options.camera);
  if (!writer.ok()) return writer.status();
  SURROUND_RETURN_IF_ERROR((*writer)->set_video(options.video_path, options.link));
  const double period = 1.0 / summary.fps;  // [s]
  for (int i = 0; i < summary.frames; ++i) {
    const TimestampNs t = static_cast<TimestampNs>(std::llround(i * period * 1e9));
    SURROUND_RETURN_IF_ERROR((*writer)->add_video_frame(t, i));
    if (options.constant_speed) {
      CanSample can;
      can.timestamp_ns = t;
      can.speed = *options.constant_speed;
      SURROUND_RETURN_IF_ERROR((*writer)->add_can(can));
    }
  }
  summary.duration = summary.frames * period;
  SURROUND_RETURN_IF_ERROR((*writer)->close(summary.duration));
  auto check = read_drive(options.out_directory);
  if (!check.ok()) return check.status().with_context("the imported drive does not read back");
  if (static_cast<int>(check->camera_frames.size()) != summary.frames) {
    return internal_error("the imported drive lists " + std::to_string(check->camera_frames.size()) + " frames, not " +
                          std::to_string(summary.frames));
  }
  return summary;
}

}  // namespace surround::drive
