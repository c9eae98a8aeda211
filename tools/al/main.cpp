// surround-al: the seed's comparative study of active learning (Chapter 4) on our data. For every
// detector family with a trainer and every query method (passive, query by confidence on labelled
// and on unlabelled data, query by misclassification) at several training-set sizes, trains a
// detector through core/learn's retraining rounds with the ground-truth oracle, evaluates it on the
// hand-boxed udacity-clips frames, and writes rows (JSON), tables like Tables 4.2-4.7 (Markdown)
// and recall vs 1-precision / recall vs FP/frame plots (PNG).
//
//   surround-al --out out/al                  # full study, defaults below
//   surround-al --out /tmp/al-smoke --quick   # a smoke test on tiny sizes
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_args.hpp"
#include "plots.hpp"
#include "surround/detect/detection_metrics.hpp"
#include "surround/detect/training_samples.hpp"
#include "surround/learn/active_learning.hpp"
#include "surround/learn/trainers.hpp"

namespace fs = std::filesystem;
using namespace surround;
using namespace surround::learn;
using nlohmann::json;

namespace {

constexpr const char* kUsage =
    "usage: surround-al --out DIR [options]\n"
    "\n"
    "Reproduces the seed's active-learning study (Chapter 4, Tables 4.2-4.7, Fig. 4.5): for every\n"
    "detector family and query method and training-set size, trains a detector (core/learn retraining\n"
    "rounds, ground-truth oracle with the documented time model), evaluates it on udacity-clips/gt\n"
    "(shadow + small1) and writes DIR/results.json, DIR/tables.md, DIR/al_<family>_<size>_{roc,fppf}.png\n"
    "and DIR/archive/<family>-<method>-<size>/ (the sample archive). Progress goes to stderr.\n"
    "\n"
    "Data (under --data, default $SURROUND_DATA or ../shared/data):\n"
    "  labelled corpus     vehicles-64 vehicles/GTI_* and uiuc-cars pos-* (positives),\n"
    "                      vehicles-64 non-vehicles/GTI and uiuc-cars neg-* (negatives)\n"
    "  independent data    vehicles-64 vehicles/KITTI_extracted crops, uiuc-cars TestImages_Scale and\n"
    "                      kitti-object frames (labels known only to the oracle); with --clip-frames on also\n"
    "                      the unannotated udacity-clips frames >= --clip-gap frames from every annotated\n"
    "                      frame, answered from interpolated boxes by the conservative rules of\n"
    "                      core/learn/interpolated_truth.hpp\n"
    "  evaluation          udacity-clips/gt shadow + small1 annotated frames (never used for training)\n"
    "  not used            vehicles-64 non-vehicles/Extras (cut from the evaluation video)\n"
    "Options:\n"
    "  --out DIR             output directory (required)\n"
    "  --data DIR            data root\n"
    "  --families LIST       comma-separated of: hog, haar (default: both)\n"
    "  --methods LIST        comma-separated of passive, confidence-labelled, confidence-unlabelled,\n"
    "                        misclassification (default: all four)\n"
    "  --sizes LIST          training-set sizes, default 1000,2500,5000\n"
    "  --initial N           initial passive set of the query methods, default 1000\n"
    "  --rounds N            retraining rounds, default 1\n"
    "  --epsilon E           Eq. 4.5 half-width, (0, 0.5], default 0.25\n"
    "  --tau T               Eq. 4.7 overlap, [0, 1), default 0.5\n"
    "  --frame-windows N     random windows per independent frame for the unlabelled query, default 100\n"
    "  --horizon ROW         evaluation: search rows >= ROW [px] of the 1280x720 frames, default 380\n"
    "  --min-width PX        narrowest window searched [px] (evaluation, independent frames), default 24\n"
    "  --scale-factor F      pyramid step, (1, 4], default 1.1\n"
    "  --hog-c C             linear SVM cost C, > 0, default 0.01\n"
    "  --haar-stages N       cascade stages, default 10 (Table 4.8: 15)\n"
    "  --haar-features N     random subset of the Haar feature pool, default 4000 (0 = all 118398)\n"
    "  --haar-max-weak N     stumps per stage at most, default 50\n"
    "  --threads N           trainer threads, default 2\n"
    "  --seed N              default 1\n"
    "  --clip-frames on|off  unannotated udacity-clips frames as independent frames, default off (they\n"
    "                        did not raise the passive / misclassification ratio, cost 3-9x the\n"
    "                        labelling time and come from the evaluation videos)\n"
    "  --clip-gap N          those frames are >= N frames from every annotated frame, >= 1, default 3\n"
    "  --clip-part-negatives IOU  clip frames: a detection near vehicles overlapping every interpolated\n"
    "                        box by IoU < IOU (and no one-neighbour box) is a false positive, [0, 0.99],\n"
    "                        default 0 = uncertain (conservative)\n"
    "  --review-score P      query by misclassification shows the oracle detections with p >= P,\n"
    "                        [0, 1], default 0 (every reported window)\n"
    "  --surplus RULE        query by misclassification, when the reviewed samples of a class outnumber\n"
    "                        the training set's share: first (in review order), random (a seeded\n"
    "                        subset of all reviewed) or hardest (false positives by score, highest\n"
    "                        first; positives lowest first); default first\n"
    "  --quick               smoke test: size 60, initial 40, small corpora, 4 stages, 3 frames per\n"
    "                        clip, --min-width 96 --scale-factor 1.3\n"
    "  --help                this text\n";

int fail(const std::string& m) {
  std::cerr << "surround-al: " << m << "\n";
  return 2;
}

struct Options {
  fs::path out, data;
  std::vector<std::string> families;
  std::vector<QueryMethod> methods = {QueryMethod::kPassive, QueryMethod::kConfidenceLabelled,
                                      QueryMethod::kConfidenceUnlabelled, QueryMethod::kMisclassification};
  std::vector<std::size_t> sizes = {1000, 2500, 5000};
  std::size_t initial = 1000;
  int rounds = 1;
  double epsilon = 0.25, tau = 0.5;
  int frame_windows = 100;
  int horizon = 380;
  int min_width = 24;        // [px] narrowest window searched (evaluation and independent frames)
  double scale_factor = 1.1; // pyramid step
  double hog_c = 0.01;
  int haar_stages = 10, haar_features = 4000, haar_max_weak = 50, threads = 2;
  std::uint64_t seed = 1;
  bool clip_frames = false;  // unannotated udacity-clips frames as independent frames (opt-in: docs/active_learning.md, session 6)
  int clip_gap = 3;          // [frames] their distance to every annotated (evaluation) frame
  double review_score = 0.0; // [-] query by misclassification reviews detections with p >= this
  double clip_part_iou = 0.0; // [-] InterpolationRules::part_negative_max_iou (0 = conservative)
  SurplusRule surplus = SurplusRule::kFirst;
  bool quick = false;
};

const std::vector<std::string> kFamilies = {"hog", "haar"};

// Reads the flags into o; a value to return from main on --help or an error, else nullopt.
std::optional<int> parse_args(int argc, char** argv, Options& o) {
  auto args = cli::Args::parse(
      argc, argv,
      {{"out"}, {"data"}, {"families"}, {"methods"}, {"sizes"}, {"initial"}, {"rounds"}, {"epsilon"}, {"tau"},
       {"frame-windows"}, {"horizon"}, {"min-width"}, {"scale-factor"}, {"hog-c"}, {"haar-stages"},
       {"haar-features"}, {"haar-max-weak"}, {"threads"}, {"seed"}, {"clip-frames"}, {"clip-gap"}, {"review-score"}, {"surplus"}, {"clip-part-negatives"}, {"quick", false},
       {"help", false}});
  if (!args.ok()) return fail(args.status().message());
  if (args->has("help")) {
    std::cout << kUsage;
    return 0;
  }
  o.quick = args->has("quick");
  // --quick shrinks every size-like default that was not given explicitly.
  const auto quick_or = [&](long long full, long long quick) { return o.quick ? quick : full; };
  auto out = args->require("out");
  auto families = args->list_or("families", kFamilies);
  auto methods = args->list_or("methods", {"passive", "confidence-labelled", "confidence-unlabelled", "misclassification"});
  auto sizes = args->list_or("sizes", o.quick ? std::vector<std::string>{"60"} : std::vector<std::string>{"1000", "2500", "5000"});
  auto initial = args->integer_or("initial", quick_or(1000, 40), 2, 1000000);
  auto rounds = args->integer_or("rounds", o.rounds, 1, 100);
  auto frame_windows = args->integer_or("frame-windows", quick_or(o.frame_windows, 20), 0, 100000);
  auto horizon = args->integer_or("horizon", o.horizon, 0, 100000);
  auto min_width = args->integer_or("min-width", quick_or(o.min_width, 96), 1, 100000);
  auto haar_stages = args->integer_or("haar-stages", quick_or(o.haar_stages, 4), 1, 50);
  auto haar_features = args->integer_or("haar-features", quick_or(o.haar_features, 300), 0, 10000000);
  auto haar_max_weak = args->integer_or("haar-max-weak", quick_or(o.haar_max_weak, 10), 1, 10000);
  auto threads = args->integer_or("threads", o.threads, 1, 64);
  auto seed = args->integer_or("seed", static_cast<long long>(o.seed), 0, 2147483647LL);
  auto clip_gap = args->integer_or("clip-gap", o.clip_gap, 1, 1000);
  auto review_score = args->number_or("review-score", o.review_score, 0.0, 1.0);
  auto clip_part_iou = args->number_or("clip-part-negatives", o.clip_part_iou, 0.0, 0.99);
  auto scale_factor = args->number_or("scale-factor", o.quick ? 1.3 : o.scale_factor, 1.0, 4.0);
  auto epsilon = args->number_or("epsilon", o.epsilon, 0.0, 0.5);
  auto tau = args->number_or("tau", o.tau, 0.0, 1.0);
  auto hog_c = args->number_or("hog-c", o.hog_c, 0.0, 1e9);
  for (const Status& st :
       {out.status(), families.status(), methods.status(), sizes.status(), initial.status(), rounds.status(),
        frame_windows.status(), horizon.status(), min_width.status(), haar_stages.status(), haar_features.status(),
        haar_max_weak.status(), threads.status(), seed.status(), clip_gap.status(), review_score.status(), clip_part_iou.status(), scale_factor.status(), epsilon.status(),
        tau.status(), hog_c.status()}) {
    if (!st.ok()) return fail(st.message());
  }
  // Open ends of the ranges (number_or's ranges are closed).
  if (*scale_factor <= 1.0) return fail("--scale-factor must be > 1, got " + args->get_or("scale-factor", ""));
  if (*epsilon <= 0.0) return fail("--epsilon must be in (0, 0.5], got " + args->get_or("epsilon", ""));
  if (*tau >= 1.0) return fail("--tau must be in [0, 1), got " + args->get_or("tau", ""));
  if (*hog_c <= 0.0) return fail("--hog-c must be > 0, got " + args->get_or("hog-c", ""));
  const std::string clip_frames = args->get_or("clip-frames", "off");
  if (clip_frames != "on" && clip_frames != "off") return fail("--clip-frames must be on or off, got '" + clip_frames + "'");
  o.clip_frames = clip_frames == "on";
  o.clip_gap = static_cast<int>(*clip_gap);
  o.review_score = *review_score;
  o.clip_part_iou = *clip_part_iou;
  auto surplus = parse_surplus_rule(args->get_or("surplus", "first"));
  if (!surplus.ok()) return fail("--surplus: " + surplus.status().message());
  o.surplus = *surplus;
  for (const auto& f : *families) {
    if (std::count(kFamilies.begin(), kFamilies.end(), f) == 0) {
      return fail("--families: unknown family '" + f + "' (use hog, haar)");
    }
  }
  o.methods.clear();
  for (const auto& m : *methods) {
    auto parsed = parse_query_method(m);
    if (!parsed.ok()) return fail("--methods: " + parsed.status().message());
    o.methods.push_back(*parsed);
  }
  o.sizes.clear();
  for (const auto& text : *sizes) {
    char* end = nullptr;
    const long long n = std::strtoll(text.c_str(), &end, 10);
    if (*end != '\0' || n < 2 || n > 1000000) {
      return fail("--sizes: '" + text + "' is not a training-set size in [2, 1000000]");
    }
    o.sizes.push_back(static_cast<std::size_t>(n));
  }
  o.out = *out;
  o.families = *families;
  o.initial = static_cast<std::size_t>(*initial);
  o.rounds = static_cast<int>(*rounds);
  o.frame_windows = static_cast<int>(*frame_windows);
  o.horizon = static_cast<int>(*horizon);
  o.min_width = static_cast<int>(*min_width);
  o.haar_stages = static_cast<int>(*haar_stages);
  o.haar_features = static_cast<int>(*haar_features);
  o.haar_max_weak = static_cast<int>(*haar_max_weak);
  o.threads = static_cast<int>(*threads);
  o.seed = static_cast<std::uint64_t>(*seed);
  o.scale_factor = *scale_factor;
  o.epsilon = *epsilon;
  o.tau = *tau;
  o.hog_c = *hog_c;
  if (auto data = args->get("data")) {
    o.data = *data;
  } else {
    const char* env = std::getenv("SURROUND_DATA");
    o.data = env ? fs::path(env) : fs::path("../shared/data");
  }
  return std::nullopt;
}

// ------------------------------------------------------------------ data

Sample to_sample(const detect::LabelledCrop& c) {
  Sample s;
  s.crop = c.image;
  s.label = c.label > 0 ? Label::kPositive : Label::kNegative;
  s.provenance = {c.file, c.frame, cv::Rect2d(c.box_px)};
  return s;
}

Status add_folder(std::vector<detect::LabelledCrop>& into, const fs::path& dir, int label, const std::string& prefix,
                  int max_per_group) {
  detect::FolderOptions fo;
  fo.name_prefix = prefix;
  fo.max_per_group = max_per_group;
  auto crops = detect::load_image_folder(dir.string(), label, fo);
  if (!crops.ok()) return crops.status();
  for (auto& c : *crops) into.push_back(std::move(c));
  return {};
}

// uiuc-cars trueLocations_Scale.txt: "n: (row,col,width) ...", 100x40 windows scaled to width.
Result<std::map<int, std::vector<detect::TruthBox>>> read_uiuc_truth(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return not_found("cannot read '" + path.string() + "'");
  std::map<int, std::vector<detect::TruthBox>> truth;
  std::string line;
  const std::regex box(R"(\((-?\d+),(-?\d+),(\d+)\))");
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    const std::string number = line.substr(0, colon);
    char* end = nullptr;
    const long id = std::strtol(number.c_str(), &end, 10);
    if (number.empty() || *end != '\0') return data_loss(path.string() + " line " + std::to_string(n) + ": no image number");
    auto& boxes = truth[int(id)];
    for (std::sregex_iterator it(line.begin() + long(colon), line.end(), box), end; it != end; ++it) {
      const double row = std::stod((*it)[1]), col = std::stod((*it)[2]), w = std::stod((*it)[3]);
      boxes.push_back({col, row, w, w * 0.4, true});
    }
  }
  return truth;
}

