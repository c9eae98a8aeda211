// surround-eval-real: the core pipeline (tracker + drivability map) in process over real
// object-level logs.
//
//   surround-eval-real --kitti ../shared/data/kitti-tracking --out kitti.json --map-png docs/images/dpdm_kitti.png
//   surround-eval-real --comma2k19 ../shared/data/comma2k19 --out comma.json
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "cli_args.hpp"
#include "surround/common/config.hpp"
#include "surround/datasets/comma2k19.hpp"
#include "surround/datasets/kitti_evaluation.hpp"
#include "surround/datasets/pipeline_frames.hpp"
#include "surround/hud/hud_renderer.hpp"

namespace {

using namespace surround;

constexpr const char* kUsage =
    "usage: surround-eval-real --kitti DIR [--sequences 0000-0018|LIST] [--noise-sigma M (0.2)] [--seed N (1)]\n"
    "                          [--gate M (2)] [--max-range M (110)] [--settle S (0)] [--tracker-config FILE.yaml]\n"
    "                          [--out FILE.json] [--map-png FILE.png] [--map-sequence NNNN --map-frame K]\n"
    "       surround-eval-real --comma2k19 DIR [--tracker-config FILE.yaml] [--out FILE.json] [--no-radar-velocity]\n"
    "\n"
    "KITTI: converts each tracking sequence (Car/Van/Truck labels as noisy lidar objects, OXTS as CAN),\n"
    "runs the pipeline (tracker, drivability map) one frame per label frame, and scores the confirmed\n"
    "tracks against the labels inside the camera's field of view (DontCare regions ignored): position\n"
    "RMSE, MOTA, MOTP, precision, recall per sequence and over all. --map-png renders the map on the\n"
    "frame with the most labelled vehicles inside the map (or --map-sequence/--map-frame).\n"
    "comma2k19: runs the pipeline over the radar tracks and CAN, one frame per radar scan, and reports\n"
    "radar objects, confirmed tracks, track life, tracked vs raw lead-vehicle distance, map occupancy.\n";

int fail(const std::string& message, int code = 2) {
  std::cerr << "surround-eval-real: " << message << "\n";
  return code;
}

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json metrics_json(const eval::TrackingMetrics& m) {
  return {{"position_rmse_m", number(m.position_rmse)}, {"motp_m", number(m.motp)},
          {"mota", number(m.mota)},                     {"precision", number(m.precision)},
          {"recall", number(m.recall)},                 {"matches", m.matches},
          {"misses", m.misses},                         {"false_positives", m.false_positives},
          {"identity_switches", m.identity_switches},   {"fragmentations", m.fragmentations},
          {"ground_truth_count", m.ground_truth_count}};
}

// Writes the JSON to `path` when given; the tool's exit code.
int write_json(const std::optional<std::string>& path, const nlohmann::json& json) {
  if (!path) return 0;
  std::ofstream f(*path);
  f << json.dump(2) << "\n";
  if (!f) return fail("cannot write '" + *path + "'", 1);
  return 0;
}

Result<std::vector<std::string>> parse_sequences(const std::string& text) {
  std::vector<std::string> out;
  auto name = [](int i) {
    char b[8];
    std::snprintf(b, sizeof b, "%04d", i);
    return std::string(b);
  };
  if (auto dash = text.find('-'); dash != std::string::npos) {
    const int a = std::atoi(text.substr(0, dash).c_str()), b = std::atoi(text.substr(dash + 1).c_str());
    if (a < 0 || b < a || b > 9999) return invalid_argument("--sequences '" + text + "' is not a range like 0000-0018");
    for (int i = a; i <= b; ++i) out.push_back(name(i));
    return out;
  }
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty() || item.find_first_not_of("0123456789") != std::string::npos) {
      return invalid_argument("--sequences '" + text + "': '" + item + "' is not a sequence number");
    }
    out.push_back(name(std::atoi(item.c_str())));
  }
  return out;
}

Result<tracking::TrackerParams> tracker_params(const std::optional<std::string>& path) {
  if (!path) return tracking::TrackerParams{};
  auto cfg = ConfigReader::from_file(*path);
  if (!cfg.ok()) return cfg.status();
  auto p = tracking::load_tracker_params(cfg->section("tracker"));
  if (!p.ok()) return p.status();
  SURROUND_RETURN_IF_ERROR(cfg->finish());
  return p;
}

