// surround-track: the camera path of the server (core/pipeline: detection, image tracking, lanes
// and the horizon gate) over a video, writing the confirmed tracked vehicles as MOTChallenge lines.
//
//   surround-track --video ../shared/data/udacity-clips/project_video_shadow.mp4 --mot-out /tmp/shadow-trk.txt
#include <filesystem>
#include <iostream>
#include <opencv2/videoio.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>

#include "camera_path.hpp"
#include "cli_args.hpp"
#include "surround/common/config.hpp"
#include "surround/eval/motchallenge.hpp"
#include "surround/track/backfill.hpp"
#include "tool_support.hpp"

namespace fs = std::filesystem;
using namespace surround;

namespace {

constexpr const char* kUsage =
    "usage: surround-track --video FILE --mot-out OUT [--frames LIST] [--no-lanes] [--model FILE]\n"
    "                      [--config FILE] [--image-tracker-config FILE] [--score-threshold P]\n"
    "                      [--tracker kalman|particle] [--integration pipeline|tool] [--backfill-out OUT]\n"
    "                      [--tracks-out OUT]\n"
    "\n"
    "Runs the server's camera path (core/pipeline) on every frame of the video: vehicle detection,\n"
    "image tracking and, unless --no-lanes, the lane tracker whose vanishing point sets the horizon\n"
    "(the detector searches below it, and tracked boxes whose bottom edge is above it are dropped).\n"
    "Writes the confirmed tracked vehicles as MOTChallenge lines\n"
    "'frame,id,left,top,width,height,score,-1,-1,-1' (frame 1-based, box [px] in the video's pixels,\n"
    "score = the track score: the evidence of the track's detections, see core/track track_score_gain).\n"
    "  --video FILE          the input video; frame 1 is its first frame\n"
    "  --mot-out OUT         the tracks, MOTChallenge text\n"
    "  --frames LIST         write only these 1-based frames (every frame up to the last one listed is\n"
    "                        still processed): a file with one number a line or a list like 1,11,21\n"
    "  --no-lanes            no lane tracker: no horizon, the whole image is searched\n"
    "  --model FILE          detector model (default: hog_svm_vehicle.yml from $SURROUND_MODELS or models/)\n"
    "  --config FILE         a server-style YAML (section `pipeline`, lane parameters from\n"
    "                        pipeline.lane_config or section `lane`); the flags override it\n"
    "  --image-tracker-config FILE  the image tracker's parameters: section `image_tracker` of this\n"
    "                        YAML (keys = the core/track ImageTrackerParams fields, absent keys keep their\n"
    "                        defaults); replaces the config's image tracker, --tracker then sets the method\n"
    "  --score-threshold P   detections scoring less are dropped, in [0, 1] (default 0.5, or the config's)\n"
    "  --tracker METHOD      kalman (Eq. 6.6-6.7, default) or particle (Condensation, Eq. 3.2-3.4)\n"
    "  --integration WHERE   pipeline (default: the pipeline's image_tracking + integration stages, as\n"
    "                        the server) or tool (the pipeline detects, this tool tracks and applies the\n"
    "                        horizon gate: bottom edge below the lanes' vanishing-point row)\n"
    "  --backfill-out OUT    also write an OFFLINE, NON-CAUSAL fixed-lag copy of --mot-out: when a track\n"
    "                        is first reported, its boxes of the earlier frames on which it was still\n"
    "                        tentative (each matched to a detection) are added to those frames, with the\n"
    "                        track's score on its first reported frame. A track never confirmed (a\n"
    "                        one-frame false positive) never appears. For evaluation only: the server\n"
    "                        and --mot-out stay causal.\n"
    "  --tracks-out OUT      also write, for every frame, each detection and each live image track of a\n"
    "                        copy of the pipeline's tracker (tentative too) as CSV lines\n"
    "                        'frame,kind,id,left,top,width,height,score,confirmed,missed_frames,part_frames'\n"
    "                        (kind det or track, id -1 for detections); for inspection\n"
    "The image tracker's image_width_px / image_height_px (core/track, used by its part observations)\n"
    "are set to the video's frame size unless the config gives them.\n"
    "  --help                this text\n";

int fail(const std::string& m, int code = 2) {
  std::cerr << "surround-track: " << m << "\n";
  return code;
}

// Pipeline params from a server-style YAML: `pipeline`, plus the files it names (relative paths are
// relative to the config file).
Result<pipeline::PipelineParams> load_config(const std::string& path) {
  auto cfg = ConfigReader::from_file(path);
  if (!cfg.ok()) return cfg.status();
  auto params = pipeline::load_pipeline_params(*cfg);
  if (!params.ok()) return params.status().with_context(path);
  SURROUND_RETURN_IF_ERROR(pipeline::load_pipeline_files(*cfg, path, *params));
  return params;
}

}  // namespace

