#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "surround/hud/hud_renderer.hpp"

namespace surround::hud {

Mp4Writer::Mp4Writer(std::string path, cv::Size frame_size) : path_(std::move(path)), frame_size_(frame_size) {}

Mp4Writer::~Mp4Writer() { (void)close(); }

Result<std::unique_ptr<Mp4Writer>> Mp4Writer::open(const std::string& path, double fps, cv::Size frame_size) {
  if (!std::isfinite(fps) || fps <= 0) {
    return invalid_argument("Mp4Writer '" + path + "': fps = " + std::to_string(fps) + " must be positive");
  }
  if (frame_size.width <= 0 || frame_size.height <= 0) {
    return invalid_argument("Mp4Writer '" + path + "': frame size " + std::to_string(frame_size.width) + "x" +
                            std::to_string(frame_size.height) + " must be positive");
  }
  const std::filesystem::path parent = std::filesystem::absolute(path).parent_path();
  if (!std::filesystem::is_directory(parent)) {
    return not_found("cannot write video '" + path + "': the directory '" + parent.string() + "' does not exist");
  }
  std::unique_ptr<Mp4Writer> writer(new Mp4Writer(path, frame_size));
  writer->writer_.open(path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, frame_size, /*isColor=*/true);
  if (!writer->writer_.isOpened()) {
    return failed_precondition("cannot open video '" + path +
                               "' for writing with the mp4v codec (is the file writable, and was OpenCV's videoio "
                               "built with FFmpeg?)");
  }
  return writer;
}

Status Mp4Writer::write(const cv::Mat& frame) {
  if (closed_) return failed_precondition("video '" + path_ + "' is already closed");
  if (frame.empty()) return invalid_argument("video '" + path_ + "': the frame is empty");
  if (frame.depth() != CV_8U || (frame.channels() != 1 && frame.channels() != 3)) {
    return invalid_argument("video '" + path_ + "': frames must be 8-bit BGR or grey");
  }
  cv::Mat bgr = frame;
  if (frame.channels() == 1) cv::cvtColor(frame, bgr, cv::COLOR_GRAY2BGR);
  if (bgr.size() != frame_size_) cv::resize(bgr, bgr, frame_size_, 0, 0, cv::INTER_AREA);
  writer_.write(bgr);
  ++frames_written_;
  return Status::ok_status();
}

Status Mp4Writer::close() {
  if (closed_) return Status::ok_status();
  closed_ = true;
  writer_.release();
  return Status::ok_status();
}

}  // namespace surround::hud
