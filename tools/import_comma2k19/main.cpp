// surround-import-comma2k19: a comma2k19 segment (its CSV copies) as a Surround drive: the radar
// tracks (CAN ids 528-541) as radar object lists, the CAN speed (+ gyro yaw rate) as CAN.
//
//   surround-import-comma2k19 --route ../shared/data/comma2k19 --out drives/comma2k19
#include <cstdio>
#include <iostream>

#include "cli_args.hpp"
#include "surround/datasets/comma2k19.hpp"
#include "surround/datasets/write_drive.hpp"

namespace {

constexpr const char* kUsage =
    "usage: surround-import-comma2k19 --route DIR --out DRIVE_DIR [--radar-forward-offset M (0.9)]\n"
    "                                 [--no-radar-velocity] [--steering-ratio R (15)]\n"
    "\n"
    "DIR holds csv_derived/ (or is it): can_radar_tracks.csv, can_speed.csv, can_steering_angle.csv,\n"
    "imu_gyro.csv. Writes a recorded drive (docs/drive_format.md) with one radar scan per radar cycle\n"
    "(x = -left distance, z = forward distance + offset, relative velocity (0, relative speed)) and one\n"
    "CAN sample per CAN speed message (yaw rate = -gyro w_down). Replay it with surround-replay\n"
    "--frame-period 0.05. See docs/real_data.md.\n";

int fail(const std::string& message, int code = 2) {
  std::cerr << "surround-import-comma2k19: " << message << "\n";
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace surround;
  auto args = cli::Args::parse(argc, argv,
                               {{"route"}, {"out"}, {"radar-forward-offset"}, {"no-radar-velocity", false},
                                {"steering-ratio"}, {"help", false}});
  if (!args.ok()) return fail(args.status().message());
  if (args->has("help")) {
    std::cout << kUsage;
    return 0;
  }
  datasets::Comma2k19ImportParams params;
  auto route = args->require("route");
  auto out = args->require("out");
  auto offset = args->number_or("radar-forward-offset", params.radar_forward_offset, -10.0, 10.0);
  auto ratio = args->number_or("steering-ratio", params.steering_ratio, 1.0, 50.0);
  for (const Status& s : {route.status(), out.status(), offset.status(), ratio.status()}) {
    if (!s.ok()) return fail(s.message());
  }
  params.radar_forward_offset = *offset;
  params.steering_ratio = *ratio;
  params.radar_velocity = !args->has("no-radar-velocity");

  auto log = datasets::read_comma2k19(*route);
  if (!log.ok()) return fail(log.status().message(), 1);
  auto d = datasets::convert_comma2k19(*log, params);
  if (!d.ok()) return fail(d.status().message(), 1);
  auto written = datasets::write_drive(*d, *out);
  if (!written.ok()) return fail(written.status().message(), 1);
  std::printf("wrote %s: %zu CAN samples, %zu radar scans, %zu radar objects, %.1f s\n", out->c_str(), written->can,
              written->scans, written->objects, d->info.duration);
  return 0;
}
