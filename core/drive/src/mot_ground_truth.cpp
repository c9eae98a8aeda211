#include "surround/drive/mot_ground_truth.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unordered_map>

namespace surround::drive {

Status validate(const MotGroundTruthParams& p) {
  if (!(p.min_visible_fraction >= 0.0 && p.min_visible_fraction <= 1.0)) {
    return invalid_argument("min_visible_fraction = " + std::to_string(p.min_visible_fraction) +
                            " is out of range: allowed [0, 1]");
  }
  if (!(p.min_height_px >= 0.0 && std::isfinite(p.min_height_px))) {
    return invalid_argument("min_height_px = " + std::to_string(p.min_height_px) + " px must be finite and >= 0");
  }
  if (p.object_class < 1) return invalid_argument("object_class = " + std::to_string(p.object_class) + " must be >= 1");
  return Status::ok_status();
}

Result<std::vector<MotGroundTruthLine>> mot_ground_truth(const Drive& drive, const MotGroundTruthParams& params) {
  SURROUND_RETURN_IF_ERROR(validate(params));
  if (drive.camera_frames.empty()) {
    return failed_precondition("drive '" + drive.directory + "' has no camera frames (written with --no-camera?)");
  }
  if (drive.ground_truth.empty()) {
    return failed_precondition("drive '" + drive.directory + "' has no ground truth (a recorded drive?)");
  }
  std::unordered_map<TimestampNs, int> frame_of;
  for (std::size_t i = 0; i < drive.camera_frames.size(); ++i) {
    frame_of.emplace(drive.camera_frames[i].timestamp_ns, static_cast<int>(i) + 1);
  }
  std::vector<MotGroundTruthLine> lines;
  for (const GroundTruthFrame& truth : drive.ground_truth) {
    const auto it = frame_of.find(truth.timestamp_ns);
    if (it == frame_of.end()) continue;
    for (const VehicleTruth& v : truth.vehicles) {
      if (!v.image_box) continue;
      MotGroundTruthLine line;
      line.frame = it->second;
      line.id = v.id;
      line.box = *v.image_box;
      line.must_detect =
          v.image_box->visible_fraction >= params.min_visible_fraction && v.image_box->height_px >= params.min_height_px;
      line.object_class = params.object_class;
      lines.push_back(line);
    }
  }
  return lines;
}

std::string mot_ground_truth_text(const std::vector<MotGroundTruthLine>& lines) {
  std::string text;
  char buffer[160];
  for (const MotGroundTruthLine& l : lines) {
    std::snprintf(buffer, sizeof buffer, "%d,%d,%.2f,%.2f,%.2f,%.2f,%d,%d,%.3f\n", l.frame, static_cast<int>(l.id),
                  l.box.left_px, l.box.top_px, l.box.width_px, l.box.height_px, l.must_detect ? 1 : 0, l.object_class,
                  l.box.visible_fraction);
    text += buffer;
  }
  return text;
}

Status write_mot_ground_truth(const Drive& drive, const std::string& path, const MotGroundTruthParams& params) {
  namespace fs = std::filesystem;
  Result<std::vector<MotGroundTruthLine>> lines = mot_ground_truth(drive, params);
  if (!lines.ok()) return lines.status();
  const fs::path out_path(path);
  std::error_code ec;
  if (out_path.has_parent_path()) fs::create_directories(out_path.parent_path(), ec);
  {
    std::ofstream out(out_path, std::ios::binary | std::ios::trunc);
    if (!out) return not_found("cannot create '" + path + "' (is the directory writable?)");
    out << mot_ground_truth_text(*lines);
    if (!out) return data_loss("writing '" + path + "' failed (disk full?)");
  }
  const fs::path frames_path = out_path.parent_path() / "frames.txt";
  std::ofstream frames(frames_path, std::ios::binary | std::ios::trunc);
  if (!frames) return not_found("cannot create '" + frames_path.string() + "'");
  for (std::size_t i = 0; i < drive.camera_frames.size(); ++i) frames << i + 1 << '\n';
  if (!frames) return data_loss("writing '" + frames_path.string() + "' failed (disk full?)");
  return Status::ok_status();
}

}  // namespace surround::drive
