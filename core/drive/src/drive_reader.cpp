// read_drive(): validates every file of a drive directory (docs/drive_format.md).
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "json_fields.hpp"
#include "record_codec.hpp"
#include "surround/drive/drive.hpp"

namespace surround::drive {
namespace {

namespace fs = std::filesystem;
using detail::fail;
using detail::JsonFields;
using detail::MonotonicClock;

Result<DriveInfo> read_info(const fs::path& dir) {
  const fs::path path = dir / "drive.json";
  std::ifstream in(path, std::ios::binary);
  if (!in) return not_found("drive.json cannot be opened");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json j =
      nlohmann::json::parse(detail::quote_non_finite_tokens(text.str()), nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return data_loss("drive.json: not valid JSON");
  if (!j.is_object()) return data_loss("drive.json: must be a JSON object");
  try {
    return detail::parse_drive_info(j);
  } catch (const detail::RecordError& e) {
    return Status(e.code, "drive.json: '" + e.key + "' " + e.message);
  }
}

// The one video of camera/, if any: camera/video.mp4 or camera/video.avi.
Result<std::optional<fs::path>> find_video(const fs::path& camera_dir) {
  std::optional<fs::path> found;
  for (const char* name : {"video.mp4", "video.avi"}) {
    const fs::path p = camera_dir / name;
    if (!fs::exists(p)) continue;
    if (found) return failed_precondition("camera/ holds both video.mp4 and video.avi; keep one");
    found = p;
  }
  return found;
}

Status read_camera_frames(const fs::path& dir, std::vector<CameraFrame>& frames) {
  const fs::path camera_dir = dir / "camera";
  const fs::path index = camera_dir / "frames.jsonl";
  if (!fs::exists(index)) {
    if (fs::exists(camera_dir)) return not_found("camera/ exists but camera/frames.jsonl is missing");
    return Status::ok_status();  // a drive without camera
  }
  auto found_video = find_video(camera_dir);
  if (!found_video.ok()) return found_video.status();
  const std::optional<fs::path> video = *found_video;
  std::optional<long long> video_frame_count;  // opened lazily, only if a line refers to the video
  MonotonicClock clock;
  return detail::read_json_lines(index, "camera/frames.jsonl", [&](int, const nlohmann::json& j) {
    JsonFields f(j, "");
    CameraFrame frame;
    frame.timestamp_ns = f.integer("t_ns");
    clock.advance(frame.timestamp_ns);
    frame.camera_id = f.string_or("camera_id", "front");
    const bool has_file = f.has("file"), has_frame = f.has("frame");
    if (has_file == has_frame) fail("file", "or 'frame' is required, and only one of them");
    if (has_file) {
      const std::string file = f.string("file");
      if (file.empty() || file.find('/') != std::string::npos || file.find('\\') != std::string::npos || file == "." ||
          file == "..") {
        fail("file", "= '" + file + "' must be a plain file name inside camera/");
      }
      const fs::path image = camera_dir / file;
      if (!fs::is_regular_file(image))
        fail("file", "= '" + file + "': camera/" + file + " does not exist", StatusCode::kNotFound);
      frame.image_path = fs::absolute(image).lexically_normal().string();
    } else {
      if (!video) {
        fail("frame", "refers to a video but neither camera/video.mp4 nor camera/video.avi exists",
             StatusCode::kNotFound);
      }
      const std::int64_t index_in_video = f.integer("frame");
      if (index_in_video < 0) fail("frame", "= " + std::to_string(index_in_video) + " must not be negative");
      if (!video_frame_count) {
        cv::VideoCapture capture(video->string());
        if (!capture.isOpened()) {
          fail("frame", "refers to camera/" + video->filename().string() +
                            ", which OpenCV cannot open (is the codec supported?)");
        }
        video_frame_count = static_cast<long long>(capture.get(cv::CAP_PROP_FRAME_COUNT));
      }
      // Some containers do not report a count (0 or negative): then the index is not checked.
      if (*video_frame_count > 0 && index_in_video >= *video_frame_count) {
        fail("frame",
             "= " + std::to_string(index_in_video) + " is past the end of camera/" + video->filename().string() + " (" +
                 std::to_string(*video_frame_count) + " frames)",
             StatusCode::kOutOfRange);
      }
      frame.image_path = fs::absolute(*video).lexically_normal().string();
      frame.video_frame_index = static_cast<int>(index_in_video);
    }
    frames.push_back(std::move(frame));
  });
}

// Splits one CSV line on commas and trims blanks (the format has no quoted fields).
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    const auto first = cell.find_first_not_of(" \t");
    const auto last = cell.find_last_not_of(" \t\r");
    cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
  }
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

double csv_number(const std::string& key, const std::string& cell) {
  if (cell.empty()) fail(key, "is empty; expected a number");
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (end != cell.c_str() + cell.size()) fail(key, "= '" + cell + "' is not a number");
  if (std::isnan(v)) fail(key, "is NaN");
  if (!std::isfinite(v)) fail(key, "is infinite");
  return v;
}

std::int64_t csv_integer(const std::string& key, const std::string& cell) {
  std::int64_t v = 0;
  const auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (ec != std::errc() || ptr != cell.data() + cell.size()) {
    fail(key, "= '" + cell + "' is not a whole number of nanoseconds");
  }
  return v;
}

Status read_can_csv(const fs::path& path, std::vector<CanSample>& samples) {
  const std::string name = "can.csv";
  std::ifstream in(path, std::ios::binary);
  if (!in) return not_found(name + " cannot be opened");
  static const char* kColumns[] = {"t_ns", "speed", "yaw_rate", "steering_angle", "accel", "turn_signal"};
  std::string line;
  if (!std::getline(in, line)) return data_loss(name + " line 1: the header is missing");
  const std::vector<std::string> header = split_csv(line);
  std::vector<int> column(6, -1);
  for (int k = 0; k < 6; ++k) {
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (header[c] == kColumns[k]) column[k] = static_cast<int>(c);
    }
    if (column[k] < 0) {
      return data_loss(name + " line 1: the header has no column '" + kColumns[k] +
                       "' (expected t_ns,speed,yaw_rate,steering_angle,accel,turn_signal)");
    }
  }
  MonotonicClock clock;
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    const bool ends_with_newline = !in.eof();
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = name + " line " + std::to_string(line_number);
    const std::vector<std::string> cells = split_csv(line);
    if (cells.size() != header.size()) {
      return data_loss(where + ": has " + std::to_string(cells.size()) + " fields, the header " +
                       std::to_string(header.size()) +
                       (ends_with_newline ? "" : " (truncated: the file ends mid-record, without a newline)"));
    }
    try {
      CanSample s;
      s.timestamp_ns = csv_integer("t_ns", cells[column[0]]);
      clock.advance(s.timestamp_ns);
      s.speed = csv_number("speed", cells[column[1]]);
      s.yaw_rate = csv_number("yaw_rate", cells[column[2]]);
      s.steering_angle = csv_number("steering_angle", cells[column[3]]);
      s.longitudinal_acceleration = csv_number("accel", cells[column[4]]);
      s.turn_signal = detail::parse_turn_signal("turn_signal", cells[column[5]]);
      samples.push_back(s);
    } catch (const detail::RecordError& e) {
      return {e.code, where + ": '" + e.key + "' " + e.message +
                          (ends_with_newline ? "" : " (the last line has no newline: truncated?)")};
    }
  }
  return Status::ok_status();
}

