#include "surround/datasets/kitti_tracking.hpp"

#include <array>
#include <map>

#include "text_fields.hpp"

namespace surround::datasets {

namespace {

using detail::line_ref;
using detail::parse_double;
using detail::parse_integer;

constexpr int kLabelColumns = 17;
constexpr int kOxtsColumns = 30;

const std::array<const char*, 18> kLabelColumnNames = {
    "frame",    "track id", "type",          "truncated",     "occluded",      "alpha",
    "bbox left", "bbox top", "bbox right",   "bbox bottom",   "height",        "width",
    "length",   "location x", "location y",  "location z",    "rotation_y",    "score"};

std::string column(int index) {
  return "column " + std::to_string(index + 1) + " (" + kLabelColumnNames[index] + ")";
}

const std::vector<std::string> kKnownTypes = {"Car",     "Van",  "Truck", "Pedestrian", "Person_sitting", "Person",
                                              "Cyclist", "Tram", "Misc",  "DontCare"};

}  // namespace

Result<std::vector<KittiLabel>> parse_kitti_labels(const std::string& text, const std::string& origin) {
  std::vector<KittiLabel> labels;
  const auto lines = detail::split_lines(text);
  int previous_frame = -1;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto fields = detail::split_fields(lines[i]);
    if (fields.empty()) continue;
    const std::string where = line_ref(origin, i + 1);
    if (fields.size() != kLabelColumns && fields.size() != kLabelColumns + 1) {
      return data_loss(where + ": expected 17 columns (18 with a score), got " + std::to_string(fields.size()));
    }
    KittiLabel l;
    std::array<double, 18> v{};
    for (int c = 0; c < static_cast<int>(fields.size()); ++c) {
      if (c == 2) continue;
      if (c <= 1 || c == 3 || c == 4) {
        auto n = parse_integer(fields[c], where, column(c));
        if (!n.ok()) return n.status();
        v[c] = static_cast<double>(*n);
      } else {
        auto x = parse_double(fields[c], where, column(c));
        if (!x.ok()) return x.status();
        v[c] = *x;
      }
    }
    l.type = std::string(fields[2]);
    bool known = false;
    for (const auto& t : kKnownTypes) known = known || t == l.type;
    if (!known) return data_loss(where + ": " + column(2) + " = '" + l.type + "' is not a KITTI object type");
    l.frame = static_cast<int>(v[0]);
    l.track_id = static_cast<int>(v[1]);
    l.truncated = static_cast<int>(v[3]);
    l.occluded = static_cast<int>(v[4]);
    l.alpha = v[5];
    l.bbox = {v[6], v[7], v[8], v[9]};
    l.height = v[10];
    l.width = v[11];
    l.length = v[12];
    l.location = {v[13], v[14], v[15]};
    l.rotation_y = v[16];
    if (fields.size() == kLabelColumns + 1) l.score = v[17];
    if (l.frame < 0) return data_loss(where + ": " + column(0) + " = " + std::to_string(l.frame) + " is negative");
    if (l.frame < previous_frame) {
      return data_loss(where + ": " + column(0) + " = " + std::to_string(l.frame) + " goes backwards (the previous line has " +
                       std::to_string(previous_frame) + ")");
    }
    previous_frame = l.frame;
    if (l.bbox[2] < l.bbox[0] || l.bbox[3] < l.bbox[1]) {
      return data_loss(where + ": the 2D box (columns 7-10) has right < left or bottom < top");
    }
    if (!l.dont_care()) {
      if (l.track_id < 0) return data_loss(where + ": " + column(1) + " = " + std::to_string(l.track_id) + " is negative for a " + l.type);
      if (l.height <= 0 || l.width <= 0 || l.length <= 0) {
        return data_loss(where + ": the 3D box dimensions (columns 11-13) must be positive for a " + l.type);
      }
    }
    labels.push_back(std::move(l));
  }
  return labels;
}

Result<std::vector<KittiOxts>> parse_kitti_oxts(const std::string& text, const std::string& origin) {
  std::vector<KittiOxts> out;
  const auto lines = detail::split_lines(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto fields = detail::split_fields(lines[i]);
    const std::string where = line_ref(origin, i + 1);
    if (fields.empty()) {
      // Blank lines only at the end: OXTS line i is frame i, so a gap would shift every frame.
      for (std::size_t j = i + 1; j < lines.size(); ++j) {
        if (!detail::split_fields(lines[j]).empty()) return data_loss(where + ": empty line inside the file (line k is frame k - 1)");
      }
      break;
    }
    if (fields.size() != kOxtsColumns) {
      return data_loss(where + ": expected 30 columns, got " + std::to_string(fields.size()));
    }
    KittiOxts o;
    o.values.resize(kOxtsColumns);
    for (int c = 0; c < kOxtsColumns; ++c) {
      auto x = parse_double(fields[c], where, "column " + std::to_string(c + 1));
      if (!x.ok()) return x.status();
      o.values[c] = *x;
    }
    o.lat = o.values[0];
    o.lon = o.values[1];
    o.alt = o.values[2];
    o.roll = o.values[3];
    o.pitch = o.values[4];
    o.yaw = o.values[5];
    o.vf = o.values[8];
    o.vl = o.values[9];
    o.af = o.values[14];
    o.wu = o.values[22];
    if (o.lat < -90 || o.lat > 90) return data_loss(where + ": column 1 (lat) = " + std::to_string(o.lat) + " is outside [-90, 90] deg");
    out.push_back(std::move(o));
  }
  return out;
}