int main(int argc, char** argv) {
  auto args = cli::Args::parse(argc, argv,
                               {{"video"}, {"mot-out"}, {"frames"}, {"no-lanes", false}, {"model"}, {"config"},
                                {"image-tracker-config"}, {"score-threshold"}, {"tracker"}, {"integration"}, {"backfill-out"}, {"tracks-out"}, {"help", false}});
  if (!args.ok()) return fail(args.status().message());
  if (args->has("help")) {
    std::cout << kUsage;
    return 0;
  }
  auto video = args->require("video");
  if (!video.ok()) return fail(video.status().message());
  auto mot_out = args->require("mot-out");
  if (!mot_out.ok()) return fail(mot_out.status().message());

  pipeline::PipelineParams params;
  if (auto config = args->get("config")) {
    auto loaded = load_config(*config);
    if (!loaded.ok()) return fail(loaded.status().message());
    params = *loaded;
  }
  if (auto file = args->get("image-tracker-config")) {
    auto cfg = ConfigReader::from_file(*file);
    if (!cfg.ok()) return fail(cfg.status().message());
    auto tracker = track::load_image_tracker_params(cfg->section("image_tracker"));
    if (!tracker.ok()) return fail(*file + ": " + tracker.status().message());
    if (const Status st = cfg->finish(); !st.ok()) return fail(st.message());
    params.image_tracker = *tracker;
  }
  params.enable_detection = true;
  params.enable_image_tracking = true;
  params.enable_map = false;
  if (args->has("no-lanes")) params.enable_lanes = false;
  auto threshold = args->number_or("score-threshold", params.detection_score_threshold, 0.0, 1.0);
  if (!threshold.ok()) return fail(threshold.status().message());
  params.detection_score_threshold = *threshold;
  if (auto method = args->get("tracker")) {
    if (*method != "kalman" && *method != "particle") {
      return fail("--tracker: '" + *method + "' is not kalman or particle");
    }
    params.image_tracker.method = *method;
  }
  if (auto model = args->get("model")) {
    params.detection_model = *model;
  } else if (!args->has("config") || params.detection_model.empty()) {
    auto path = tools::default_model_path(argv[0]);
    if (!path.ok()) return fail(path.status().message());
    params.detection_model = *path;
  }

  std::optional<std::set<int>> wanted;
  if (auto frames = args->get("frames")) {
    auto list = tools::read_frame_list(*frames);
    if (!list.ok()) return fail(list.status().message());
    wanted = *list;
  }

  if (!fs::is_regular_file(*video)) return fail("no video file '" + *video + "'");
  cv::VideoCapture capture(*video, cv::CAP_FFMPEG);
  if (!capture.isOpened()) return fail("cannot decode video '" + *video + "'", 1);
  double fps = capture.get(cv::CAP_PROP_FPS);
  if (!(fps > 0 && fps < 1000)) fps = 25.0;  // [1/s] frame times only need to increase

  const std::string integration = args->get_or("integration", "pipeline");
  if (integration != "pipeline" && integration != "tool") {
    return fail("--integration: '" + integration + "' is not pipeline or tool");
  }
  if (params.image_tracker.image_width_px == 0 && params.image_tracker.image_height_px == 0) {
    params.image_tracker.image_width_px = capture.get(cv::CAP_PROP_FRAME_WIDTH);
    params.image_tracker.image_height_px = capture.get(cv::CAP_PROP_FRAME_HEIGHT);
  }
  const std::optional<std::string> backfill_out = args->get("backfill-out");
  const std::optional<std::string> tracks_out = args->get("tracks-out");
  std::FILE* tracks_file = nullptr;
  if (tracks_out) {
    tracks_file = std::fopen(tracks_out->c_str(), "w");
    if (!tracks_file) return fail("cannot write '" + *tracks_out + "'", 1);
  }
  tools::CameraPathParams path_params{params, integration == "pipeline"};
  path_params.report_image_tracks = backfill_out.has_value() || tracks_out.has_value();
  auto path = tools::CameraPath::create(path_params);
  if (!path.ok()) return fail(path.status().message());

  std::vector<eval::MotRecord> records, backfilled;  // backfilled: the boxes added by --backfill-out
  track::TrackBackfill backfill;
  long copy_mismatches = 0;  // reported vehicles whose box differs from the tracker copy's (should be 0)
  int frame = 0;
  long written_frames = 0, from_pipeline = 0;
  cv::Mat image;
  const int last = wanted ? *wanted->rbegin() : -1;
  while (last < 0 || frame < last) {
    if (!capture.read(image) || image.empty()) break;
    ++frame;
    const TimestampNs t = seconds_to_ns((frame - 1) / fps);
    auto out = (*path)->process(image, static_cast<std::uint64_t>(frame - 1), t);
    if (!out.ok()) return fail("frame " + std::to_string(frame) + ": " + out.status().message(), 1);
    from_pipeline += out->from_pipeline;
    if (tracks_file) {
      for (const ImageDetection& d : out->detections) {
        std::fprintf(tracks_file, "%d,det,-1,%.2f,%.2f,%.2f,%.2f,%.4f,0,0,0\n", frame, d.left_px, d.top_px, d.width_px,
                     d.height_px, d.score);
      }
      for (const track::ImageTrack& t : out->image_tracks) {
        std::fprintf(tracks_file, "%d,track,%d,%.2f,%.2f,%.2f,%.2f,%.4f,%d,%d,%d\n", frame, t.id, t.left_px, t.top_px,
                     t.width_px, t.height_px, t.score, t.confirmed ? 1 : 0, t.missed_frames, t.part_frames);
      }
    }
    if (backfill_out) {
      std::vector<std::int32_t> reported;
      for (const ImageVehicle& v : out->vehicles) {
        reported.push_back(v.track_id);
        bool same = false;
        for (const track::ImageTrack& t : out->image_tracks) {
          same = same || (t.id == v.track_id && std::abs(t.left_px - v.left_px) < 1e-6 &&
                          std::abs(t.top_px - v.top_px) < 1e-6 && std::abs(t.width_px - v.width_px) < 1e-6 &&
                          std::abs(t.height_px - v.height_px) < 1e-6);
        }
        copy_mismatches += !same;
      }
      for (const track::BackfillBox& b : backfill.update(frame, out->image_tracks, reported)) {
        if (wanted && !wanted->count(static_cast<int>(b.frame))) continue;
        eval::MotRecord r;
        r.frame = static_cast<int>(b.frame);
        r.id = b.id;
        r.bb_left = b.left_px;
        r.bb_top = b.top_px;
        r.bb_width = b.width_px;
        r.bb_height = b.height_px;
        r.confidence = b.score;
        backfilled.push_back(r);
      }
    }
    if (wanted && !wanted->count(frame)) continue;
    ++written_frames;
    for (const ImageVehicle& v : out->vehicles) {
      eval::MotRecord r;
      r.frame = frame;
      r.id = v.track_id;
      r.bb_left = v.left_px;
      r.bb_top = v.top_px;
      r.bb_width = v.width_px;
      r.bb_height = v.height_px;
      r.confidence = v.score;
      records.push_back(r);
    }
  }
  if (tracks_file) std::fclose(tracks_file);
  if (frame == 0) return fail("cannot decode any frame of '" + *video + "'", 1);
  if (wanted && written_frames < static_cast<long>(wanted->size())) {
    std::cerr << "surround-track: " << wanted->size() - written_frames << " listed frame(s) are beyond the video's "
              << frame << " frames\n";
  }
  if (const Status st = eval::write_motchallenge_file(*mot_out, records); !st.ok()) return fail(st.message(), 1);
  if (backfill_out) {
    std::vector<eval::MotRecord> all = records;
    all.insert(all.end(), backfilled.begin(), backfilled.end());
    std::stable_sort(all.begin(), all.end(), [](const eval::MotRecord& a, const eval::MotRecord& b) {
      return a.frame != b.frame ? a.frame < b.frame : a.id < b.id;
    });
    if (const Status st = eval::write_motchallenge_file(*backfill_out, all); !st.ok()) return fail(st.message(), 1);
    std::printf("backfill (offline, non-causal): %zu boxes added on written frames\n", backfilled.size());
    if (copy_mismatches > 0) {
      std::fprintf(stderr, "surround-track: %ld reported boxes differ from the tracker copy's (backfill may be wrong)\n",
                   copy_mismatches);
    }
  }
  std::printf("frames %d  written %ld  vehicle boxes %zu  (integration: %s)\n",
              frame, written_frames, records.size(), from_pipeline == frame ? "pipeline" : from_pipeline ? "partly pipeline" : "tool (interim)");
  return 0;
}