Status read_can(const fs::path& dir, std::vector<CanSample>& samples) {
  const bool has_jsonl = fs::exists(dir / "can.jsonl"), has_csv = fs::exists(dir / "can.csv");
  if (has_jsonl && has_csv) return failed_precondition("both can.jsonl and can.csv exist; keep one");
  if (has_csv) return read_can_csv(dir / "can.csv", samples);
  if (!has_jsonl) return not_found("can.jsonl (or can.csv) is missing; every drive needs the vehicle bus");
  MonotonicClock clock;
  return detail::read_json_lines(dir / "can.jsonl", "can.jsonl", [&](int, const nlohmann::json& j) {
    CanSample s = detail::parse_can(j);
    clock.advance(s.timestamp_ns);
    samples.push_back(s);
  });
}

Status read_scans(const fs::path& dir, std::vector<ObjectScan>& scans) {
  if (!fs::exists(dir / "objects.jsonl")) return Status::ok_status();
  MonotonicClock clock;
  return detail::read_json_lines(dir / "objects.jsonl", "objects.jsonl", [&](int, const nlohmann::json& j) {
    ObjectScan scan = detail::parse_scan(j);
    clock.advance(scan.timestamp_ns);
    scans.push_back(std::move(scan));
  });
}

Status read_ground_truth(const fs::path& dir, std::vector<GroundTruthFrame>& frames) {
  if (!fs::exists(dir / "ground_truth.jsonl")) return Status::ok_status();
  MonotonicClock clock;
  return detail::read_json_lines(dir / "ground_truth.jsonl", "ground_truth.jsonl", [&](int, const nlohmann::json& j) {
    GroundTruthFrame frame = detail::parse_ground_truth(j);
    clock.advance(frame.timestamp_ns);
    frames.push_back(std::move(frame));
  });
}

