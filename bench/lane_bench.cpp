// surround-bench-lanes: per-stage timing of the lane tracker on a real video, on one core.
//
//   surround-bench-lanes --video ../shared/data/lane-videos/solidWhiteRight.mp4 [--size 704x480] [--repeat 3] [--speed 25]
// Prints ms/frame (mean, median, 95th percentile) per stage and in total, and checks the result is
// still right: both ego boundaries reported in at least --min-detected of the frames (exit 1 if not).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <cstdlib>
#include <iostream>
#include <map>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include "surround/lane/lane_tracker.hpp"

namespace {
int fail(const std::string& m) {
  std::cerr << "surround-bench-lanes: " << m << "\n";
  return 2;
}
double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}
}  // namespace

int main(int argc, char** argv) {
  std::string video;
  int width = 704, height = 480, repeat = 3;
  double min_detected = 0.9;
  std::optional<double> speed;  // [m/s] CAN speed given to the tracker (as the server does); none: no ego speed
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has = i + 1 < argc;
    if (a == "--help" || a == "-h") {
      std::cout << "usage: surround-bench-lanes --video FILE [--size WxH|native] [--repeat N] [--min-detected F] [--speed V]\n"
                   "  --size WxH        resize every frame first (default 704x480, the seed's frame size);\n"
                   "                    'native' keeps the video's size\n"
                   "  --repeat N        passes over the video, default 3 (the first warms the caches)\n"
                   "  --min-detected F  share of frames that must report both ego boundaries, default 0.9\n"
                   "  --speed V         ego speed [m/s] given with every frame, as the server passes the CAN\n"
                   "                    speed (the marking evidence is accumulated only with a speed); default none\n";
      return 0;
    } else if (a == "--video" && has) {
      video = argv[++i];
    } else if (a == "--size" && has) {
      const std::string s = argv[++i];
      if (s == "native") width = height = 0;
      else if (std::sscanf(s.c_str(), "%dx%d", &width, &height) != 2 || width < 16 || height < 16) {
        return fail("--size needs WxH (e.g. 704x480) or native");
      }
    } else if (a == "--repeat" && has) {
      repeat = std::atoi(argv[++i]);
      if (repeat < 1 || repeat > 100) return fail("--repeat needs an integer in [1, 100]");
    } else if (a == "--speed" && has) {
      char* end = nullptr;
      const double v = std::strtod(argv[++i], &end);
      if (end == argv[i] || *end != '\0' || !std::isfinite(v) || v < 0 || v > 100) {
        return fail("--speed needs a speed in [0, 100] m/s");
      }
      speed = v;
    } else if (a == "--min-detected" && has) {
      min_detected = std::atof(argv[++i]);
      if (min_detected < 0 || min_detected > 1) return fail("--min-detected needs a share in [0, 1]");
    } else {
      return fail("unknown or incomplete flag '" + a + "' (see --help)");
    }
  }
  if (video.empty()) return fail("--video FILE is required (see --help)");
  cv::setNumThreads(1);  // one core, as the target says
  cv::VideoCapture cap(video);
  if (!cap.isOpened()) return fail("cannot open video '" + video + "'");
  std::vector<cv::Mat> frames;
  for (cv::Mat f; cap.read(f);) {
    if (width > 0) cv::resize(f, f, cv::Size(width, height), 0, 0, cv::INTER_AREA);
    frames.push_back(f.clone());
  }
  if (frames.empty()) return fail("no frame could be decoded from '" + video + "'");

  std::map<std::string, std::vector<double>> per_stage;
  std::vector<std::string> order;
  std::vector<double> totals;
  int detected = 0, measured = 0;
  for (int pass = 0; pass < repeat; ++pass) {
    auto tracker = surround::lane::LaneTracker::create(surround::lane::LaneParams{}, std::nullopt);
    if (!tracker.ok()) return fail(tracker.status().message());
    for (std::size_t k = 0; k < frames.size(); ++k) {
      auto out = (*tracker)->process(frames[k], surround::seconds_to_ns(k / 25.0), speed,
                                    speed ? std::optional<double>(0.0) : std::nullopt);
      if (!out.ok()) return fail(out.status().message());
      if (pass == 0) continue;  // warm-up pass
      double total = 0;
      for (const auto& s : out->timings) {
        if (!per_stage.count(s.stage)) order.push_back(s.stage);
        per_stage[s.stage].push_back(s.duration * 1e3);
        total += s.duration * 1e3;
      }
      totals.push_back(total);
      bool l = false, r = false;
      for (const auto& e : out->lanes) {
        l = l || e.boundary.position == surround::BoundaryPosition::kEgoLeft;
        r = r || e.boundary.position == surround::BoundaryPosition::kEgoRight;
      }
      detected += l && r;
      ++measured;
    }
  }
  if (measured == 0) {  // --repeat 1: time the only pass
    return fail("use --repeat 2 or more (the first pass is a warm-up)");
  }
  std::printf("surround-bench-lanes: %s, %zu frames %dx%d, %d timed passes, 1 OpenCV thread, %s\n", video.c_str(),
              frames.size(), frames[0].cols, frames[0].rows, repeat - 1,
              speed ? ("ego speed " + std::to_string(*speed) + " m/s").c_str() : "no ego speed");
  std::printf("%-12s %9s %9s %9s  [ms/frame]\n", "stage", "mean", "median", "p95");
  for (const auto& s : order) {
    const auto& v = per_stage[s];
    double mean = 0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    std::printf("%-12s %9.3f %9.3f %9.3f\n", s.c_str(), mean, percentile(v, 0.5), percentile(v, 0.95));
  }
  double mean = 0;
  for (double x : totals) mean += x;
  mean /= static_cast<double>(totals.size());
  std::printf("%-12s %9.3f %9.3f %9.3f\n", "total", mean, percentile(totals, 0.5), percentile(totals, 0.95));
  const double share = static_cast<double>(detected) / measured;
  std::printf("both ego boundaries reported in %.1f%% of frames (required %.1f%%)\n", 100 * share, 100 * min_detected);
  return share >= min_detected ? 0 : 1;
}
