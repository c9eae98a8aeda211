// surround-hud: renders a HUD video of a session, live (Watch) or from a results file.
#include <chrono>
#include <iostream>
#include <thread>

#include <opencv2/imgcodecs.hpp>

#include "cli_args.hpp"
#include "convert.hpp"
#include "grpc_client.hpp"
#include "results_io.hpp"
#include "surround/drive/drive.hpp"
#include "surround/hud/hud_renderer.hpp"
#include "surround/v1/perception_service.grpc.pb.h"

namespace {

constexpr const char* kUsage = R"(usage: surround-hud --server HOST:PORT --session ID --out FILE.mp4 [options]
       surround-hud --results FILE.jsonl --drive DIR --out FILE.mp4 [options]

Renders the HUD video: the camera view with tracked objects (coloured by lane) and lanes, beside
a bird's-eye panel of the surround (drivability cells and recommendations when present).
Live: follows a running session (any number of HUDs may watch one session). Offline: reads the
results surround-replay wrote, with the drive they came from.

options:
  --server HOST:PORT  server to watch (live)
  --session ID        session to watch (live)
  --wait S            live: seconds to wait for the session to appear        [10]
  --results FILE      results JSON lines (offline)
  --drive DIR         the drive of the results (offline; gives camera images and ground truth)
  --out FILE.mp4      the video to write                                     (required)
  --fps F             video frame rate                                       [25]
  --truth             offline: draw ground-truth vehicles as outlines
  --max-frames N      stop after N frames (0 = all)                          [0]
  --snapshot FILE.png also save one rendered frame as a picture
  --snapshot-frame N  which frame --snapshot saves (0-based)                 [0]
  --quiet             no progress output
  --help              this text
)";

