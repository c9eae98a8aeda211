// surround-eval-image-tracking: recall vs false positives per frame of detection alone
// (surround-detect), image tracking alone (surround-track --no-lanes) and integrated tracking
// (surround-track) on hand-made ground truth, like the seed's Fig. 5.13 and Tables 5.4-5.5.
//
//   surround-eval-image-tracking --runs runs.csv --curve-out curve.csv --plot recall_fp.png
// runs.csv, one run a line: series,threshold,gt,results (# comments allowed), e.g.
//   detection,0.6,../shared/data/udacity-clips/gt/shadow/gt.txt,/tmp/shadow-det.txt
//   tracking,0.6,../shared/data/udacity-clips/gt/shadow/gt.txt,/tmp/shadow-trk-nolanes-0.6.txt
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "cli_args.hpp"
#include "plots.hpp"
#include "surround/detect/detection_metrics.hpp"
#include "surround/eval/box_tracking_metrics.hpp"
#include "surround/eval/motchallenge.hpp"
#include "tool_support.hpp"

namespace fs = std::filesystem;
using namespace surround;

namespace {

constexpr const char* kUsage =
    "usage: surround-eval-image-tracking --runs FILE [--curve-out CSV] [--plot PNG] [--x-max FP]\n"
    "\n"
    "Scores MOTChallenge result files (surround-detect / surround-track output) against hand-made\n"
    "ground truth on its annotated frames (frames.txt beside the gt file): a box is a true positive\n"
    "when IoU > 0.5 with a flag-1 box, ignored on a flag-0 box (Eq. 2.2, core/detect's counting), and\n"
    "the image-box CLEAR MOT / IDF1 of the tracks (core/eval, IoU >= 0.5) on the same frames.\n"
    "  --runs FILE     CSV lines 'series,threshold,gt,results[,min_score]': the boxes of `results` with\n"
    "                  score >= min_score (default: threshold) are one point of `series` labelled\n"
    "                  threshold; the runs of one (series, threshold) on several clips are summed.\n"
    "                  Series named 'detection' are the baseline. min_score 0 scores a tracker run\n"
    "                  made at detection threshold `threshold` as it is (its output score is the track score).\n"
    "  --curve-out CSV every point: series,threshold,frames,vehicles,tp,fp,recall,fp_per_frame,mota,motp,idf1,switches\n"
    "  --baseline-out CSV  the dense detection curve (every distinct score as threshold) the matched\n"
    "                  operating points are read from: the least FP/frame reaching each recall\n"
    "  --fp-levels L   FP/frame levels of the best-recall table (seed Table 5.4), default 0.04,0.08,0.15,0.2,0.5\n"
    "  --recall-levels L  recall levels of the least-FP/frame table (Table 5.5), default 0.6,0.65,0.7,0.75\n"
    "  --plot PNG      recall vs FP/frame, one curve per series (x axis up to --x-max, default 3);\n"
    "                  the detection series is drawn from its dense curve\n";

int fail(const std::string& m, int code = 2) {
  std::cerr << "surround-eval-image-tracking: " << m << "\n";
  return code;
}

struct Run {
  std::string series, gt, results;
  double threshold = 0;  // the point's label (and, without min_score, the score filter)
  double min_score = 0;  // boxes scoring less are dropped
};

struct Point {
  std::string series;
  double threshold = 0;
  detect::DetectionCounts counts;
  eval::BoxTrackingMetrics mot;
};

Result<std::vector<Run>> read_runs(const std::string& path) {
  std::ifstream in(path);
  if (!in) return not_found("cannot read --runs '" + path + "'");
  std::vector<Run> runs;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string item;
    while (std::getline(ss, item, ',')) f.push_back(item);
    char* end = nullptr;
    const bool shape = f.size() == 4 || f.size() == 5;
    const double t = shape ? std::strtod(f[1].c_str(), &end) : NAN;
    bool good = shape && end != f[1].c_str() && !*end && t >= 0 && t <= 1;
    double min_score = t;
    if (good && f.size() == 5) {
      min_score = std::strtod(f[4].c_str(), &end);
      good = end != f[4].c_str() && !*end && min_score >= 0 && min_score <= 1;
    }
    if (!good) {
      return invalid_argument(path + " line " + std::to_string(n) +
                              ": expected 'series,threshold,gt,results[,min_score]' with threshold and min_score in [0, 1]");
    }
    runs.push_back({f[0], f[2], f[3], t, min_score});
  }
  if (runs.empty()) return invalid_argument(path + " lists no runs");
  return runs;
}

