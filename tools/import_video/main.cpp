// surround-import-video: a dashcam video as a Surround drive, ready for surround-replay and surround-hud.
//
//   surround-import-video --video clip.mp4 --out drives/clip [--speed 27] [--camera cal.yaml]
#include <iostream>

#include "cli_args.hpp"
#include "surround/drive/video_import.hpp"

namespace {

constexpr const char* kUsage =
    "usage: surround-import-video --video FILE --out DRIVE_DIR [--fps F] [--speed M_PER_S]\n"
    "                             [--camera CALIBRATION.yaml] [--name TEXT] [--link]\n"
    "\n"
    "Writes a Surround drive (docs/drive_format.md) whose camera is the video (.mp4 or .avi, any codec\n"
    "the installed OpenCV decodes): camera/video.*, one frame line per decoded frame, timestamps from\n"
    "the frame rate. Stream it with surround-replay and draw it with surround-hud, or run\n"
    "VIDEO=FILE ./scripts/demo.sh, which does all three.\n"
    "  --video FILE        the video\n"
    "  --out DRIVE_DIR     the drive to write (must not hold a drive already)\n"
    "  --fps F             frame rate [1/s], (0, 1000] (default: the video's own)\n"
    "  --speed M_PER_S     the ego speed, if known and about constant: one CAN sample per frame at this\n"
    "                      speed, straight ahead, [0, 100] m/s. Without it the drive has no CAN samples\n"
    "                      and the pipeline runs without ego motion (nothing is made up)\n"
    "  --camera FILE       the camera's calibration (surround-calibrate's output), as calibration.yaml;\n"
    "                      without it the lane tracker estimates the horizon from the lanes\n"
    "  --name TEXT         the drive's name (default: the video's file name)\n"
    "  --link              link to the video instead of copying it\n";

int fail(const std::string& message, int code = 2) {
  std::cerr << "surround-import-video: " << message << "\n";
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace surround;
  auto args = cli::Args::parse(argc, argv,
                               {{"video"}, {"out"}, {"fps"}, {"speed"}, {"camera"}, {"name"}, {"link", false}, {"help", false}});
  if (!args.ok()) return fail(args.status().message());
  if (args->has("help")) {
    std::cout << kUsage;
    return 0;
  }
  auto video = args->require("video");
  auto out = args->require("out");
  auto fps = args->number_or("fps", 0.0, 1e-3, 1000.0);
  auto speed = args->number_or("speed", 0.0, 0.0, 100.0);
  for (const Status& s : {video.status(), out.status(), fps.status(), speed.status()}) {
    if (!s.ok()) return fail(s.message());
  }
  drive::VideoImportOptions options;
  options.video_path = *video;
  options.out_directory = *out;
  options.name = args->get_or("name", "");
  options.fps = args->has("fps") ? *fps : 0.0;
  if (args->has("speed")) options.constant_speed = *speed;
  options.link = args->has("link");
  if (auto path = args->get("camera")) {
    auto camera = camera::PinholeCamera::load(*path);
    if (!camera.ok()) return fail("--camera " + *path + ": " + camera.status().message());
    options.camera = *camera;
  }
  auto summary = drive::import_video(options);
  if (!summary.ok()) return fail(summary.status().message(), 1);
  std::cout << "surround-import-video: " << *out << ": " << summary->frames << " frames " << summary->size.width << "x"
            << summary->size.height << " at " << summary->fps << " fps (" << summary->duration << " s)"
            << (options.constant_speed ? ", CAN at a constant speed" : ", no CAN samples")
            << (options.camera ? ", calibrated camera" : "") << "\n";
  return 0;
}