Result<Drive> read_drive_unlabelled(const fs::path& dir) {
  if (!fs::is_directory(dir)) return not_found("the directory does not exist");
  if (!fs::exists(dir / "drive.json")) {
    return not_found("drive.json is missing: this is not a Surround drive directory (see docs/drive_format.md)");
  }
  Drive drive;
  drive.directory = fs::absolute(dir).lexically_normal().string();
  auto info = read_info(dir);
  if (!info.ok()) return info.status();
  drive.info = *info;
  if (fs::exists(dir / "calibration.yaml")) {
    auto camera = camera::PinholeCamera::load((dir / "calibration.yaml").string());
    if (!camera.ok()) return camera.status();
    drive.camera = *camera;
  }
  SURROUND_RETURN_IF_ERROR(read_camera_frames(dir, drive.camera_frames));
  SURROUND_RETURN_IF_ERROR(read_can(dir, drive.can));
  SURROUND_RETURN_IF_ERROR(read_scans(dir, drive.scans));
  SURROUND_RETURN_IF_ERROR(read_ground_truth(dir, drive.ground_truth));
  return drive;
}

}  // namespace

Result<Drive> read_drive(const std::string& directory) {
  auto drive = read_drive_unlabelled(fs::path(directory));
  if (!drive.ok()) return drive.status().with_context("drive '" + directory + "'");
  return drive;
}

Result<cv::Mat> load_camera_image(const CameraFrame& frame) {
  if (frame.video_frame_index < 0) {
    cv::Mat image = cv::imread(frame.image_path, cv::IMREAD_COLOR);
    if (image.empty()) return data_loss("cannot decode image '" + frame.image_path + "'");
    return image;
  }
  cv::VideoCapture capture(frame.image_path);
  if (!capture.isOpened()) return data_loss("cannot open video '" + frame.image_path + "'");
  // Decoding from the start is frame-exact for every codec (seeking is not), but costs O(index):
  // this is for spot reads; CameraImageReader reads a sequence with one decode per frame.
  cv::Mat image;
  for (int i = 0; i <= frame.video_frame_index; ++i) {
    if (!capture.read(image)) {
      return out_of_range("video '" + frame.image_path + "' ends before frame " +
                          std::to_string(frame.video_frame_index));
    }
  }
  return image;
}

struct CameraImageReader::Video {
  std::string path;
  cv::VideoCapture capture;
  int next_index = 0;  // the frame the next capture.read() returns
};

CameraImageReader::CameraImageReader() = default;
CameraImageReader::~CameraImageReader() = default;
CameraImageReader::CameraImageReader(CameraImageReader&&) noexcept = default;
CameraImageReader& CameraImageReader::operator=(CameraImageReader&&) noexcept = default;

Result<cv::Mat> CameraImageReader::read(const CameraFrame& frame) {
  if (frame.video_frame_index < 0) {
    cv::Mat image = cv::imread(frame.image_path, cv::IMREAD_COLOR);
    if (image.empty()) {
      std::error_code ec;
      if (!std::filesystem::exists(frame.image_path, ec)) return not_found("camera image '" + frame.image_path + "' does not exist");
      return data_loss("cannot decode camera image '" + frame.image_path + "'");
    }
    return image;
  }
  if (!video_ || video_->path != frame.image_path || frame.video_frame_index < video_->next_index) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(frame.image_path, ec)) {
      video_.reset();
      return not_found("video '" + frame.image_path + "' does not exist or is not a file");
    }
    auto video = std::make_unique<Video>();
    video->path = frame.image_path;
    if (!video->capture.open(frame.image_path) || !video->capture.isOpened()) {
      video_.reset();
      return not_found("cannot open video '" + frame.image_path + "'");
    }
    video_ = std::move(video);
  }
  // Forward only: grab (no decode) the frames in between.
  while (video_->next_index < frame.video_frame_index) {
    if (!video_->capture.grab()) {
      const int ended_at = video_->next_index;
      video_.reset();
      return out_of_range("video '" + frame.image_path + "' ends after " + std::to_string(ended_at) +
                          " frames, before frame " + std::to_string(frame.video_frame_index));
    }
    ++video_->next_index;
  }
  cv::Mat image;
  if (!video_->capture.read(image) || image.empty()) {
    video_.reset();
    return out_of_range("cannot read frame " + std::to_string(frame.video_frame_index) + " of video '" +
                        frame.image_path + "' (the video ends or the frame does not decode)");
  }
  ++video_->next_index;
  return image;
}

}  // namespace surround::drive