// The least FP/frame of the baseline's dense curve (every distinct score as threshold) among its
// points with recall >= `recall`: what detection alone needs to reach that recall (NaN if it never does).
double fp_at_recall(const std::vector<detect::CurvePoint>& curve, double recall) {
  double best = NAN;
  for (const auto& p : curve) {
    if (p.counts.tpr() + 1e-12 < recall) continue;
    if (!(p.counts.fp_per_frame() >= best)) best = p.counts.fp_per_frame();
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  auto args = cli::Args::parse(argc, argv, {{"runs"}, {"curve-out"}, {"baseline-out"}, {"plot"}, {"x-max"}, {"fp-levels"}, {"recall-levels"}, {"help", false}});
  if (!args.ok()) return fail(args.status().message());
  if (args->has("help")) {
    std::cout << kUsage;
    return 0;
  }
  auto runs_path = args->require("runs");
  if (!runs_path.ok()) return fail(runs_path.status().message());
  auto x_max = args->number_or("x-max", 3.0, 0.01, 1000.0);
  if (!x_max.ok()) return fail(x_max.status().message());
  auto runs = read_runs(*runs_path);
  if (!runs.ok()) return fail(runs.status().message());

  std::map<std::pair<std::string, double>, std::vector<detect::EvalFrame>> det_frames;
  std::map<std::pair<std::string, double>, std::vector<eval::BoxFrame>> mot_frames;
  std::map<std::string, std::vector<eval::MotRecord>> gt_cache;
  std::map<std::string, std::set<int>> frames_cache;
  int clip = 0;
  for (const Run& run : *runs) {
    if (!gt_cache.count(run.gt)) {
      auto gt = eval::read_motchallenge_file(run.gt);
      if (!gt.ok()) return fail(gt.status().message(), 1);
      gt_cache[run.gt] = *gt;
      const fs::path frames_txt = fs::path(run.gt).parent_path() / "frames.txt";
      auto list = tools::read_frame_list(frames_txt.string());
      if (!list.ok()) return fail(list.status().message() + " (the annotated frames of " + run.gt + ")", 1);
      frames_cache[run.gt] = *list;
    }
    auto res = eval::read_motchallenge_file(run.results);
    if (!res.ok()) return fail(res.status().message(), 1);
    std::vector<eval::MotRecord> kept;
    for (const auto& r : *res) {
      if (r.confidence >= run.min_score) kept.push_back(r);
    }
    // Ids offset per run so that clips summed into one point never share an id.
    const std::int64_t offset = 1000000LL * ++clip;
    auto boxes = eval::box_frames_from_motchallenge(kept, gt_cache[run.gt], frames_cache[run.gt]);
    auto& det = det_frames[{run.series, run.threshold}];
    auto& mot = mot_frames[{run.series, run.threshold}];
    for (eval::BoxFrame& f : boxes) {
      detect::EvalFrame d;
      for (eval::EvalBox& b : f.tracks) {
        ImageDetection x;
        x.left_px = b.left_px;
        x.top_px = b.top_px;
        x.width_px = b.width_px;
        x.height_px = b.height_px;
        for (const auto& r : kept) {
          if (r.frame == f.frame && r.bb_left == b.left_px && r.bb_top == b.top_px) x.score = r.confidence;
        }
        d.detections.push_back(x);
        b.id += offset;
      }
      std::sort(d.detections.begin(), d.detections.end(),
                [](const ImageDetection& a, const ImageDetection& b) { return a.score > b.score; });
      for (eval::EvalBox& b : f.truth) {
        d.truth.push_back({b.left_px, b.top_px, b.width_px, b.height_px, b.must_detect});
        b.id += offset;
      }
      det.push_back(std::move(d));
      mot.push_back(std::move(f));
    }
  }

  std::vector<Point> points;
  for (const auto& [key, frames] : det_frames) {
    Point p;
    p.series = key.first;
    p.threshold = key.second;
    p.counts = detect::count_frames(frames, 0.0);
    p.mot = eval::evaluate_box_tracking(mot_frames[key], {});
    points.push_back(p);
  }

  std::printf("| series | threshold | frames | vehicles | TP | FP | recall | FP/frame | MOTA | MOTP (1-IoU) | IDF1 | ID sw |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Point& p : points) {
    std::printf("| %s | %.2f | %ld | %ld | %ld | %ld | %.3f | %.3f | %.3f | %.3f | %.3f | %d |\n", p.series.c_str(),
                p.threshold, p.counts.frames, p.counts.vehicles, p.counts.true_positives, p.counts.false_positives,
                p.counts.tpr(), p.counts.fp_per_frame(), p.mot.clear.mota, p.mot.clear.motp, p.mot.clear.identity.idf1,
                p.mot.clear.identity_switches);
  }

  // Matched operating points: each tracking point against detection at the same recall.
  // The baseline's dense curve from its lowest-threshold runs (a detector's boxes at threshold t are its
  // boxes at a lower threshold with score >= t).
  std::vector<detect::CurvePoint> baseline;
  for (const auto& [key, frames] : det_frames) {
    if (key.first == "detection") {
      baseline = detect::detection_curve(frames);
      break;
    }
  }
  if (!baseline.empty()) {
    std::printf("\n| series | threshold | recall | FP/frame | detection alone: least FP/frame at >= that recall | FP/frame reduction |\n");
    std::printf("|---|---|---|---|---|---|\n");
    for (const Point& p : points) {
      if (p.series == "detection") continue;
      const double base = fp_at_recall(baseline, p.counts.tpr());
      std::printf("| %s | %.2f | %.3f | %.3f | %.3f | %s |\n", p.series.c_str(), p.threshold, p.counts.tpr(),
                  p.counts.fp_per_frame(), base,
                  std::isfinite(base) && base > 0
                      ? (std::to_string(static_cast<int>(std::lround(100.0 * (1.0 - p.counts.fp_per_frame() / base)))) + " %").c_str()
                      : "n/a");
    }
  }

  // Seed Tables 5.4 / 5.5: each series' best recall at <= an FP/frame, and least FP/frame at >= a
  // recall, over its points (detection: its dense curve).
  auto fp_levels = args->list_or("fp-levels", {"0.04", "0.08", "0.15", "0.2", "0.5"});
  auto recall_levels = args->list_or("recall-levels", {"0.6", "0.65", "0.7", "0.75"});
  if (!fp_levels.ok()) return fail(fp_levels.status().message());
  if (!recall_levels.ok()) return fail(recall_levels.status().message());
  std::map<std::string, std::vector<std::pair<double, double>>> curves;  // series -> (recall, fp/frame)
  for (const Point& p : points) {
    if (p.series != "detection" || baseline.empty()) curves[p.series].emplace_back(p.counts.tpr(), p.counts.fp_per_frame());
  }
  for (const auto& p : baseline) curves["detection"].emplace_back(p.counts.tpr(), p.counts.fp_per_frame());
  std::printf("\n| best recall at FP/frame <= |");
  for (const auto& [name, c] : curves) std::printf(" %s |", name.c_str());
  std::printf("\n|---|");
  for (std::size_t i = 0; i < curves.size(); ++i) std::printf("---|");
  std::printf("\n");
  for (const std::string& level : *fp_levels) {
    const double x = std::atof(level.c_str());
    std::printf("| %s |", level.c_str());
    for (const auto& [name, c] : curves) {
      double best = NAN;
      for (const auto& [r, fp] : c) {
        if (fp <= x + 1e-12 && !(r <= best)) best = r;
      }
      std::printf(" %.3f |", best);
    }
    std::printf("\n");
  }
  std::printf("\n| least FP/frame at recall >= |");
  for (const auto& [name, c] : curves) std::printf(" %s |", name.c_str());
  std::printf("\n|---|");
  for (std::size_t i = 0; i < curves.size(); ++i) std::printf("---|");
  std::printf("\n");
  for (const std::string& level : *recall_levels) {
    const double y = std::atof(level.c_str());
    std::printf("| %s |", level.c_str());
    for (const auto& [name, c] : curves) {
      double best = NAN;
      for (const auto& [r, fp] : c) {
        if (r + 1e-12 >= y && !(fp >= best)) best = fp;
      }
      std::printf(" %.3f |", best);
    }
    std::printf("\n");
  }

  if (auto out = args->get("curve-out")) {
    std::ofstream f(*out);
    f << "series,threshold,frames,vehicles,tp,fp,recall,fp_per_frame,mota,motp,idf1,switches\n";
    for (const Point& p : points) {
      f << p.series << ',' << p.threshold << ',' << p.counts.frames << ',' << p.counts.vehicles << ','
        << p.counts.true_positives << ',' << p.counts.false_positives << ',' << p.counts.tpr() << ','
        << p.counts.fp_per_frame() << ',' << p.mot.clear.mota << ',' << p.mot.clear.motp << ','
        << p.mot.clear.identity.idf1 << ',' << p.mot.clear.identity_switches << '\n';
    }
    if (!f) return fail("cannot write '" + *out + "'", 1);
  }
  if (auto out = args->get("baseline-out"); out && !baseline.empty()) {
    std::ofstream f(*out);
    f << "score_threshold,recall,fp_per_frame\n";
    for (const auto& p : baseline) f << p.score_threshold << ',' << p.counts.tpr() << ',' << p.counts.fp_per_frame() << '\n';
    if (!f) return fail("cannot write '" + *out + "'", 1);
  }
  if (auto png = args->get("plot")) {
    const std::vector<cv::Scalar> colours = {{200, 80, 0}, {0, 140, 255}, {40, 160, 40}, {180, 0, 180}, {0, 0, 200}, {110, 110, 110}};
    std::map<std::string, al::Series> series;
    for (const Point& p : points) {
      auto& s = series[p.series];
      s.name = p.series;
      s.points.emplace_back(p.counts.fp_per_frame(), p.counts.tpr());
    }
    if (!baseline.empty()) {
      auto& s = series["detection"];
      s.points.clear();
      for (const auto& p : baseline) s.points.emplace_back(p.counts.fp_per_frame(), p.counts.tpr());
    }
    std::vector<al::Series> list;
    for (auto& [name, s] : series) {
      std::sort(s.points.begin(), s.points.end(), [](const cv::Point2d& a, const cv::Point2d& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
      s.colour = colours[list.size() % colours.size()];
      list.push_back(s);
    }
    const cv::Mat img = al::draw_plot({"Recall vs FP/frame (udacity gt)", "false positives per frame", "recall", *x_max, 1.0}, list);
    if (!cv::imwrite(*png, img)) return fail("cannot write '" + *png + "'", 1);
  }
  return 0;
}
