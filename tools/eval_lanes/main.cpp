// surround-eval-lanes: scores lane detections against ground truth.
//
//   surround-eval-lanes --culane-pred /tmp/pred --culane-gt ../shared/data/culane-sample
//   surround-eval-lanes --tusimple-pred pred.json --tusimple-gt gt.json
//   surround-eval-lanes --types /tmp/types.csv --expect-left dashed --expect-right solid
//   surround-eval-lanes --synthetic-drive /tmp/lanes-free-flow --out /tmp/free-flow.json
//   surround-eval-lanes --synthetic-drive /tmp/lane-dense-100 --mask-vehicles truth
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <opencv2/imgproc.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "surround/common/config.hpp"
#include "surround/drive/drive.hpp"
#include "surround/lane/lane_metrics.hpp"
#include "surround/lane/lane_params.hpp"
#include "surround/lane/synthetic_evaluation.hpp"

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
    "  --per-frame         also print each frame's counts and the best IoU of each truth ego lane\n"
    "  --culane-report FILE.csv  also write one row per frame and ego side (truth or predicted ego lane):\n"
    "                      matched or why not (no_prediction, wrong_side, extent, lateral_offset,\n"
    "                      far_shape, wrong_marking; spurious: a predicted ego lane on a side without\n"
    "                      truth), the IoUs and offsets behind it; prints the table of causes\n"
    "  --culane-overlay DIR  also write DIR/<frame>.png: the image, truth ego lanes 30 px wide in green,\n"
    "                      all truth lanes thin blue, predicted lanes red, the ego causes as text\n"
    "  Reports all lanes and the two ego boundaries (the lanes nearest the image centre at the\n"
    "  bottom row, on either side; chosen the same way in prediction and truth).\n"
    "TuSimple (accuracy, FP, FN; 20 px threshold, 85 % of points):\n"
    "  --tusimple-pred FILE --tusimple-gt FILE   JSON lines with raw_file, h_samples, lanes\n"
    "Marking types (a CSV from surround-lanes --types-out):\n"
    "  --types FILE --expect-left TYPE --expect-right TYPE   TYPE: solid|dashed|botts_dots|not_detected\n"
    "Synthetic drive (surround-sim output with ground truth; Table 5.2 of the seed):\n"
    "  --synthetic-drive DIR   runs the lane tracker over the drive's frames with its CAN speed\n"
    "  --camera FILE           calibration YAML overriding the drive's calibration.yaml\n"
    "  --warm-up S             seconds from the first frame processed but not scored, default 0\n"
    "  --mask-vehicles M      none | truth: give the tracker no vehicle boxes (default) or the ground\n"
    "                          truth's image boxes, whose marking candidates are then not fitted\n"
    "                          (Section 5.4.1, Eq. 5.7-5.8)\n"
    "  --lane-config FILE      YAML whose `lane` section overrides the lane parameters (as\n"
    "                          deploy/config/lane.yaml), e.g. lane.vehicle_mask.mask_ridge\n"
    "  --out FILE.json         also write the figures as JSON\n"
    "  --frames-csv FILE       also write each scored frame: time, candidates, removed, boxes, the\n"
    "                          estimated and true x at 20 m of the four boundaries [m] and their\n"
    "                          estimated and true marking types\n"
    "  Prints MAE and std of |x_est - x_true| at 10, 20, 40 m [cm], detected and typed-right shares.\n"
    "  --help\n";

int fail(const std::string& m) {
  std::cerr << "surround-eval-lanes: " << m << "\n";
  return 2;
}

