// surround-detect: runs a vehicle detector (core/detect) over a video or an image folder, writes every
// detection as MOTChallenge lines and, given hand-made ground truth, prints the seed's detection
// metrics (Eq. 3.5-3.9).
//
//   surround-detect --video ../shared/data/udacity-clips/project_video_shadow.mp4 --horizon 360
//       --gt ../shared/data/udacity-clips/gt/shadow/gt.txt --mot-out /tmp/shadow-det.txt
// (the shipped models/hog_svm_vehicle.yml; --model FILE for another, e.g. an OpenCV Haar cascade)
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "surround/detect/combined_detector.hpp"
#include "surround/detect/detection_metrics.hpp"
#include "surround/detect/vehicle_detector.hpp"
#include "surround/eval/motchallenge.hpp"
#include "tool_support.hpp"

namespace fs = std::filesystem;
using namespace surround;
using surround::tools::parse_double;
using surround::tools::parse_long;

namespace {

constexpr const char* kUsage =
    "usage: surround-detect [--model FILE] (--video FILE | --images DIR) [--mot-out OUT] [--gt FILE] [options]\n"
    "\n"
    "Detects vehicles in every frame (or in the frames of --frames) and writes them as MOTChallenge\n"
    "lines 'frame,-1,left,top,width,height,score,-1,-1,-1' (frame 1-based, box [px], score in [0, 1]).\n"
    "Inputs:\n"
    "  --model FILE          one of our models (surround-hog-svm YAML) or any OpenCV Haar cascade XML;\n"
    "                        default: hog_svm_vehicle.yml from $SURROUND_MODELS, else the repository's\n"
    "                        models/ folder (found beside the executable or where it was built from)\n"
    "  --video FILE          a video file; frame 1 is its first frame\n"
    "  --images DIR          every *.jpg / *.png in DIR in sorted order, frame 1 = the first\n"
    "  --frames LIST         only these 1-based frames: a file with one number a line (e.g.\n"
    "                        udacity-clips/gt/shadow/frames.txt) or a comma-separated list\n"
    "Outputs (at least one):\n"
    "  --mot-out OUT         the detections, MOTChallenge text\n"
    "  --gt FILE             MOTChallenge-17 ground truth 'frame,id,left,top,width,height,flag,...'\n"
    "                        (flag 0 = don't care); prints TPR, FDR, FP/frame, TP/frame, FP/object on the\n"
    "                        annotated frames: --frames, else frames.txt beside FILE, else the frames in FILE\n"
    "  --curve-out FILE      with --gt: CSV of the metrics at every score threshold\n"
    "Detector options:\n"
    "  --horizon ROW         search only rows >= ROW [px] (default: whole image)\n"
    "  --min-width PX        narrowest window [px], default 24 (HOG-SVM: not below the model's 96 px\n"
    "                        window except inside --upsample-rows)\n"
    "  --upsample-rows A:B   HOG-SVM: also search windows narrower than the model's (down to\n"
    "                        --min-width, at most 4x upsampled) in image rows [A, B) [px], on\n"
    "                        upsampled copies of that band; default: never upsample\n"
    "  --max-width PX        widest window [px], default 0 = no limit\n"
    "  --scale-factor F      pyramid step, default 1.1\n"
    "  --min-neighbors N     raw windows per kept group, default 3\n"
    "  --nms-iou F           non-maximum suppression IoU, default 0.3\n"
    "  --score-threshold S   keep detections with score >= S, default 0\n"
    "  --max-inside F        drop a detection lying more than F of its area inside a larger one\n"
    "                        (after NMS), in (0, 1], default 1 = off; --curve-out applies it at\n"
    "                        every threshold\n"
    "  --edge-pad F          HOG-SVM: windows may reach F of the window width past the left/right image\n"
    "                        edge (edge pixels repeated; boxes clipped to the image), in [0, 1],\n"
    "                        default 0.35\n"
    "  --ground-gate ROW     drop (before NMS) boxes that cannot be a whole vehicle on flat ground with\n"
    "                        the horizon at image row ROW [px]: width / (bottom row - ROW) outside\n"
    "                        --gate-width-per-row, or the bottom above the horizon (ground_gate.hpp);\n"
    "                        default: off\n"
    "  --gate-width-per-row A:B  the band of width / (bottom - horizon), default 0.7:2.8 (vehicles\n"
    "                        1.4-2.8 m wide, camera 1.0-2.0 m high)\n"
    "  --gate-tolerance PX   the horizon may be this far from ROW [px], default 10\n"
    "  --gate-min-height-per-row F  boxes cut by the left/right image edge: height / (bottom - horizon)\n"
    "                        at least F (their width is only checked against B), default 0.5\n"
    "Second, small-window model (combined_detector.hpp; default: none):\n"
    "  --small-model FILE    also run this model (e.g. a 32x24 HOG-SVM) for windows narrower than\n"
    "                        --model's window; detections merged by NMS (--nms-iou), then --max-inside\n"
    "  --small-max-width PX  widest window of the small model [px], default 0 = the big model's window\n"
    "                        width - 1 (95 px for the 96 px window)\n"
    "  --small-rows A:B      the small model searches only image rows [A, B) [px] (within --horizon);\n"
    "                        default: the whole search region\n"
    "  --small-max-x PX      the small model searches only image columns [0, PX) [px] (the oncoming\n"
    "                        carriageway with right-hand traffic), default 0 = every column\n"
    "  --small-min-score S   the small model's detections need score >= max(S, --score-threshold),\n"
    "                        in [0, 1], default 0\n"
    "  --small-ground-gate full|horizon|off  how --ground-gate applies to the small model's\n"
    "                        detections: all of it (default), only 'bottom below the horizon' (the\n"
    "                        box bottom of a distant oncoming car behind a median barrier is the\n"
    "                        barrier's top, not the road), or not at all\n"
    "  --help                this text\n";

int fail(const std::string& m) {
  std::cerr << "surround-detect: " << m << "\n";
  return 2;
}

struct Options {
  std::string model, video, images, mot_out, gt, curve_out, frames;
  std::optional<long> horizon;
  std::optional<std::pair<int, int>> upsample_rows;  // [px] first row, one past the last row
  std::string small_model;
  detect::CombinedDetectorParams combined;
  detect::DetectOptions detect;
};

// Parses argv; returns an exit code when the program should stop (help or error).
std::optional<int> parse_args(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    }
    if (i + 1 >= argc) return fail("unknown flag or missing value for '" + a + "' (see --help)");
    const std::string v = argv[++i];
    auto number = [&](double& out) -> bool {
      const auto d = parse_double(v);
      if (d) out = *d;
      return d.has_value();
    };
    auto integer = [&](int& out) -> bool {
      const auto d = parse_long(v);
      if (d && *d >= -1000000 && *d <= 1000000) out = static_cast<int>(*d);
      return d.has_value();
    };
    bool ok = true;
    if (a == "--model") o.model = v;
    else if (a == "--video") o.video = v;
    else if (a == "--images") o.images = v;
    else if (a == "--mot-out") o.mot_out = v;
    else if (a == "--gt") o.gt = v;
    else if (a == "--curve-out") o.curve_out = v;
    else if (a == "--frames") o.frames = v;
    else if (a == "--horizon") { o.horizon = parse_long(v); ok = o.horizon.has_value() && *o.horizon >= 0; }
    else if (a == "--min-width") ok = integer(o.detect.min_width_px);
    else if (a == "--upsample-rows") {
      const auto colon = v.find(':');
      const auto top = colon == std::string::npos ? std::nullopt : parse_long(v.substr(0, colon));
      const auto bottom = colon == std::string::npos ? std::nullopt : parse_long(v.substr(colon + 1));
      ok = top && bottom && *top >= 0 && *bottom > *top && *bottom <= 1000000;
      if (ok) o.upsample_rows = std::make_pair(static_cast<int>(*top), static_cast<int>(*bottom));
      if (!ok) return fail("--upsample-rows: '" + v + "' must be A:B with 0 <= A < B (rows [px])");
    }
    else if (a == "--small-model") o.small_model = v;
    else if (a == "--small-max-width") {
      const auto w = parse_long(v);
      if (!w || *w < 0 || *w > 1000000) return fail("--small-max-width: '" + v + "' must be a width >= 0 [px] (0 = the big window - 1)");
      o.combined.small_max_width_px = static_cast<int>(*w);
    }
    else if (a == "--small-min-score") {
      const auto s = parse_double(v);
      if (!s || !(*s >= 0 && *s <= 1)) return fail("--small-min-score: '" + v + "' must be a score in [0, 1]");
      o.combined.small_min_score = *s;
    }
    else if (a == "--small-rows") {
      const auto colon = v.find(':');
      const auto top = colon == std::string::npos ? std::nullopt : parse_long(v.substr(0, colon));
      const auto bottom = colon == std::string::npos ? std::nullopt : parse_long(v.substr(colon + 1));
      if (!(top && bottom && *top >= 0 && *bottom > *top && *bottom <= 1000000)) {
        return fail("--small-rows: '" + v + "' must be A:B with 0 <= A < B (rows [px])");
      }
      o.combined.small_region = cv::Rect(0, static_cast<int>(*top), 1, static_cast<int>(*bottom - *top));
    }
    else if (a == "--small-ground-gate") {
      using Gate = detect::CombinedDetectorParams::SmallGate;
      if (v == "full") o.combined.small_ground_gate = Gate::kFull;
      else if (v == "horizon") o.combined.small_ground_gate = Gate::kHorizonOnly;
      else if (v == "off") o.combined.small_ground_gate = Gate::kOff;
      else return fail("--small-ground-gate: '" + v + "' must be full, horizon or off");
    }
    else if (a == "--small-max-x") {
      const auto x = parse_long(v);
      if (!(x && *x > 0 && *x <= 1000000)) return fail("--small-max-x: '" + v + "' must be a column > 0 [px]");
      o.combined.small_max_x_px = static_cast<int>(*x);
    }
    else if (a == "--max-width") ok = integer(o.detect.max_width_px);
    else if (a == "--scale-factor") ok = number(o.detect.scale_factor);
    else if (a == "--min-neighbors") ok = integer(o.detect.min_neighbors);
    else if (a == "--nms-iou") ok = number(o.detect.nms_iou);
    else if (a == "--score-threshold") ok = number(o.detect.score_threshold);
    else if (a == "--max-inside") ok = number(o.detect.max_inside_fraction);
    else if (a == "--edge-pad") ok = number(o.detect.edge_pad_fraction);
    else if (a == "--ground-gate") {
      ok = number(o.detect.ground_gate.horizon_row_px);
      o.detect.ground_gate.enabled = true;
    }
    else if (a == "--gate-width-per-row") {
      const auto colon = v.find(':');
      const auto lo = colon == std::string::npos ? std::nullopt : parse_double(v.substr(0, colon));
      const auto hi = colon == std::string::npos ? std::nullopt : parse_double(v.substr(colon + 1));
      if (!lo || !hi) return fail("--gate-width-per-row: '" + v + "' must be A:B (two numbers)");
      o.detect.ground_gate.min_width_per_row = *lo;
      o.detect.ground_gate.max_width_per_row = *hi;
    }
    else if (a == "--gate-tolerance") ok = number(o.detect.ground_gate.horizon_tolerance_px);
    else if (a == "--gate-min-height-per-row") ok = number(o.detect.ground_gate.min_height_per_row);
    else return fail("unknown flag '" + a + "' (see --help)");
    if (!ok) return fail(a + ": '" + v + "' is not a valid value (see --help)");
  }
  if (o.video.empty() == o.images.empty()) return fail("give exactly one of --video FILE or --images DIR");
  if (o.mot_out.empty() && o.gt.empty()) return fail("nothing to do: give --mot-out OUT and/or --gt FILE");
  if (!o.curve_out.empty() && o.gt.empty()) return fail("--curve-out needs --gt FILE");
  if (o.small_model.empty() && (o.combined.small_max_width_px != 0 || o.combined.small_region.height > 0 || o.combined.small_max_x_px != 0 ||
                                 o.combined.small_min_score > 0 ||
                                 o.combined.small_ground_gate != detect::CombinedDetectorParams::SmallGate::kFull)) {
    return fail("--small-max-width, --small-rows, --small-max-x, --small-min-score and --small-ground-gate need --small-model FILE");
  }
  if (const Status st = detect::validate(o.detect); !st.ok()) return fail(st.message());
  return std::nullopt;
}