int fail(const std::string& m) {
  std::cerr << "surround-hud: " << m << "\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace surround;
  auto args = cli::Args::parse(argc, argv,
                               {{"server"}, {"session"}, {"wait"}, {"results"}, {"drive"}, {"out"}, {"fps"},
                                {"truth", false}, {"max-frames"}, {"snapshot"}, {"snapshot-frame"}, {"quiet", false}, {"help", false}});
  if (!args.ok()) {
    std::cerr << "surround-hud: " << args.status().message() << "\n";
    return 2;
  }
  if (args->has("help")) {
    std::cout << kUsage;
    return 0;
  }
  auto out_path = args->require("out");
  auto fps = args->number_or("fps", 25.0, 1.0, 240.0);
  auto wait = args->number_or("wait", 10.0, 0.0, 3600.0);
  auto max_frames = args->integer_or("max-frames", 0, 0, 100000000);
  auto snapshot_frame = args->integer_or("snapshot-frame", 0, 0, 100000000);
  for (const Status& s : {out_path.status(), fps.status(), wait.status(), max_frames.status(), snapshot_frame.status()}) {
    if (!s.ok()) {
      std::cerr << "surround-hud: " << s.message() << "\n";
      return 2;
    }
  }
  const bool live = args->has("server") || args->has("session");
  const bool offline = args->has("results") || args->has("drive");
  if (live == offline) {
    std::cerr << "surround-hud: give either --server and --session (live) or --results and --drive (offline)\n";
    return 2;
  }
  const bool quiet = args->has("quiet");
  std::unique_ptr<hud::Mp4Writer> video;
  std::size_t written = 0;
  const std::string snapshot = args->get_or("snapshot", "");
  bool snapshot_saved = false;
  auto write = [&](const cv::Mat& image) -> Status {
    if (!snapshot.empty() && written == static_cast<std::size_t>(*snapshot_frame)) {
      if (!cv::imwrite(snapshot, image)) return Status(StatusCode::kInvalidArgument, "cannot write snapshot '" + snapshot + "'");
      snapshot_saved = true;
    }
    if (!video) {
      auto w = hud::Mp4Writer::open(*out_path, *fps, image.size());
      if (!w.ok()) return w.status();
      video = std::move(w).value();
    }
    ++written;
    if (!quiet && written % 100 == 0) std::cerr << "surround-hud: " << written << " frames\n";
    return video->write(image);
  };

  if (offline) {
    auto results_path = args->require("results");
    auto drive_dir = args->require("drive");
    if (!results_path.ok() || !drive_dir.ok()) {
      std::cerr << "surround-hud: offline mode needs both --results and --drive\n";
      return 2;
    }
    auto drive = drive::read_drive(*drive_dir);
    if (!drive.ok()) return fail(drive.status().message());
    auto results = client::read_results_jsonl(*results_path);
    if (!results.ok()) return fail(results.status().message());
    if (results->empty()) return fail(*results_path + " holds no results");
    hud::HudRenderer renderer(hud::HudParams{}, drive->camera);
    drive::CameraImageReader images;
    std::size_t gt = 0;
    for (const v1::PerceptionResult& r : *results) {
      if (*max_frames && written >= static_cast<std::size_t>(*max_frames)) break;
      cv::Mat image;
      if (r.frame_index() < drive->camera_frames.size()) {
        const auto& cf = drive->camera_frames[r.frame_index()];
        auto read = images.read(cf);
        if (!read.ok()) return fail("frame " + std::to_string(r.frame_index()) + ": " + read.status().message());
        image = std::move(read).value();
      }
      const std::vector<drive::VehicleTruth>* truth = nullptr;
      if (args->has("truth") && !drive->ground_truth.empty()) {
        while (gt + 1 < drive->ground_truth.size() &&
               std::llabs(drive->ground_truth[gt + 1].timestamp_ns - r.timestamp_ns()) <=
                   std::llabs(drive->ground_truth[gt].timestamp_ns - r.timestamp_ns())) {
          ++gt;
        }
        truth = &drive->ground_truth[gt].vehicles;
      }
      Status s = write(renderer.render(image, server::result_from_proto(r), truth));
      if (!s.ok()) return fail(s.message());
    }
  } else {
    auto address = args->require("server");
    auto session = args->require("session");
    if (!address.ok() || !session.ok()) {
      std::cerr << "surround-hud: live mode needs both --server and --session\n";
      return 2;
    }
    auto channel = client::connect(*address, 10.0);
    if (!channel.ok()) return fail(channel.status().message());
    auto stub = v1::Perception::NewStub(*channel);
    // Wait for the session to appear (a HUD is often started before the replay).
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(*wait * 1000));
    for (;;) {
      grpc::ClientContext ctx;
      ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
      v1::ListSessionsResponse list;
      grpc::Status st = stub->ListSessions(&ctx, v1::ListSessionsRequest{}, &list);
      if (!st.ok()) return fail("ListSessions failed: " + client::describe(st));
      bool found = false;
      for (const auto& s : list.sessions()) found = found || s.session_id() == *session;
      if (found) break;
      if (std::chrono::steady_clock::now() > give_up) {
        return fail("no session '" + *session + "' appeared on " + *address + " within " +
                    std::to_string(static_cast<int>(*wait)) + " s");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    grpc::ClientContext ctx;
    v1::WatchRequest request;
    request.set_session_id(*session);
    request.set_include_camera(true);
    auto reader = stub->Watch(&ctx, request);
    v1::WatchResponse response;
    std::optional<hud::HudRenderer> renderer;
    while (reader->Read(&response)) {
      if (response.has_session()) {
        std::optional<camera::PinholeCamera> cam;
        if (response.session().has_camera()) {
          auto c = server::camera_from_proto(response.session().camera());
          if (c.ok()) cam = *c;
        }
        renderer.emplace(hud::HudParams{}, cam);
        continue;
      }
      if (!response.has_result() || !renderer) continue;
      cv::Mat image;
      if (response.has_camera() && response.camera().has_encoded()) {
        const std::string& bytes = response.camera().encoded();
        image = cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data())),
                             cv::IMREAD_COLOR);
      }
      Status s = write(renderer->render(image, server::result_from_proto(response.result())));
      if (!s.ok()) return fail(s.message());
      if (*max_frames && written >= static_cast<std::size_t>(*max_frames)) {
        ctx.TryCancel();
        break;
      }
    }
    grpc::Status st = reader->Finish();
    if (!st.ok() && !(*max_frames && written >= static_cast<std::size_t>(*max_frames))) {
      if (video) (void)video->close();
      return fail("the watch ended: " + client::describe(st) + " after " + std::to_string(written) + " frames");
    }
  }
  if (!video) return fail("no frames to render");
  Status s = video->close();
  if (!s.ok()) return fail(s.message());
  if (!snapshot.empty() && !snapshot_saved) {
    return fail("--snapshot-frame " + std::to_string(*snapshot_frame) + " is past the last frame (" +
                std::to_string(written) + " rendered)");
  }
  if (!quiet) std::cerr << "surround-hud: wrote " << written << " frames to " << *out_path << "\n";
  return 0;
}