int eval_culane(const std::string& pred_dir, const std::string& gt_dir, int def_w, int def_h, int width_px,
                bool per_frame, const std::string& report_path, const std::string& overlay_dir) {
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
  std::ofstream csv;
  if (!report_path.empty()) {
    csv.open(report_path);
    if (!csv) return fail("cannot write --culane-report '" + report_path + "'");
    csv << "frame,side,has_truth,has_prediction,cause,iou,best_iou_any,pred_top_y,pred_bottom_y,truth_top_y,"
              "truth_bottom_y,median_dx_px,near_dx_px,far_dx_px,iou_resampled,iou_shifted\n";
  }
  if (!overlay_dir.empty()) {
    std::error_code e2;
    fs::create_directories(overlay_dir, e2);
    if (!fs::is_directory(overlay_dir)) return fail("cannot create --culane-overlay directory '" + overlay_dir + "'");
  }
  std::map<std::string, int> cause_count[2];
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
    cv::Mat colour;
    if (fs::exists(img)) {
      colour = cv::imread(img, cv::IMREAD_COLOR);
      if (!colour.empty()) {
        w = colour.cols;
        h = colour.rows;
      }
    }
    const lane::DetectionCounts a = lane::culane_match(pred, *truth, w, h, width_px);
    const auto pe = lane::ego_lanes(pred, w, h), te = lane::ego_lanes(*truth, w, h);
    const lane::DetectionCounts e = lane::culane_match(pe, te, w, h, width_px);
    all += a;
    ego += e;
    if (csv.is_open() || !overlay_dir.empty()) {
      const auto diag = lane::diagnose_ego_lanes(pred, *truth, w, h, width_px);
      std::string text;
      for (const auto& d : diag) {
        const char* cause = lane::ego_loss_cause_name(d.cause);
        ++cause_count[d.side][cause];
        text += std::string(d.side == 0 ? "L " : "R ") + cause + " " + cv::format("%.2f  ", d.iou);
        if (!csv.is_open()) continue;
        auto num = [](double v) { return std::isfinite(v) ? cv::format("%.3f", v) : std::string(); };
        csv << rel.string() << ',' << (d.side == 0 ? "left" : "right") << ',' << d.has_truth << ','
               << d.has_prediction << ',' << cause << ',' << num(d.iou) << ',' << num(d.best_iou_any) << ','
               << num(d.pred_top_y) << ',' << num(d.pred_bottom_y) << ',' << num(d.truth_top_y) << ','
               << num(d.truth_bottom_y) << ',' << num(d.median_dx) << ',' << num(d.near_dx) << ','
               << num(d.far_dx) << ',' << num(d.iou_resampled) << ',' << num(d.iou_shifted) << '\n';
      }
      if (!overlay_dir.empty()) {
        if (colour.empty()) colour = cv::Mat(h, w, CV_8UC3, cv::Scalar(0, 0, 0));
        auto poly = [](const ImageLane& l) {
          std::vector<cv::Point> pts;
          for (const auto& q : l) pts.emplace_back(static_cast<int>(std::lround(q.x())), static_cast<int>(std::lround(q.y())));
          return pts;
        };
        cv::Mat layer = colour.clone();
        for (const auto& t : te) cv::polylines(layer, poly(t), false, cv::Scalar(0, 200, 0), width_px);
        cv::addWeighted(layer, 0.4, colour, 0.6, 0.0, colour);
        for (const auto& t : *truth) cv::polylines(colour, poly(t), false, cv::Scalar(255, 0, 0), 1);
        for (const auto& q : pred) cv::polylines(colour, poly(q), false, cv::Scalar(0, 0, 255), 2);
        cv::putText(colour, rel.string() + "  " + text, cv::Point(10, 30), cv::FONT_HERSHEY_SIMPLEX, 0.8,
                    cv::Scalar(255, 255, 255), 2);
        fs::path o = fs::path(overlay_dir) / rel;
        o.replace_extension("");
        o.replace_extension(".png");
        fs::create_directories(o.parent_path(), ec);
        if (!cv::imwrite(o.string(), colour)) return fail("cannot write overlay '" + o.string() + "'");
      }
    }
    if (per_frame) {
      // Each truth ego lane's best IoU with any predicted ego lane.
      std::printf("%s  all TP %d FP %d FN %d  ego TP %d FP %d FN %d  ego IoU", rel.string().c_str(), a.true_positives,
                  a.false_positives, a.false_negatives, e.true_positives, e.false_positives, e.false_negatives);
      for (const auto& t : te) {
        double best = 0;
        for (const auto& q : pe) best = std::max(best, lane::culane_iou(q, t, w, h, width_px));
        std::printf(" %.2f", best);
      }
      std::printf("\n");
    }
  }
  auto report = [](const char* name, const lane::DetectionCounts& c) {
    std::printf("%-18s TP %4d  FP %4d  FN %4d  precision %.3f  recall %.3f  F1 %.3f\n", name, c.true_positives,
                c.false_positives, c.false_negatives, c.precision(), c.recall(), c.f1());
  };
  std::printf("CULane metric over %zu frames (%d without a prediction file), lane width %d px, IoU > 0.5\n",
              gts.size(), missing, width_px);
  report("all lanes", all);
  report("ego boundaries", ego);
  if (!report_path.empty() || !overlay_dir.empty()) {
    std::printf("ego lanes by cause (truth sides; spurious: predicted side without truth)\n");
    std::printf("%-16s %6s %6s\n", "cause", "left", "right");
    for (int c = 0; c <= static_cast<int>(lane::EgoLossCause::kSpurious); ++c) {
      const char* name = lane::ego_loss_cause_name(static_cast<lane::EgoLossCause>(c));
      std::printf("%-16s %6d %6d\n", name, cause_count[0][name], cause_count[1][name]);
    }
  }
  if (csv.is_open() && !csv.flush()) return fail("writing --culane-report '" + report_path + "' failed");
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

