// DriveWriter: streams each record to its open file as it arrives (docs/drive_format.md).
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "json_fields.hpp"
#include "record_codec.hpp"
#include "surround/drive/drive.hpp"

namespace surround::drive {
namespace {

namespace fs = std::filesystem;

constexpr int kJpegQuality = 90;

// One JSON-lines file being appended to, with the timestamp gate of its stream.
class JsonLinesFile {
 public:
  JsonLinesFile(fs::path path, std::string name) : path_(std::move(path)), name_(std::move(name)) {}

  Status open() {
    out_.open(path_, std::ios::binary | std::ios::trunc);
    if (!out_) return not_found("cannot create " + path_.string() + " (is the directory writable?)");
    return Status::ok_status();
  }
  bool is_open() const { return out_.is_open(); }

  Status append(const nlohmann::json& record, TimestampNs timestamp_ns) {
    try {
      detail::require_finite(record);
      clock_.advance(timestamp_ns);
    } catch (const detail::RecordError& e) {
      return {e.code == StatusCode::kDataLoss ? StatusCode::kInvalidArgument : e.code,
              name_ + ": '" + e.key + "' " + e.message + "; the record was not written"};
    }
    out_ << record.dump() << '\n';
    if (!out_) return data_loss("writing " + name_ + " failed (disk full?)");
    return Status::ok_status();
  }

  Status close() {
    if (!out_.is_open()) return Status::ok_status();
    out_.close();
    if (!out_) return data_loss("closing " + name_ + " failed (disk full?)");
    return Status::ok_status();
  }

 private:
  fs::path path_;
  std::string name_;
  std::ofstream out_;
  detail::MonotonicClock clock_;
};

Status write_file_atomically(const fs::path& path, const std::string& text) {
  const fs::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) return not_found("cannot create " + temporary.string());
    out << text;
    out.close();
    if (!out) return data_loss("writing " + temporary.string() + " failed (disk full?)");
  }
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if (ec) return data_loss("renaming " + temporary.string() + " to " + path.string() + ": " + ec.message());
  return Status::ok_status();
}

class DirectoryDriveWriter final : public DriveWriter {
 public:
  DirectoryDriveWriter(fs::path dir, DriveInfo info)
      : dir_(std::move(dir)),
        info_(std::move(info)),
        frames_(dir_ / "camera" / "frames.jsonl", "camera/frames.jsonl"),
        can_(dir_ / "can.jsonl", "can.jsonl"),
        scans_(dir_ / "objects.jsonl", "objects.jsonl"),
        ground_truth_(dir_ / "ground_truth.jsonl", "ground_truth.jsonl") {}

  Status open(const std::optional<camera::PinholeCamera>& camera) {
    std::error_code ec;
    fs::create_directories(dir_ / "camera", ec);
    if (ec) return not_found("cannot create " + (dir_ / "camera").string() + ": " + ec.message());
    if (camera) SURROUND_RETURN_IF_ERROR(camera->save((dir_ / "calibration.yaml").string()));
    SURROUND_RETURN_IF_ERROR(frames_.open());
    SURROUND_RETURN_IF_ERROR(can_.open());
    SURROUND_RETURN_IF_ERROR(scans_.open());
    // drive.json first, with duration 0: a writer that dies early still leaves a readable drive.
    return write_info(0.0);
  }

  Status add_camera_frame(TimestampNs timestamp_ns, const cv::Mat& bgr) override {
    SURROUND_RETURN_IF_ERROR(check_open());
    if (video_set_) {
      return failed_precondition("add_camera_frame: this drive's camera is a video (set_video); a drive holds "
                                 "still images or one video, not both");
    }
    if (bgr.empty()) return invalid_argument("add_camera_frame: the image is empty");
    char file[32];
    std::snprintf(file, sizeof file, "%06d.jpg", frame_count_);
    nlohmann::json record = {{"t_ns", timestamp_ns}, {"file", file}, {"camera_id", "front"}};
    std::vector<uchar> jpeg;
    try {
      if (!cv::imencode(".jpg", bgr, jpeg, {cv::IMWRITE_JPEG_QUALITY, kJpegQuality})) {
        return invalid_argument("add_camera_frame: JPEG encoding failed (the image must be 8-bit BGR or grey)");
      }
    } catch (const cv::Exception& e) {
      return invalid_argument(std::string("add_camera_frame: JPEG encoding failed: ") + e.what());
    }
    // The index line is appended only after its image is on disk, so every line names a file.
    const fs::path path = dir_ / "camera" / file;
    {
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      out.write(reinterpret_cast<const char*>(jpeg.data()), static_cast<std::streamsize>(jpeg.size()));
      out.close();
      if (!out) return data_loss("writing " + path.string() + " failed (disk full?)");
    }
    Status s = frames_.append(record, timestamp_ns);
    if (!s.ok()) {
      std::error_code ec;
      fs::remove(path, ec);
      return s;
    }
    ++frame_count_;
    return Status::ok_status();
  }