// Reads frames in order and calls f(frame_1based, image) for the wanted ones; errors are one line.
class FrameSource {
 public:
  static Result<FrameSource> open(const Options& o) {
    FrameSource s;
    if (!o.video.empty()) {
      if (!fs::is_regular_file(o.video)) return not_found("no video file '" + o.video + "'");
      s.capture_.open(o.video);
      if (!s.capture_.isOpened()) return data_loss("cannot decode video '" + o.video + "'");
    } else {
      if (!fs::is_directory(o.images)) return not_found("no image directory '" + o.images + "'");
      for (const auto& e : fs::directory_iterator(o.images)) {
        std::string ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
        if (e.is_regular_file() && (ext == ".jpg" || ext == ".jpeg" || ext == ".png")) s.images_.push_back(e.path());
      }
      std::sort(s.images_.begin(), s.images_.end());
      if (s.images_.empty()) return not_found("no *.jpg or *.png images in '" + o.images + "'");
    }
    return s;
  }
  // The next frame (1-based number in *frame); decode only when wanted. False at the end.
  bool next(int* frame, bool wanted, cv::Mat* image, std::string* error) {
    ++index_;
    *frame = index_;
    if (!images_.empty()) {
      if (index_ > static_cast<int>(images_.size())) return false;
      if (wanted) {
        *image = cv::imread(images_[index_ - 1].string(), cv::IMREAD_COLOR);
        if (image->empty()) {
          *error = "cannot read image '" + images_[index_ - 1].string() + "'";
          return false;
        }
      }
      return true;
    }
    if (!capture_.grab()) return false;
    if (wanted && !capture_.retrieve(*image)) {
      *error = "cannot decode frame " + std::to_string(index_);
      return false;
    }
    return true;
  }

