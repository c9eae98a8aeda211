// surround-bench-detect: vehicle detection time per frame at the seed's 704x480, for our HOG-SVM
// model and the peer Haar cascade on the same real frames.
//
//   surround-bench-detect [--video FILE] [--model FILE] [--peer FILE] [--frames N] [--size WxH]
// Prints ms/frame (wall: mean, median, 99th percentile; and CPU time of all threads) for each
// detector, the machine load and the threads used, and checks the result is still sane: the HOG-SVM model must report between
// --min-detections and --max-detections per frame on average at p >= 0.5 (exit 1 if not).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <sys/resource.h>
#include <vector>

#include "surround/detect/combined_detector.hpp"
#include "surround/detect/vehicle_detector.hpp"

namespace fs = std::filesystem;
using namespace surround;

namespace {

int fail(const std::string& m) {
  std::cerr << "surround-bench-detect: " << m << "\n";
  return 2;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

fs::path data_dir() {
  if (const char* env = std::getenv("SURROUND_DATA")) return env;
  return "../shared/data";
}

fs::path models_dir() {
  if (const char* env = std::getenv("SURROUND_MODELS")) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path("models") : exe.parent_path().parent_path().parent_path() / "models";
}

struct Timing {
  std::vector<double> ms;  // [ms] wall time per frame
  double cpu_ms = 0;       // [ms] CPU time (all threads) per frame: what an idle machine would need
  long detections = 0;
};

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

Result<Timing> run(detect::VehicleDetector& d, const std::vector<cv::Mat>& frames, const detect::DetectOptions& o,
                   int repeat) {
  Timing t;
  for (int r = 0; r < repeat; ++r) {
    const double cpu0 = cpu_seconds();
    for (const auto& f : frames) {
      const auto t0 = std::chrono::steady_clock::now();
      auto dets = d.detect(f, o);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      if (!dets.ok()) return dets.status();
      if (r == repeat - 1) {
        t.ms.push_back(ms);
        for (const auto& x : *dets) t.detections += x.score >= 0.5;
      }
    }
    t.cpu_ms = 1e3 * (cpu_seconds() - cpu0) / static_cast<double>(frames.size());
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  std::string video = (data_dir() / "udacity-clips" / "project_video_shadow.mp4").string();
  std::string model = (models_dir() / "hog_svm_vehicle.yml").string();
  std::string peer = (data_dir() / "peer-haar" / "cars.xml").string();
  int width = 704, height = 480, n_frames = 100, repeat = 2, horizon = 250, max_width = 400, min_width = 24;
  int up_top = 0, up_bottom = 0;  // [px] rows of DetectOptions::upsample_region; empty = off
  double max_inside = 1.0;
  double gate_horizon = -1;  // [px] DetectOptions::ground_gate horizon row of the resized frame; < 0 = off
  std::string small_model;  // a second, small-window model (combined_detector.hpp); empty = none
  detect::CombinedDetectorParams combined;
  double min_detections = 0.5, max_detections = 10, scale_factor = 1.2, score_threshold = 0.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has = i + 1 < argc;
    if (a == "--help" || a == "-h") {
      std::cout << "usage: surround-bench-detect [--video FILE] [--model FILE] [--peer FILE|none] [--frames N]\n"
                   "         [--size WxH] [--repeat N] [--horizon ROW] [--max-width PX] [--scale-factor F] [--score-threshold S]\n"
                   "         [--min-width PX] [--upsample-rows A:B] [--max-inside F] [--ground-gate ROW]\n"
                   "         [--min-detections F] [--max-detections F] [--small-model FILE [--small-max-width PX]\n"
                   "         [--small-rows A:B] [--small-min-score S] [--small-max-x PX]]\n"
                   "  --video FILE        default $SURROUND_DATA/udacity-clips/project_video_shadow.mp4\n"
                   "  --model FILE        default models/hog_svm_vehicle.yml ($SURROUND_MODELS overrides)\n"
                   "  --peer FILE|none    the comparison cascade, default $SURROUND_DATA/peer-haar/cars.xml\n"
                   "  --frames N          frames read from the video, default 100\n"
                   "  --size WxH          every frame resized to this first, default 704x480\n"
                   "  --repeat N          passes over the frames, default 2 (only the last is timed)\n"
                   "  --horizon ROW       [px] search rows >= ROW of the resized frame, default 250\n"
                   "  --max-width PX      [px] widest window, default 400\n"
                   "  --scale-factor F    pyramid step, default 1.2\n"
                   "  --score-threshold S detections with score >= S only, default 0\n"
                   "  --min-width PX      [px] narrowest window, default 24 (HOG-SVM: the model's 96 px\n"
                   "                      outside --upsample-rows)\n"
                   "  --upsample-rows A:B [px] rows of the resized frame searched with upsampled levels\n"
                   "                      (DetectOptions::upsample_region), default off\n"
                   "  --max-inside F      DetectOptions::max_inside_fraction, default 1 = off\n"
                   "  --ground-gate ROW   DetectOptions::ground_gate with the horizon at row ROW [px] of the\n"
                   "                      resized frame (default physical bounds), default off\n"
                   "  --small-model FILE  also run this small-window model for windows narrower than --model's\n"
                   "                      (create_combined_detector), default none\n"
                   "  --small-max-width PX its widest window [px], default 0 = the big window - 1\n"
                   "  --small-rows A:B    [px] rows of the resized frame it searches, default all\n"
                   "  --small-min-score S its detections need score >= max(S, --score-threshold), default 0\n"
                   "  --small-max-x PX    [px] it searches only columns left of PX of the resized frame (the oncoming\n"
                   "                      carriageway), default 0 = every column\n"
                   "  --min-detections F  least mean HOG-SVM detections (p >= 0.5) per frame, default 0.5\n"
                   "  --max-detections F  most, default 10\n";
      return 0;
    }
    if (!has) return fail("unknown flag or missing value for '" + a + "' (see --help)");
    const std::string v = argv[++i];
    if (a == "--video") video = v;
    else if (a == "--model") model = v;
    else if (a == "--peer") peer = v;
    else if (a == "--frames") n_frames = std::atoi(v.c_str());
    else if (a == "--repeat") repeat = std::atoi(v.c_str());
    else if (a == "--horizon") horizon = std::atoi(v.c_str());
    else if (a == "--max-width") max_width = std::atoi(v.c_str());
    else if (a == "--scale-factor") scale_factor = std::atof(v.c_str());
    else if (a == "--score-threshold") score_threshold = std::atof(v.c_str());
    else if (a == "--min-width") min_width = std::atoi(v.c_str());
    else if (a == "--max-inside") max_inside = std::atof(v.c_str());
    else if (a == "--ground-gate") gate_horizon = std::atof(v.c_str());
    else if (a == "--upsample-rows") {
      if (std::sscanf(v.c_str(), "%d:%d", &up_top, &up_bottom) != 2 || up_top < 0 || up_bottom <= up_top) {
        return fail("--upsample-rows needs A:B with 0 <= A < B (e.g. 210:290)");
      }
    }
    else if (a == "--small-model") small_model = v;
    else if (a == "--small-max-width") {
      combined.small_max_width_px = std::atoi(v.c_str());
      if (combined.small_max_width_px < 0) return fail("--small-max-width needs a width >= 0 [px] (0 = the big window - 1)");
    }
    else if (a == "--small-min-score") {
      combined.small_min_score = std::atof(v.c_str());
      if (!(combined.small_min_score >= 0 && combined.small_min_score <= 1)) return fail("--small-min-score needs a score in [0, 1]");
    }
    else if (a == "--small-max-x") {
      combined.small_max_x_px = std::atoi(v.c_str());
      if (combined.small_max_x_px < 0) return fail("--small-max-x needs a column >= 0 [px] (0 = every column)");
    }
    else if (a == "--small-rows") {
      int top = 0, bottom = 0;
      if (std::sscanf(v.c_str(), "%d:%d", &top, &bottom) != 2 || top < 0 || bottom <= top) {
        return fail("--small-rows needs A:B with 0 <= A < B (e.g. 230:290)");
      }
      combined.small_region = cv::Rect(0, top, 1, bottom - top);
    }
    else if (a == "--min-detections") min_detections = std::atof(v.c_str());
    else if (a == "--max-detections") max_detections = std::atof(v.c_str());
    else if (a == "--size") {
      if (std::sscanf(v.c_str(), "%dx%d", &width, &height) != 2 || width < 96 || height < 72) {
        return fail("--size needs WxH of at least 96x72 (e.g. 704x480)");
      }
    } else {
      return fail("unknown flag '" + a + "' (see --help)");
    }
  }
  if (n_frames < 1 || n_frames > 100000) return fail("--frames needs an integer in [1, 100000]");
  if (repeat < 1 || repeat > 100) return fail("--repeat needs an integer in [1, 100]");

  cv::VideoCapture cap(video);
  if (!cap.isOpened()) return fail("cannot open video '" + video + "' (set SURROUND_DATA or give --video)");
  std::vector<cv::Mat> frames;
  cv::Mat f;
  while (static_cast<int>(frames.size()) < n_frames && cap.read(f)) {
    cv::Mat r;
    cv::resize(f, r, cv::Size(width, height), 0, 0, cv::INTER_AREA);
    frames.push_back(r);
  }
  if (frames.empty()) return fail("no frame decoded from '" + video + "'");

  detect::DetectOptions o;
  o.search_region = detect::below_horizon(horizon, cv::Size(width, height));
  o.max_width_px = max_width;
  o.scale_factor = scale_factor;
  o.score_threshold = score_threshold;
  o.min_width_px = min_width;
  o.max_inside_fraction = max_inside;
  if (up_bottom > up_top) o.upsample_region = cv::Rect(0, up_top, width, up_bottom - up_top);
  if (gate_horizon >= 0) {
    o.ground_gate.enabled = true;
    o.ground_gate.horizon_row_px = gate_horizon;
    // The default tolerance is 10 px at 720 rows; keep the same angle at this height.
    o.ground_gate.horizon_tolerance_px = 10.0 * height / 720.0;
  }
  if (const Status st = detect::validate(o); !st.ok()) return fail(st.message());

  std::printf("frames %zu of %s at %dx%d, search rows >= %d, max width %d px, step %.2f, OpenCV threads %d, cores %d\n",
              frames.size(), fs::path(video).filename().c_str(), width, height, horizon, max_width, scale_factor,
              cv::getNumThreads(), cv::getNumberOfCPUs());
  if (up_bottom > up_top) {
    std::printf("upsampled levels in rows %d-%d down to %d px windows, max inside fraction %.2f\n", up_top, up_bottom,
                min_width, max_inside);
  }
  if (o.ground_gate.enabled) {
    std::printf("ground gate: horizon row %.1f, tolerance %.1f px, width / (bottom - horizon) in [%.2f, %.2f]\n",
                o.ground_gate.horizon_row_px, o.ground_gate.horizon_tolerance_px, o.ground_gate.min_width_per_row,
                o.ground_gate.max_width_per_row);
  }
  std::printf("load average before: %s\n", load_average().c_str());
  auto ours = detect::load_detector(model);
  if (!ours.ok()) return fail(ours.status().message());
  if (!small_model.empty()) {
    auto small = detect::load_detector(small_model);
    if (!small.ok()) return fail("--small-model: " + small.status().message());
    auto c = detect::create_combined_detector(std::move(*ours), std::move(*small), combined);
    if (!c.ok()) return fail(c.status().message());
    ours = std::move(c);
    std::printf("small model %s for windows up to %d px (0 = big window - 1)\n", fs::path(small_model).filename().c_str(),
                combined.small_max_width_px);
  }
  auto t = run(**ours, frames, o, repeat);
  if (!t.ok()) return fail(t.status().message());
  const double per_frame = static_cast<double>(t->detections) / static_cast<double>(frames.size());
  std::printf("%-8s %-24s mean %6.2f  p50 %6.2f  p99 %6.2f ms/frame (wall), CPU %6.2f ms/frame, detections(p>=0.5)/frame %.2f\n",
              (*ours)->name().c_str(), fs::path(model).filename().c_str(), cv::mean(t->ms)[0], percentile(t->ms, 0.5),
              percentile(t->ms, 0.99), t->cpu_ms, per_frame);
  if (peer != "none") {
    auto theirs = detect::load_detector(peer);
    if (!theirs.ok()) return fail(theirs.status().message());
    auto tp = run(**theirs, frames, o, repeat);
    if (!tp.ok()) return fail(tp.status().message());
    std::printf("%-8s %-24s mean %6.2f  p50 %6.2f  p99 %6.2f ms/frame (wall), CPU %6.2f ms/frame, detections(p>=0.5)/frame %.2f\n",
                (*theirs)->name().c_str(), fs::path(peer).filename().c_str(), cv::mean(tp->ms)[0],
                percentile(tp->ms, 0.5), percentile(tp->ms, 0.99), tp->cpu_ms,
                static_cast<double>(tp->detections) / static_cast<double>(frames.size()));
  }
  std::printf("load average after: %s\n", load_average().c_str());
  if (per_frame < min_detections || per_frame > max_detections) {
    std::fprintf(stderr, "surround-bench-detect: %.2f HOG-SVM detections per frame is outside [%.2f, %.2f]\n", per_frame,
                 min_detections, max_detections);
    return 1;
  }
  return 0;
}
