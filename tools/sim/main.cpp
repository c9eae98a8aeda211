// surround-sim: writes a deterministic synthetic drive (camera, CAN, radar/lidar, ground truth).
//
//   surround-sim --preset free-flow --seed 1 --duration 20 --out /tmp/d
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "surround/common/config.hpp"
#include "surround/drive/mot_ground_truth.hpp"
#include "surround/sim/drive_export.hpp"
#include "surround/sim/scenario.hpp"
#include "tool_support.hpp"

using surround::tools::parse_double;

namespace {

constexpr const char* kUsage =
    "usage: surround-sim --preset NAME --seed S --duration SECONDS --out DIR\n"
    "                    [--no-camera] [--camera-fps F] [--can-hz H] [--config FILE.yaml] [--mot-gt FILE [--mot-min-visible F] [--mot-min-height PX]] [--help]\n"
    "\n"
    "Writes a deterministic synthetic drive: the same preset, seed and duration give identical files.\n"
    "  --preset NAME      free-flow | dense | merge | urban\n"
    "  --seed S           unsigned integer seed of every random stream\n"
    "  --duration SECONDS drive length, (0, 3600]\n"
    "  --out DIR          output directory (created; must not already hold a drive)\n"
    "  --no-camera        skip rendering camera frames (ground truth stays at 25 Hz)\n"
    "  --camera-fps F     camera frame rate [Hz], [1, 120], default 25\n"
    "  --can-hz H         CAN sample rate [Hz], [1, 1000], default 50\n"
    "  --config FILE      YAML overrides (sections road, traffic, ego, can, camera_render)\n"
    "  --mot-gt FILE      also write the vehicles' image boxes as MOTChallenge-17 ground truth\n"
    "                     'frame,id,left,top,width,height,flag,class,visibility' (frame 1 = camera/000000.jpg;\n"
    "                     flag 1 when visibility >= 0.5 and height >= 20 px; class 3) and frames.txt beside it\n"
    "  --mot-min-visible F  with --mot-gt: visible fraction a flag-1 box needs, [0, 1], default 0.5\n"
    "  --mot-min-height PX  with --mot-gt: height [px] a flag-1 box needs, >= 0, default 20\n";

struct Options {
  std::string preset;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration;
  std::string out;
  bool camera = true;
  std::optional<double> camera_fps;
  std::optional<double> can_hz;
  std::string config;
  std::string mot_gt;
  surround::drive::MotGroundTruthParams mot;
};

int fail(const std::string& message) {
  std::cerr << "surround-sim: " << message << " (see --help)\n";
  return 2;
}

std::optional<std::uint64_t> parse_seed(const std::string& text) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (errno != 0 || end != text.c_str() + text.size()) return std::nullopt;
  return static_cast<std::uint64_t>(v);
}

