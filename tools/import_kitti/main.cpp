// surround-import-kitti: one KITTI tracking sequence as a Surround drive (lidar objects from the
// Car/Van/Truck labels with seeded Gaussian noise, CAN from OXTS, the labels as ground truth).
//
//   surround-import-kitti --kitti ../shared/data/kitti-tracking --sequence 0000 --out drives/kitti0000
#include <cstdio>
#include <iostream>
#include <limits>

#include "cli_args.hpp"
#include "surround/datasets/kitti_convert.hpp"
#include "surround/datasets/write_drive.hpp"

namespace {

constexpr const char* kUsage =
    "usage: surround-import-kitti --kitti DIR --sequence NNNN --out DRIVE_DIR\n"
    "                             [--noise-sigma M (0.2)] [--noise-sigma-x M] [--noise-sigma-z M] [--seed N (1)]\n"
    "                             [--no-covariance]\n"
    "\n"
    "Writes a Surround drive (docs/drive_format.md) from KITTI tracking label_02/, oxts/ and calib/:\n"
    "one lidar scan per frame (10 Hz) with the Car/Van/Truck boxes' centres in the ego frame plus\n"
    "Gaussian noise (sigma per axis [m], seeded), one CAN sample per frame (speed = OXTS vf, yaw rate =\n"
    "OXTS wu), and ground_truth.jsonl with the labels (surround-eval-tracking can score it). Replay it\n"
    "with surround-replay --frame-period 0.1. See docs/real_data.md.\n";

int fail(const std::string& message, int code = 2) {
  std::cerr << "surround-import-kitti: " << message << "\n";
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace surround;
  auto args = cli::Args::parse(argc, argv,
                               {{"kitti"}, {"sequence"}, {"out"}, {"noise-sigma"}, {"noise-sigma-x"}, {"noise-sigma-z"},
                                {"seed"}, {"no-covariance", false}, {"help", false}});
  if (!args.ok()) return fail(args.status().message());
  if (args->has("help")) {
    std::cout << kUsage;
    return 0;
  }
  auto root = args->require("kitti");
  auto sequence = args->require("sequence");
  auto out = args->require("out");
  datasets::KittiImportParams params;
  auto sigma = args->number_or("noise-sigma", params.noise_sigma_x, 0.0, 5.0);
  if (!sigma.ok()) return fail(sigma.status().message());
  auto sigma_x = args->number_or("noise-sigma-x", *sigma, 0.0, 5.0);
  auto sigma_z = args->number_or("noise-sigma-z", *sigma, 0.0, 5.0);
  auto seed = args->integer_or("seed", 1, 0, std::numeric_limits<long long>::max());
  for (const Status& s : {root.status(), sequence.status(), out.status(), sigma_x.status(), sigma_z.status(), seed.status()}) {
    if (!s.ok()) return fail(s.message());
  }
  params.noise_sigma_x = *sigma_x;
  params.noise_sigma_z = *sigma_z;
  params.seed = static_cast<std::uint64_t>(*seed);
  params.report_covariance = !args->has("no-covariance");

  auto seq = datasets::read_kitti_sequence(*root, *sequence);
  if (!seq.ok()) return fail(seq.status().message(), 1);
  auto kitti = datasets::convert_kitti_sequence(*seq, params);
  if (!kitti.ok()) return fail(kitti.status().message(), 1);
  const drive::Drive& d = kitti->drive;
  auto written = datasets::write_drive(d, *out);
  if (!written.ok()) return fail(written.status().message(), 1);
  const std::size_t objects = written->objects;
  std::printf("wrote %s: kitti sequence %s, %zu frames (%.1f s), %zu lidar objects, noise sigma x %.3g m z %.3g m, seed %llu\n",
              out->c_str(), sequence->c_str(), d.scans.size(), d.info.duration, objects, params.noise_sigma_x,
              params.noise_sigma_z, static_cast<unsigned long long>(params.seed));
  return 0;
}