 private:
  cv::VideoCapture capture_;
  std::vector<fs::path> images_;
  int index_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (const auto code = parse_args(argc, argv, o)) return *code;

  if (o.model.empty()) {
    auto path = tools::default_model_path(argv[0]);
    if (!path.ok()) return fail(path.status().message());
    o.model = *path;
  }
  auto detector = detect::load_detector(o.model);
  if (!detector.ok()) return fail(detector.status().message());
  if (!o.small_model.empty()) {
    auto small = detect::load_detector(o.small_model);
    if (!small.ok()) return fail("--small-model: " + small.status().message());
    auto combined = detect::create_combined_detector(std::move(*detector), std::move(*small), o.combined);
    if (!combined.ok()) return fail(combined.status().message());
    detector = std::move(combined);
  }

  std::optional<std::set<int>> wanted;
  if (!o.frames.empty()) {
    auto list = tools::read_frame_list(o.frames);
    if (!list.ok()) return fail(list.status().message());
    wanted = *list;
  }

  // Ground truth and the frames it annotates.
  std::map<int, std::vector<detect::TruthBox>> truth;
  std::set<int> eval_frames;
  if (!o.gt.empty()) {
    auto gt = eval::read_motchallenge_file(o.gt);
    if (!gt.ok()) return fail(gt.status().message());
    for (const auto& r : *gt) {
      truth[r.frame].push_back({r.bb_left, r.bb_top, r.bb_width, r.bb_height, r.confidence != 0});
    }
    const fs::path frames_txt = fs::path(o.gt).parent_path() / "frames.txt";
    if (wanted) {
      eval_frames = *wanted;
    } else if (fs::is_regular_file(frames_txt)) {
      auto list = tools::read_frame_list(frames_txt.string());
      if (!list.ok()) return fail(list.status().message());
      eval_frames = *list;
    } else {
      for (const auto& [f, boxes] : truth) eval_frames.insert(f);
      std::cerr << "surround-detect: no --frames and no " << frames_txt
                << "; evaluating only the frames that have ground-truth lines\n";
    }
  }

