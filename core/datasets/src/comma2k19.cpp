#include "surround/datasets/comma2k19.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "text_fields.hpp"

namespace surround::datasets {

namespace {

using detail::line_ref;

constexpr double kPi = 3.14159265358979323846;

// Column index of each wanted header name; DATA_LOSS naming the missing one.
Result<std::vector<int>> header_columns(std::string_view header, const std::vector<std::string>& wanted,
                                        const std::string& origin) {
  const auto names = detail::split_fields(header, ',');
  std::vector<int> index;
  for (const std::string& w : wanted) {
    int found = -1;
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == w) found = static_cast<int>(i);
    }
    if (found < 0) return data_loss(line_ref(origin, 1) + ": the header has no column '" + w + "'");
    index.push_back(found);
  }
  return index;
}

struct CsvRows {
  std::vector<std::vector<std::string_view>> rows;
  std::vector<std::size_t> line_numbers;
  std::vector<int> columns;
};

Result<CsvRows> read_csv(const std::string& text, const std::vector<std::string>& wanted, const std::string& origin) {
  const auto lines = detail::split_lines(text);
  if (lines.empty()) return data_loss(origin + ": empty file (a header line is needed)");
  auto columns = header_columns(lines[0], wanted, origin);
  if (!columns.ok()) return columns.status();
  CsvRows out;
  out.columns = *columns;
  const std::size_t header_fields = detail::split_fields(lines[0], ',').size();
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (detail::trim(lines[i]).empty()) continue;
    auto fields = detail::split_fields(lines[i], ',');
    if (fields.size() != header_fields) {
      return data_loss(line_ref(origin, i + 1) + ": " + std::to_string(fields.size()) + " fields, the header has " +
                       std::to_string(header_fields));
    }
    out.rows.push_back(std::move(fields));
    out.line_numbers.push_back(i + 1);
  }
  return out;
}

Status check_time_order(double t, double& previous, const std::string& where) {
  if (t < previous) {
    return data_loss(where + ": t_boot_s = " + std::to_string(t) + " goes backwards (the previous row has " +
                     std::to_string(previous) + ")");
  }
  previous = t;
  return Status::ok_status();
}

// Linear interpolation of a time-sorted series at t (held constant outside it).
double interpolate(const std::vector<TimedValue>& s, double t) {
  if (s.empty()) return 0.0;
  auto it = std::lower_bound(s.begin(), s.end(), t, [](const TimedValue& v, double x) { return v.t_boot < x; });
  if (it == s.begin()) return s.front().value;
  if (it == s.end()) return s.back().value;
  const TimedValue& b = *it;
  const TimedValue& a = *(it - 1);
  const double span = b.t_boot - a.t_boot;
  return span > 0 ? a.value + (b.value - a.value) * (t - a.t_boot) / span : b.value;
}

}  // namespace

Result<std::vector<Comma2k19RadarRow>> parse_comma2k19_radar(const std::string& text, const std::string& origin) {
  auto csv = read_csv(text, {"t_boot_s", "forward_dist_m", "left_dist_m", "rel_speed_mps", "can_address", "new_track"}, origin);
  if (!csv.ok()) return csv.status();
  const std::vector<std::string> names = {"t_boot_s", "forward_dist_m", "left_dist_m", "rel_speed_mps", "can_address", "new_track"};
  std::vector<Comma2k19RadarRow> out;
  double previous = -std::numeric_limits<double>::infinity();
  for (std::size_t r = 0; r < csv->rows.size(); ++r) {
    const std::string where = line_ref(origin, csv->line_numbers[r]);
    double v[4];
    for (int c = 0; c < 4; ++c) {
      auto x = detail::parse_double(csv->rows[r][csv->columns[c]], where, names[c]);
      if (!x.ok()) return x.status();
      v[c] = *x;
    }
    auto address = detail::parse_integer(csv->rows[r][csv->columns[4]], where, names[4]);
    if (!address.ok()) return address.status();
    auto new_track = detail::parse_integer(csv->rows[r][csv->columns[5]], where, names[5]);
    if (!new_track.ok()) return new_track.status();
    if (*address < 528 || *address > 543) {
      return data_loss(where + ": can_address = " + std::to_string(*address) + " is not a radar track id (528..543)");
    }
    if (*new_track != 0 && *new_track != 1) return data_loss(where + ": new_track = " + std::to_string(*new_track) + " is not 0 or 1");
    if (v[1] < 0 || v[1] > 400) return data_loss(where + ": forward_dist_m = " + std::to_string(v[1]) + " is outside [0, 400] m");
    SURROUND_RETURN_IF_ERROR(check_time_order(v[0], previous, where));
    out.push_back({v[0], v[1], v[2], v[3], static_cast<int>(*address), *new_track == 1});
  }
  return out;
}

