#include "drive_frames.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>

#include <opencv2/imgcodecs.hpp>

#include "convert.hpp"

namespace surround::client {

Result<DriveFrames> DriveFrames::create(drive::Drive drive, double frame_period) {
  DriveFrames f;
  f.drive_ = std::move(drive);
  const auto& d = f.drive_;
  if (!d.camera_frames.empty()) {
    for (std::size_t i = 0; i < d.camera_frames.size(); ++i) {
      f.times_.push_back(d.camera_frames[i].timestamp_ns);
      f.camera_index_.push_back(static_cast<int>(i));
    }
  } else {
    TimestampNs first = std::numeric_limits<TimestampNs>::max(), last = std::numeric_limits<TimestampNs>::min();
    for (const auto& c : d.can) first = std::min(first, c.timestamp_ns), last = std::max(last, c.timestamp_ns);
    for (const auto& s : d.scans) first = std::min(first, s.timestamp_ns), last = std::max(last, s.timestamp_ns);
    if (first > last) return invalid_argument(d.directory + ": the drive has no camera frames, CAN samples or scans");
    const TimestampNs step = seconds_to_ns(frame_period);
    for (TimestampNs t = first; t < last + step; t += step) {
      f.times_.push_back(t);
      f.camera_index_.push_back(-1);
    }
  }
  std::size_t ci = 0, si = 0;
  for (TimestampNs t : f.times_) {
    const std::size_t c0 = ci, s0 = si;
    while (ci < d.can.size() && d.can[ci].timestamp_ns <= t) ++ci;
    while (si < d.scans.size() && d.scans[si].timestamp_ns <= t) ++si;
    f.can_range_.emplace_back(c0, ci);
    f.scan_range_.emplace_back(s0, si);
  }
  return f;
}

Result<v1::SensorFrame> DriveFrames::frame(std::size_t i) const {
  v1::SensorFrame frame;
  frame.set_timestamp_ns(times_[i]);
  if (camera_index_[i] >= 0) {
    const drive::CameraFrame& cf = drive_.camera_frames[camera_index_[i]];
    v1::CameraImage* cam = frame.mutable_camera();
    cam->set_camera_id(cf.camera_id);
    if (cf.video_frame_index >= 0) {
      // A video-backed drive: decode the frame (forward, one decode per frame in order) and send it
      // re-encoded as JPEG.
      auto image = images_.read(cf);
      if (!image.ok()) return image.status();
      std::vector<std::uint8_t> jpeg;
      cv::imencode(".jpg", *image, jpeg, {cv::IMWRITE_JPEG_QUALITY, 90});
      cam->set_encoded(jpeg.data(), jpeg.size());
    } else {
      std::ifstream in(cf.image_path, std::ios::binary);
      if (!in) return not_found("cannot read camera image '" + cf.image_path + "'");
      std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (bytes.empty()) return data_loss("camera image '" + cf.image_path + "' is empty");
      cam->set_encoded(std::move(bytes));
    }
  }
  for (std::size_t c = can_range_[i].first; c < can_range_[i].second; ++c) server::can_to_proto(drive_.can[c], frame.add_can());
  for (std::size_t s = scan_range_[i].first; s < scan_range_[i].second; ++s) {
    server::scan_to_proto(drive_.scans[s], frame.add_scans());
  }
  return frame;
}

v1::SessionStart DriveFrames::session_start(v1::SessionMode mode, const std::string& session_id) const {
  v1::SessionStart start;
  start.set_mode(mode);
  start.set_session_id(session_id);
  start.set_description(drive_.info.name.empty() ? drive_.directory : drive_.info.name);
  if (drive_.camera) {
    const std::string id = drive_.camera_frames.empty() ? "front" : drive_.camera_frames.front().camera_id;
    *start.mutable_camera() = server::camera_to_proto(*drive_.camera, id);
  }
  return start;
}

}  // namespace surround::client
