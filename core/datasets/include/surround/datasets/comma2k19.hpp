// comma2k19 (one 60 s Toyota RAV4 highway segment) -> Surround drive: the radar tracks (CAN ids
// 528-541) as radar object lists, the CAN speed as CAN, with the yaw rate from the phone's gyro.
// Read from the segment's CSV copies (csv_derived/: can_radar_tracks.csv, can_speed.csv,
// can_steering_angle.csv, imu_gyro.csv).
//
//   auto log = surround::datasets::read_comma2k19("/data/comma2k19");        // or .../csv_derived
//   auto d = surround::datasets::convert_comma2k19(*log, surround::datasets::Comma2k19ImportParams{});
//
// Radar rows are [forward distance, left distance, relative speed] as openpilot parsed them: the
// left distance is the DBC's LAT_DIST negated (checked on the raw CAN of this log: LAT_DIST +2.76
// is left -2.76), and the forward distance is LONG_DIST + 2.7 m (openpilot's radar-to-reference
// offset; checked the same way). Surround: x = -left [m], z = forward + radar_forward_offset [m],
// relative velocity (0, rel_speed) [m/s] (the radar reports no lateral speed; 0 is the
// parallel-traffic assumption, or leave velocities out with radar_velocity = false).
// CAN: speed as logged; yaw rate = -gyro w_down (the phone's [forward, right, down] frame: a turn to
// the left is a negative rotation about down), linearly interpolated; steering angle = steering
// wheel angle / steering_ratio; acceleration = the speed's central difference over +-0.25 s.
// Times: t_ns = (t_boot - the earliest t_boot of the four files) [ns].
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "surround/common/perception_result.hpp"
#include "surround/common/status.hpp"
#include "surround/common/types.hpp"
#include "surround/drive/drive.hpp"
#include "surround/pipeline/pipeline.hpp"

namespace surround::datasets {

struct Comma2k19RadarRow {
  double t_boot = 0.0;         // [s] device boot time
  double forward_dist = 0.0;   // [m]
  double left_dist = 0.0;      // [m] positive left
  double rel_speed = 0.0;      // [m/s] longitudinal speed relative to the ego, positive = moving away
  int address = 0;             // CAN id 528..543: the radar's track slot
  bool new_track = false;      // the slot holds a new object
};

struct TimedValue {
  double t_boot = 0.0;  // [s]
  double value = 0.0;   // in the series' unit
};

struct Comma2k19Log {
  std::vector<Comma2k19RadarRow> radar;
  std::vector<TimedValue> speed;           // [m/s] CAN vehicle speed
  std::vector<TimedValue> steering_wheel;  // [deg] CAN steering wheel angle, positive left
  std::vector<TimedValue> yaw_rate;        // [rad/s] positive left (= -imu w_down)
};

// can_radar_tracks.csv: header t_boot_s,forward_dist_m,left_dist_m,rel_speed_mps,nan1,nan2,can_address,new_track.
Result<std::vector<Comma2k19RadarRow>> parse_comma2k19_radar(const std::string& text, const std::string& origin = "<radar>");
// Any csv_derived series: the header must name t_boot_s and `column`; returns (t_boot_s, column).
Result<std::vector<TimedValue>> parse_comma2k19_series(const std::string& text, const std::string& column,
                                                       const std::string& origin = "<series>");
// `directory` holds csv_derived/ (or is it). Times must not go backwards in any file.
Result<Comma2k19Log> read_comma2k19(const std::string& directory);

struct Comma2k19ImportParams {
  double radar_forward_offset = 0.9;  // [m] ego z of the radar distances' origin: openpilot's reference
                                      // is 2.7 m behind the radar at the front bumper; the RAV4's bumper is
                                      // ~3.6 m ahead of its rear axle (published dimensions, not measured)
  double scan_window = 0.02;          // [s] radar messages within this of a cycle's first (and with distinct
                                      // ids) form one scan; the radar sends all slots every 50 ms
  bool radar_velocity = true;         // report (0, rel_speed) as the relative velocity
  double steering_ratio = 15.0;       // steering wheel / road wheel angle (nominal; Surround does not use it)
  std::string sensor_id = "radar_front";

  Status validate() const;  // names the field: offset [-10, 10] m, window (0, 0.05] s, ratio [1, 50]
};

Result<drive::Drive> convert_comma2k19(const Comma2k19Log& log, const Comma2k19ImportParams& params);

// What can be measured honestly on a log without ground truth, from a pipeline run over it with one
// frame per radar scan (results[i] is the result of frames[i]).
struct Comma2k19Summary {
  int frames = 0;
  double duration = 0.0;                  // [s] first to last frame
  int radar_measurements = 0;             // radar objects over all scans
  double radar_objects_per_scan = 0.0;    // mean
  int radar_stationary_measurements = 0;  // |rel_speed + ego speed| < 1 m/s: not moving over ground
  int radar_track_ids = 0;                // radar tracks: runs of one slot (CAN id) without a gap over 0.5 s
  int confirmed_tracks = 0;               // distinct confirmed track ids output by the tracker
  double track_life_mean = 0.0;           // [s] first to last frame in which a confirmed track was output
  double track_life_median = 0.0;         // [s]
  double track_life_max = 0.0;            // [s]
  double tracks_per_frame = 0.0;          // mean confirmed tracks per frame
  // Lead vehicle: nearest object ahead with |x| <= lane_half_width (raw radar) / ego-lane track (z > 0).
  int frames_with_radar_lead = 0;
  int frames_with_track_lead = 0;
  int frames_with_both = 0;
  double lead_distance_mean_abs_difference = 0.0;  // [m] |z_track - z_radar| over frames with both
  double lead_distance_rms_difference = 0.0;       // [m]
  double lead_distance_max_difference = 0.0;       // [m]
  double lead_same_object_share = 0.0;             // frames with both where |difference| < 2 m
  double lead_radar_distance_mean = 0.0;           // [m] over frames with both
  // Map (DPDM) over all frames with a valid map.
  double map_occupied_cell_share = 0.0;      // cells with an occupant
  double map_blocked_cell_share = 0.0;       // cells with P(D) < 0.5
  double map_ego_lane_ahead_blocked_share = 0.0;  // ego-lane cells in rows > ego_row with P(D) < 0.5
};

// lane_half_width [m]: a radar object with |x| at most this is in the ego lane; ego_row: the map row
// holding the ego (dpdm rows_behind).
Comma2k19Summary summarise_comma2k19_run(const std::vector<pipeline::FrameInput>& frames,
                                         const std::vector<PerceptionResult>& results, double lane_half_width,
                                         int ego_row);

// One pipeline frame time per radar scan.
std::vector<TimestampNs> scan_times(const drive::Drive& drive);

}  // namespace surround::datasets