Result<std::vector<TimedValue>> parse_comma2k19_series(const std::string& text, const std::string& column,
                                                       const std::string& origin) {
  auto csv = read_csv(text, {"t_boot_s", column}, origin);
  if (!csv.ok()) return csv.status();
  std::vector<TimedValue> out;
  double previous = -std::numeric_limits<double>::infinity();
  for (std::size_t r = 0; r < csv->rows.size(); ++r) {
    const std::string where = line_ref(origin, csv->line_numbers[r]);
    auto t = detail::parse_double(csv->rows[r][csv->columns[0]], where, "t_boot_s");
    if (!t.ok()) return t.status();
    auto v = detail::parse_double(csv->rows[r][csv->columns[1]], where, column);
    if (!v.ok()) return v.status();
    SURROUND_RETURN_IF_ERROR(check_time_order(*t, previous, where));
    out.push_back({*t, *v});
  }
  return out;
}

Result<Comma2k19Log> read_comma2k19(const std::string& directory) {
  namespace fs = std::filesystem;
  fs::path dir(directory);
  if (fs::is_directory(dir / "csv_derived")) dir /= "csv_derived";
  if (!fs::exists(dir / "can_radar_tracks.csv")) {
    return not_found(directory + ": neither it nor its csv_derived/ holds can_radar_tracks.csv (a comma2k19 segment's CSV copies)");
  }
  auto load = [&](const char* name) { return detail::read_text_file((dir / name).string()); };
  Comma2k19Log log;
  auto radar_text = load("can_radar_tracks.csv");
  if (!radar_text.ok()) return radar_text.status();
  auto radar = parse_comma2k19_radar(*radar_text, (dir / "can_radar_tracks.csv").string());
  if (!radar.ok()) return radar.status();
  log.radar = std::move(radar).value();
  struct Series {
    const char* file;
    const char* column;
    std::vector<TimedValue>* out;
  };
  for (const Series& s : {Series{"can_speed.csv", "speed_mps", &log.speed},
                          Series{"can_steering_angle.csv", "steering_angle_deg", &log.steering_wheel},
                          Series{"imu_gyro.csv", "w_down_rads", &log.yaw_rate}}) {
    auto text = load(s.file);
    if (!text.ok()) return text.status();
    auto series = parse_comma2k19_series(*text, s.column, (dir / s.file).string());
    if (!series.ok()) return series.status();
    *s.out = std::move(series).value();
  }
  for (TimedValue& v : log.yaw_rate) v.value = -v.value;  // about down -> about up (left positive)
  if (log.speed.empty()) return data_loss((dir / "can_speed.csv").string() + ": no rows");
  return log;
}

Status Comma2k19ImportParams::validate() const {
  auto bad = [](const char* key, double v, const char* range) {
    return invalid_argument(std::string("comma2k19 import: ") + key + " = " + std::to_string(v) + " is out of range: allowed " + range);
  };
  if (!std::isfinite(radar_forward_offset) || std::abs(radar_forward_offset) > 10) return bad("radar_forward_offset", radar_forward_offset, "[-10, 10] m");
  if (!(scan_window > 0 && scan_window <= 0.05)) return bad("scan_window", scan_window, "(0, 0.05] s");
  if (!(steering_ratio >= 1 && steering_ratio <= 50)) return bad("steering_ratio", steering_ratio, "[1, 50]");
  if (sensor_id.empty()) return invalid_argument("comma2k19 import: sensor_id must not be empty");
  return Status::ok_status();
}

