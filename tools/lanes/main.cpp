// surround-lanes: runs the lane tracker (core/lane) over images or a video and writes the lanes in
// CULane or TuSimple form, the marking types per frame, overlays and per-stage timings.
//
//   surround-lanes --images ../shared/data/culane-sample --self-calibrate --culane-out /tmp/culane-pred
//   surround-lanes --video solidWhiteRight.mp4 --types-out /tmp/types.csv --timing
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <optional>
#include <string>
#include <vector>

#include "surround/common/config.hpp"
#include "surround/detect/vehicle_detector.hpp"
#include "surround/lane/lane_metrics.hpp"
#include "surround/lane/lane_tracker.hpp"
#include "tool_support.hpp"

namespace fs = std::filesystem;
using namespace surround;
using surround::tools::parse_double;
using lane::ImageLane;

namespace {

constexpr const char* kUsage =
    "usage: surround-lanes (--images DIR | --video FILE) [outputs] [options]\n"
    "\n"
    "Detects and tracks up to four lane boundaries per frame.\n"
    "Inputs (one of):\n"
    "  --images DIR        every *.jpg under DIR (recursively, in sorted order)\n"
    "  --video FILE        a video file (frames at its frame rate)\n"
    "Outputs (any):\n"
    "  --culane-out OUT    OUT/<relative path of the image with .lines.txt> (video: OUT/NNNNN.lines.txt),\n"
    "                      one lane a line 'x1 y1 x2 y2 ...' [px], left to right, up to 4 lanes\n"
    "  --tusimple-out FILE TuSimple JSON lines (raw_file, h_samples every 10 px, lanes, run_time [ms])\n"
    "  --types-out FILE    CSV per frame: frame,file,left_left,left,right,right_right marking types\n"
    "  --overlay-out DIR   PNG of each frame with the boundaries drawn (debugging); with --images, the\n"
    "                      ground truth NAME.lines.txt beside an image, if any, is drawn thin in blue\n"
    "  --ipm-out DIR       PNG of each frame's IPM image and ridge strength side by side (debugging)\n"
    "  --timing            print the mean ms/frame of every stage at the end\n"
    "  --verbose           print one line per frame: vanishing point, candidates, boundaries found\n"
    "Options:\n"
    "  --camera FILE       calibration YAML (core/camera); without it the camera is estimated\n"
    "  --config FILE       YAML with a `lane` section (deploy/config/lane.yaml)\n"
    "  --sequence          treat --images as consecutive frames (default: each image on its own)\n"
    "  --self-calibrate    with --images and no --camera: first run over every image only to estimate the\n"
    "                      camera (vanishing point consensus; no ground truth used), then detect each image\n"
    "                      with that camera fixed. For a set of images from one uncalibrated camera.\n"
    "  --fps F             frame rate for timestamps of --images --sequence, default 10\n"
    "  --speed V           ego speed [m/s] given to the tracker (default: none)\n"
    "  --max-frames N      stop after N frames\n"
    "  --mask-vehicles M   detector | none: run the vehicle detector on each frame and pass its boxes to the\n"
    "                      tracker, which drops marking candidates on them (seed 5.4.1; core/lane vehicle_mask)\n"
    "                      and centres a first fit on the lead vehicle (lane.fit.lead_vehicle_centring), or\n"
    "                      not. Default: detector with --images (independent images have no track, and the\n"
    "                      boxes are their only evidence of a boundary hidden under a car), none with --video\n"
    "  --model FILE        detector model for --mask-vehicles (default: hog_svm_vehicle.yml from\n"
    "                      $SURROUND_MODELS or models/)\n"
    "  --detect-threshold S  detections scoring below S in [0, 1] are not used (default 0.5)\n"
    "  --detect-min-width W  [px] narrowest detector window (default 48)\n"
    "  --help              this text\n";

int fail(const std::string& m) {
  std::cerr << "surround-lanes: " << m << "\n";
  return 2;
}

struct Options {
  std::string images, video, culane_out, tusimple_out, types_out, overlay_out, ipm_out, camera, config;
  std::string mask_vehicles, model;
  double detect_threshold = 0.5;
  int detect_min_width = 48;
  bool sequence = false, timing = false, verbose = false, self_calibrate = false;
  double fps = 10.0;
  std::optional<double> speed;
  long max_frames = -1;
};

std::vector<ImageLane> to_image_lanes(const lane::LaneFrameOutput& out) {
  std::vector<ImageLane> lanes;
  for (const auto& e : out.lanes) lanes.push_back(e.image_polyline);
  return lanes;
}

const char* type_at(const lane::LaneFrameOutput& out, BoundaryPosition pos) {
  for (const auto& e : out.lanes) {
    if (e.boundary.position == pos) return marking_type_name(e.boundary.marking);
  }
  return "none";
}

void draw_overlay(cv::Mat& img, const lane::LaneFrameOutput& out) {
  for (const auto& e : out.lanes) {
    std::vector<cv::Point> pts;
    for (const auto& p : e.image_polyline) pts.emplace_back(static_cast<int>(p.x()), static_cast<int>(p.y()));
    cv::Scalar colour = e.boundary.marking == MarkingType::kSolid    ? cv::Scalar(0, 255, 255)
                        : e.boundary.marking == MarkingType::kDashed ? cv::Scalar(0, 255, 0)
                        : e.boundary.marking == MarkingType::kBottsDots ? cv::Scalar(255, 0, 255)
                                                                     : cv::Scalar(128, 128, 128);
    cv::polylines(img, pts, false, colour, 3);
    if (!pts.empty()) {
      cv::putText(img, marking_type_name(e.boundary.marking), pts.back() + cv::Point(-30, -10),
                  cv::FONT_HERSHEY_SIMPLEX, 0.6, colour, 2);
    }
  }
  const auto& vp = out.vanishing_point_px;
  cv::circle(img, cv::Point(static_cast<int>(vp.x()), static_cast<int>(vp.y())), 5, cv::Scalar(0, 0, 255), 2);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& out) -> bool {
      if (i + 1 >= args.size()) return false;
      out = args[++i];
      return true;
    };
    std::string v;
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (a == "--images") {
      if (!value(o.images)) return fail("--images needs a directory (see --help)");
    } else if (a == "--video") {
      if (!value(o.video)) return fail("--video needs a file (see --help)");
    } else if (a == "--culane-out") {
      if (!value(o.culane_out)) return fail("--culane-out needs a directory (see --help)");
    } else if (a == "--tusimple-out") {
      if (!value(o.tusimple_out)) return fail("--tusimple-out needs a file (see --help)");
    } else if (a == "--types-out") {
      if (!value(o.types_out)) return fail("--types-out needs a file (see --help)");
    } else if (a == "--overlay-out") {
      if (!value(o.overlay_out)) return fail("--overlay-out needs a directory (see --help)");
    } else if (a == "--ipm-out") {
      if (!value(o.ipm_out)) return fail("--ipm-out needs a directory (see --help)");
    } else if (a == "--camera") {
      if (!value(o.camera)) return fail("--camera needs a file (see --help)");
    } else if (a == "--config") {
      if (!value(o.config)) return fail("--config needs a file (see --help)");
    } else if (a == "--mask-vehicles") {
      if (!value(o.mask_vehicles) || (o.mask_vehicles != "detector" && o.mask_vehicles != "none")) {
        return fail("--mask-vehicles needs 'detector' or 'none' (see --help)");
      }
    } else if (a == "--model") {
      if (!value(o.model)) return fail("--model needs a file (see --help)");
    } else if (a == "--detect-threshold") {
      auto d = value(v) ? parse_double(v) : std::nullopt;
      if (!d || *d < 0 || *d > 1) return fail("--detect-threshold needs a number in [0, 1]");
      o.detect_threshold = *d;
    } else if (a == "--detect-min-width") {
      auto d = value(v) ? parse_double(v) : std::nullopt;
      if (!d || *d < 8 || *d > 4096 || *d != std::floor(*d)) return fail("--detect-min-width needs an integer in [8, 4096]");
      o.detect_min_width = static_cast<int>(*d);
    } else if (a == "--sequence") {
      o.sequence = true;
    } else if (a == "--self-calibrate") {
      o.self_calibrate = true;
    } else if (a == "--verbose") {
      o.verbose = true;
    } else if (a == "--timing") {
      o.timing = true;
    } else if (a == "--fps") {
      auto d = value(v) ? parse_double(v) : std::nullopt;
      if (!d || *d <= 0 || *d > 1000) return fail("--fps needs a number in (0, 1000]");
      o.fps = *d;
    } else if (a == "--speed") {
      auto d = value(v) ? parse_double(v) : std::nullopt;
      if (!d || std::abs(*d) > 100) return fail("--speed needs a number in [-100, 100] m/s");
      o.speed = d;
    } else if (a == "--max-frames") {
      auto d = value(v) ? parse_double(v) : std::nullopt;
      if (!d || *d < 1 || *d != std::floor(*d)) return fail("--max-frames needs a positive integer");
      o.max_frames = static_cast<long>(*d);
    } else {
      return fail("unknown flag '" + a + "' (see --help)");
    }
  }
  if (o.images.empty() == o.video.empty()) return fail("give exactly one of --images DIR or --video FILE (see --help)");
  if (o.mask_vehicles.empty()) o.mask_vehicles = o.images.empty() ? "none" : "detector";
  const bool use_detector = o.mask_vehicles == "detector";

  lane::LaneParams params;
  if (!o.config.empty()) {
    auto cfg = ConfigReader::from_file(o.config);
    if (!cfg.ok()) return fail(cfg.status().message());
    auto p = lane::load_lane_params(cfg->section("lane"));
    if (!p.ok()) return fail(p.status().message());
    Status fin = cfg->finish();
    if (!fin.ok()) return fail(fin.message());
    params = *p;
  }
  std::optional<camera::PinholeCamera> cam;
  if (!o.camera.empty()) {
    auto c = camera::PinholeCamera::load(o.camera);
    if (!c.ok()) return fail(c.status().message());
    cam = *c;
  }
  auto tracker = lane::LaneTracker::create(params, cam);
  if (!tracker.ok()) return fail(tracker.status().message());
  if (!o.model.empty() && !use_detector) return fail("--model is used only with --mask-vehicles detector");
  std::unique_ptr<detect::VehicleDetector> detector;
  if (use_detector) {
    std::string model = o.model;
    if (model.empty()) {
      auto path = tools::default_model_path(argv[0]);
      if (!path.ok()) return fail(path.status().message() + " (--mask-vehicles none runs without the detector)");
      model = *path;
    }
    auto d = detect::load_detector(model);
    if (!d.ok()) {
      return fail("--model '" + model + "': " + d.status().message() +
                  (o.model.empty() ? " (the default --mask-vehicles detector of --images; --mask-vehicles none runs without)" : ""));
    }
    detector = std::move(d).value();
  }
  // This frame's vehicle boxes (none with --mask-vehicles none): the detector below the horizon of the
  // tracker's current camera, as the pipeline's detection stage searches.
  auto vehicle_boxes = [&](const cv::Mat& img, std::vector<lane::VehicleBox>& boxes) -> Status {
    boxes.clear();
    if (!detector) return Status::ok_status();
    detect::DetectOptions options;
    options.min_width_px = o.detect_min_width;
    options.score_threshold = o.detect_threshold;
    if (const auto c = (*tracker)->camera()) {
      const double horizon = c->horizon_row_px();
      if (horizon > 0.0 && horizon < img.rows - 1) {
        const int top = std::max(0, static_cast<int>(horizon) - img.rows / 10);
        options.search_region = detect::below_horizon(top, img.size());
      }
    }
    auto dets = detector->detect(img, options);
    if (!dets.ok()) return dets.status();
    for (const auto& d : *dets) boxes.push_back({d.left_px, d.top_px, d.width_px, d.height_px});
    return Status::ok_status();
  };
  std::vector<lane::VehicleBox> boxes;
  long boxes_total = 0, candidates_total = 0, candidates_masked = 0;

  // The frames: (relative name, reader).
  std::vector<fs::path> files;
  cv::VideoCapture video;
  double video_fps = 25.0;
  if (!o.images.empty()) {
    std::error_code ec;
    if (!fs::is_directory(o.images, ec)) return fail("--images '" + o.images + "' is not a readable directory");
    for (auto it = fs::recursive_directory_iterator(o.images, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
      if (it->is_regular_file() && it->path().extension() == ".jpg") files.push_back(it->path());
    }
    if (ec) return fail("cannot list '" + o.images + "': " + ec.message());
    std::sort(files.begin(), files.end());
    if (files.empty()) return fail("no *.jpg under '" + o.images + "'");
  } else {
    if (!fs::is_regular_file(o.video)) return fail("--video '" + o.video + "' is not a readable file");
    if (!video.open(o.video)) return fail("cannot decode video '" + o.video + "'");
    const double f = video.get(cv::CAP_PROP_FPS);
    if (f > 0 && f < 1000) video_fps = f;
  }
  for (const std::string& d : {o.culane_out, o.overlay_out, o.ipm_out}) {
    if (d.empty()) continue;
    std::error_code ec;
    fs::create_directories(d, ec);
    if (!fs::is_directory(d)) return fail("cannot create output directory '" + d + "'");
  }
  std::ofstream tusimple, types;
  if (!o.tusimple_out.empty()) {
    tusimple.open(o.tusimple_out);
    if (!tusimple) return fail("cannot write '" + o.tusimple_out + "'");
  }
  if (!o.types_out.empty()) {
    types.open(o.types_out);
    if (!types) return fail("cannot write '" + o.types_out + "'");
    types << "frame,file,left_left,left,right,right_right\n";
  }

  if (o.self_calibrate) {
    if (files.empty() || o.sequence || cam) return fail("--self-calibrate needs --images, no --sequence and no --camera");
    for (std::size_t k = 0; k < files.size(); ++k) {
      const cv::Mat img = cv::imread(files[k].string(), cv::IMREAD_COLOR);
      if (img.empty()) return fail("cannot read image '" + files[k].string() + "'");
      (*tracker)->reset_tracks();
      if (Status s = vehicle_boxes(img, boxes); !s.ok()) return fail(files[k].string() + ": " + s.message());
      auto out = (*tracker)->process(img, seconds_to_ns(10.0 * static_cast<double>(k)), o.speed, std::nullopt, boxes);
      if (!out.ok()) return fail(files[k].string() + ": " + out.status().message());
    }
    cam = (*tracker)->camera();
    if (!cam) return fail("--self-calibrate: no camera could be estimated");
    const auto& ex = cam->extrinsics();
    std::cout << "surround-lanes: self-calibrated over " << files.size() << " images: pitch " << ex.pitch
              << " rad, yaw " << ex.yaw << " rad";
    // For information: the lane width measured with this camera (its metric scale rests on the assumed
    // height). The detection pass measures it again (its tracker starts afresh apart from the camera).
    if (const auto w = (*tracker)->measured_lane_width()) std::cout << ", lane width " << *w << " m";
    std::cout << "\n";
    tracker = lane::LaneTracker::create(params, cam);
    if (!tracker.ok()) return fail(tracker.status().message());
  }
  std::map<std::string, double> stage_total;
  std::vector<std::string> stage_order;
  long frames = 0, with_lanes = 0;
  double total_time = 0;
  for (long k = 0;; ++k) {
    if (o.max_frames > 0 && k >= o.max_frames) break;
    cv::Mat img;
    std::string rel;
    if (!files.empty()) {
      if (k >= static_cast<long>(files.size())) break;
      img = cv::imread(files[k].string(), cv::IMREAD_COLOR);
      if (img.empty()) return fail("cannot read image '" + files[k].string() + "'");
      rel = fs::relative(files[k], o.images).string();
      if (!o.sequence) (*tracker)->reset_tracks();
    } else {
      if (!video.read(img) || img.empty()) break;
      char buf[32];
      std::snprintf(buf, sizeof buf, "%05ld.jpg", k);
      rel = buf;
    }
    const double fps = files.empty() ? video_fps : o.fps;
    // Independent images get timestamps 10 s apart so no motion model links them.
    const double t = (files.empty() || o.sequence) ? k / fps : k * 10.0;
    if (Status s = vehicle_boxes(img, boxes); !s.ok()) return fail(rel + ": " + s.message());
    auto out = (*tracker)->process(img, seconds_to_ns(t), o.speed, std::nullopt, boxes);
    if (!out.ok()) return fail(rel + ": " + out.status().message());
    boxes_total += static_cast<long>(boxes.size());
    candidates_total += out->candidates;
    candidates_masked += out->candidates_on_vehicles;
    ++frames;
    if (out->valid) ++with_lanes;
    for (const auto& st : out->timings) {
      if (!stage_total.count(st.stage)) stage_order.push_back(st.stage);
      stage_total[st.stage] += st.duration;
      total_time += st.duration;
    }
    const std::vector<ImageLane> lanes = to_image_lanes(*out);
    if (o.verbose) {
      std::printf("%s vp %.0f %.0f candidates %d (on vehicles %d, boxes %zu) lanes %zu:", rel.c_str(),
                  out->vanishing_point_px.x(), out->vanishing_point_px.y(), out->candidates,
                  out->candidates_on_vehicles, boxes.size(), out->lanes.size());
      for (const auto& e : out->lanes) {
        std::printf(" [%d a %.2f b %.3f C0 %.4f %s conf %.2f]", static_cast<int>(e.boundary.position),
                    e.boundary.lateral_offset, std::tan(e.boundary.heading), e.boundary.curvature,
                    marking_type_name(e.boundary.marking), e.boundary.confidence);
      }
      std::printf("\n");
    }
    if (!o.culane_out.empty()) {
      fs::path p = fs::path(o.culane_out) / rel;
      p.replace_extension(".lines.txt");
      std::error_code ec;
      fs::create_directories(p.parent_path(), ec);
      Status s = lane::write_culane_lines(p.string(), lanes);
      if (!s.ok()) return fail(s.message());
    }
    if (tusimple) {
      lane::TusimpleFrame f;
      f.raw_file = rel;
      const double start = std::ceil((out->vanishing_point_px.y() + 10.0) / 10.0) * 10.0;
      for (double y = std::max(0.0, start); y < img.rows; y += 10.0) f.h_samples.push_back(y);
      for (const auto& l : lanes) f.lanes.push_back(lane::sample_lane_at_rows(l, f.h_samples));
      double ms = 0;
      for (const auto& st : out->timings) ms += st.duration * 1e3;
      f.run_time_ms = ms;
      tusimple << lane::tusimple_json_line(f) << "\n";
    }
    if (types) {
      types << k << "," << rel << "," << type_at(*out, BoundaryPosition::kLeftOfLeftLane) << ","
            << type_at(*out, BoundaryPosition::kEgoLeft) << "," << type_at(*out, BoundaryPosition::kEgoRight) << ","
            << type_at(*out, BoundaryPosition::kRightOfRightLane) << "\n";
    }
    if (!o.ipm_out.empty()) {
      const cv::Mat ipm = (*tracker)->last_ipm(), ridge = (*tracker)->last_ridge();
      if (!ipm.empty() && !ridge.empty()) {
        cv::Mat r8, side;
        ridge.convertTo(r8, CV_8U, 8.0);  // ridge strength x 8, clipped at 255
        cv::hconcat(ipm, r8, side);
        fs::path p = fs::path(o.ipm_out) / rel;
        p.replace_extension(".png");
        std::error_code ec;
        fs::create_directories(p.parent_path(), ec);
        cv::imwrite(p.string(), side);
      }
    }
    if (!o.overlay_out.empty()) {
      if (!files.empty()) {
        fs::path gt = files[k];
        gt.replace_extension(".lines.txt");
        if (auto truth = lane::read_culane_lines(gt.string()); truth.ok()) {
          for (const auto& l : *truth) {
            std::vector<cv::Point> pts;
            for (const auto& p : l) pts.emplace_back(static_cast<int>(p.x()), static_cast<int>(p.y()));
            cv::polylines(img, pts, false, cv::Scalar(255, 0, 0), 1);
          }
        }
      }
      for (const auto& b : boxes) {
        cv::rectangle(img, cv::Rect(static_cast<int>(b.left_px), static_cast<int>(b.top_px), static_cast<int>(b.width_px),
                                    static_cast<int>(b.height_px)),
                      cv::Scalar(0, 0, 255), 2);
      }
      draw_overlay(img, *out);
      fs::path p = fs::path(o.overlay_out) / rel;
      p.replace_extension(".png");
      std::error_code ec;
      fs::create_directories(p.parent_path(), ec);
      cv::imwrite(p.string(), img);
    }
  }
  if (frames == 0) return fail("no frame could be read");
  std::cout << "surround-lanes: " << frames << " frames, " << with_lanes << " with at least one boundary\n";
  if (detector) {
    std::cout << "surround-lanes: " << boxes_total << " vehicle boxes, " << candidates_masked << " of "
              << candidates_total << " marking candidates on them\n";
  }
  if (o.timing) {
    std::printf("stage          ms/frame\n");
    for (const auto& s : stage_order) std::printf("%-14s %8.3f\n", s.c_str(), 1e3 * stage_total[s] / frames);
    std::printf("%-14s %8.3f\n", "total", 1e3 * total_time / frames);
  }
  return 0;
}
