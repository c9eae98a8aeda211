// surround-eval-lanes: scores lane detections against ground truth.
//
//   surround-eval-lanes --culane-pred /tmp/pred --culane-gt ../shared/data/culane-sample
//   surround-eval-lanes --tusimple-pred pred.json --tusimple-gt gt.json
//   surround-eval-lanes --types /tmp/types.csv --expect-left dashed --expect-right solid
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "surround/lane/lane_metrics.hpp"

namespace fs = std::filesystem;
using namespace surround;
using lane::ImageLane;

namespace {

constexpr const char* kUsage =
    "usage: surround-eval-lanes MODE [options]\n"
    "\n"
    "CULane (each lane drawn 30 px wide; a prediction is correct when IoU > 0.5, one-to-one):\n"
    "  --culane-pred DIR   predicted *.lines.txt (same relative paths as the ground truth)\n"
    "  --culane-gt DIR     ground-truth *.lines.txt; the image size is read from the .jpg next to\n"
    "                      each file (else --size WxH, default 1640x590)\n"
    "  --size WxH          canvas size when there is no image\n"
    "  --width PX          lane width [px], default 30\n"
    "  Reports all lanes and the two ego boundaries (the lanes nearest the image centre at the\n"
    "  bottom row, on either side; chosen the same way in prediction and truth).\n"
    "TuSimple (accuracy, FP, FN; 20 px threshold, 85 % of points):\n"
    "  --tusimple-pred FILE --tusimple-gt FILE   JSON lines with raw_file, h_samples, lanes\n"
    "Marking types (a CSV from surround-lanes --types-out):\n"
    "  --types FILE --expect-left TYPE --expect-right TYPE   TYPE: solid|dashed|botts_dots|not_detected\n"
    "  --help\n";

int fail(const std::string& m) {
  std::cerr << "surround-eval-lanes: " << m << "\n";
  return 2;
}

int eval_culane(const std::string& pred_dir, const std::string& gt_dir, int def_w, int def_h, int width_px) {
  std::error_code ec;
  if (!fs::is_directory(gt_dir, ec)) return fail("--culane-gt '" + gt_dir + "' is not a readable directory");
  if (!fs::is_directory(pred_dir, ec)) return fail("--culane-pred '" + pred_dir + "' is not a readable directory");
  std::vector<fs::path> gts;
  for (auto it = fs::recursive_directory_iterator(gt_dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (it->is_regular_file() && name.size() > 10 && name.substr(name.size() - 10) == ".lines.txt") {
      gts.push_back(it->path());
    }
  }
  if (gts.empty()) return fail("no *.lines.txt under '" + gt_dir + "'");
  std::sort(gts.begin(), gts.end());
  lane::DetectionCounts all, ego;
  int missing = 0;
  for (const auto& g : gts) {
    const fs::path rel = fs::relative(g, gt_dir);
    auto truth = lane::read_culane_lines(g.string());
    if (!truth.ok()) return fail(truth.status().message());
    std::vector<ImageLane> pred;
    const fs::path p = fs::path(pred_dir) / rel;
    if (fs::exists(p)) {
      auto r = lane::read_culane_lines(p.string());
      if (!r.ok()) return fail(r.status().message());
      pred = *r;
    } else {
      ++missing;
    }
    int w = def_w, h = def_h;
    std::string img = g.string();
    img = img.substr(0, img.size() - 10) + ".jpg";
    if (fs::exists(img)) {
      const cv::Mat m = cv::imread(img, cv::IMREAD_GRAYSCALE);
      if (!m.empty()) {
        w = m.cols;
        h = m.rows;
      }
    }
    all += lane::culane_match(pred, *truth, w, h, width_px);
    ego += lane::culane_match(lane::ego_lanes(pred, w, h), lane::ego_lanes(*truth, w, h), w, h, width_px);
  }
  auto report = [](const char* name, const lane::DetectionCounts& c) {
    std::printf("%-18s TP %4d  FP %4d  FN %4d  precision %.3f  recall %.3f  F1 %.3f\n", name, c.true_positives,
                c.false_positives, c.false_negatives, c.precision(), c.recall(), c.f1());
  };
  std::printf("CULane metric over %zu frames (%d without a prediction file), lane width %d px, IoU > 0.5\n",
              gts.size(), missing, width_px);
  report("all lanes", all);
  report("ego boundaries", ego);
  return 0;
}

int eval_tusimple(const std::string& pred_path, const std::string& gt_path) {
  auto pred = lane::read_tusimple_json_lines(pred_path);
  if (!pred.ok()) return fail(pred.status().message());
  auto gt = lane::read_tusimple_json_lines(gt_path);
  if (!gt.ok()) return fail(gt.status().message());
  auto s = lane::tusimple_score(*pred, *gt);
  if (!s.ok()) return fail(s.status().message());
  std::printf("TuSimple metric over %zu frames: accuracy %.4f  FP %.4f  FN %.4f\n", gt->size(), s->accuracy, s->fp,
              s->fn);
  return 0;
}

int eval_types(const std::string& path, const std::string& left, const std::string& right) {
  const std::vector<std::string> allowed = {"solid", "dashed", "botts_dots", "not_detected"};
  for (const auto& t : {left, right}) {
    if (std::find(allowed.begin(), allowed.end(), t) == allowed.end()) {
      return fail("--expect-left/--expect-right must be one of solid, dashed, botts_dots, not_detected; got '" + t +
                  "'");
    }
  }
  std::ifstream in(path);
  if (!in) return fail("cannot open '" + path + "'");
  std::string line;
  std::getline(in, line);
  if (line.rfind("frame,file,left_left,left,right,right_right", 0) != 0) {
    return fail("'" + path + "' is not a surround-lanes --types-out CSV (header differs)");
  }
  int frames = 0, left_ok = 0, right_ok = 0, both_ok = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string tok;
    while (std::getline(ss, tok, ',')) f.push_back(tok);
    if (f.size() != 6) return fail(path + ": a row needs 6 fields: " + line);
    ++frames;
    const bool l = f[3] == left, r = f[4] == right;
    left_ok += l;
    right_ok += r;
    both_ok += l && r;
  }
  if (frames == 0) return fail("'" + path + "' has no frames");
  std::printf("marking types over %d frames: left %s %.1f%%  right %s %.1f%%  both %.1f%%\n", frames, left.c_str(),
              100.0 * left_ok / frames, right.c_str(), 100.0 * right_ok / frames, 100.0 * both_ok / frames);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  std::string culane_pred, culane_gt, ts_pred, ts_gt, types, exp_left, exp_right;
  int w = 1640, h = 590, width_px = 30;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= args.size()) return false;
      out = args[++i];
      return true;
    };
    std::string v;
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (a == "--culane-pred") {
      if (!value(culane_pred)) return fail("--culane-pred needs a directory (see --help)");
    } else if (a == "--culane-gt") {
      if (!value(culane_gt)) return fail("--culane-gt needs a directory (see --help)");
    } else if (a == "--tusimple-pred") {
      if (!value(ts_pred)) return fail("--tusimple-pred needs a file (see --help)");
    } else if (a == "--tusimple-gt") {
      if (!value(ts_gt)) return fail("--tusimple-gt needs a file (see --help)");
    } else if (a == "--types") {
      if (!value(types)) return fail("--types needs a file (see --help)");
    } else if (a == "--expect-left") {
      if (!value(exp_left)) return fail("--expect-left needs a type (see --help)");
    } else if (a == "--expect-right") {
      if (!value(exp_right)) return fail("--expect-right needs a type (see --help)");
    } else if (a == "--size") {
      if (!value(v) || std::sscanf(v.c_str(), "%dx%d", &w, &h) != 2 || w <= 0 || h <= 0 || w > 100000 || h > 100000) {
        return fail("--size needs WxH, e.g. 1640x590");
      }
    } else if (a == "--width") {
      if (!value(v) || std::sscanf(v.c_str(), "%d", &width_px) != 1 || width_px < 1 || width_px > 1000) {
        return fail("--width needs a lane width in [1, 1000] px");
      }
    } else {
      return fail("unknown flag '" + a + "' (see --help)");
    }
  }
  const int modes = (!culane_pred.empty() || !culane_gt.empty()) + (!ts_pred.empty() || !ts_gt.empty()) + !types.empty();
  if (modes != 1) return fail("choose one mode: --culane-pred/--culane-gt, --tusimple-pred/--tusimple-gt or --types");
  if (!culane_pred.empty() || !culane_gt.empty()) {
    if (culane_pred.empty() || culane_gt.empty()) return fail("CULane needs both --culane-pred and --culane-gt");
    return eval_culane(culane_pred, culane_gt, w, h, width_px);
  }
  if (!ts_pred.empty() || !ts_gt.empty()) {
    if (ts_pred.empty() || ts_gt.empty()) return fail("TuSimple needs both --tusimple-pred and --tusimple-gt");
    return eval_tusimple(ts_pred, ts_gt);
  }
  if (exp_left.empty() || exp_right.empty()) return fail("--types needs --expect-left and --expect-right");
  return eval_types(types, exp_left, exp_right);
}