// kitti-object label_2: Car/Van/Truck at least 20 px tall, truncation < 0.5 and occlusion <= 1 are
// vehicles to find; other vehicles, Tram and DontCare are don't care.
Result<std::vector<detect::TruthBox>> read_kitti_labels(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return not_found("cannot read '" + path.string() + "'");
  std::vector<detect::TruthBox> truth;
  std::string type;
  double trunc, alpha, l, t, r, b;
  int occ;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    if (!(ls >> type >> trunc >> occ >> alpha >> l >> t >> r >> b)) continue;
    const bool vehicle = type == "Car" || type == "Van" || type == "Truck";
    if (!vehicle && type != "Tram" && type != "DontCare") continue;
    const bool must = vehicle && b - t >= 20 && trunc < 0.5 && occ <= 1;
    truth.push_back({l, t, r - l, b - t, must});
  }
  return truth;
}

struct Data {
  Corpus corpus;
  GroundTruthOracle oracle;
  std::vector<detect::EvalFrame> eval_template;  // truth only; detections filled per detector
  std::vector<cv::Mat> eval_images;
  std::vector<std::string> eval_clip;            // "shadow" / "small1" per frame
  std::map<std::string, std::size_t> counts;
};

Status load_data(const Options& o, Data& d) {
  const fs::path v64 = o.data / "vehicles-64", uiuc = o.data / "uiuc-cars";
  const int cap = o.quick ? 30 : 0;  // crops per folder in --quick
  std::vector<detect::LabelledCrop> labelled;
  for (const char* g : {"GTI_Far", "GTI_Left", "GTI_MiddleClose"}) {
    SURROUND_RETURN_IF_ERROR(add_folder(labelled, v64 / "vehicles" / g, +1, "", cap));
  }
  SURROUND_RETURN_IF_ERROR(add_folder(labelled, uiuc / "TrainImages", +1, "pos-", cap));
  SURROUND_RETURN_IF_ERROR(add_folder(labelled, v64 / "non-vehicles" / "GTI", -1, "", cap * 3));
  SURROUND_RETURN_IF_ERROR(add_folder(labelled, uiuc / "TrainImages", -1, "neg-", cap));
  for (const auto& c : labelled) {
    d.corpus.labelled.push_back(to_sample(c));
    ++d.counts[c.label > 0 ? "labelled_positives" : "labelled_negatives"];
  }
  std::vector<detect::LabelledCrop> kitti;
  SURROUND_RETURN_IF_ERROR(add_folder(kitti, v64 / "vehicles" / "KITTI_extracted", +1, "", o.quick ? 100 : 0));
  for (const auto& c : kitti) {
    d.oracle.add_crop(c.file, Label::kPositive, c.image.size());
    CropQuery q;
    q.crop = c.image;
    q.provenance = {c.file, -1, cv::Rect2d(0, 0, c.image.cols, c.image.rows)};
    d.corpus.independent_crops.push_back(std::move(q));
  }
  d.counts["independent_crops"] = kitti.size();
  auto uiuc_truth = read_uiuc_truth(uiuc / "trueLocations_Scale.txt");
  if (!uiuc_truth.ok()) return uiuc_truth.status();
  for (const auto& [id, boxes] : *uiuc_truth) {
    if (o.quick && id >= 10) break;
    const fs::path img = uiuc / "TestImages_Scale" / ("test-" + std::to_string(id) + ".pgm");
    FrameQuery f;
    f.image = cv::imread(img.string(), cv::IMREAD_COLOR);
    if (f.image.empty()) return data_loss("cannot read '" + img.string() + "'");
    f.file = img.string();
    d.oracle.add_frame_truth(f.file, -1, boxes);
    d.corpus.independent_frames.push_back(std::move(f));
  }
  for (const auto& e : fs::directory_iterator(o.data / "kitti-object" / "image_2")) {
    const fs::path label = o.data / "kitti-object" / "label_2" / (e.path().stem().string() + ".txt");
    auto truth = read_kitti_labels(label);
    if (!truth.ok()) return truth.status();
    FrameQuery f;
    f.image = cv::imread(e.path().string(), cv::IMREAD_COLOR);
    if (f.image.empty()) return data_loss("cannot read '" + e.path().string() + "'");
    f.file = e.path().string();
    d.oracle.add_frame_truth(f.file, -1, *truth);
    d.corpus.independent_frames.push_back(std::move(f));
  }

  // Evaluation frames: only the hand-annotated frames of the two clips. Independent frames (with
  // --clip-frames on): the unannotated frames of the same clips, >= clip_gap frames from every
  // annotated one, answered by the oracle from interpolated boxes (interpolated_truth.hpp).
  const fs::path clips = o.data / "udacity-clips";
  InterpolationRules rules;
  rules.min_gap_frames = o.clip_gap;
  rules.part_negative_max_iou = o.clip_part_iou;
  for (const auto& [name, video] : std::vector<std::pair<std::string, std::string>>{
           {"shadow", "project_video_shadow.mp4"}, {"small1", "test_small1.mp4"}}) {
    auto ann = detect::load_mot_annotations((clips / "gt" / name / "gt.txt").string());
    if (!ann.ok()) return ann.status();
    std::vector<int> frames;
    for (const auto& [f, boxes] : ann->frames) frames.push_back(f);
    const std::string path = (clips / video).string();
    std::vector<int> independent;
    if (o.clip_frames && !frames.empty()) {
      independent = answerable_frames(*ann, frames.back(), rules);
      if (o.quick && independent.size() > 3) independent.resize(3);
      SURROUND_RETURN_IF_ERROR(d.oracle.add_interpolated_clip(path, *ann, rules));
    }
    if (o.quick && frames.size() > 3) frames.resize(3);
    SURROUND_RETURN_IF_ERROR(detect::for_each_video_frame(path, frames, [&](int f, const cv::Mat& img) {
      detect::EvalFrame e;
      for (const auto& b : ann->frames.at(f)) {
        e.truth.push_back({b.box_px.x, b.box_px.y, b.box_px.width, b.box_px.height, b.must_detect});
      }
      d.eval_template.push_back(std::move(e));
      d.eval_images.push_back(img.clone());
      d.eval_clip.push_back(name);
      return Status{};
    }));
    if (!independent.empty()) {
      SURROUND_RETURN_IF_ERROR(detect::for_each_video_frame(path, independent, [&](int f, const cv::Mat& img) {
        FrameQuery q;
        q.image = img.clone();
        q.file = path;
        q.frame = f;
        q.search_region = detect::below_horizon(o.horizon, img.size());  // as the evaluation
        d.corpus.independent_frames.push_back(std::move(q));
        return Status{};
      }));
    }
    d.counts["independent_clip_frames_" + name] = independent.size();
  }
  d.counts["independent_frames"] = d.corpus.independent_frames.size();
  d.counts["evaluation_frames"] = d.eval_images.size();
  return {};
}

