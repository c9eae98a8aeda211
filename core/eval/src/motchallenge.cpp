#include "surround/eval/motchallenge.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace surround::eval {

namespace {

constexpr std::array<const char*, 10> kFieldNames = {"frame",     "id",        "bb_left", "bb_top", "bb_width",
                                                     "bb_height", "conf", "x",       "y",      "z"};

std::string shortest(double v) {
  std::array<char, 64> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return ec == std::errc() ? std::string(buf.data(), end) : std::string("nan");
}

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

bool parse_double(const std::string& s, double& out) {
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, out);
  return ec == std::errc() && ptr == end && std::isfinite(out);
}

}  // namespace

std::string motchallenge_line(int frame_1based, int id, double bb_left, double bb_top, double bb_width,
                              double bb_height, double confidence, double x, double y, double z) {
  std::string line = std::to_string(frame_1based) + "," + std::to_string(id);
  for (double v : {bb_left, bb_top, bb_width, bb_height, confidence, x, y, z}) line += "," + shortest(v);
  return line;
}

std::string motchallenge_line(const MotRecord& r) {
  return motchallenge_line(r.frame, r.id, r.bb_left, r.bb_top, r.bb_width, r.bb_height, r.confidence, r.x, r.y, r.z);
}

MotRecord motchallenge_record(int frame_1based, const TrackedObject& track) {
  MotRecord r;
  r.frame = frame_1based;
  r.id = static_cast<int>(track.track_id);
  r.confidence = 1.0;
  r.x = track.position.x();
  r.y = track.position.y();
  r.z = -1.0;
  return r;
}

Result<std::vector<MotRecord>> parse_motchallenge(const std::string& text, const std::string& origin) {
  std::vector<MotRecord> records;
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (trim(line).empty()) continue;
    const std::string where = origin + " line " + std::to_string(line_number) + ": ";
    std::vector<std::string> fields;
    std::stringstream ss(line);
    std::string field;
    while (std::getline(ss, field, ',')) fields.push_back(trim(field));
    if (!line.empty() && line.back() == ',') fields.push_back("");
    if (fields.size() < 6 || fields.size() > 10) {
      return data_loss(where + "expected 6 to 10 comma-separated fields (frame,id,bb_left,bb_top,bb_width,"
                               "bb_height[,conf,x,y,z]), got " + std::to_string(fields.size()));
    }
    std::array<double, 10> values;
    values.fill(-1.0);
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (!parse_double(fields[i], values[i])) {
        return data_loss(where + kFieldNames[i] + " = '" + fields[i] + "' is not a finite number");
      }
    }
    for (int i : {0, 1}) {
      if (values[i] != std::floor(values[i]) || std::abs(values[i]) > 2e9) {
        return data_loss(where + kFieldNames[i] + " = '" + fields[i] + "' must be a whole number");
      }
    }
    if (values[0] < 1) return data_loss(where + "frame = " + fields[0] + " must be >= 1 (frames are 1-based)");
    MotRecord r;
    r.frame = static_cast<int>(values[0]);
    r.id = static_cast<int>(values[1]);
    r.bb_left = values[2];
    r.bb_top = values[3];
    r.bb_width = values[4];
    r.bb_height = values[5];
    r.confidence = values[6];
    r.x = values[7];
    r.y = values[8];
    r.z = values[9];
    records.push_back(r);
  }
  return records;
}

Result<std::vector<MotRecord>> read_motchallenge_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) return not_found("cannot open MOTChallenge file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_motchallenge(ss.str(), path);
}

Status write_motchallenge_file(const std::string& path, const std::vector<MotRecord>& records) {
  std::ofstream out(path);
  if (!out) return not_found("cannot create MOTChallenge file '" + path + "' (does its directory exist?)");
  for (const MotRecord& r : records) out << motchallenge_line(r) << '\n';
  out.close();
  if (!out) return data_loss("writing MOTChallenge file '" + path + "' failed");
  return Status::ok_status();
}

std::vector<EvalFrame> eval_frames_from_motchallenge(const std::vector<MotRecord>& results,
                                                     const std::vector<MotRecord>& ground_truth,
                                                     double frame_period) {
  int last_frame = 0;
  for (const auto* list : {&results, &ground_truth}) {
    for (const MotRecord& r : *list) last_frame = std::max(last_frame, r.frame);
  }
  std::vector<EvalFrame> frames(last_frame);
  for (int f = 0; f < last_frame; ++f) frames[f].timestamp_ns = seconds_to_ns(f * frame_period);
  for (const MotRecord& r : results) {
    if (r.frame >= 1) frames[r.frame - 1].tracks.push_back({r.id, {r.x, r.y}});
  }
  for (const MotRecord& r : ground_truth) {
    if (r.frame >= 1 && r.confidence != 0.0) frames[r.frame - 1].truth.push_back({r.id, {r.x, r.y}});
  }
  return frames;
}

}  // namespace surround::eval
