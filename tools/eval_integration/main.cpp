// surround-eval-integration: the camera path with its lane/vehicle integration on a synthetic drive
// with ground truth (issue 6): tracking quality (MOTA, MOTP, IDF1), the lane-assignment confusion
// matrix, the lane error at 10/20/40 m and the time per pipeline stage.
//
//   surround-sim --preset dense --seed 100 --duration 60 --out /tmp/dense-100
//   surround-eval-integration --drive /tmp/dense-100 --model models/hog_svm_synthetic.yml --out /tmp/int.json
//   surround-eval-integration --drive /tmp/dense-100 --model models/hog_svm_synthetic.yml --no-lane-mask
//   surround-eval-integration --drive /tmp/dense-100 --model models/hog_svm_synthetic.yml --compare-lane-mask
#include <fstream>
#include <iostream>

#include "cli_args.hpp"
#include "surround/common/config.hpp"
#include "surround/drive/drive.hpp"
#include "surround/fusion_eval/evaluation.hpp"
#include "tool_support.hpp"

using namespace surround;

namespace {

constexpr const char* kUsage =
    "usage: surround-eval-integration --drive DIR [--model FILE] [--out FILE.json] [options]\n"
    "\n"
    "Runs the server's pipeline (detection, image tracking, lanes, integration, radar/lidar tracking)\n"
    "over every camera frame of a drive with ground truth (surround-sim writes one) and prints JSON:\n"
    "camera-vehicle tracking (MOTA, MOTP = mean 1 - IoU, IDF1) against the truth's image boxes,\n"
    "the confusion matrix of lane indices -2..2, the lane error at 10/20/40 m and ms per stage.\n"
    "  --drive DIR            the drive (its ground truth must hold image boxes)\n"
    "  --model FILE           detector model (default: hog_svm_synthetic.yml from $SURROUND_MODELS or\n"
    "                         models/: the HOG-SVM trained on rendered frames)\n"
    "  --config FILE          a server-style YAML (section `pipeline`, `fusion`, `lane`, ...); default\n"
    "                         the built-in defaults\n"
    "  --score-threshold P    detections scoring less are dropped, [0, 1] (default: the config's)\n"
    "  --tracker METHOD       kalman (default) or particle\n"
    "  --no-lane-mask         do not remove lane markings under tracked vehicles (seed 5.4.1)\n"
    "  --no-object-mask       ... under the radar/lidar object tracks (camera vehicles only)\n"
    "  --compare-lane-mask    run twice, with the mask and without, and print both reports and the\n"
    "                         lane error on the frames both report each boundary in:\n"
    "                         {\"with_mask\": ..., \"without_mask\": ..., \"common_frames\": ...}\n"
    "  --no-fusion            no camera/radar fusion and no camera-only tracks\n"
    "  --warm-up SEC          seconds processed but not scored, default 1\n"
    "  --min-visible F        a truth box must be found when at least this visible, default 0.5\n"
    "  --min-height PX        ... and at least this tall [px], default 20 (others: don't care)\n"
    "  --out FILE.json        also write the report here\n"
    "  --help                 this text\n";

int fail(const std::string& m) {
  std::cerr << "surround-eval-integration: " << m << "\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  auto args = cli::Args::parse(argc, argv,
                               {{"drive"}, {"model"}, {"config"}, {"score-threshold"}, {"tracker"}, {"out"},
                                {"warm-up"}, {"min-visible"}, {"min-height"}, {"no-lane-mask", false}, {"no-object-mask", false},
                                {"compare-lane-mask", false}, {"no-fusion", false}, {"help", false}});
  if (!args.ok()) return fail(args.status().message());
  if (args->has("help")) {
    std::cout << kUsage;
    return 0;
  }
  auto drive_dir = args->require("drive");
  if (!drive_dir.ok()) return fail(drive_dir.status().message());

  fusion_eval::EvalOptions options;
  if (auto config = args->get("config")) {
    auto cfg = ConfigReader::from_file(*config);
    if (!cfg.ok()) return fail("--config: " + cfg.status().message());
    auto params = pipeline::load_pipeline_params(*cfg);
    if (!params.ok()) return fail("--config '" + *config + "': " + params.status().message());
    options.pipeline = *params;
    // The files it names (lane_config, tracker_config, ..., detection_model), relative to it.
    if (const Status s = pipeline::load_pipeline_files(*cfg, *config, options.pipeline); !s.ok()) {
      return fail("--config '" + *config + "': " + s.message());
    }
  }
  options.pipeline.enable_detection = true;
  if (auto model = args->get("model")) {
    options.pipeline.detection_model = *model;
  } else if (options.pipeline.detection_model.empty()) {  // neither --model nor the config names one
    auto model_path = tools::default_model_path(argv[0], "hog_svm_synthetic.yml");
    if (!model_path.ok()) return fail(model_path.status().message());
    options.pipeline.detection_model = *model_path;
  }
  auto threshold = args->number_or("score-threshold", options.pipeline.detection_score_threshold, 0.0, 1.0);
  auto warm_up = args->number_or("warm-up", options.warm_up, 0.0, 3600.0);
  auto min_visible = args->number_or("min-visible", options.min_visible_fraction, 0.0, 1.0);
  auto min_height = args->number_or("min-height", options.min_height_px, 0.0, 10000.0);
  for (const Status& s : {threshold.status(), warm_up.status(), min_visible.status(), min_height.status()}) {
    if (!s.ok()) return fail(s.message());
  }
  options.pipeline.detection_score_threshold = *threshold;
  options.warm_up = *warm_up;
  options.min_visible_fraction = *min_visible;
  options.min_height_px = *min_height;
  if (auto tracker = args->get("tracker")) {
    if (*tracker != "kalman" && *tracker != "particle") return fail("--tracker must be kalman or particle, got '" + *tracker + "'");
    options.pipeline.image_tracker.method = *tracker;
  }
  options.pipeline.enable_image_tracking = true;
  if (args->has("no-lane-mask")) options.pipeline.lane_vehicle_mask = false;
  if (args->has("no-object-mask")) options.pipeline.lane_mask_object_tracks = false;
  const bool compare = args->has("compare-lane-mask");
  if (compare && args->has("no-lane-mask")) return fail("--compare-lane-mask and --no-lane-mask exclude each other");
  if (args->has("no-fusion")) {
    options.pipeline.fusion.enable_fusion = false;
    options.pipeline.fusion.publish_camera_tracks = false;
  }

  auto drive = drive::read_drive(*drive_dir);
  if (!drive.ok()) return fail(drive.status().message());
  auto report = fusion_eval::evaluate_drive(*drive, options);
  if (!report.ok()) return fail(report.status().message());
  std::string json;
  if (compare) {
    fusion_eval::EvalOptions off = options;
    off.pipeline.lane_vehicle_mask = false;
    auto unmasked = fusion_eval::evaluate_drive(*drive, off);
    if (!unmasked.ok()) return fail(unmasked.status().message());
    json = fusion_eval::comparison_to_json(*report, "with_mask", *unmasked, "without_mask");
  } else {
    json = fusion_eval::to_json(*report);
  }
  if (auto out = args->get("out")) {
    std::ofstream file(*out, std::ios::trunc);
    file << json;
    if (!file) return fail("cannot write --out '" + *out + "'");
  }
  std::cout << json;
  return 0;
}