  Status set_video(const std::string& source_path, bool link) override {
    SURROUND_RETURN_IF_ERROR(check_open());
    if (video_set_) return failed_precondition("set_video: the drive already has its video");
    if (frame_count_ > 0) {
      return failed_precondition("set_video: the drive already holds still images; a drive holds still images "
                                 "or one video, not both");
    }
    const fs::path source(source_path);
    auto name = drive_video_name(source_path);
    if (!name.ok()) return invalid_argument("set_video: " + name.status().message());
    std::error_code ec;
    if (!fs::is_regular_file(source, ec)) return not_found("set_video: '" + source_path + "' is not a readable file");
    const fs::path target = dir_ / "camera" / *name;
    if (link) {
      const fs::path absolute = fs::absolute(source, ec);
      if (!ec) fs::create_symlink(absolute, target, ec);
      if (ec) return data_loss("set_video: linking " + target.string() + " to " + source_path + ": " + ec.message());
    } else {
      fs::copy_file(source, target, fs::copy_options::overwrite_existing, ec);
      if (ec) return data_loss("set_video: copying " + source_path + " to " + target.string() + ": " + ec.message());
    }
    video_set_ = true;
    return Status::ok_status();
  }

  Status add_video_frame(TimestampNs timestamp_ns, int frame_index) override {
    SURROUND_RETURN_IF_ERROR(check_open());
    if (!video_set_) return failed_precondition("add_video_frame: call set_video first");
    if (frame_index <= last_video_frame_) {
      return invalid_argument("add_video_frame: frame_index = " + std::to_string(frame_index) +
                              " must be above the previous one (" + std::to_string(last_video_frame_) + ")");
    }
    nlohmann::json record = {{"t_ns", timestamp_ns}, {"frame", frame_index}, {"camera_id", "front"}};
    SURROUND_RETURN_IF_ERROR(frames_.append(record, timestamp_ns));
    last_video_frame_ = frame_index;
    return Status::ok_status();
  }

  Status add_can(const CanSample& sample) override {
    SURROUND_RETURN_IF_ERROR(check_open());
    return can_.append(detail::to_json(sample), sample.timestamp_ns);
  }

  Status add_scan(const ObjectScan& scan) override {
    SURROUND_RETURN_IF_ERROR(check_open());
    return scans_.append(detail::to_json(scan), scan.timestamp_ns);
  }

  Status add_ground_truth(const GroundTruthFrame& frame) override {
    SURROUND_RETURN_IF_ERROR(check_open());
    if (!ground_truth_.is_open()) SURROUND_RETURN_IF_ERROR(ground_truth_.open());  // recorded drives have none
    const nlohmann::json record = detail::to_json(frame);
    try {
      // The reader's rules beyond finiteness (e.g. image_box ranges), so what is written reads back.
      detail::require_finite(record);
      detail::parse_ground_truth(record);
    } catch (const detail::RecordError& e) {
      return invalid_argument("ground_truth.jsonl: '" + e.key + "' " + e.message + "; the record was not written");
    }
    return ground_truth_.append(record, frame.timestamp_ns);
  }

  Status close(double duration) override {
    SURROUND_RETURN_IF_ERROR(check_open());
    if (!std::isfinite(duration) || duration < 0) {
      return invalid_argument("close: duration = " + detail::format_double(duration) +
                              " s must be finite and not negative");
    }
    closed_ = true;
    SURROUND_RETURN_IF_ERROR(frames_.close());
    SURROUND_RETURN_IF_ERROR(can_.close());
    SURROUND_RETURN_IF_ERROR(scans_.close());
    SURROUND_RETURN_IF_ERROR(ground_truth_.close());
    return write_info(duration);
  }

 private:
  Status check_open() const {
    if (closed_) return failed_precondition("the drive writer for " + dir_.string() + " is already closed");
    return Status::ok_status();
  }

  Status write_info(double duration) {
    DriveInfo info = info_;
    info.duration = duration;
    return write_file_atomically(dir_ / "drive.json", detail::to_json(info).dump(2) + "\n");
  }

  fs::path dir_;
  DriveInfo info_;
  JsonLinesFile frames_, can_, scans_, ground_truth_;
  int frame_count_ = 0;
  bool video_set_ = false;      // set_video was called: frames are video frames
  int last_video_frame_ = -1;   // the last frame index add_video_frame listed
  bool closed_ = false;
};

}  // namespace

Result<std::string> drive_video_name(const std::string& source_path) {
  std::string extension = fs::path(source_path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension != ".mp4" && extension != ".avi") {
    return invalid_argument("'" + source_path + "' must end in .mp4 or .avi (the drive format's two video names); "
                            "re-encode or rename it");
  }
  return "video" + extension;
}

Result<std::unique_ptr<DriveWriter>> DriveWriter::create(const std::string& directory, const DriveInfo& info,
                                                         const std::optional<camera::PinholeCamera>& camera) {
  const fs::path dir(directory);
  if (fs::exists(dir / "drive.json")) {
    return failed_precondition("'" + directory +
                               "' already holds a drive (drive.json exists); remove it or "
                               "choose another directory");
  }
  if (info.format_version != kDriveFormatVersion) {
    return invalid_argument("DriveInfo.format_version = " + std::to_string(info.format_version) +
                            ": this writer writes version " + std::to_string(kDriveFormatVersion));
  }
  if (info.source != "synthetic" && info.source != "recorded") {
    return invalid_argument("DriveInfo.source = '" + info.source + "' must be 'synthetic' or 'recorded'");
  }
  if (info.lane_count < 0 || info.lane_count > 100) {
    return invalid_argument("DriveInfo.lane_count = " + std::to_string(info.lane_count) +
                            " is out of range: allowed [0, 100]");
  }
  auto writer = std::make_unique<DirectoryDriveWriter>(dir, info);
  Status s = writer->open(camera);
  if (!s.ok()) return s.with_context("creating drive '" + directory + "'");
  return std::unique_ptr<DriveWriter>(std::move(writer));
}

}  // namespace surround::drive