  auto source = FrameSource::open(o);
  if (!source.ok()) return fail(source.status().message());

  std::vector<eval::MotRecord> records;
  std::vector<detect::EvalFrame> evaluated;
  std::vector<detect::EvalFrame> raw_evaluated;  // before the containment rule (--curve-out with --max-inside)
  int frame = 0;
  long processed = 0;
  double detect_seconds = 0;  // [s]
  cv::Mat image;
  std::string error;
  const int last_wanted = wanted ? *wanted->rbegin() : -1;
  while (true) {
    const bool peek_wanted = !wanted || wanted->count(frame + 1) > 0;
    if (wanted && frame + 1 > last_wanted) break;
    if (!source->next(&frame, peek_wanted, &image, &error)) break;
    if (!peek_wanted) continue;
    detect::DetectOptions options = o.detect;
    if (o.horizon) options.search_region = detect::below_horizon(static_cast<int>(*o.horizon), image.size());
    if (o.upsample_rows) {
      options.upsample_region = cv::Rect(0, o.upsample_rows->first, image.cols, o.upsample_rows->second - o.upsample_rows->first);
    }
    const auto t0 = std::chrono::steady_clock::now();
    // With a curve to write, detect at the lowest threshold without the containment rule and apply
    // both per threshold (at_score_threshold gives detect()'s output at each).
    const bool sweep = !o.curve_out.empty() && options.max_inside_fraction < 1.0;
    if (sweep) options.max_inside_fraction = 1.0;
    auto raw = (*detector)->detect(image, options);
    if (!raw.ok()) return fail("frame " + std::to_string(frame) + ": " + raw.status().message());
    std::vector<ImageDetection> dets_v =
        sweep ? detect::at_score_threshold(*raw, o.detect.score_threshold, o.detect.max_inside_fraction) : *raw;
    detect_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::vector<ImageDetection>* dets = &dets_v;
    ++processed;
    for (const auto& d : *dets) {
      eval::MotRecord r;
      r.frame = frame;
      r.bb_left = d.left_px;
      r.bb_top = d.top_px;
      r.bb_width = d.width_px;
      r.bb_height = d.height_px;
      r.confidence = d.score;
      records.push_back(r);
    }
    if (eval_frames.count(frame)) {
      const auto it = truth.find(frame);
      evaluated.push_back({*dets, it == truth.end() ? std::vector<detect::TruthBox>{} : it->second});
      if (sweep) raw_evaluated.push_back({*raw, evaluated.back().truth});
    }
  }
  if (!error.empty()) return fail(error);
  if (processed == 0) return fail("no frames processed (is --frames beyond the end of the input?)");
  if (wanted && processed < static_cast<long>(wanted->size())) {
    std::cerr << "surround-detect: " << wanted->size() - processed << " listed frame(s) are beyond the input's "
              << frame - 1 << " frames\n";
  }