// ------------------------------------------------------------------ evaluation

struct Evaluation {
  detect::DetectionCounts all, shadow, small1;  // at score threshold 0
  detect::DetectionCounts decision;              // both clips at p >= 0.5, the classifier's decision
  std::vector<detect::CurvePoint> curve;         // both clips together
  double ms_per_frame = 0;                       // [ms]
};

Result<Evaluation> evaluate(detect::VehicleDetector& detector, const Data& d, const detect::DetectOptions& options,
                            int horizon) {
  Evaluation ev;
  std::vector<detect::EvalFrame> frames = d.eval_template;
  std::vector<detect::EvalFrame> shadow, small1;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < frames.size(); ++i) {
    detect::DetectOptions opt = options;
    opt.search_region = detect::below_horizon(horizon, d.eval_images[i].size());
    auto dets = detector.detect(d.eval_images[i], opt);
    if (!dets.ok()) return dets.status();
    frames[i].detections = *dets;
    (d.eval_clip[i] == "shadow" ? shadow : small1).push_back(frames[i]);
  }
  ev.ms_per_frame = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() /
                    std::max<std::size_t>(1, frames.size());
  ev.all = detect::count_frames(frames);
  ev.decision = detect::count_frames(frames, 0.5);
  ev.shadow = detect::count_frames(shadow);
  ev.small1 = detect::count_frames(small1);
  ev.curve = detect::detection_curve(frames);
  return ev;
}