// The HUD's bird's-eye panel alone, sized for the map's extent, with a caption.
cv::Mat render_map(const PerceptionResult& result, const std::vector<drive::VehicleTruth>& truth,
                   const std::string& caption) {
  hud::HudParams hp;
  hp.panel_width_px = 400;
  hp.placeholder_width_px = 16;
  hp.placeholder_height_px = 760;
  hp.panel_range_ahead = 52.0;
  hp.panel_range_behind = 52.0;
  hp.panel_half_width = 10.0;
  hud::HudRenderer renderer(hp, std::nullopt);
  const cv::Mat full = renderer.render(cv::Mat(), result, &truth);
  const cv::Size view = renderer.camera_view_size(cv::Mat());
  cv::Mat panel = full(cv::Rect(view.width, 0, hp.panel_width_px, view.height)).clone();
  cv::rectangle(panel, cv::Rect(0, 0, panel.cols, 36), cv::Scalar(0, 0, 0), cv::FILLED);
  std::stringstream lines(caption);
  std::string line;
  for (int row = 14; std::getline(lines, line); row += 16) {
    cv::putText(panel, line, {6, row}, cv::FONT_HERSHEY_SIMPLEX, 0.42, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  return panel;
}

int run_kitti(const cli::Args& args) {
  auto root = args.require("kitti");
  auto sequences = parse_sequences(args.get_or("sequences", "0000-0018"));
  datasets::KittiImportParams import;
  auto sigma = args.number_or("noise-sigma", import.noise_sigma_x, 0.0, 5.0);
  auto seed = args.integer_or("seed", 1, 0, std::numeric_limits<long long>::max());
  datasets::KittiEvalParams ep;
  auto gate = args.number_or("gate", ep.match_gate, 0.1, 20.0);
  auto range = args.number_or("max-range", ep.max_range, 1.0, 1000.0);
  auto settle = args.number_or("settle", ep.settle_time, 0.0, 100.0);
  auto map_frame = args.integer_or("map-frame", -1, 0, 100000);
  for (const Status& s : {root.status(), sequences.status(), sigma.status(), seed.status(), gate.status(), range.status(),
                          settle.status(), map_frame.status()}) {
    if (!s.ok()) return fail(s.message());
  }
  if (args.has("map-sequence") != args.has("map-frame")) return fail("--map-sequence and --map-frame go together");
  import.noise_sigma_x = import.noise_sigma_z = *sigma;
  import.seed = static_cast<std::uint64_t>(*seed);
  ep.match_gate = *gate;
  ep.max_range = *range;
  ep.settle_time = *settle;
  auto tracker = tracker_params(args.get("tracker-config"));
  if (!tracker.ok()) return fail(tracker.status().message());
  const pipeline::PipelineParams pp = datasets::kitti_pipeline_params(*tracker);
  const double map_half_width = pp.map.default_lane_width * pp.map.lanes / 2.0;  // [m]
  const double map_z_min = -pp.map.rows_behind * pp.map.cell_length;           // [m]
  const double map_z_max = (pp.map.rows - pp.map.rows_behind) * pp.map.cell_length;

  // The map picture's frame: given, or the one with the most labelled vehicles inside the map.
  std::string pick_sequence = args.get_or("map-sequence", "");
  int pick_frame = static_cast<int>(*map_frame), pick_count = -1;
  std::vector<datasets::KittiDrive> drives;
  for (const std::string& name : *sequences) {
    auto seq = datasets::read_kitti_sequence(*root, name);
    if (!seq.ok()) return fail(seq.status().message(), 1);
    auto kd = datasets::convert_kitti_sequence(*seq, import);
    if (!kd.ok()) return fail(kd.status().message(), 1);
    if (!args.has("map-sequence")) {
      for (std::size_t k = 0; k < kd->drive.ground_truth.size(); ++k) {
        const int n = datasets::vehicles_in_extent(kd->drive.ground_truth[k], map_half_width, map_z_min, map_z_max);
        if (n > pick_count) pick_count = n, pick_sequence = name, pick_frame = static_cast<int>(k);
      }
    }
    drives.push_back(std::move(kd).value());
  }

  nlohmann::json per_sequence = nlohmann::json::array();
  std::vector<eval::TrackingMetrics> parts;
  std::optional<PerceptionResult> picked;
  double measurement_sq = 0.0;  // [m^2]
  int measurements = 0;
  std::vector<drive::VehicleTruth> picked_truth;
  std::printf("%-8s %6s %8s %8s %7s %7s %7s %6s %5s %5s %4s\n", "sequence", "frames", "rmse_m", "meas_m", "mota", "prec",
              "recall", "gt", "fp", "miss", "ids");
  for (std::size_t i = 0; i < drives.size(); ++i) {
    const std::string& name = (*sequences)[i];
    auto on_result = [&](int k, const PerceptionResult& r) {
      if (name == pick_sequence && k == pick_frame) {
        picked = r;
        picked_truth = drives[i].drive.ground_truth[k].vehicles;
      }
    };
    auto ev = datasets::evaluate_kitti_sequence(drives[i], pp, ep, on_result);
    if (!ev.ok()) return fail("sequence " + name + ": " + ev.status().message(), 1);
    const eval::TrackingMetrics& m = ev->metrics;
    parts.push_back(m);
    std::printf("%-8s %6d %8.3f %8.3f %7.3f %7.3f %7.3f %6d %5d %5d %4d\n", name.c_str(), ev->frames, m.position_rmse,
                ev->measurement_rmse, m.mota, m.precision, m.recall, m.ground_truth_count, m.false_positives, m.misses,
                m.identity_switches);
    nlohmann::json j = metrics_json(m);
    j["sequence"] = name;
    j["frames"] = ev->frames;
    j["confirmed_tracks"] = ev->confirmed_tracks;
    j["tracks_ignored_in_dont_care"] = ev->tracks_ignored_in_dont_care;
    j["measurement_rmse_m"] = number(ev->measurement_rmse);
    measurement_sq += ev->measurements_scored > 0 ? ev->measurement_rmse * ev->measurement_rmse * ev->measurements_scored : 0.0;
    measurements += ev->measurements_scored;
    per_sequence.push_back(j);
  }
  const eval::TrackingMetrics all = datasets::pool_tracking_metrics(parts);
  const double measurement_rmse = measurements > 0 ? std::sqrt(measurement_sq / measurements) : std::nan("");
  std::printf("%-8s %6s %8.3f %8.3f %7.3f %7.3f %7.3f %6d %5d %5d %4d\n", "all", "", all.position_rmse, measurement_rmse,
              all.mota, all.precision, all.recall, all.ground_truth_count, all.false_positives, all.misses,
              all.identity_switches);

  nlohmann::json out = {
      {"dataset", "kitti-tracking"},
      {"classes", {"Car", "Van", "Truck"}},
      {"noise_sigma_m", import.noise_sigma_x},
      {"seed", import.seed},
      {"match_gate_m", ep.match_gate},
      {"max_range_m", ep.max_range},
      {"image_width_px", ep.image_width_px},
      {"settle_time_s", ep.settle_time},
      {"region", "left colour camera horizontal field of view within max_range; DontCare-box tracks without truth within the gate ignored"},
      {"sequences", per_sequence},
      {"all", metrics_json(all)},
      {"all_measurement_rmse_m", number(measurement_rmse)},
  };
  if (auto png = args.get("map-png")) {
    if (!picked) {
      return fail("--map-png: sequence " + pick_sequence + " frame " + std::to_string(pick_frame) +
                  " was not run (is the sequence in --sequences, the frame before its end?)");
    }
    int inside = 0;
    for (std::size_t i = 0; i < drives.size(); ++i) {
      if ((*sequences)[i] == pick_sequence) {
        inside = datasets::vehicles_in_extent(drives[i].drive.ground_truth[pick_frame], map_half_width, map_z_min, map_z_max);
      }
    }
    char caption[256];
    std::snprintf(caption, sizeof caption,
                  "KITTI %s frame %d: %d labelled vehicles in the map\n%zu confirmed tracks (filled), labels (white)",
                  pick_sequence.c_str(), pick_frame, inside, picked->tracks.size());
    const cv::Mat image = render_map(*picked, picked_truth, caption);
    if (!cv::imwrite(*png, image, {cv::IMWRITE_PNG_COMPRESSION, 9})) return fail("cannot write '" + *png + "'", 1);
    out["map_png"] = {{"file", *png}, {"sequence", pick_sequence}, {"frame", pick_frame}, {"vehicles_in_map", inside},
                      {"confirmed_tracks", picked->tracks.size()}};
    std::printf("map: %s (sequence %s frame %d, %d labelled vehicles in the map, %zu confirmed tracks)\n", png->c_str(),
                pick_sequence.c_str(), pick_frame, inside, picked->tracks.size());
  }
  return write_json(args.get("out"), out);
}

int run_comma2k19(const cli::Args& args) {
  auto dir = args.require("comma2k19");
  if (!dir.ok()) return fail(dir.status().message());
  auto tracker = tracker_params(args.get("tracker-config"));
  if (!tracker.ok()) return fail(tracker.status().message());
  auto log = datasets::read_comma2k19(*dir);
  if (!log.ok()) return fail(log.status().message(), 1);
  datasets::Comma2k19ImportParams import;
  import.radar_velocity = !args.has("no-radar-velocity");
  auto d = datasets::convert_comma2k19(*log, import);
  if (!d.ok()) return fail(d.status().message(), 1);
  pipeline::PipelineParams pp = datasets::kitti_pipeline_params(*tracker);  // same object-level setup
  auto pipe = pipeline::Pipeline::create(pp, std::nullopt);
  if (!pipe.ok()) return fail(pipe.status().message(), 1);
  const auto frames = datasets::pipeline_frames(*d, datasets::scan_times(*d));
  std::vector<PerceptionResult> results;
  std::optional<TimestampNs> previous;
  for (const pipeline::FrameInput& f : frames) {
    if (Status s = pipeline::validate_frame(f, previous); !s.ok()) return fail(s.message(), 1);
    previous = f.timestamp_ns;
    auto r = (*pipe)->process(f);
    if (!r.ok()) return fail(r.status().message(), 1);
    results.push_back(std::move(r).value());
  }
  int new_track_flags = 0;
  for (const auto& row : log->radar) new_track_flags += row.new_track ? 1 : 0;
  const auto s = datasets::summarise_comma2k19_run(frames, results, pp.nominal_lane_width / 2.0, pp.map.rows_behind);
  nlohmann::json out = {
      {"dataset", "comma2k19"},
      {"radar_velocity", import.radar_velocity},
      {"radar_forward_offset_m", import.radar_forward_offset},
      {"frames", s.frames},
      {"duration_s", s.duration},
      {"radar_measurements", s.radar_measurements},
      {"radar_objects_per_scan", s.radar_objects_per_scan},
      {"radar_stationary_measurements", s.radar_stationary_measurements},
      {"radar_track_ids", s.radar_track_ids},
      {"radar_new_track_flags", new_track_flags},
      {"confirmed_tracks", s.confirmed_tracks},
      {"tracks_per_frame", s.tracks_per_frame},
      {"track_life_s", {{"mean", s.track_life_mean}, {"median", s.track_life_median}, {"max", s.track_life_max}}},
      {"lead",
       {{"frames_with_radar_lead", s.frames_with_radar_lead},
        {"frames_with_track_lead", s.frames_with_track_lead},
        {"frames_with_both", s.frames_with_both},
        {"mean_abs_difference_m", s.lead_distance_mean_abs_difference},
        {"rms_difference_m", s.lead_distance_rms_difference},
        {"max_difference_m", s.lead_distance_max_difference},
        {"same_object_share", s.lead_same_object_share},
        {"radar_distance_mean_m", s.lead_radar_distance_mean}}},
      {"map",
       {{"occupied_cell_share", s.map_occupied_cell_share},
        {"blocked_cell_share", s.map_blocked_cell_share},
        {"ego_lane_ahead_blocked_share", s.map_ego_lane_ahead_blocked_share}}},
  };
  std::printf("comma2k19: %d frames over %.1f s; %d radar objects (%.2f per scan, %d stationary), %d radar track runs, "
              "%d new_track flags\n",
              s.frames, s.duration, s.radar_measurements, s.radar_objects_per_scan, s.radar_stationary_measurements,
              s.radar_track_ids, new_track_flags);
  std::printf("tracker: %d confirmed tracks, %.2f per frame, life mean %.2f s median %.2f s max %.2f s\n",
              s.confirmed_tracks, s.tracks_per_frame, s.track_life_mean, s.track_life_median, s.track_life_max);
  std::printf("lead: radar %d frames, track %d, both %d; |track - radar| mean %.3f m rms %.3f m max %.3f m, "
              "same object (< 2 m) %.3f; mean radar lead distance %.1f m\n",
              s.frames_with_radar_lead, s.frames_with_track_lead, s.frames_with_both,
              s.lead_distance_mean_abs_difference, s.lead_distance_rms_difference, s.lead_distance_max_difference,
              s.lead_same_object_share, s.lead_radar_distance_mean);
  std::printf("map: occupied cells %.3f, P(D) < 0.5 cells %.3f, ego lane ahead P(D) < 0.5 %.3f\n",
              s.map_occupied_cell_share, s.map_blocked_cell_share, s.map_ego_lane_ahead_blocked_share);
  return write_json(args.get("out"), out);
}

}  // namespace

int main(int argc, char** argv) {
  auto args = cli::Args::parse(argc, argv,
                               {{"kitti"}, {"comma2k19"}, {"sequences"}, {"noise-sigma"}, {"seed"}, {"gate"},
                                {"max-range"}, {"settle"}, {"tracker-config"}, {"out"}, {"map-png"}, {"map-sequence"},
                                {"map-frame"}, {"no-radar-velocity", false}, {"help", false}});
  if (!args.ok()) return fail(args.status().message());
  if (args->has("help")) {
    std::cout << kUsage;
    return 0;
  }
  if (args->has("kitti") == args->has("comma2k19")) return fail("give exactly one of --kitti DIR and --comma2k19 DIR (see --help)");
  return args->has("kitti") ? run_kitti(*args) : run_comma2k19(*args);
}