Result<KittiCalib> parse_kitti_calib(const std::string& text, const std::string& origin) {
  // key (without a trailing ':') -> values
  std::map<std::string, std::vector<double>> entries;
  const auto lines = detail::split_lines(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto fields = detail::split_fields(lines[i]);
    if (fields.empty()) continue;
    const std::string where = line_ref(origin, i + 1);
    std::string key(fields[0]);
    if (!key.empty() && key.back() == ':') key.pop_back();
    std::vector<double> values;
    for (std::size_t c = 1; c < fields.size(); ++c) {
      auto x = parse_double(fields[c], where, key + " value " + std::to_string(c));
      if (!x.ok()) return x.status();
      values.push_back(*x);
    }
    if (entries.count(key)) return data_loss(where + ": '" + key + "' appears twice");
    entries[key] = std::move(values);
  }
  auto find = [&](std::initializer_list<const char*> names, std::size_t count,
                  const char* what) -> Result<std::vector<double>> {
    for (const char* n : names) {
      auto it = entries.find(n);
      if (it == entries.end()) continue;
      if (it->second.size() != count) {
        return data_loss(origin + ": '" + n + "' has " + std::to_string(it->second.size()) + " values, expected " +
                         std::to_string(count));
      }
      return it->second;
    }
    return data_loss(origin + ": " + what + " is missing (expected a line starting with '" + *names.begin() + "')");
  };
  KittiCalib calib;
  auto p2 = find({"P2"}, 12, "P2 (left colour camera projection)");
  if (!p2.ok()) return p2.status();
  auto r = find({"R_rect", "R0_rect"}, 9, "R_rect (rectifying rotation)");
  if (!r.ok()) return r.status();
  auto velo = find({"Tr_velo_cam", "Tr_velo_to_cam"}, 12, "Tr_velo_cam (velodyne to camera)");
  if (!velo.ok()) return velo.status();
  auto imu = find({"Tr_imu_velo", "Tr_imu_to_velo"}, 12, "Tr_imu_velo (IMU to velodyne)");
  if (!imu.ok()) return imu.status();
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 4; ++col) {
      calib.p2(row, col) = (*p2)[row * 4 + col];
      calib.tr_velo_cam(row, col) = (*velo)[row * 4 + col];
      calib.tr_imu_velo(row, col) = (*imu)[row * 4 + col];
    }
    for (int col = 0; col < 3; ++col) calib.r_rect(row, col) = (*r)[row * 3 + col];
  }
  if (calib.p2(2, 2) <= 0) return data_loss(origin + ": P2 has a non-positive (3, 3) element: not a camera projection");
  return calib;
}

Result<KittiSequence> read_kitti_sequence(const std::string& root, const std::string& name) {
  KittiSequence seq;
  seq.name = name;
  const std::string label_path = root + "/label_02/" + name + ".txt";
  const std::string oxts_path = root + "/oxts/" + name + ".txt";
  const std::string calib_path = root + "/calib/" + name + ".txt";
  auto label_text = detail::read_text_file(label_path);
  if (!label_text.ok()) return label_text.status();
  auto labels = parse_kitti_labels(*label_text, label_path);
  if (!labels.ok()) return labels.status();
  auto oxts_text = detail::read_text_file(oxts_path);
  if (!oxts_text.ok()) return oxts_text.status();
  auto oxts = parse_kitti_oxts(*oxts_text, oxts_path);
  if (!oxts.ok()) return oxts.status();
  auto calib_text = detail::read_text_file(calib_path);
  if (!calib_text.ok()) return calib_text.status();
  auto calib = parse_kitti_calib(*calib_text, calib_path);
  if (!calib.ok()) return calib.status();
  seq.labels = std::move(labels).value();
  seq.oxts = std::move(oxts).value();
  seq.calib = *calib;
  if (seq.oxts.empty()) return data_loss(oxts_path + ": no OXTS lines (one per frame is needed)");
  if (!seq.labels.empty() && seq.labels.back().frame >= seq.frame_count()) {
    return data_loss(label_path + ": frame " + std::to_string(seq.labels.back().frame) + " has no OXTS line (" + oxts_path +
                     " has " + std::to_string(seq.frame_count()) + " lines)");
  }
  return seq;
}

}  // namespace surround::datasets