// Where the training samples came from: source -> decision -> count. Sources: the labelled corpus,
// udacity-clips frames (interpolated oracle), uiuc-cars scenes, kitti-object frames, KITTI crops.
json training_sources(const std::vector<Sample>& set) {
  std::map<std::string, std::map<std::string, int>> n;
  for (const auto& s : set) {
    const std::string& f = s.provenance.file;
    std::string source = "other";
    if (s.decision == Decision::kCorpusLabel) source = "labelled corpus";
    else if (f.find("udacity-clips") != std::string::npos) source = "udacity-clips frames";
    else if (f.find("TestImages_Scale") != std::string::npos) source = "uiuc-cars scenes";
    else if (f.find("kitti-object") != std::string::npos) source = "kitti-object frames";
    else if (f.find("KITTI_extracted") != std::string::npos) source = "KITTI crops";
    ++n[source][decision_name(s.decision)];
  }
  return n;
}

json counts_json(const detect::DetectionCounts& c) {
  return {{"frames", c.frames},         {"vehicles", c.vehicles},   {"tp", c.true_positives},
          {"fp", c.false_positives},    {"tpr", c.tpr()},           {"fdr", c.fdr()},
          {"fp_per_frame", c.fp_per_frame()}, {"tp_per_frame", c.tp_per_frame()}, {"fp_per_object", c.fp_per_object()}};
}