Result<drive::Drive> convert_comma2k19(const Comma2k19Log& log, const Comma2k19ImportParams& params) {
  SURROUND_RETURN_IF_ERROR(params.validate());
  double t0 = log.speed.front().t_boot;
  if (!log.radar.empty()) t0 = std::min(t0, log.radar.front().t_boot);
  if (!log.steering_wheel.empty()) t0 = std::min(t0, log.steering_wheel.front().t_boot);
  if (!log.yaw_rate.empty()) t0 = std::min(t0, log.yaw_rate.front().t_boot);
  auto to_ns = [t0](double t) { return seconds_to_ns(t - t0); };

  drive::Drive d;
  d.info.name = "comma2k19 segment";
  d.info.source = "recorded";
  constexpr double kAccelHalfWindow = 0.25;  // [s]
  for (const TimedValue& s : log.speed) {
    CanSample c;
    c.timestamp_ns = to_ns(s.t_boot);
    c.speed = std::max(s.value, 0.0);
    c.yaw_rate = interpolate(log.yaw_rate, s.t_boot);
    c.steering_angle = interpolate(log.steering_wheel, s.t_boot) * kPi / 180.0 / params.steering_ratio;
    c.longitudinal_acceleration =
        (interpolate(log.speed, s.t_boot + kAccelHalfWindow) - interpolate(log.speed, s.t_boot - kAccelHalfWindow)) /
        (2 * kAccelHalfWindow);
    d.can.push_back(c);
  }

  ObjectScan scan;
  std::set<int> in_scan;
  double scan_start = 0.0;
  auto flush = [&]() {
    if (!scan.objects.empty()) d.scans.push_back(scan);
    scan.objects.clear();
    in_scan.clear();
  };
  for (const Comma2k19RadarRow& r : log.radar) {
    if (!scan.objects.empty() && (r.t_boot - scan_start > params.scan_window || in_scan.count(r.address))) flush();
    if (scan.objects.empty()) {
      scan_start = r.t_boot;
      scan.kind = SensorKind::kRadar;
      scan.sensor_id = params.sensor_id;
    }
    scan.timestamp_ns = to_ns(r.t_boot);  // the cycle's last message
    ObjectMeasurement m;
    m.object_id = r.address;
    m.position = {-r.left_dist, r.forward_dist + params.radar_forward_offset};
    if (params.radar_velocity) m.relative_velocity = Eigen::Vector2d(0.0, r.rel_speed);
    scan.objects.push_back(m);
    in_scan.insert(r.address);
  }
  flush();
  const TimestampNs last = std::max(d.can.back().timestamp_ns, d.scans.empty() ? 0 : d.scans.back().timestamp_ns);
  d.info.duration = ns_to_seconds(last);
  return d;
}

std::vector<TimestampNs> scan_times(const drive::Drive& drive) {
  std::vector<TimestampNs> t;
  for (const ObjectScan& s : drive.scans) t.push_back(s.timestamp_ns);
  return t;
}

