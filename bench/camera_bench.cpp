// surround-bench-camera: per-stage time of the whole camera path (seed Table 5.7) per frame at the
// seed's 704x480: JPEG decode, then core/pipeline's lanes, vehicle detection, image tracking and
// integration (tools/track's CameraPath, as surround-track and the server run them).
//
//   surround-bench-camera [--video FILE] [--frames N] [--size WxH] [--score-threshold P] [--no-lanes]
//                         [--integration pipeline|tool]
// Prints mean and p95 ms/frame per stage and in total, with the machine load, and checks the result
// is still sane: some vehicles must be tracked over the run (exit 1 if none).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <sys/resource.h>
#include <vector>

#include "camera_path.hpp"
#include "cli_args.hpp"
#include "tool_support.hpp"

namespace fs = std::filesystem;
using namespace surround;

namespace {

int fail(const std::string& m) {
  std::cerr << "surround-bench-camera: " << m << "\n";
  return 2;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / static_cast<double>(v.size());
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

// [s] CPU time of all threads of this process: what the work costs without the machine's other load.
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

fs::path data_dir() {
  if (const char* env = std::getenv("SURROUND_DATA")) return env;
  return "../shared/data";
}

}  // namespace

int main(int argc, char** argv) {
  auto args = cli::Args::parse(argc, argv,
                               {{"video"}, {"frames"}, {"size"}, {"model"}, {"score-threshold"}, {"tracker"},
                                {"integration"}, {"no-lanes", false}, {"help", false}});
  if (!args.ok()) return fail(args.status().message());
  if (args->has("help")) {
    std::cout << "usage: surround-bench-camera [--video FILE] [--frames N] [--size WxH] [--model FILE]\n"
                 "         [--score-threshold P] [--tracker kalman|particle] [--no-lanes]\n"
                 "  --video FILE          default $SURROUND_DATA/udacity-clips/project_video_shadow.mp4\n"
                 "  --frames N            frames read (in order, tracking needs them consecutive), default 150\n"
                 "  --size WxH            every frame resized to this first, default 704x480\n"
                 "  --model FILE          detector, default models/hog_svm_vehicle.yml\n"
                 "  --score-threshold P   detection threshold, default 0.5 (the pipeline's default)\n"
                 "  --integration WHERE   pipeline (default: the pipeline's image_tracking + integration\n"
                 "                        stages) or tool (surround-track's interim tracker + horizon gate)\n";
    return 0;
  }
  const std::string video =
      args->get_or("video", (data_dir() / "udacity-clips" / "project_video_shadow.mp4").string());
  auto n_frames = args->integer_or("frames", 150, 1, 100000);
  auto threshold = args->number_or("score-threshold", 0.5, 0.0, 1.0);
  for (const Status& s : {n_frames.status(), threshold.status()}) {
    if (!s.ok()) return fail(s.message());
  }
  int width = 704, height = 480;
  if (auto size = args->get("size")) {
    if (std::sscanf(size->c_str(), "%dx%d", &width, &height) != 2 || width < 96 || height < 72) {
      return fail("--size needs WxH of at least 96x72 (e.g. 704x480)");
    }
  }
  pipeline::PipelineParams params;
  params.enable_detection = true;
  params.enable_lanes = !args->has("no-lanes");
  params.detection_score_threshold = *threshold;
  params.image_tracker.method = args->get_or("tracker", "kalman");
  if (auto model = args->get("model")) {
    params.detection_model = *model;
  } else {
    auto path = tools::default_model_path(argv[0]);
    if (!path.ok()) return fail(path.status().message());
    params.detection_model = *path;
  }

  cv::VideoCapture cap(video, cv::CAP_FFMPEG);
  if (!cap.isOpened()) return fail("cannot open video '" + video + "' (set SURROUND_DATA or give --video)");
  double fps = cap.get(cv::CAP_PROP_FPS);
  if (!(fps > 0 && fps < 1000)) fps = 25.0;
  // The frames as the server receives them: JPEG (quality 90) at the benchmark size.
  std::vector<std::vector<std::uint8_t>> jpegs;
  cv::Mat f;
  while (static_cast<long long>(jpegs.size()) < *n_frames && cap.read(f)) {
    cv::Mat r;
    cv::resize(f, r, cv::Size(width, height), 0, 0, cv::INTER_AREA);
    auto& buf = jpegs.emplace_back();
    cv::imencode(".jpg", r, buf, {cv::IMWRITE_JPEG_QUALITY, 90});
  }
  if (jpegs.empty()) return fail("no frame decoded from '" + video + "'");

  const std::string integration = args->get_or("integration", "pipeline");
  if (integration != "pipeline" && integration != "tool") {
    return fail("--integration: '" + integration + "' is not pipeline or tool");
  }
  auto path = tools::CameraPath::create({params, integration == "pipeline"});
  if (!path.ok()) return fail(path.status().message());

  std::printf("frames %zu of %s at %dx%d, lanes %s, tracker %s, score threshold %.2f, OpenCV threads %d, cores %d\n",
              jpegs.size(), fs::path(video).filename().c_str(), width, height, params.enable_lanes ? "on" : "off",
              params.image_tracker.method.c_str(), *threshold, cv::getNumThreads(), cv::getNumberOfCPUs());
  std::printf("load average before: %s\n", load_average().c_str());
  std::vector<std::string> order = {"decode"};
  std::map<std::string, std::vector<double>> ms;  // [ms] per stage per frame
  std::vector<double> total;
  long vehicles = 0;
  bool from_pipeline = false;
  const double cpu0 = cpu_seconds();
  const auto wall0 = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < jpegs.size(); ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const cv::Mat bgr = cv::imdecode(jpegs[k], cv::IMREAD_COLOR);
    const double decode_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    auto out = (*path)->process(bgr, k, seconds_to_ns(static_cast<double>(k) / fps));
    if (!out.ok()) return fail("frame " + std::to_string(k + 1) + ": " + out.status().message());
    ms["decode"].push_back(decode_ms);
    double sum = decode_ms;
    for (const StageTiming& t : out->timings) {
      if (t.stage == "camera_decode" || t.stage == "ego_motion" || t.stage == "tracking") continue;  // no-ops here
      if (!ms.count(t.stage)) order.push_back(t.stage);
      ms[t.stage].push_back(1e3 * t.duration);
      sum += 1e3 * t.duration;
    }
    total.push_back(sum);
    vehicles += static_cast<long>(out->vehicles.size());
    from_pipeline = out->from_pipeline;
  }
  const double cpu_ms = 1e3 * (cpu_seconds() - cpu0) / static_cast<double>(jpegs.size());
  const double wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall0).count() /
                         static_cast<double>(jpegs.size());
  std::printf("load average after: %s\n", load_average().c_str());
  std::printf("whole loop: wall %.2f ms/frame, CPU (all threads) %.2f ms/frame\n", wall_ms, cpu_ms);
  std::printf("| stage | mean ms/frame | p95 ms/frame |\n|---|---|---|\n");
  for (const std::string& s : order) std::printf("| %s | %.2f | %.2f |\n", s.c_str(), mean(ms[s]), percentile(ms[s], 0.95));
  std::printf("| total | %.2f | %.2f |\n", mean(total), percentile(total, 0.95));
  std::printf("tracked vehicle boxes per frame %.2f (integration from the pipeline: %s)\n",
              static_cast<double>(vehicles) / static_cast<double>(jpegs.size()), from_pipeline ? "yes" : "no, interim");
  if (vehicles == 0) {
    std::fprintf(stderr, "surround-bench-camera: no vehicle was tracked in %zu frames\n", jpegs.size());
    return 1;
  }
  return 0;
}