// Lowest FP/frame of the curve among the points with TPR >= tpr; NaN if none.
double fp_per_frame_at(const std::vector<detect::CurvePoint>& curve, double tpr) {
  double best = NAN;
  for (const auto& p : curve) {
    if (p.counts.tpr() + 1e-12 >= tpr && (std::isnan(best) || p.counts.fp_per_frame() < best)) best = p.counts.fp_per_frame();
  }
  return best;
}

struct Row {
  std::string family;
  QueryMethod method;
  std::size_t samples = 0;
  ActiveLearningResult result;
  std::size_t total_data = 0;
  double train_seconds = 0;  // [s]
  Evaluation eval;
};

std::string hours(double seconds) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f h", seconds / 3600.0);
  return b;
}

const char* pretty(QueryMethod m) {
  switch (m) {
    case QueryMethod::kPassive: return "Random samples (passive)";
    case QueryMethod::kConfidenceLabelled: return "Labelled query by confidence";
    case QueryMethod::kConfidenceUnlabelled: return "Unlabelled query by confidence";
    case QueryMethod::kMisclassification: return "Query by misclassification";
  }
  return "?";
}

const char* legend(QueryMethod m) {
  switch (m) {
    case QueryMethod::kPassive: return "passive (random)";
    case QueryMethod::kConfidenceLabelled: return "QBC labelled";
    case QueryMethod::kConfidenceUnlabelled: return "QBC unlabelled";
    case QueryMethod::kMisclassification: return "QBM";
  }
  return "?";
}

