// surround-train-hog: trains the HOG + linear SVM vehicle detector (Table 4.4) with a hard-negative
// mining round, fits Platt's sigmoid (Eq. 4.4) on a held-out split and writes a model file that
// load_detector() reads. Progress goes to stderr; the same flags and --seed give the same model.
//
//   surround-train-hog --data ../shared/data --out models/hog_svm_vehicle.yml
//   surround-train-hog --synthetic-drives /tmp/train --window 32x24 --cell-size 4 --out models/hog_svm_synthetic.yml
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <numeric>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "surround/detect/hog_svm_detector.hpp"
#include "surround/drive/drive.hpp"
#include "surround/detect/platt.hpp"
#include "surround/detect/training_samples.hpp"
#include "surround/detect/view_clusters.hpp"

namespace fs = std::filesystem;
using namespace surround;
using namespace surround::detect;

namespace {

constexpr const char* kUsage =
    "usage: surround-train-hog --out MODEL.yml [--data DIR] [options]\n"
    "\n"
    "Trains HOG (96x72 window, 8x8 cells, 4 orientations) + a linear SVM on labelled crops, mines hard\n"
    "negatives on the vehicle-free parts of training video frames, fits Platt's sigmoid on the held-out\n"
    "split and writes the model. Data (paths relative to --data, default $SURROUND_DATA or ../shared/data):\n"
    "  vehicles-64/vehicles (+1), vehicles-64/non-vehicles (-1), uiuc-cars/TrainImages/neg-* (-1),\n"
    "  mining clips: udacity-clips/project_video_shadow.mp4 with gt/shadow and test_small1.mp4 with\n"
    "  gt/small1; only frames NOT in gt/*/frames.txt and at least --mining-gap frames away from them are\n"
    "  used (their vehicle boxes interpolated between annotated frames, grown by --mining-margin).\n"
    "Options:\n"
    "  --data DIR             data root\n"
    "  --no-mining-clips      train on the crops only (no udacity frames at all)\n"
    "  --block-size N         split unit: N consecutive file numbers of a folder, default 100\n"
    "  --validation-every K   every K-th unit (sorted) is held out for Platt and metrics, default 5\n"
    "  --c C                  SVM cost, default 1\n"
    "  --positive-weight W    extra cost factor of positives, default 1\n"
    "  --no-flip              do not add mirrored positives\n"
    "  --truncate-share F     share of training positives also added cut by an image edge (10-35 % of\n"
    "                         the width replaced by the edge column, as the scan pads), default 0.25\n"
    "  --occlude-share F      share of training positives also added with the bottom 15-35 % of the\n"
    "                         rows hidden by a flat band (vehicles behind a barrier), default 0\n"
    "  --lowres-share F       share of training positives also added at low resolution: shrunk to\n"
    "                         40-60 % of their size and enlarged back (bilinear), as the scan's upsampled\n"
    "                         levels see a vehicle 38-58 px wide at the 96 px window, default 0\n"
    "  --mining-rounds N      hard-negative rounds, default 3\n"
    "  --mining-step N        every N-th clip frame is a mining frame, default 1\n"
    "  --mining-gap G         mining frames are >= G frames from any annotated frame, default 3\n"
    "  --mining-margin PX     [px] growth of the vehicle boxes before the overlap test, default 16\n"
    "  --mining-horizon ROW   [px] mine rows >= ROW of the 1280x720 frames, default 360\n"
    "  --mining-per-frame N   background false positives kept per frame and round, default 60\n"
    "  --parts-per-frame N    false positives on parts of vehicles (0 < IoU < 0.3) kept per frame and\n"
    "                         round, default 60\n"
    "  --random-per-frame N   random vehicle-free windows per mining frame, default 30\n"
    "  --mining-upsample-rows A:B  also scan rows [A, B) of the mining frames with windows narrower\n"
    "                         than the model's (DetectOptions::upsample_region, down to\n"
    "                         --mining-min-width) and mine those that fall on parts of vehicles\n"
    "                         (0 < IoU < --mining-max-iou; never background: small vehicles the\n"
    "                         interpolated boxes miss must not become negatives); default: off\n"
    "  --mining-min-width PX  [px] narrowest upsampled window, default 40\n"
    "  --small-parts-per-frame N  upsampled part-of-vehicle false positives kept per frame and round,\n"
    "                         default 60\n"
    "  --mining-max-iou F     a scanned window is a false positive when its box overlaps every vehicle\n"
    "                         box by IoU < F, (0, 0.5], default 0.3 (0.5 = every window the IoU > 0.5\n"
    "                         evaluation would count as a false positive)\n"
    "  --mining-exclude X0:Y0:X1:Y1  no negative (random or mined) from a window whose centre lies in\n"
    "                         this rectangle of the mining frames [px] (e.g. the oncoming carriageway,\n"
    "                         where the boxes interpolated between annotated frames miss the fast small\n"
    "                         oncoming cars, which would then become negatives); default: none\n"
    "  --no-box-calibration   keep the detection box = the window\n"
    "  --mining-max-width PX  [px] hard negatives only from scanned windows at most PX wide (a small\n"
    "                         model used only below the big model's width), default 0 = no limit\n"
    "  --box-fit-max-height PX  fit the box calibration only on vehicles less than PX [px] tall (e.g. 40\n"
    "                         for a small-window model meant for distant vehicles), default 0 = all\n"
    "  --components K         view mixture: k-means (seeded) on the HOG of the training positives\n"
    "                         (crops and their mirrored copies) into K clusters, every positive to\n"
    "                         its nearest centre; one linear SVM per cluster against all negatives,\n"
    "                         hard negatives mined with the mixture (a window's score = max of the\n"
    "                         components' probabilities), one Platt sigmoid per component on its\n"
    "                         cluster's held-out positives and all held-out negatives; writes a\n"
    "                         format_version 2 file. Default 1 = one linear model (version 1)\n"
    "  --contact-sheet PNG    with --components > 1: a PNG of 12 training crops per cluster\n"
    "  --component-platt-on-all  with --components > 1: fit every component's Platt sigmoid on all\n"
    "                         held-out positives (not only its cluster's) and all held-out negatives\n"
    "  --extra-positives VIDEO:GT  more positives (repeatable): the flag-1 boxes of the annotated frames\n"
    "                         of a MOTChallenge-17 file GT ('frame,id,left,top,width,height,flag,...') on\n"
    "                         VIDEO (a relative path is tried as given, then under --data), cut with\n"
    "                         positive_window() (centred, the window's aspect ratio), boxes at least\n"
    "                         --extra-min-height tall and away from the image edges; all on the training\n"
    "                         side (hold other frames out in a second file, never given here); each is\n"
    "                         also mirrored, and both get --extra-copies jittered copies; default: none\n"
    "  --extra-min-height PX  [px] shortest extra positive box, default 16\n"
    "  --extra-edge-cut       with --extra-positives: also the boxes cut by the left or right image edge\n"
    "                         (their window is filled past the edge with the edge pixels, as the scan\n"
    "                         pads); default: such boxes are left out\n"
    "  --extra-box-in-window L:T:W  cut each extra positive with the window that holds its box at\n"
    "                         left L, top T and width W (shares of the window, as a box calibration;\n"
    "                         the window's height from its aspect ratio), e.g. -0.10:0.01:1.06 frames\n"
    "                         them as the small model's box calibration does; default: centred\n"
    "  --extra-every-frame    with --extra-positives: also every frame between two annotated frames of\n"
    "                         the file, with the boxes of the ids annotated in both interpolated\n"
    "                         linearly (flag 1 in both); default: the annotated frames only\n"
    "  --extra-copies N       jittered copies of every extra positive and of its mirror (window shifted\n"
    "                         by up to 6 % of its size, scaled by 0.94-1.06), default 8\n"
    "  --uiuc-side-parts      more positives: near side views cut by the image edge, from the 550\n"
    "                         uiuc-cars/TrainImages/pos-* side views: each image's left end and (mirrored)\n"
    "                         right end in a window of the image's height, the columns past a random\n"
    "                         55-100 % of its width repeated (side_part_crop()), and their mirrors; all on\n"
    "                         the training side; default: off\n"
    "  --seed S               default 1\n"
    "Synthetic drives (instead of every real set above; --data is then not needed):\n"
    "  --synthetic-drives DIR[,DIR...]  drives written by surround-sim (a drive directory, or a folder of\n"
    "                         them); positives = ground-truth image boxes, random and mined negatives =\n"
    "                         windows of the same frames away from every vehicle box; every\n"
    "                         --validation-every-th drive (sorted by path) is held out for Platt\n"
    "  --synthetic-frame-step N  every N-th camera frame gives positives and random negatives, default 5\n"
    "  --synthetic-mining-step N every N-th camera frame is kept for mining and box calibration, default 25\n"
    "  --min-visible F        positives need a visible fraction >= F, default 0.7\n"
    "  --min-height PX        positives need a box height >= PX [px], default 24\n"
    "  --context F            positive window grown by F of its size on every side, default 0\n"
    "                         (mining on synthetic drives searches the whole image unless --mining-horizon)\n"
    "HOG (the model file stores them):\n"
    "  --window WxH           window [px], multiples of --cell-size, default 96x72\n"
    "  --cell-size PX         default 8\n"
    "  --orientation-bins N   default 4\n"
    "  --help                 this text\n";

int fail(const std::string& m) {
  std::cerr << "surround-train-hog: " << m << "\n";
  return 2;
}

struct Options {
  std::string data, out;
  bool mining_clips = true, flip = true, box_calibration = true;
  int block_size = 100, validation_every = 5, mining_rounds = 3, mining_step = 1, mining_gap = 3;
  int mining_per_frame = 60, parts_per_frame = 60, random_per_frame = 30, mining_horizon = 360;
  double c = 1.0, positive_weight = 1.0, mining_margin = 16, truncate_share = 0.25;
  unsigned seed = 1;
  bool mining_horizon_given = false;
  double mining_max_iou = 0.3;
  double occlude_share = 0.0;  // share of positives also added with the bottom hidden
  double lowres_share = 0.0;   // share of positives also added shrunk and enlarged back
  int mining_up_top = 0, mining_up_bottom = 0;  // [px] rows of the upsampled mining band; empty = off
  int mining_min_width = 40;                    // [px]
  int box_fit_max_height = 0;                   // [px] box calibration on vehicles shorter than this; 0 = all
  int mining_max_width = 0;                     // [px] widest window scanned for hard negatives; 0 = no limit
  int small_parts_per_frame = 60;
  int components = 1;         // view mixture components (1 = one linear model)
  std::string contact_sheet;  // PNG of crops per cluster (components > 1); empty = none
  bool component_platt_on_all = false;  // components' Platt on every held-out positive, not their cluster's
  std::vector<std::string> synthetic_drives;  // empty = the real data sets
  std::vector<std::pair<std::string, std::string>> extra_positives;  // (video, MOT gt) pairs
  double extra_min_height_px = 16.0;  // [px]
  int extra_copies = 8;               // jittered copies of every extra positive
  bool extra_every_frame = false;     // also the frames between annotated ones (interpolated boxes)
  bool uiuc_side_parts = false;       // side views cut by the image edge from uiuc-cars positives
  bool extra_edge_cut = false;        // extra positives may be boxes cut by the left/right image edge
  cv::Rect2d mining_exclude;          // [px] no negative centred here; empty = none
  std::optional<BoxCalibration> extra_box_in_window;  // box inside the window (width, height unused: aspect)
  int synthetic_frame_step = 5, synthetic_mining_step = 25;
  double min_visible = 0.7, min_height_px = 24.0, context = 0.0;
  HogParams hog;
};

std::vector<std::string> split_commas(const std::string& v) {
  std::vector<std::string> out;
  std::stringstream ss(v);
  for (std::string item; std::getline(ss, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

std::optional<int> parse_args(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    }
    if (a == "--no-mining-clips") { o.mining_clips = false; continue; }
    if (a == "--no-flip") { o.flip = false; continue; }
    if (a == "--no-box-calibration") { o.box_calibration = false; continue; }
    if (a == "--component-platt-on-all") { o.component_platt_on_all = true; continue; }
    if (a == "--extra-every-frame") { o.extra_every_frame = true; continue; }
    if (a == "--uiuc-side-parts") { o.uiuc_side_parts = true; continue; }
    if (a == "--extra-edge-cut") { o.extra_edge_cut = true; continue; }
    if (i + 1 >= argc) return fail("unknown flag or missing value for '" + a + "' (see --help)");
    const std::string v = argv[++i];
    char* end = nullptr;
    const double num = std::strtod(v.c_str(), &end);
    const bool is_num = !v.empty() && end == v.c_str() + v.size() && std::isfinite(num);
    auto integer = [&](int& out, int lo, int hi) {
      if (!is_num || num != std::floor(num) || num < lo || num > hi) {
        return fail(a + ": '" + v + "' must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      }
      out = static_cast<int>(num);
      return -1;
    };
    int r = -1;
    if (a == "--data") o.data = v;
    else if (a == "--out") o.out = v;
    else if (a == "--block-size") r = integer(o.block_size, 1, 100000);
    else if (a == "--validation-every") r = integer(o.validation_every, 2, 1000);
    else if (a == "--mining-rounds") r = integer(o.mining_rounds, 0, 10);
    else if (a == "--mining-step") r = integer(o.mining_step, 1, 1000);
    else if (a == "--mining-gap") r = integer(o.mining_gap, 1, 1000);
    else if (a == "--mining-per-frame") r = integer(o.mining_per_frame, 0, 10000);
    else if (a == "--parts-per-frame") r = integer(o.parts_per_frame, 0, 10000);
    else if (a == "--random-per-frame") r = integer(o.random_per_frame, 0, 10000);
    else if (a == "--mining-horizon") { r = integer(o.mining_horizon, 0, 100000); o.mining_horizon_given = true; }
    else if (a == "--synthetic-drives") { o.synthetic_drives = split_commas(v); if (o.synthetic_drives.empty()) return fail("--synthetic-drives needs at least one directory"); }
    else if (a == "--synthetic-frame-step") r = integer(o.synthetic_frame_step, 1, 100000);
    else if (a == "--synthetic-mining-step") r = integer(o.synthetic_mining_step, 1, 100000);
    else if (a == "--min-visible") { if (!is_num || num < 0 || num > 1) return fail("--min-visible must be in [0, 1]"); o.min_visible = num; }
    else if (a == "--min-height") { if (!is_num || num < 1) return fail("--min-height must be >= 1 px"); o.min_height_px = num; }
    else if (a == "--mining-max-iou") { if (!is_num || num <= 0 || num > 0.5) return fail("--mining-max-iou must be in (0, 0.5]"); o.mining_max_iou = num; }
    else if (a == "--context") { if (!is_num || num < 0 || num >= 1) return fail("--context must be in [0, 1)"); o.context = num; }
    else if (a == "--cell-size") r = integer(o.hog.cell_size_px, 2, 64);
    else if (a == "--orientation-bins") r = integer(o.hog.orientation_bins, 2, 18);
    else if (a == "--window") {
      int w = 0, h = 0;
      char x = 0, rest = 0;
      if (std::sscanf(v.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X') || w < 1 || h < 1) {
        return fail("--window: '" + v + "' must be WIDTHxHEIGHT in pixels, e.g. 32x24");
      }
      o.hog.window_px = {w, h};
    }
    else if (a == "--seed") { int s = 0; r = integer(s, 0, 1 << 30); o.seed = static_cast<unsigned>(s); }
    else if (a == "--c") { if (!is_num || num <= 0) return fail("--c must be > 0"); o.c = num; }
    else if (a == "--positive-weight") { if (!is_num || num <= 0) return fail("--positive-weight must be > 0"); o.positive_weight = num; }
    else if (a == "--truncate-share") { if (!is_num || num < 0 || num > 1) return fail("--truncate-share must be in [0, 1]"); o.truncate_share = num; }
    else if (a == "--mining-upsample-rows") {
      const auto colon = v.find(':');
      char* e1 = nullptr;
      char* e2 = nullptr;
      const long top = colon == std::string::npos ? -1 : std::strtol(v.c_str(), &e1, 10);
      const long bottom = colon == std::string::npos ? -1 : std::strtol(v.c_str() + colon + 1, &e2, 10);
      if (colon == std::string::npos || e1 != v.c_str() + colon || e2 != v.c_str() + v.size() || top < 0 ||
          bottom <= top || bottom > 100000) {
        return fail("--mining-upsample-rows: '" + v + "' must be A:B with 0 <= A < B (rows [px])");
      }
      o.mining_up_top = static_cast<int>(top);
      o.mining_up_bottom = static_cast<int>(bottom);
    }
    else if (a == "--mining-min-width") r = integer(o.mining_min_width, 24, 10000);
    else if (a == "--mining-max-width") r = integer(o.mining_max_width, 0, 100000);
    else if (a == "--box-fit-max-height") r = integer(o.box_fit_max_height, 0, 100000);
    else if (a == "--small-parts-per-frame") r = integer(o.small_parts_per_frame, 0, 10000);
    else if (a == "--components") r = integer(o.components, 1, 8);
    else if (a == "--contact-sheet") o.contact_sheet = v;
    else if (a == "--extra-positives") {
      const auto colon = v.rfind(':');
      if (colon == std::string::npos || colon == 0 || colon + 1 == v.size()) {
        return fail("--extra-positives: '" + v + "' must be VIDEO:GT (a video and its MOTChallenge-17 boxes)");
      }
      o.extra_positives.emplace_back(v.substr(0, colon), v.substr(colon + 1));
    }
    else if (a == "--extra-min-height") { if (!is_num || num < 8) return fail("--extra-min-height must be >= 8 px"); o.extra_min_height_px = num; }
    else if (a == "--extra-copies") r = integer(o.extra_copies, 0, 100);
    else if (a == "--mining-exclude") {
      double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
      char rest = 0;
      if (std::sscanf(v.c_str(), "%lf:%lf:%lf:%lf%c", &x0, &y0, &x1, &y1, &rest) != 4 || !(x1 > x0) || !(y1 > y0) || x0 < 0 || y0 < 0) {
        return fail("--mining-exclude: '" + v + "' must be X0:Y0:X1:Y1 with 0 <= X0 < X1 and 0 <= Y0 < Y1 [px]");
      }
      o.mining_exclude = cv::Rect2d(x0, y0, x1 - x0, y1 - y0);
    }
    else if (a == "--extra-box-in-window") {
      double l = 0, t = 0, w = 0;
      char rest = 0;
      if (std::sscanf(v.c_str(), "%lf:%lf:%lf%c", &l, &t, &w, &rest) != 3 || !std::isfinite(l) || !std::isfinite(t) ||
          !(w > 0.2 && w < 5) || std::abs(l) > 1 || std::abs(t) > 1) {
        return fail("--extra-box-in-window: '" + v + "' must be L:T:W with |L|, |T| <= 1 and W in (0.2, 5) (shares of the window)");
      }
      o.extra_box_in_window = BoxCalibration{l, t, w, 1.0};
    }
    else if (a == "--lowres-share") { if (!is_num || num < 0 || num > 1) return fail("--lowres-share must be in [0, 1]"); o.lowres_share = num; }
    else if (a == "--occlude-share") { if (!is_num || num < 0 || num > 1) return fail("--occlude-share must be in [0, 1]"); o.occlude_share = num; }
    else if (a == "--mining-margin") { if (!is_num || num < 0) return fail("--mining-margin must be >= 0"); o.mining_margin = num; }
    else return fail("unknown flag '" + a + "' (see --help)");
    if (r >= 0) return r;
  }
  if (o.out.empty()) return fail("--out MODEL.yml is required (see --help)");
  if (!o.contact_sheet.empty() && o.components < 2) return fail("--contact-sheet needs --components >= 2");
  if (o.component_platt_on_all && o.components < 2) return fail("--component-platt-on-all needs --components >= 2");
  if (const Status st = validate(o.hog); !st.ok()) return fail("--window/--cell-size/--orientation-bins: " + st.message());
  if (o.mining_max_width > 0 && o.mining_max_width < o.hog.window_px.width) {
    return fail("--mining-max-width " + std::to_string(o.mining_max_width) + " is narrower than the " +
                std::to_string(o.hog.window_px.width) + " px window: it must be 0 (no limit) or >= the window width");
  }
  if (o.extra_every_frame && o.extra_positives.empty()) return fail("--extra-every-frame needs --extra-positives");
  if (o.extra_edge_cut && o.extra_positives.empty()) return fail("--extra-edge-cut needs --extra-positives");
  if (o.uiuc_side_parts && !o.synthetic_drives.empty()) return fail("--uiuc-side-parts needs the real data sets (not --synthetic-drives)");
  if (!o.synthetic_drives.empty() && !o.extra_positives.empty()) return fail("--extra-positives needs the real data sets (not --synthetic-drives)");
  if (!o.synthetic_drives.empty()) {
    if (!o.mining_horizon_given) o.mining_horizon = 0;  // rendered vehicles reach above the horizon: whole image
    return std::nullopt;
  }
  if (o.data.empty()) {
    const char* env = std::getenv("SURROUND_DATA");
    o.data = env ? env : "../shared/data";
  }
  if (!fs::is_directory(o.data)) return fail("no data folder '" + o.data + "' (give --data DIR or set SURROUND_DATA)");
  return std::nullopt;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Descriptors of crops (rows of a CV_32F matrix), in parallel, deterministic.
cv::Mat descriptors(const std::vector<const cv::Mat*>& crops, const HogParams& hog) {
  const int d = hog_descriptor_size(hog);
  cv::Mat x(static_cast<int>(crops.size()), d, CV_32F);
  cv::parallel_for_(cv::Range(0, static_cast<int>(crops.size())), [&](const cv::Range& r) {
    for (int i = r.start; i < r.end; ++i) {
      auto v = hog_descriptor(*crops[static_cast<std::size_t>(i)], hog);
      if (v.ok()) std::copy(v->begin(), v->end(), x.ptr<float>(i));
      else x.row(i).setTo(0);
    }
  });
  return x;
}

struct Clip {
  std::string video;
  Annotations annotations;
  std::vector<int> train_frames, validation_frames;  // mining frames
  int frame_count = 0;
};

// One frame of a clip kept in memory for mining (grey is enough for HOG; BGR for the crops).
struct MiningFrame {
  const Clip* clip;
  int frame;
  bool validation;
  cv::Mat image;
  std::vector<AnnotatedBox> boxes;  // interpolated vehicle boxes
};

struct Dataset {
  std::vector<cv::Mat> crops;
  std::vector<int> labels;
  std::vector<std::string> kinds;  // "crop", "flip", "random", "mined" (for the summary)
  std::vector<std::string> groups; // source folder of a labelled crop ("" otherwise; view-cluster summary)
};

void add(Dataset& d, cv::Mat crop, int label, const std::string& kind, const std::string& group = "") {
  d.crops.push_back(std::move(crop));
  d.labels.push_back(label);
  d.kinds.push_back(kind);
  d.groups.push_back(group);
}

// The window's pixels; parts outside the image are filled with the edge pixels, as the scan does.
cv::Mat crop_window(const cv::Mat& image, const cv::Rect2d& w) {
  const cv::Rect r(cvRound(w.x), cvRound(w.y), cvRound(w.width), cvRound(w.height));
  const cv::Rect inside = r & cv::Rect(0, 0, image.cols, image.rows);
  if (inside.area() == 0) return {};
  cv::Mat out;
  cv::copyMakeBorder(image(inside), out, inside.y - r.y, r.y + r.height - inside.y - inside.height, inside.x - r.x,
                     r.x + r.width - inside.x - inside.width, cv::BORDER_REPLICATE);
  return out;
}

double iou(const cv::Rect2d& a, const cv::Rect2d& b) {
  const double inter = (a & b).area();
  return inter > 0 ? inter / (a.area() + b.area() - inter) : 0.0;
}

// Windows of the model's scan on a mining frame whose detection box overlaps every vehicle box by
// IoU < --mining-max-iou (0.3): the false positives, on the background and on parts of vehicles.
std::vector<ScoredWindow> false_positives(const HogSvmModel& m, const MiningFrame& f, const Options& o) {
  DetectOptions opt;
  opt.search_region = below_horizon(o.mining_horizon, f.image.size());
  opt.scale_factor = 1.15;
  opt.max_width_px = o.mining_max_width;
  if (o.mining_up_bottom > o.mining_up_top) {
    opt.upsample_region = cv::Rect(0, o.mining_up_top, f.image.cols, o.mining_up_bottom - o.mining_up_top);
    opt.min_width_px = o.mining_min_width;
  }
  const double p_floor = m.platt.probability(-1.0);  // decision value >= -1: inside the margin
  auto windows = scan_windows(m, f.image, opt, std::min(p_floor, 0.5));
  std::vector<ScoredWindow> background, parts, small_parts;
  if (!windows.ok()) return {};
  for (const auto& w : *windows) {
    if (o.mining_exclude.area() > 0 && o.mining_exclude.contains((w.window_px.tl() + w.window_px.br()) * 0.5)) continue;
    const cv::Rect2d box = calibrated_box(w.window_px, m.box, f.image.size());
    double best = 0;
    for (const auto& b : f.boxes) best = std::max(best, iou(box, b.box_px));
    if (best >= o.mining_max_iou) continue;
    const bool upsampled = w.window_px.width < m.hog.window_px.width - 1e-6;
    if (upsampled) {
      if (best > 0) small_parts.push_back(w);  // never background at these sizes (see --help)
    } else {
      (best > 0 ? parts : background).push_back(w);
    }
  }
  // Best first, spread (no two kept windows overlap by IoU > 0.5), a quota for each kind.
  auto pick = [](std::vector<ScoredWindow> v, int keep) {
    std::stable_sort(v.begin(), v.end(), [](const ScoredWindow& a, const ScoredWindow& b) { return a.decision_value > b.decision_value; });
    std::vector<ScoredWindow> kept;
    for (const auto& w : v) {
      if (static_cast<int>(kept.size()) >= keep) break;
      const bool dup = std::any_of(kept.begin(), kept.end(), [&](const ScoredWindow& k) { return iou(w.window_px, k.window_px) > 0.5; });
      if (!dup) kept.push_back(w);
    }
    return kept;
  };
  std::vector<ScoredWindow> out = pick(std::move(background), o.mining_per_frame);
  const auto p = pick(std::move(parts), o.parts_per_frame);
  out.insert(out.end(), p.begin(), p.end());
  const auto sp = pick(std::move(small_parts), o.small_parts_per_frame);
  out.insert(out.end(), sp.begin(), sp.end());
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Box calibration: the median offset/size of the interpolated vehicle boxes relative to the window
// that detects them best (IoU > 0.3 with the current calibration), on the training mining frames
// (never on annotated frames). Keeps the current calibration with fewer than 5 matches.
BoxCalibration fit_box_calibration(const HogSvmModel& model, const std::vector<MiningFrame>& frames, const Options& o,
                                   bool verbose) {
  std::vector<double> dl, dt, dw, dh;
  for (const auto& f : frames) {
    if (f.validation) continue;
    DetectOptions opt;
    opt.search_region = below_horizon(o.mining_horizon, f.image.size());
    auto windows = scan_windows(model, f.image, opt, 0.5);
    if (!windows.ok()) continue;
    for (const auto& b : f.boxes) {
      // The window cannot fit smaller ones (40 px for the 72 px tall window).
      if (!b.must_detect || b.box_px.height < 40.0 * model.hog.window_px.height / 72.0) continue;
      if (o.box_fit_max_height > 0 && b.box_px.height >= o.box_fit_max_height) continue;
      if (b.box_px.x <= 1 || b.box_px.x + b.box_px.width >= f.image.cols - 1) continue;  // cut by the edge
      double best = 0.3;
      const ScoredWindow* match = nullptr;
      for (const auto& w : *windows) {
        const double v = iou(calibrated_box(w.window_px, model.box, f.image.size()), b.box_px);
        if (v > best) { best = v; match = &w; }
      }
      if (!match) continue;
      const cv::Rect2d& w = match->window_px;
      dl.push_back((b.box_px.x - w.x) / w.width);
      dt.push_back((b.box_px.y - w.y) / w.height);
      dw.push_back(b.box_px.width / w.width);
      dh.push_back(b.box_px.height / w.height);
    }
  }
  if (dl.size() < 5) {
    if (verbose) std::cerr << "box calibration: only " << dl.size() << " matched vehicles, keeping the current one\n";
    return model.box;
  }
  const BoxCalibration c{median(dl), median(dt), median(dw), median(dh)};
  if (verbose) {
    std::cerr << "box calibration from " << dl.size() << " matched vehicles: left " << c.left << ", top " << c.top
              << ", width " << c.width << ", height " << c.height << " (of the window)\n";
  }
  return c;
}

// Vehicles cut by the left or right image edge: the scan repeats the edge pixels there. Adds a
// share of the training positives with 10-35 % of their width replaced by the edge column.
void add_truncated_positives(Dataset& train, const Options& o) {
  std::mt19937 rng(o.seed + 101);
  std::uniform_real_distribution<double> u(0.0, 1.0), cut(0.10, 0.35);
  const std::size_t n = train.crops.size();
  long added = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (train.labels[i] != 1 || u(rng) >= o.truncate_share) continue;
    cv::Mat t = train.crops[i].clone();
    const int k = std::max(1, static_cast<int>(cut(rng) * t.cols));
    const bool right = u(rng) < 0.5;
    const int keep_col = right ? t.cols - k - 1 : k;
    for (int x = 0; x < k; ++x) t.col(keep_col).copyTo(t.col(right ? t.cols - 1 - x : x));
    add(train, t, 1, "truncated");
    ++added;
  }
  std::cerr << "positives cut by an image edge: " << added << "\n";
}

// Near side views cut by the left or right image edge (the car beside the ego car that the
// positive sets lack): two side_part_crop()s of every uiuc-cars side-view positive (its left end and
// its mirrored right end, cut at a random 55-100 % of the window) and their mirrors. Drawn after the
// other augmentations from their own stream, so those are unchanged with or without it.
Status add_side_part_positives(Dataset& train, const Options& o, const fs::path& data) {
  if (!o.uiuc_side_parts) return {};
  FolderOptions pos_only;
  pos_only.name_prefix = "pos-";
  auto side = load_image_folder((data / "uiuc-cars" / "TrainImages").string(), 1, pos_only);
  if (!side.ok()) return Status(side.status().code(), "--uiuc-side-parts: " + side.status().message());
  std::mt19937 rng(o.seed + 505);
  std::uniform_real_distribution<double> cut(0.55, 1.0);
  long n = 0;
  for (const LabelledCrop& lc : *side) {
    for (const bool right_end : {false, true}) {
      cv::Mat crop = side_part_crop(lc.image, o.hog.window_px, right_end, cut(rng));
      if (crop.empty()) continue;
      add(train, crop, 1, "side-part", "uiuc-pos");
      ++n;
      if (o.flip) {
        cv::Mat flipped;
        cv::flip(crop, flipped, 1);
        add(train, flipped, 1, "side-part", "uiuc-pos");
        ++n;
      }
    }
  }
  std::cerr << "side views cut by an image edge (uiuc-cars positives): " << n << " crops\n";
  if (n == 0) return failed_precondition("--uiuc-side-parts: no uiuc-cars/TrainImages/pos-* image gave a crop");
  return {};
}

// Vehicles whose lower part is hidden (oncoming cars behind the median barrier, a car behind the
// bonnet of another): adds a share of the training positives with the bottom 15-35 % of the rows
// replaced by one flat band of the hidden part's mean colour. Off (no random draw) at share 0.
void add_bottom_occluded_positives(Dataset& train, const Options& o) {
  if (o.occlude_share <= 0) return;
  std::mt19937 rng(o.seed + 202);
  std::uniform_real_distribution<double> u(0.0, 1.0), cut(0.15, 0.35);
  const std::size_t n = train.crops.size();
  long added = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (train.labels[i] != 1 || u(rng) >= o.occlude_share) continue;
    cv::Mat t = train.crops[i].clone();
    const int k = std::max(1, static_cast<int>(cut(rng) * t.rows));
    cv::Mat band = t.rowRange(t.rows - k, t.rows);
    band.setTo(cv::mean(band));
    add(train, t, 1, "occluded");
    ++added;
  }
  std::cerr << "positives with the bottom hidden: " << added << "\n";
}

// Small vehicles found on the scan's upsampled levels (DetectOptions::upsample_region) are blurred
// enlargements of a few pixels: adds a share of the training positives (after the edge-cut and
// bottom-hidden ones, so those are drawn from too) shrunk to 40-60 % of their size (INTER_AREA)
// and enlarged back (INTER_LINEAR, as the scan). Off (no random draw) at share 0.
void add_low_resolution_positives(Dataset& train, const Options& o) {
  if (o.lowres_share <= 0) return;
  std::mt19937 rng(o.seed + 303);
  std::uniform_real_distribution<double> u(0.0, 1.0), shrink(0.40, 0.60);
  const std::size_t n = train.crops.size();
  long added = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (train.labels[i] != 1 || u(rng) >= o.lowres_share) continue;
    const cv::Mat& c = train.crops[i];
    const double f = shrink(rng);
    cv::Mat small, back;
    cv::resize(c, small, cv::Size(std::max(8, static_cast<int>(c.cols * f)), std::max(8, static_cast<int>(c.rows * f))), 0, 0,
               cv::INTER_AREA);
    cv::resize(small, back, c.size(), 0, 0, cv::INTER_LINEAR);
    add(train, back, 1, "low-resolution");
    ++added;
  }
  std::cerr << "low-resolution positives: " << added << "\n";
}

// --extra-positives: the flag-1 boxes of the annotated frames of each (video, MOT file) pair, cut
// with positive_window() at the model's aspect ratio, each also mirrored, and both with
// --extra-copies jittered windows (shift up to 6 % of the window, scale 0.94-1.06; own random
// stream, so the other augmentations draw as without this flag). All go to the training side.
Status add_extra_positives(Dataset& train, const Options& o, const fs::path& data) {
  std::mt19937 rng(o.seed + 404);
  std::uniform_real_distribution<double> shift(-0.06, 0.06), scale(0.94, 1.06);
  auto resolve = [&](const std::string& p) {
    if (fs::exists(p) || fs::path(p).is_absolute()) return fs::path(p);
    return data / p;
  };
  for (const auto& [video_arg, gt_arg] : o.extra_positives) {
    const fs::path video = resolve(video_arg), gt = resolve(gt_arg);
    if (!fs::is_regular_file(video)) return not_found("--extra-positives: no video '" + video_arg + "' (nor under --data)");
    if (!fs::is_regular_file(gt)) return not_found("--extra-positives: no box file '" + gt_arg + "' (nor under --data)");
    // Its annotated frames: a frames.txt beside the file when there is one, else the frames with lines.
    auto a = load_mot_annotations(gt.string());
    if (!a.ok()) return Status(a.status().code(), "--extra-positives: " + a.status().message());
    if (o.extra_every_frame) *a = with_interpolated_frames(*a);
    std::vector<int> frames;
    for (const auto& [f, boxes] : a->frames) frames.push_back(f);
    PositiveCropOptions pc;
    pc.window_px = o.hog.window_px;
    pc.min_height_px = o.extra_min_height_px;
    const std::string group = "extra:" + video.stem().string();
    long n = 0, boxes_seen = 0;
    const Status st = for_each_video_frame(video.string(), frames, [&](int frame, const cv::Mat& image) -> Status {
      const auto& boxes = a->frames.at(frame);
      boxes_seen += std::count_if(boxes.begin(), boxes.end(), [](const AnnotatedBox& b) { return b.must_detect; });
      for (const AnnotatedBox& b : boxes) {
        if (!b.must_detect || b.box_px.height < o.extra_min_height_px) continue;
        if (!(o.extra_edge_cut && cut_by_side_edge(b.box_px, image.size()))) {
          const auto kept = positive_crops(image, {b}, pc, video.string(), frame, group);
          if (kept.empty()) continue;  // cut by an image edge or its window leaves the image
        }
        cv::Rect2d w = positive_window(b.box_px, o.hog.window_px);
        if (o.extra_box_in_window) {
          const BoxCalibration& k = *o.extra_box_in_window;
          w = window_holding_box(b.box_px, o.hog.window_px, k.left, k.top, k.width);
        }
        for (int copy = 0; copy <= o.extra_copies; ++copy) {
          cv::Rect2d j = w;
          if (copy > 0) {
            const double s = scale(rng), dx = shift(rng) * w.width, dy = shift(rng) * w.height;
            j = cv::Rect2d(w.x + 0.5 * w.width * (1 - s) + dx, w.y + 0.5 * w.height * (1 - s) + dy, w.width * s, w.height * s);
          }
          cv::Mat crop = crop_window(image, j);
          if (crop.empty()) continue;
          add(train, crop, 1, copy == 0 ? "extra" : "extra-jitter", group);
          if (o.flip) {
            cv::Mat flipped;
            cv::flip(crop, flipped, 1);
            add(train, flipped, 1, copy == 0 ? "extra-flip" : "extra-jitter", group);
          }
          n += o.flip ? 2 : 1;
        }
      }
      return {};
    });
    if (!st.ok()) return Status(st.code(), "--extra-positives '" + video_arg + "': " + st.message());
    std::cerr << "extra positives from " << video.filename().string() << " (" << frames.size() << " frames, " << boxes_seen
              << " flag-1 boxes): " << n << " crops with mirrored and jittered copies\n";
    if (n == 0) return failed_precondition("--extra-positives '" + gt_arg + "': no box gave a positive (all shorter than --extra-min-height, cut by an edge, or flag 0)");
  }
  return {};
}

// The drives named by --synthetic-drives: each entry is a drive directory (holds drive.json) or a
// folder of them. Sorted by path, so the validation split does not depend on the listing order.
Result<std::vector<std::string>> synthetic_drive_dirs(const std::vector<std::string>& entries) {
  std::vector<std::string> dirs;
  for (const std::string& e : entries) {
    if (fs::is_regular_file(fs::path(e) / "drive.json")) {
      dirs.push_back(fs::path(e).lexically_normal().string());
      continue;
    }
    if (!fs::is_directory(e)) return not_found("--synthetic-drives: no directory '" + e + "'");
    const std::size_t before = dirs.size();
    for (const auto& sub : fs::directory_iterator(e)) {
      if (sub.is_directory() && fs::is_regular_file(sub.path() / "drive.json")) {
        dirs.push_back(sub.path().lexically_normal().string());
      }
    }
    if (dirs.size() == before) {
      return not_found("--synthetic-drives: '" + e + "' is neither a drive (no drive.json) nor a folder of drives");
    }
  }
  std::sort(dirs.begin(), dirs.end());
  dirs.erase(std::unique(dirs.begin(), dirs.end()), dirs.end());
  return dirs;
}

// Every vehicle box of a ground-truth frame (the negatives avoid them all); must_detect = fit to be
// a positive: visible fraction >= --min-visible and height >= --min-height.
std::vector<AnnotatedBox> truth_boxes(const drive::GroundTruthFrame& truth, const Options& o) {
  std::vector<AnnotatedBox> boxes;
  for (const drive::VehicleTruth& v : truth.vehicles) {
    if (!v.image_box) continue;
    const drive::ImageBoxTruth& b = *v.image_box;
    boxes.push_back({v.id, cv::Rect2d(b.left_px, b.top_px, b.width_px, b.height_px),
                     b.visible_fraction >= o.min_visible && b.height_px >= o.min_height_px});
  }
  return boxes;
}

// Positives, random negatives and mining frames from synthetic drives (replaces steps 1 and 2 of
// the real data). Every --validation-every-th drive goes to the held-out side as a whole.
Status load_synthetic(const Options& o, const HogParams& hog, Dataset& train, Dataset& validation,
                      std::vector<MiningFrame>& frames) {
  Result<std::vector<std::string>> dirs = synthetic_drive_dirs(o.synthetic_drives);
  if (!dirs.ok()) return dirs.status();
  PositiveCropOptions pos;
  pos.window_px = hog.window_px;
  pos.context = o.context;
  pos.min_height_px = o.min_height_px;
  std::mt19937 rng(o.seed);
  long n_pos_train = 0, n_pos_val = 0, n_random = 0, n_validation_drives = 0;
  for (std::size_t k = 0; k < dirs->size(); ++k) {
    const std::string& dir = (*dirs)[k];
    const bool held_out = static_cast<int>(k % o.validation_every) == 1 % o.validation_every;
    n_validation_drives += held_out;
    Result<drive::Drive> d = drive::read_drive(dir);
    if (!d.ok()) return d.status();
    if (d->ground_truth.empty() || d->camera_frames.empty()) {
      return failed_precondition("drive '" + dir + "' has no camera frames or no ground truth: not a synthetic drive?");
    }
    std::map<TimestampNs, const drive::GroundTruthFrame*> truth_at;
    for (const auto& t : d->ground_truth) truth_at[t.timestamp_ns] = &t;
    const std::string name = fs::path(dir).filename().string();
    Dataset& side = held_out ? validation : train;
    long boxes_seen = 0;
    for (std::size_t i = 0; i < d->camera_frames.size(); ++i) {
      const bool for_crops = i % static_cast<std::size_t>(o.synthetic_frame_step) == 0;
      const bool for_mining = o.mining_rounds > 0 && i % static_cast<std::size_t>(o.synthetic_mining_step) ==
                                                         static_cast<std::size_t>(o.synthetic_mining_step / 2);
      if (!for_crops && !for_mining) continue;
      const auto t = truth_at.find(d->camera_frames[i].timestamp_ns);
      if (t == truth_at.end()) continue;
      Result<cv::Mat> image = drive::load_camera_image(d->camera_frames[i]);
      if (!image.ok()) return image.status();
      const std::vector<AnnotatedBox> boxes = truth_boxes(*t->second, o);
      boxes_seen += static_cast<long>(boxes.size());
      const int frame = static_cast<int>(i) + 1;
      const cv::Rect region = below_horizon(o.mining_horizon, image->size());
      if (for_crops) {
        for (LabelledCrop& c : positive_crops(*image, boxes, pos, d->camera_frames[i].image_path, frame, name)) {
          if (!held_out && o.flip) {
            cv::Mat flipped;
            cv::flip(c.image, flipped, 1);
            add(side, flipped, 1, "flip");
          }
          add(side, c.image, 1, "crop");
          ++(held_out ? n_pos_val : n_pos_train);
        }
        NegativeWindowOptions nw;
        nw.window_px = hog.window_px;
        nw.min_scale = 1.0;
        nw.max_scale = std::max(4.0, 0.5 * image->cols / hog.window_px.width);
        nw.margin_px = o.mining_margin;
        nw.region_px = region;
        std::vector<cv::Rect> windows = vehicle_free_windows(image->size(), boxes, nw);
        std::shuffle(windows.begin(), windows.end(), rng);
        if (static_cast<int>(windows.size()) > o.random_per_frame) windows.resize(static_cast<std::size_t>(o.random_per_frame));
        for (const auto& r : windows) add(side, (*image)(r).clone(), -1, "random");
        n_random += static_cast<long>(windows.size());
      }
      if (for_mining) {
        cv::Mat grey;
        cv::cvtColor(*image, grey, cv::COLOR_BGR2GRAY);
        frames.push_back({nullptr, frame, held_out, grey, boxes});
      }
    }
    if (boxes_seen == 0) std::cerr << "warning: drive '" << dir << "' has no image boxes (written before they existed?)\n";
  }
  std::cerr << "synthetic drives: " << dirs->size() << " (" << n_validation_drives << " held out); positives "
            << n_pos_train << " train (+ as many mirrored), " << n_pos_val << " held out; random vehicle-free windows "
            << n_random << "; mining frames " << frames.size() << "\n";
  if (n_pos_train == 0) return failed_precondition("no positive crop in the training drives (check --min-visible/--min-height)");
  add_truncated_positives(train, o);
  add_bottom_occluded_positives(train, o);
  add_low_resolution_positives(train, o);
  return {};
}

// View clusters of the training positives (--components K > 1): k-means on the descriptors of the
// crops and their mirrored copies, then every positive row (edge-cut, bottom-hidden, low-resolution
// and later ones too) to its nearest centre; negatives are -1 (they train every component).
struct ViewClusters {
  cv::Mat centres;          // K rows of descriptors
  std::vector<int> of_row;  // cluster of every training row, -1 for negatives
};

Result<ViewClusters> cluster_positives(const cv::Mat& x, const Dataset& train, const Options& o) {
  std::vector<int> rows;
  for (std::size_t i = 0; i < train.labels.size(); ++i) {
    if (train.labels[i] == 1 && (train.kinds[i] == "crop" || train.kinds[i] == "flip")) rows.push_back(static_cast<int>(i));
  }
  cv::Mat xs(static_cast<int>(rows.size()), x.cols, CV_32F);
  for (std::size_t r = 0; r < rows.size(); ++r) x.row(rows[r]).copyTo(xs.row(static_cast<int>(r)));
  KMeansOptions ko;
  ko.k = o.components;
  ko.seed = o.seed;
  auto km = kmeans_cluster(xs, ko);
  if (!km.ok()) return km.status();
  ViewClusters v;
  v.centres = km->centres;
  v.of_row.assign(train.labels.size(), -1);
  std::vector<long> size(static_cast<std::size_t>(o.components), 0);
  std::vector<std::map<std::string, long>> groups(static_cast<std::size_t>(o.components));
  for (std::size_t i = 0; i < train.labels.size(); ++i) {
    if (train.labels[i] != 1) continue;
    const int c = nearest_centre(v.centres, x.ptr<float>(static_cast<int>(i)));
    v.of_row[i] = c;
    ++size[static_cast<std::size_t>(c)];
    if (train.kinds[i] == "crop" || train.kinds[i] == "flip") ++groups[static_cast<std::size_t>(c)][train.groups[i] + " " + train.kinds[i]];
  }
  std::cerr << "view clusters (k-means on " << rows.size() << " crops + mirrored copies, " << km->iterations
            << " iterations, inertia " << km->inertia << "):\n";
  for (int c = 0; c < o.components; ++c) {
    std::cerr << "  cluster " << c << ": " << size[static_cast<std::size_t>(c)] << " positives;";
    for (const auto& [g, n] : groups[static_cast<std::size_t>(c)]) std::cerr << " " << g << " " << n << ",";
    std::cerr << "\n";
  }
  return v;
}

// Extends the cluster list of the training rows with negatives (rows added after clustering).
void extend_as_negatives(ViewClusters& v, const Dataset& train) {
  v.of_row.resize(train.labels.size(), -1);
}

// 12 training crops per cluster (unmirrored crops, evenly spread over the list), one row per
// cluster, each crop at the window size.
Status write_contact_sheet(const Dataset& train, const ViewClusters& v, int k, cv::Size window, const std::string& path) {
  const int per_row = 12, gap = 4;
  cv::Mat sheet(k * (window.height + gap) + gap, per_row * (window.width + gap) + gap, CV_8UC3, cv::Scalar(255, 255, 255));
  for (int c = 0; c < k; ++c) {
    std::vector<std::size_t> rows;
    for (std::size_t i = 0; i < train.labels.size(); ++i) {
      if (v.of_row[i] == c && train.kinds[i] == "crop") rows.push_back(i);
    }
    for (int j = 0; j < per_row && !rows.empty(); ++j) {
      const cv::Mat& img = train.crops[rows[static_cast<std::size_t>(j) * rows.size() / per_row]];
      cv::Mat bgr, tile;
      if (img.channels() == 1) cv::cvtColor(img, bgr, cv::COLOR_GRAY2BGR);
      else bgr = img;
      cv::resize(bgr, tile, window, 0, 0, cv::INTER_AREA);
      tile.copyTo(sheet(cv::Rect(gap + j * (window.width + gap), gap + c * (window.height + gap), window.width, window.height)));
    }
  }
  try {
    if (!cv::imwrite(path, sheet)) return data_loss("--contact-sheet: cannot write '" + path + "'");
  } catch (const cv::Exception& e) {
    return data_loss("--contact-sheet: cannot write '" + path + "': " + e.what());
  }
  std::cerr << "contact sheet: " << path << " (one row per cluster)\n";
  return {};
}

// One linear SVM per cluster: the cluster's positives against every negative.
Result<std::vector<LinearSvm>> train_components(const cv::Mat& x, const std::vector<int>& labels, const ViewClusters& v,
                                                int k, const LinearSvmOptions& svm_options) {
  std::vector<LinearSvm> out;
  for (int c = 0; c < k; ++c) {
    std::vector<int> rows;
    for (std::size_t i = 0; i < labels.size(); ++i) {
      if (labels[i] == -1 || v.of_row[i] == c) rows.push_back(static_cast<int>(i));
    }
    cv::Mat xc(static_cast<int>(rows.size()), x.cols, CV_32F);
    std::vector<int> yc(rows.size());
    for (std::size_t r = 0; r < rows.size(); ++r) {
      x.row(rows[r]).copyTo(xc.row(static_cast<int>(r)));
      yc[r] = labels[static_cast<std::size_t>(rows[r])];
    }
    auto svm = train_linear_svm(xc, yc, svm_options);
    if (!svm.ok()) return Status(svm.status().code(), "component " + std::to_string(c) + ": " + svm.status().message());
    long errors = 0;
    for (int i = 0; i < xc.rows; ++i) errors += (svm->decision_value(xc.ptr<float>(i)) >= 0 ? 1 : -1) != yc[static_cast<std::size_t>(i)];
    std::cerr << "[component " << c << ": " << xc.rows << " samples, training error " << static_cast<double>(errors) / xc.rows
              << "] ";
    out.push_back(std::move(*svm));
  }
  return out;
}

void set_components(HogSvmModel& model, const std::vector<LinearSvm>& svms, const std::vector<PlattSigmoid>& platts) {
  model.svm = svms[0];
  model.platt = platts[0];
  model.extra_components.clear();
  for (std::size_t c = 1; c < svms.size(); ++c) model.extra_components.push_back({svms[c], platts[c]});
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (const auto code = parse_args(argc, argv, o)) return *code;
  const auto t_start = std::chrono::steady_clock::now();
  const fs::path data(o.data);
  HogSvmModel model;
  model.hog = o.hog;
  const HogParams& hog = model.hog;
  Dataset train, validation;
  std::vector<Clip> clips;
  std::vector<MiningFrame> frames;
  if (!o.synthetic_drives.empty()) {
    if (const Status st = load_synthetic(o, hog, train, validation, frames); !st.ok()) return fail(st.message());
  } else {
  // 1. Labelled crops, split by blocks of file numbers inside each folder.
  auto vehicles = load_image_folder((data / "vehicles-64" / "vehicles").string(), 1);
  if (!vehicles.ok()) return fail(vehicles.status().message());
  auto non_vehicles = load_image_folder((data / "vehicles-64" / "non-vehicles").string(), -1);
  if (!non_vehicles.ok()) return fail(non_vehicles.status().message());
  FolderOptions neg_only;
  neg_only.name_prefix = "neg-";
  auto uiuc = load_image_folder((data / "uiuc-cars" / "TrainImages").string(), -1, neg_only);
  if (!uiuc.ok()) return fail(uiuc.status().message());
  std::vector<LabelledCrop> crops = std::move(*vehicles);
  crops.insert(crops.end(), non_vehicles->begin(), non_vehicles->end());
  for (auto& c : *uiuc) c.group = "uiuc-neg";
  crops.insert(crops.end(), uiuc->begin(), uiuc->end());
  SplitOptions split_options;
  split_options.block_size = o.block_size;
  split_options.validation_every = o.validation_every;
  split_options.validation_offset = 1 % o.validation_every;
  auto split = split_by_group(crops, split_options);
  if (!split.ok()) return fail(split.status().message());
  std::cerr << "crops: " << crops.size() << " (" << split->train.size() << " train, " << split->validation.size()
            << " validation, split by blocks of " << o.block_size << " file numbers per folder, every "
            << o.validation_every << "th block held out)\n";

  for (int i : split->train) {
    const LabelledCrop& lc = crops[static_cast<std::size_t>(i)];
    add(train, lc.image, lc.label, "crop", lc.group);
    if (o.flip && lc.label == 1) {
      cv::Mat f;
      cv::flip(lc.image, f, 1);
      add(train, f, 1, "flip", lc.group);
    }
  }
  if (const Status st = add_extra_positives(train, o, data); !st.ok()) return fail(st.message());
  add_truncated_positives(train, o);
  add_bottom_occluded_positives(train, o);
  add_low_resolution_positives(train, o);
  if (const Status st = add_side_part_positives(train, o, data); !st.ok()) return fail(st.message());
  for (int i : split->validation) add(validation, crops[static_cast<std::size_t>(i)].image, crops[static_cast<std::size_t>(i)].label, "crop");

  // 2. Mining frames from the udacity clips: never an annotated frame, >= mining_gap away from one.
  if (o.mining_clips) {
    const fs::path u = data / "udacity-clips";
    for (const auto& [video, gt] : std::vector<std::pair<std::string, std::string>>{
             {"project_video_shadow.mp4", "gt/shadow/gt.txt"}, {"test_small1.mp4", "gt/small1/gt.txt"}}) {
      Clip clip;
      clip.video = (u / video).string();
      auto a = load_mot_annotations((u / gt).string());
      if (!a.ok()) return fail(a.status().message());
      clip.annotations = std::move(*a);
      clips.push_back(std::move(clip));
    }
    for (auto& clip : clips) {
      std::vector<int> annotated;
      for (const auto& [f, b] : clip.annotations.frames) annotated.push_back(f);
      const int last = annotated.back();  // boxes_at only interpolates between annotated frames
      int k = 0;
      for (int f = 1; f <= last; f += o.mining_step) {
        const bool near = std::any_of(annotated.begin(), annotated.end(), [&](int a) { return std::abs(a - f) < o.mining_gap; });
        if (near) continue;
        (k++ % o.validation_every == 1 % o.validation_every ? clip.validation_frames : clip.train_frames).push_back(f);
      }
      std::vector<int> all(clip.train_frames);
      all.insert(all.end(), clip.validation_frames.begin(), clip.validation_frames.end());
      std::sort(all.begin(), all.end());
      const std::set<int> val(clip.validation_frames.begin(), clip.validation_frames.end());
      const Status st = for_each_video_frame(clip.video, all, [&](int frame, const cv::Mat& image) -> Status {
        frames.push_back({&clip, frame, val.count(frame) > 0, image.clone(), boxes_at(clip.annotations, frame)});
        return {};
      });
      if (!st.ok()) {
        // Frames past the end of the clip are dropped; any other error stops.
        if (st.code() != StatusCode::kOutOfRange) return fail(st.message());
      }
      std::cerr << "mining frames from " << fs::path(clip.video).filename().string() << ": " << clip.train_frames.size()
                << " train, " << clip.validation_frames.size() << " validation (annotated frames and +-" << o.mining_gap - 1
                << " excluded)\n";
    }
    // Random vehicle-free windows of every mining frame.
    std::mt19937 rng(o.seed);
    NegativeWindowOptions nw;
    nw.window_px = hog.window_px;
    nw.min_scale = 1.0;
    nw.max_scale = 4.0;
    nw.margin_px = o.mining_margin;
    long n_random = 0;
    for (const auto& f : frames) {
      nw.region_px = below_horizon(o.mining_horizon, f.image.size());
      auto windows = vehicle_free_windows(f.image.size(), f.boxes, nw);
      std::shuffle(windows.begin(), windows.end(), rng);
      if (static_cast<int>(windows.size()) > o.random_per_frame) windows.resize(static_cast<std::size_t>(o.random_per_frame));
      for (const auto& r : windows) {
        const cv::Point2d centre(r.x + 0.5 * r.width, r.y + 0.5 * r.height);
        if (o.mining_exclude.area() > 0 && o.mining_exclude.contains(centre)) continue;
        add(f.validation ? validation : train, f.image(r).clone(), -1, "random");
        ++n_random;
      }
    }
    std::cerr << "random vehicle-free windows: " << n_random << "\n";
  }

  }  // real data

  // 3. Train, mine, retrain.
  LinearSvmOptions svm_options;
  svm_options.c = o.c;
  svm_options.positive_weight = o.positive_weight;
  svm_options.seed = o.seed;
  auto pointers = [](const Dataset& d) {
    std::vector<const cv::Mat*> v;
    for (const auto& c : d.crops) v.push_back(&c);
    return v;
  };
  cv::Mat x_train = descriptors(pointers(train), hog);
  const bool mixture = o.components > 1;
  ViewClusters views;
  if (mixture) {
    auto v = cluster_positives(x_train, train, o);
    if (!v.ok()) return fail(v.status().message());
    views = std::move(*v);
    if (!o.contact_sheet.empty()) {
      if (const Status st = write_contact_sheet(train, views, o.components, hog.window_px, o.contact_sheet); !st.ok()) {
        return fail(st.message());
      }
    }
  }
  for (int round = 0;; ++round) {
    const auto t0 = std::chrono::steady_clock::now();
    long pos = std::count(train.labels.begin(), train.labels.end(), 1);
    std::cerr << "round " << round << ": training on " << train.labels.size() << " samples (" << pos << " positive) ... ";
    if (mixture) {
      extend_as_negatives(views, train);
      auto svms = train_components(x_train, train.labels, views, o.components, svm_options);
      if (!svms.ok()) return fail(svms.status().message());
      // Platt from the margin for now, as below, for every component (so their scores compare).
      set_components(model, *svms, std::vector<PlattSigmoid>(svms->size(), PlattSigmoid{-2.0, 0.0}));
      std::cerr << "done in " << seconds_since(t0) << " s\n";
    } else {
    auto svm = train_linear_svm(x_train, train.labels, svm_options);
    if (!svm.ok()) return fail(svm.status().message());
    model.svm = *svm;
    long errors = 0;
    for (int i = 0; i < x_train.rows; ++i) {
      errors += (model.svm.decision_value(x_train.ptr<float>(i)) >= 0 ? 1 : -1) != train.labels[static_cast<std::size_t>(i)];
    }
    std::cerr << "done in " << seconds_since(t0) << " s, training error " << static_cast<double>(errors) / x_train.rows << "\n";
    }
    if (round >= o.mining_rounds || frames.empty()) break;
    // Platt from the margin for now (A = -2, B = 0 keeps f = -1 at p ~ 0.12); the real fit comes last.
    model.platt = {-2.0, 0.0};
    if (o.box_calibration) model.box = fit_box_calibration(model, frames, o, true);
    long added = 0, added_val = 0;
    std::vector<std::vector<ScoredWindow>> per_frame(frames.size());
    for (std::size_t i = 0; i < frames.size(); ++i) per_frame[i] = false_positives(model, frames[i], o);
    Dataset mined_train;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      for (const auto& w : per_frame[i]) {
        cv::Mat crop = crop_window(frames[i].image, w.window_px);
        if (crop.empty()) continue;
        if (frames[i].validation) {
          add(validation, crop, -1, "mined");
          ++added_val;
        } else {
          add(mined_train, crop, -1, "mined");
          ++added;
        }
      }
    }
    std::cerr << "round " << round << ": mined " << added << " false positives for training, " << added_val
              << " for validation\n";
    if (added == 0) break;
    cv::Mat x_new = descriptors(pointers(mined_train), hog);
    cv::vconcat(x_train, x_new, x_train);
    for (std::size_t i = 0; i < mined_train.crops.size(); ++i) {
      add(train, mined_train.crops[i], -1, "mined");
    }
  }

  // 4. Platt's sigmoid on the held-out split.
  cv::Mat x_val = descriptors(pointers(validation), hog);
  if (mixture) {
    // One sigmoid per component: its cluster's held-out positives (nearest centre) and every
    // held-out negative; then the mixture's held-out rates at p >= 0.5.
    std::vector<int> val_cluster(validation.labels.size(), -1);
    for (std::size_t i = 0; i < validation.labels.size(); ++i) {
      if (validation.labels[i] == 1) val_cluster[i] = nearest_centre(views.centres, x_val.ptr<float>(static_cast<int>(i)));
    }
    std::vector<LinearSvm> svms{model.svm};
    for (const auto& c : model.extra_components) svms.push_back(c.svm);
    std::vector<PlattSigmoid> platts;
    for (int c = 0; c < o.components; ++c) {
      std::vector<double> f;
      std::vector<int> y;
      for (std::size_t i = 0; i < validation.labels.size(); ++i) {
        if (validation.labels[i] == -1 || val_cluster[i] == c || o.component_platt_on_all) {
          f.push_back(svms[static_cast<std::size_t>(c)].decision_value(x_val.ptr<float>(static_cast<int>(i))));
          y.push_back(validation.labels[i]);
        }
      }
      auto pc = fit_platt(f, y);
      if (!pc.ok()) return fail("component " + std::to_string(c) + ": " + pc.status().message());
      const long n_pos = std::count(y.begin(), y.end(), 1);
      std::cerr << "component " << c << ": Platt on " << f.size() << " held-out samples (" << n_pos << " positive): A = " << pc->a
                << ", B = " << pc->b << "\n";
      platts.push_back(*pc);
    }
    set_components(model, svms, platts);
    long tp = 0, fp = 0, pos = 0, neg = 0;
    for (int i = 0; i < x_val.rows; ++i) {
      const bool p = descriptor_probability(model, x_val.ptr<float>(i)) >= 0.5;
      if (validation.labels[static_cast<std::size_t>(i)] == 1) { ++pos; tp += p; } else { ++neg; fp += p; }
    }
    std::cerr << "mixture of " << o.components << " on " << x_val.rows << " held-out samples: at p >= 0.5 TPR "
              << static_cast<double>(tp) / std::max(1L, pos) << ", FPR " << static_cast<double>(fp) / std::max(1L, neg) << "\n";
  } else {
  std::vector<double> f_val(static_cast<std::size_t>(x_val.rows));
  for (int i = 0; i < x_val.rows; ++i) f_val[static_cast<std::size_t>(i)] = model.svm.decision_value(x_val.ptr<float>(i));
  auto platt = fit_platt(f_val, validation.labels);
  if (!platt.ok()) return fail(platt.status().message());
  model.platt = *platt;
  long tp = 0, fp = 0, pos = 0, neg = 0;
  for (std::size_t i = 0; i < f_val.size(); ++i) {
    const bool p = model.platt.probability(f_val[i]) >= 0.5;
    if (validation.labels[i] == 1) { ++pos; tp += p; } else { ++neg; fp += p; }
  }
  std::cerr << "Platt on " << f_val.size() << " held-out samples: A = " << model.platt.a << ", B = " << model.platt.b
            << "; at p >= 0.5 held-out TPR " << static_cast<double>(tp) / std::max(1L, pos) << ", FPR "
            << static_cast<double>(fp) / std::max(1L, neg) << "\n";
  }

  if (o.box_calibration && !frames.empty()) model.box = fit_box_calibration(model, frames, o, true);

  std::ostringstream prov;
  if (!o.synthetic_drives.empty()) {
    prov << "surround-train-hog --synthetic-drives";
    for (const auto& d : o.synthetic_drives) prov << " " << d;
    prov << " (every " << o.validation_every << "th drive held out), mining max IoU " << o.mining_max_iou << ", window "
         << hog.window_px.width << "x" << hog.window_px.height << ", cell " << hog.cell_size_px << ", "
         << hog.orientation_bins << " bins, positives visible >= " << o.min_visible << " and >= " << o.min_height_px
         << " px tall every " << o.synthetic_frame_step << "th frame, mining every " << o.synthetic_mining_step
         << "th frame; ";
  }
  prov << "surround-train-hog seed " << o.seed << ", C " << o.c << ", positive weight " << o.positive_weight << ", "
       << (o.flip ? "mirrored positives, " : "") << "block split " << o.block_size << "/" << o.validation_every << ", "
       << o.mining_rounds << " mining rounds on "
       << (!o.synthetic_drives.empty() ? "synthetic drive frames" : o.mining_clips ? "udacity clip frames not annotated" : "no clip")
       << "; " << train.labels.size() << " training samples, " << validation.labels.size() << " held out";
  if (o.occlude_share > 0) prov << "; bottom-hidden positives share " << o.occlude_share;
  if (o.lowres_share > 0) prov << "; low-resolution positives share " << o.lowres_share;
  if (o.uiuc_side_parts) prov << "; uiuc-cars side views cut by an image edge";
  if (o.mining_exclude.area() > 0) {
    prov << "; no negative centred in x " << o.mining_exclude.x << "-" << o.mining_exclude.x + o.mining_exclude.width << ", y "
         << o.mining_exclude.y << "-" << o.mining_exclude.y + o.mining_exclude.height << " of the mining frames";
  }
  for (const auto& [v, g] : o.extra_positives) {
    prov << "; extra positives " << fs::path(g).filename().string() << " on " << fs::path(v).filename().string() << " (>= "
         << o.extra_min_height_px << " px, " << o.extra_copies << " jittered copies"
         << (o.extra_every_frame ? ", every frame between annotated ones interpolated" : "")
         << (o.extra_edge_cut ? ", boxes cut by the image edge too" : "")
         << (o.extra_box_in_window ? ", box placed in the window as a calibration " + std::to_string(o.extra_box_in_window->left) + ":" +
                                         std::to_string(o.extra_box_in_window->top) + ":" + std::to_string(o.extra_box_in_window->width)
                                   : std::string()) << ")";
  }
  if (mixture) {
    prov << "; view mixture of " << o.components << " components (k-means seed " << o.seed
         << " on the HOG of the training crops and mirrored copies, one SVM per cluster against all negatives, "
         << (o.component_platt_on_all ? "one Platt per component on all held-out samples)"
                                      : "one Platt per component on its cluster's held-out positives and all held-out negatives)");
  }
  if (o.mining_up_bottom > o.mining_up_top) {
    prov << "; upsampled part-of-vehicle mining in rows " << o.mining_up_top << "-" << o.mining_up_bottom << " down to "
         << o.mining_min_width << " px windows, " << o.small_parts_per_frame << " per frame";
  }
  model.provenance = prov.str();
  if (const Status st = save_hog_svm_model(model, o.out); !st.ok()) return fail(st.message());
  std::cerr << "wrote " << o.out << " in " << seconds_since(t_start) << " s\n";
  return 0;
}