Comma2k19Summary summarise_comma2k19_run(const std::vector<pipeline::FrameInput>& frames,
                                         const std::vector<PerceptionResult>& results, double lane_half_width,
                                         int ego_row) {
  Comma2k19Summary s;
  s.frames = static_cast<int>(std::min(frames.size(), results.size()));
  if (s.frames == 0) return s;
  s.duration = ns_to_seconds(frames[s.frames - 1].timestamp_ns - frames[0].timestamp_ns);
  int scans = 0;
  std::map<int, TimestampNs> slot_last_seen;  // radar slot -> last time [ns]
  std::map<std::uint32_t, std::pair<TimestampNs, TimestampNs>> life;  // track -> first, last output
  double sum_tracks = 0.0, sum_abs = 0.0, sum_sq = 0.0, sum_lead = 0.0;
  int same = 0, map_frames = 0;
  double occupied_share = 0.0, blocked_share = 0.0, ego_blocked_share = 0.0;
  for (int i = 0; i < s.frames; ++i) {
    const pipeline::FrameInput& f = frames[i];
    const PerceptionResult& r = results[i];
    std::optional<double> radar_lead, track_lead;  // [m]
    for (const ObjectScan& scan : f.scans) {
      if (scan.kind != SensorKind::kRadar) continue;
      ++scans;
      for (const ObjectMeasurement& m : scan.objects) {
        ++s.radar_measurements;
        if (m.relative_velocity && std::abs(m.relative_velocity->y() + r.ego_speed) < 1.0) ++s.radar_stationary_measurements;
        auto last = slot_last_seen.find(m.object_id);
        if (last == slot_last_seen.end() || ns_to_seconds(scan.timestamp_ns - last->second) > 0.5) ++s.radar_track_ids;
        slot_last_seen[m.object_id] = scan.timestamp_ns;
        if (std::abs(m.position.x()) <= lane_half_width && m.position.y() > 0 &&
            (!radar_lead || m.position.y() < *radar_lead)) {
          radar_lead = m.position.y();
        }
      }
    }
    sum_tracks += static_cast<double>(r.tracks.size());
    for (const TrackedObject& t : r.tracks) {
      auto [it, inserted] = life.try_emplace(t.track_id, r.timestamp_ns, r.timestamp_ns);
      it->second.second = r.timestamp_ns;
      if (t.lane_index == 0 && t.position.y() > 0 && (!track_lead || t.position.y() < *track_lead)) track_lead = t.position.y();
    }
    if (radar_lead) ++s.frames_with_radar_lead;
    if (track_lead) ++s.frames_with_track_lead;
    if (radar_lead && track_lead) {
      ++s.frames_with_both;
      const double diff = std::abs(*track_lead - *radar_lead);
      sum_abs += diff;
      sum_sq += diff * diff;
      sum_lead += *radar_lead;
      s.lead_distance_max_difference = std::max(s.lead_distance_max_difference, diff);
      if (diff < 2.0) ++same;
    }
    if (r.map_valid && !r.cells.empty()) {
      ++map_frames;
      int occupied = 0, blocked = 0, ego_ahead = 0, ego_ahead_blocked = 0;
      for (const DrivabilityCell& c : r.cells) {
        if (!c.occupant_track_ids.empty()) ++occupied;
        if (c.probability_drivable < 0.5) ++blocked;
        if (c.lane == 0 && c.row > ego_row) {
          ++ego_ahead;
          if (c.probability_drivable < 0.5) ++ego_ahead_blocked;
        }
      }
      occupied_share += static_cast<double>(occupied) / r.cells.size();
      blocked_share += static_cast<double>(blocked) / r.cells.size();
      if (ego_ahead > 0) ego_blocked_share += static_cast<double>(ego_ahead_blocked) / ego_ahead;
    }
  }
  s.radar_objects_per_scan = scans > 0 ? static_cast<double>(s.radar_measurements) / scans : 0.0;
  s.confirmed_tracks = static_cast<int>(life.size());
  s.tracks_per_frame = sum_tracks / s.frames;
  std::vector<double> lives;
  for (const auto& [id, span] : life) lives.push_back(ns_to_seconds(span.second - span.first));
  std::sort(lives.begin(), lives.end());
  if (!lives.empty()) {
    double sum = 0.0;
    for (double l : lives) sum += l;
    s.track_life_mean = sum / lives.size();
    s.track_life_median = lives.size() % 2 ? lives[lives.size() / 2]
                                           : 0.5 * (lives[lives.size() / 2 - 1] + lives[lives.size() / 2]);
    s.track_life_max = lives.back();
  }
  if (s.frames_with_both > 0) {
    s.lead_distance_mean_abs_difference = sum_abs / s.frames_with_both;
    s.lead_distance_rms_difference = std::sqrt(sum_sq / s.frames_with_both);
    s.lead_same_object_share = static_cast<double>(same) / s.frames_with_both;
    s.lead_radar_distance_mean = sum_lead / s.frames_with_both;
  }
  if (map_frames > 0) {
    s.map_occupied_cell_share = occupied_share / map_frames;
    s.map_blocked_cell_share = blocked_share / map_frames;
    s.map_ego_lane_ahead_blocked_share = ego_blocked_share / map_frames;
  }
  return s;
}

}  // namespace surround::datasets