cv::Scalar colour(QueryMethod m) {
  switch (m) {
    case QueryMethod::kPassive: return {200, 80, 0};             // blue
    case QueryMethod::kConfidenceLabelled: return {0, 160, 0};   // green
    case QueryMethod::kConfidenceUnlabelled: return {0, 140, 255};  // orange
    case QueryMethod::kMisclassification: return {0, 0, 210};    // red
  }
  return {0, 0, 0};
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (const auto code = parse_args(argc, argv, o)) return *code;
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) return fail("--out: cannot create '" + o.out.string() + "': " + ec.message());
  if (!fs::is_directory(o.data / "vehicles-64")) {
    return fail("--data: no vehicles-64/ under '" + o.data.string() + "' (set --data or SURROUND_DATA)");
  }

  Data d;
  std::cerr << "surround-al: loading data from " << o.data << "\n";
  if (const Status st = load_data(o, d); !st.ok()) return fail(st.message());
  for (const auto& [k, v] : d.counts) std::cerr << "  " << k << ": " << v << "\n";

  // Writes results.json, tables.md and the plots for the rows so far; returns the tables.
  auto write_outputs = [&](const std::vector<Row>& rows) {
  // results.json
    json out;
    out["command"] = [&] {
      std::string c;
      for (int i = 0; i < argc; ++i) c += std::string(i ? " " : "") + argv[i];
      return c;
    }();
    out["data_counts"] = d.counts;
    out["seed"] = o.seed;
    out["clip_frames"] = o.clip_frames;
    out["clip_gap"] = o.clip_gap;
    out["review_score"] = o.review_score;
    out["clip_part_negatives"] = o.clip_part_iou;
    out["surplus"] = surplus_rule_name(o.surplus);
    out["time_model"] = {{"corpus_label_s", d.oracle.time_model().corpus_label}, {"click_s", d.oracle.time_model().click},
                         {"draw_box_s", d.oracle.time_model().draw_box},     {"frame_look_s", d.oracle.time_model().frame_look},
                         {"crop_decision_s", d.oracle.time_model().crop_decision}, {"mark_crop_s", d.oracle.time_model().mark_crop}};
    for (const auto& r : rows) {
      json j;
      j["family"] = r.family;
      j["method"] = query_method_name(r.method);
      j["samples"] = r.samples;
      j["positives"] = r.result.positives;
      j["negatives"] = r.result.negatives;
      j["initial_size"] = r.result.initial_size;
      j["total_data"] = r.total_data;
      j["corpus_labelling_time_s"] = r.result.corpus_labelling_time;
      j["query_labelling_time_s"] = r.result.query_labelling_time;
      j["train_seconds"] = r.train_seconds;
      j["training_sources"] = training_sources(r.result.training_set);
      for (const auto& rr : r.result.rounds) {
        j["rounds"].push_back({{"round", rr.round}, {"candidates", rr.candidates}, {"positives", rr.positives},
                               {"negatives", rr.negatives}, {"topped_up", rr.topped_up}, {"tp", rr.true_positives},
                               {"fp", rr.false_positives}, {"missed", rr.missed}, {"labelling_time_s", rr.labelling_time},
                               {"effective_epsilon", rr.effective_epsilon}});
      }
      j["eval"] = {{"all", counts_json(r.eval.all)}, {"p_at_least_0_5", counts_json(r.eval.decision)}, {"shadow", counts_json(r.eval.shadow)}, {"small1", counts_json(r.eval.small1)},
                   {"ms_per_frame", r.eval.ms_per_frame}};
      for (const auto& p : r.eval.curve) {
        j["eval"]["curve"].push_back({{"score_threshold", p.score_threshold}, {"tpr", p.counts.tpr()}, {"fdr", p.counts.fdr()},
                                      {"fp_per_frame", p.counts.fp_per_frame()}});
      }
      out["rows"].push_back(j);
    }
  
    // tables.md and plots
    std::ostringstream md;
    md << "# surround-al results\n\n`" << out["command"].get<std::string>() << "`\n\n";
    md << "Evaluation: udacity-clips/gt shadow + small1, " << d.eval_images.size()
       << " annotated frames, rows >= " << o.horizon << " px, windows >= " << o.min_width << " px wide, pyramid step "
       << o.scale_factor << "; TPR, FDR, FP/frame, TP/frame at p >= 0.5 (the classifier's decision), the last two columns at p >= 0 (every detection). Labelling time: "
          "passive and corpus samples projected at " << d.oracle.time_model().corpus_label
       << " s a sample (seed Table 4.7); queried samples charged by the ground-truth oracle's time model.\n";
    for (const auto& family : o.families) {
      for (const std::size_t size : o.sizes) {
        md << "\n## " << family << ", " << size << " samples\n\n";
        md << "| Method | Data samples (pos/neg) | Total data | Labelling time | Total time | Indep. samples? | TPR | FDR | "
              "FP/frame | TP/frame | TPR (p >= 0) | FP/frame (p >= 0) |\n";
        md << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
        std::vector<al::Series> roc, fppf;
        double fp_max = 0.5;
        const Row* passive = nullptr;
        const Row* qbm = nullptr;
        for (const auto& r : rows) {
          if (r.family != family || r.samples != size) continue;
          if (r.method == QueryMethod::kPassive) passive = &r;
          if (r.method == QueryMethod::kMisclassification) qbm = &r;
          const bool independent = r.method == QueryMethod::kConfidenceUnlabelled || r.method == QueryMethod::kMisclassification;
          const double labelling = r.method == QueryMethod::kPassive ? r.result.corpus_labelling_time : r.result.query_labelling_time;
          char cells[256];
          std::snprintf(cells, sizeof cells, "%.3f | %.3f | %.3f | %.3f | %.3f | %.2f", r.eval.decision.tpr(),
                        r.eval.decision.fdr(), r.eval.decision.fp_per_frame(), r.eval.decision.tp_per_frame(),
                        r.eval.all.tpr(), r.eval.all.fp_per_frame());
          md << "| " << pretty(r.method) << " | " << r.samples << " (" << r.result.positives << "/" << r.result.negatives
             << ") | " << r.total_data << " | " << hours(labelling) << (r.method == QueryMethod::kPassive ? " [projected]" : "")
             << " | " << hours(r.result.corpus_labelling_time + r.result.query_labelling_time) << " | "
             << (independent ? "Yes" : "No") << " | " << cells << " |\n";
          al::Series a{legend(r.method), colour(r.method), {}}, b = a;
          for (auto it = r.eval.curve.rbegin(); it != r.eval.curve.rend(); ++it) {
            a.points.emplace_back(it->counts.fdr(), it->counts.tpr());
            b.points.emplace_back(it->counts.fp_per_frame(), it->counts.tpr());
            fp_max = std::max(fp_max, it->counts.fp_per_frame());
          }
          roc.push_back(std::move(a));
          fppf.push_back(std::move(b));
        }
        if (passive && qbm) {
        // FP/frame of each method at equal TPR (the lowest FP/frame of its curve among the points
        // with at least that TPR), and the passive / misclassification ratio (issue 5 target: >= 3x).
        const double levels[] = {0.25, 0.5, 0.6, 0.7, 0.75};
        md << "\nFP/frame at equal TPR (lowest FP/frame of the score-threshold curve with at least that TPR; - = "
              "never reached):\n\n| Method |";
        for (const double t : levels) md << " TPR " << t << " |";
        md << "\n|---|";
        for (std::size_t k = 0; k < std::size(levels); ++k) md << "---|";
        md << "\n";
        auto cell = [](double v) {
          char b[32];
          if (std::isnan(v)) return std::string("-");
          std::snprintf(b, sizeof b, "%.2f", v);
          return std::string(b);
        };
        for (const auto& r : rows) {
          if (r.family != family || r.samples != size) continue;
          md << "| " << pretty(r.method) << " |";
          for (const double t : levels) md << " " << cell(fp_per_frame_at(r.eval.curve, t)) << " |";
          md << "\n";
        }
        md << "| ratio passive / misclassification |";
        for (const double t : levels) {
          const double fp_p = fp_per_frame_at(passive->eval.curve, t), fp_q = fp_per_frame_at(qbm->eval.curve, t);
          if (std::isnan(fp_p) || std::isnan(fp_q)) md << " - |";
          else if (fp_q <= 0) md << " inf (QBM 0) |";
          else md << " " << cell(fp_p / fp_q) << "x |";
        }
        md << "\n";
      }
      const std::string stem = "al_" + family + "_" + std::to_string(size);
        const std::string title = family + ", " + std::to_string(size) + " samples, udacity-clips gt";
        cv::imwrite((o.out / (stem + "_roc.png")).string(),
                    al::draw_plot({"Recall vs 1-precision: " + title, "1 - precision (FDR)", "recall (TPR)", 1.0, 1.0}, roc));
        // The region that matters (the seed's target is 0.32 FP/frame): the axis is cut at 5 FP/frame;
        // curves beyond it run along the right edge.
        const double fp_axis = std::min(5.0, std::ceil(fp_max * 2) / 2);
        cv::imwrite((o.out / (stem + "_fppf.png")).string(),
                    al::draw_plot({"Recall vs FP/frame: " + title, "false positives per frame (axis cut at 5)",
                                   "recall (TPR)", fp_axis, 1.0},
                                  fppf));
      }
    }
    std::ofstream(o.out / "results.json") << out.dump(1) << "\n";
    std::ofstream(o.out / "tables.md") << md.str();
    return md.str();
  };

  std::vector<Row> rows;
  for (const auto& family : o.families) {
    for (const std::size_t size : o.sizes) {
      for (const QueryMethod method : o.methods) {
        std::unique_ptr<DetectorTrainer> trainer;
        if (family == "hog") {
          HogTrainerOptions h;
          h.svm.c = o.hog_c;
          h.svm.seed = unsigned(o.seed);
          trainer = create_hog_trainer(h);
        } else {
          HaarTrainerOptions h;
          h.cascade.num_stages = o.haar_stages;
          h.cascade.max_features = o.haar_features;
          h.cascade.max_weak_per_stage = o.haar_max_weak;
          h.cascade.num_threads = o.threads;
          h.cascade.seed = unsigned(o.seed);
          trainer = create_haar_trainer(h);
        }
        ActiveLearningParams p;
        p.method = method;
        p.samples = size;
        p.initial_size = o.initial;
        p.rounds = o.rounds;
        p.confidence.epsilon = o.epsilon;
        p.confidence.tau = o.tau;
        p.windows_per_frame = o.frame_windows;
        p.seed = o.seed;
        p.review_min_score = o.review_score;
        p.surplus = o.surplus;
        p.detect.min_width_px = o.min_width;
        p.detect.scale_factor = o.scale_factor;
        std::cerr << "surround-al: " << family << " " << query_method_name(method) << " " << size << "\n";
        const fs::path archive_dir = o.out / "archive" / (family + "-" + query_method_name(method) + "-" + std::to_string(size));
        fs::remove_all(archive_dir, ec);
        auto archive = SampleArchive::open(archive_dir.string());
        if (!archive.ok()) return fail(archive.status().message());
        GroundTruthOracle& oracle = d.oracle;
        const auto t0 = std::chrono::steady_clock::now();
        auto result = run_active_learning(*trainer, d.corpus, oracle, p, &*archive, &std::cerr);
        if (!result.ok()) return fail(family + " " + query_method_name(method) + " " + std::to_string(size) + ": " + result.status().message());
        Row row;
        row.family = family;
        row.method = method;
        row.samples = size;
        row.train_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        row.total_data = result->initial_size;
        for (const auto& s : result->training_set) row.total_data += s.round >= 1 || method == QueryMethod::kPassive;
        auto ev = evaluate(*result->detector, d, p.detect, o.horizon);
        if (!ev.ok()) return fail(ev.status().message());
        row.eval = *ev;
        row.result = std::move(*result);
        std::cerr << "  -> TPR " << row.eval.all.tpr() << "  FP/frame " << row.eval.all.fp_per_frame() << "  FDR "
                  << row.eval.all.fdr() << "  (" << row.train_seconds << " s training, " << row.eval.ms_per_frame
                  << " ms/frame)\n";
        rows.push_back(std::move(row));
        write_outputs(rows);  // a long study keeps every finished row on disk
      }
    }
  }

  std::cout << write_outputs(rows);
  std::cerr << "surround-al: wrote " << (o.out / "results.json") << ", " << (o.out / "tables.md") << " and the plots\n";
  return 0;
}