// Checks that dir can be created and written, without leaving anything behind but the directory.
std::optional<std::string> check_writable(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) return "cannot create output directory '" + dir + "'" + (ec ? ": " + ec.message() : "");
  const fs::path probe = fs::path(dir) / ".surround-sim-write-test";
  std::FILE* f = std::fopen(probe.c_str(), "w");
  if (!f) return "output directory '" + dir + "' is not writable";
  std::fclose(f);
  fs::remove(probe, ec);
  if (fs::exists(fs::path(dir) / "drive.json")) {
    return "output directory '" + dir + "' already holds a drive (drive.json); choose another --out or remove it";
  }
  return std::nullopt;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace surround;
  Options o;
  const std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& flag = args[i];
    if (flag == "--help" || flag == "-h") {
      std::cout << kUsage;
      return 0;
    }
    if (flag == "--no-camera") {
      o.camera = false;
      continue;
    }
    const bool takes_value = flag == "--preset" || flag == "--seed" || flag == "--duration" || flag == "--out" ||
                             flag == "--camera-fps" || flag == "--can-hz" || flag == "--config" ||
                             flag == "--mot-gt" || flag == "--mot-min-visible" || flag == "--mot-min-height";
    if (!takes_value) return fail("unknown argument '" + flag + "'");
    if (i + 1 >= args.size() || args[i + 1].rfind("--", 0) == 0) return fail(flag + " needs a value");
    const std::string& value = args[++i];
    if (flag == "--preset") {
      o.preset = value;
    } else if (flag == "--seed") {
      o.seed = parse_seed(value);
      if (!o.seed) return fail("--seed '" + value + "' is not an unsigned integer");
    } else if (flag == "--duration") {
      o.duration = parse_double(value);
      if (!o.duration) return fail("--duration '" + value + "' is not a number");
      if (*o.duration <= 0.0 || *o.duration > 3600.0) return fail("--duration " + value + " is out of range: allowed (0, 3600] s");
    } else if (flag == "--out") {
      o.out = value;
    } else if (flag == "--camera-fps") {
      o.camera_fps = parse_double(value);
      if (!o.camera_fps) return fail("--camera-fps '" + value + "' is not a number");
      if (*o.camera_fps < 1.0 || *o.camera_fps > 120.0) return fail("--camera-fps " + value + " is out of range: allowed [1, 120] Hz");
    } else if (flag == "--can-hz") {
      o.can_hz = parse_double(value);
      if (!o.can_hz) return fail("--can-hz '" + value + "' is not a number");
      if (*o.can_hz < 1.0 || *o.can_hz > 1000.0) return fail("--can-hz " + value + " is out of range: allowed [1, 1000] Hz");
    } else if (flag == "--config") {
      o.config = value;
    } else if (flag == "--mot-gt") {
      o.mot_gt = value;
    } else if (flag == "--mot-min-visible" || flag == "--mot-min-height") {
      const std::optional<double> v = parse_double(value);
      if (!v) return fail(flag + " '" + value + "' is not a number");
      (flag == "--mot-min-visible" ? o.mot.min_visible_fraction : o.mot.min_height_px) = *v;
      if (Status st = drive::validate(o.mot); !st.ok()) return fail(flag + ": " + st.message());
    }
  }
  if (o.preset.empty()) return fail("--preset is required");
  if (!o.seed) return fail("--seed is required");
  if (!o.duration) return fail("--duration is required");
  if (o.out.empty()) return fail("--out is required");
  if (!o.mot_gt.empty() && !o.camera) return fail("--mot-gt needs the camera (image boxes); drop --no-camera");

  Result<sim::ScenarioConfig> config = sim::preset(o.preset, *o.seed);
  if (!config.ok()) return fail(config.status().message());
  if (o.can_hz) config->sensors.can.rate_hz = *o.can_hz;
  if (o.camera_fps) config->camera_render.frame_rate_hz = *o.camera_fps;
  if (!o.config.empty()) {
    Result<ConfigReader> reader = ConfigReader::from_file(o.config);
    if (!reader.ok()) return fail(reader.status().message());
    if (Status st = sim::apply_config(*reader, *config); !st.ok()) return fail(st.message());
  }
  if (auto problem = check_writable(o.out)) return fail(*problem);

  sim::DriveOptions options;
  options.duration = *o.duration;
  options.camera = o.camera;
  int last_decile = 0;
  const auto started = std::chrono::steady_clock::now();
  auto progress = [&](double fraction) {
    const int decile = static_cast<int>(std::floor(fraction * 10.0 + 1e-9));
    if (*o.duration >= 10.0 && decile > last_decile && decile < 10) {
      last_decile = decile;
      std::cerr << "surround-sim: " << decile * 10 << "% (" << fraction * *o.duration << " of " << *o.duration << " s)\n";
    }
  };
  Result<sim::DriveSummary> summary = sim::write_drive(*config, options, o.out, progress);
  if (!summary.ok()) return fail(summary.status().message());
  if (!o.mot_gt.empty()) {
    Result<drive::Drive> written = drive::read_drive(o.out);
    if (!written.ok()) return fail(written.status().message());
    if (Status st = drive::write_mot_ground_truth(*written, o.mot_gt, o.mot); !st.ok()) return fail("--mot-gt: " + st.message());
  }
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::cout << "surround-sim: wrote " << summary->duration << " s of preset " << o.preset << " seed " << *o.seed << " to "
            << std::filesystem::absolute(o.out).string() << ": " << summary->camera_frames << " camera frames, "
            << summary->scans << " radar/lidar scans, " << summary->can_samples << " CAN samples, "
            << summary->ground_truth_frames << " ground-truth frames in " << elapsed << " s\n";
  return 0;
}