  if (!o.mot_out.empty()) {
    if (const Status st = eval::write_motchallenge_file(o.mot_out, records); !st.ok()) return fail(st.message());
  }
  std::printf("frames %ld  detections %zu  mean detect time %.1f ms/frame\n", processed, records.size(),
              1e3 * detect_seconds / processed);

  if (!o.gt.empty()) {
    if (evaluated.size() < eval_frames.size()) {
      std::cerr << "surround-detect: " << eval_frames.size() - evaluated.size()
                << " annotated frame(s) were not processed and are left out of the metrics\n";
    }
    const detect::DetectionCounts c = detect::count_frames(evaluated, o.detect.score_threshold);
    std::printf("annotated frames %ld  vehicles %ld  TP %ld  FP %ld  ignored (don't care) %ld\n", c.frames, c.vehicles,
                c.true_positives, c.false_positives, c.ignored);
    std::printf("TPR %.3f  FDR %.3f  FP/frame %.3f  TP/frame %.3f  FP/object %.3f\n", c.tpr(), c.fdr(),
                c.fp_per_frame(), c.tp_per_frame(), c.fp_per_object());
    if (!o.curve_out.empty()) {
      std::ofstream out(o.curve_out);
      if (!out) return fail("cannot write '" + o.curve_out + "'");
      out << "score_threshold,tpr,fdr,fp_per_frame,tp_per_frame,fp_per_object,tp,fp\n";
      const auto curve = raw_evaluated.empty()
                             ? detect::detection_curve(evaluated)
                             : detect::detection_curve(raw_evaluated, 0.5, o.detect.max_inside_fraction);
      for (const auto& p : curve) {
        const auto& k = p.counts;
        out << p.score_threshold << ',' << k.tpr() << ',' << k.fdr() << ',' << k.fp_per_frame() << ','
            << k.tp_per_frame() << ',' << k.fp_per_object() << ',' << k.true_positives << ',' << k.false_positives
            << '\n';
      }
      if (!out) return fail("cannot write '" + o.curve_out + "'");
    }
  }
  return 0;
}