const char* boundary_name(BoundaryPosition p) {
  switch (p) {
    case BoundaryPosition::kLeftOfLeftLane: return "left of left lane";
    case BoundaryPosition::kEgoLeft: return "ego left";
    case BoundaryPosition::kEgoRight: return "ego right";
    case BoundaryPosition::kRightOfRightLane: return "right of right lane";
  }
  return "?";
}

int eval_synthetic(const std::string& dir, const std::string& camera_path, double warm_up, const std::string& out,
                   lane::VehicleMasking masking, const std::string& lane_config, const std::string& frames_csv) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return fail("--synthetic-drive '" + dir + "' is not a readable directory");
  auto drive = drive::read_drive(dir);
  if (!drive.ok()) return fail(drive.status().message());
  if (drive->ground_truth.empty()) {
    return fail("drive '" + dir + "' has no ground truth; generate one with surround-sim --preset P --out DIR");
  }
  std::optional<camera::PinholeCamera> cam;
  if (!camera_path.empty()) {
    auto c = camera::PinholeCamera::load(camera_path);
    if (!c.ok()) return fail(c.status().message());
    cam = *c;
  }
  lane::LaneParams params;
  if (!lane_config.empty()) {
    auto cfg = ConfigReader::from_file(lane_config);
    if (!cfg.ok()) return fail(cfg.status().message());
    auto p = lane::load_lane_params(cfg->section("lane"));
    if (!p.ok()) return fail(lane_config + ": " + p.status().message());
    if (Status s = cfg->finish(); !s.ok()) return fail(lane_config + ": " + s.message());
    params = *p;
  }
  lane::SyntheticEvaluationOptions options;
  options.warm_up = warm_up;
  options.mask_vehicles = masking;
  options.keep_frames = !frames_csv.empty();
  auto eval = lane::evaluate_synthetic_drive(*drive, params, cam, options);
  if (!eval.ok()) return fail(eval.status().message());

  const bool calibrated = cam || drive->camera;
  std::printf("Synthetic drive '%s' (%s, seed %llu, %.1f s): %d frames, %d scored, %d without CAN; camera %s\n\n",
              dir.c_str(), drive->info.preset.c_str(), static_cast<unsigned long long>(drive->info.seed),
              drive->info.duration, eval->frames, eval->frames_scored, eval->frames_without_can,
              calibrated ? "calibrated" : "estimated");
  std::printf("Vehicle masking %s: %lld vehicle boxes given, %lld of %lld marking candidates removed (%.2f%%)\n\n",
              lane::vehicle_masking_name(masking), static_cast<long long>(eval->vehicle_boxes),
              static_cast<long long>(eval->candidates_on_vehicles), static_cast<long long>(eval->candidates),
              eval->candidates ? 100.0 * eval->candidates_on_vehicles / eval->candidates : 0.0);
  std::printf("| boundary | MAE 10 m [cm] | std 10 m | MAE 20 m [cm] | std 20 m | MAE 40 m [cm] | std 40 m "
              "| MAE 40 m, Eq. 7.1 only [cm] | detected | type right |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  nlohmann::json j;
  j["drive"] = dir;
  j["preset"] = drive->info.preset;
  j["seed"] = drive->info.seed;
  j["frames"] = eval->frames;
  j["frames_scored"] = eval->frames_scored;
  j["frames_without_can"] = eval->frames_without_can;
  j["warm_up_s"] = warm_up;
  j["calibrated"] = calibrated;
  j["mask_vehicles"] = lane::vehicle_masking_name(masking);
  j["lane_config"] = lane_config;
  j["vehicle_boxes"] = eval->vehicle_boxes;
  j["candidates"] = eval->candidates;
  j["candidates_on_vehicles"] = eval->candidates_on_vehicles;
  j["boundaries"] = nlohmann::json::array();
  auto cm = [](double m) { return 100.0 * m; };
  for (const auto& b : eval->boundaries) {
    std::printf("| %s |", boundary_name(b.position));
    nlohmann::json jb;
    jb["position"] = static_cast<int>(b.position);
    jb["name"] = boundary_name(b.position);
    for (std::size_t i = 0; i < lane::kEvaluationDistances.size(); ++i) {
      const auto& s = b.at[i];
      if (s.samples) {
        std::printf(" %.1f | %.1f |", cm(s.mean_abs_error), cm(s.std_abs_error));
      } else {
        std::printf(" - | - |");
      }
      nlohmann::json js;
      js["z_m"] = lane::kEvaluationDistances[i];
      js["samples"] = s.samples;
      js["mae_cm"] = cm(s.mean_abs_error);
      js["std_cm"] = cm(s.std_abs_error);
      jb["at"].push_back(js);
    }
    const auto& p = b.at_40m_polynomial;
    if (p.samples) {
      std::printf(" %.1f |", cm(p.mean_abs_error));
    } else {
      std::printf(" - |");
    }
    jb["at_40m_polynomial"] = {{"samples", p.samples}, {"mae_cm", cm(p.mean_abs_error)}, {"std_cm", cm(p.std_abs_error)}};
    std::printf(" %.1f%% | %.1f%% |\n", 100.0 * b.detected_share(), 100.0 * b.type_right_share());
    jb["frames_with_truth"] = b.frames_with_truth;
    jb["frames_detected"] = b.frames_detected;
    jb["frames_type_right"] = b.frames_type_right;
    jb["detected_share"] = b.detected_share();
    jb["type_right_share"] = b.type_right_share();
    j["boundaries"].push_back(jb);
  }
  if (!frames_csv.empty()) {
    std::ofstream f(frames_csv);
    if (!f) return fail("cannot write --frames-csv '" + frames_csv + "'");
    f << "t_s,candidates,candidates_on_vehicles,vehicle_boxes,est_ll,est_l,est_r,est_rr,true_ll,true_l,true_r,true_rr,"
         "type_ll,type_l,type_r,type_rr,true_type_ll,true_type_l,true_type_r,true_type_rr\n";
    const TimestampNs t0 = drive->camera_frames.front().timestamp_ns;
    for (const auto& fe : eval->scored_frames) {
      f << ns_to_seconds(fe.timestamp_ns - t0) << ',' << fe.candidates << ',' << fe.candidates_on_vehicles << ','
        << fe.vehicle_boxes;
      for (double x : fe.estimated_20m) f << ',' << x;
      for (double x : fe.true_20m) f << ',' << x;
      for (MarkingType m : fe.estimated_type) f << ',' << marking_type_name(m);
      for (MarkingType m : fe.true_type) f << ',' << marking_type_name(m);
      f << '\n';
    }
    if (!f) return fail("writing --frames-csv '" + frames_csv + "' failed");
  }
  if (!out.empty()) {
    std::ofstream f(out);
    if (!f) return fail("cannot write --out '" + out + "'");
    f << j.dump(2) << "\n";
    if (!f) return fail("writing --out '" + out + "' failed");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  std::string culane_pred, culane_gt, ts_pred, ts_gt, types, exp_left, exp_right, synthetic, camera_path, out;
  std::string lane_config, frames_csv;
  std::optional<lane::VehicleMasking> masking;
  bool per_frame = false;
  std::string culane_report, culane_overlay;
  double warm_up = 0.0;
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
    } else if (a == "--per-frame") {
      per_frame = true;
    } else if (a == "--culane-report") {
      if (!value(culane_report)) return fail("--culane-report needs a CSV file (see --help)");
    } else if (a == "--culane-overlay") {
      if (!value(culane_overlay)) return fail("--culane-overlay needs a directory (see --help)");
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
    } else if (a == "--synthetic-drive") {
      if (!value(synthetic)) return fail("--synthetic-drive needs a directory (see --help)");
    } else if (a == "--camera") {
      if (!value(camera_path)) return fail("--camera needs a calibration YAML file (see --help)");
    } else if (a == "--mask-vehicles") {
      if (!value(v) || !(masking = lane::parse_vehicle_masking(v))) {
        return fail("--mask-vehicles needs none or truth (see --help)");
      }
    } else if (a == "--frames-csv") {
      if (!value(frames_csv)) return fail("--frames-csv needs a file (see --help)");
    } else if (a == "--lane-config") {
      if (!value(lane_config)) return fail("--lane-config needs a YAML file (see --help)");
    } else if (a == "--out") {
      if (!value(out)) return fail("--out needs a file (see --help)");
    } else if (a == "--warm-up") {
      if (!value(v) || std::sscanf(v.c_str(), "%lf", &warm_up) != 1 || !(warm_up >= 0.0) || warm_up > 3600.0) {
        return fail("--warm-up needs seconds in [0, 3600]");
      }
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
  const int modes = (!culane_pred.empty() || !culane_gt.empty()) + (!ts_pred.empty() || !ts_gt.empty()) +
                    !types.empty() + !synthetic.empty();
  if (modes != 1) {
    return fail(
        "choose one mode: --culane-pred/--culane-gt, --tusimple-pred/--tusimple-gt, --types or --synthetic-drive");
  }
  if (synthetic.empty() && (!camera_path.empty() || !out.empty() || masking || !lane_config.empty() || !frames_csv.empty())) {
    return fail("--camera, --mask-vehicles, --lane-config, --frames-csv and --out belong to --synthetic-drive");
  }
  if ((!culane_report.empty() || !culane_overlay.empty()) && culane_pred.empty() && culane_gt.empty()) {
    return fail("--culane-report and --culane-overlay belong to --culane-pred/--culane-gt");
  }
  if (!synthetic.empty()) {
    return eval_synthetic(synthetic, camera_path, warm_up, out, masking.value_or(lane::VehicleMasking::kNone),
                          lane_config, frames_csv);
  }
  if (!culane_pred.empty() || !culane_gt.empty()) {
    if (culane_pred.empty() || culane_gt.empty()) return fail("CULane needs both --culane-pred and --culane-gt");
    return eval_culane(culane_pred, culane_gt, w, h, width_px, per_frame, culane_report, culane_overlay);
  }
  if (!ts_pred.empty() || !ts_gt.empty()) {
    if (ts_pred.empty() || ts_gt.empty()) return fail("TuSimple needs both --tusimple-pred and --tusimple-gt");
    return eval_tusimple(ts_pred, ts_gt);
  }
  if (exp_left.empty() || exp_right.empty()) return fail("--types needs --expect-left and --expect-right");
  return eval_types(types, exp_left, exp_right);
}
