// surround-replay: streams a drive to a Surround server and writes every result.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <thread>

#include "cli_args.hpp"
#include "drive_frames.hpp"
#include "grpc_client.hpp"
#include "results_io.hpp"
#include "surround/v1/perception_service.grpc.pb.h"

namespace {

constexpr const char* kUsage = R"(usage: surround-replay --server HOST:PORT --drive DIR --out FILE.jsonl [options]

Streams a drive (docs/drive_format.md) to surround-server and writes one PerceptionResult per
frame as JSON lines (docs/results_format.md). Exits 0 when every frame got its result.

options:
  --server HOST:PORT     the server                                     (required)
  --drive DIR            the drive directory                            (required)
  --out FILE.jsonl       results, one JSON object per line              (required)
  --mot-out FILE         also write the tracks in MOTChallenge format
  --rate recorded|max    send at the drive's recorded rate or as fast as the server takes them [max]
  --mode replay|live     replay: lossless; live: the server may drop frames when behind [replay]
  --session-id ID        name the session (watchers use it); default: the server picks one
  --frame-period S       frame spacing for drives without camera [s]    [0.04]
  --connect-timeout S    seconds to wait for the server                 [10]
  --deadline S           give up after S seconds (0 = no deadline)      [0]
  --quiet                no progress output
  --help                 this text
)";

int fail(const std::string& message) {
  std::cerr << "surround-replay: " << message << "\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace surround;
  auto args = cli::Args::parse(argc, argv,
                               {{"server"}, {"drive"}, {"out"}, {"mot-out"}, {"rate"}, {"mode"}, {"session-id"},
                                {"frame-period"}, {"connect-timeout"}, {"deadline"}, {"quiet", false}, {"help", false}});
  if (!args.ok()) {
    std::cerr << "surround-replay: " << args.status().message() << "\n";
    return 2;
  }
  if (args->has("help")) {
    std::cout << kUsage;
    return 0;
  }
  auto server = args->require("server");
  auto drive_dir = args->require("drive");
  auto out_path = args->require("out");
  auto period = args->number_or("frame-period", 0.04, 0.001, 10.0);
  auto connect_timeout = args->number_or("connect-timeout", 10.0, 0.1, 600.0);
  auto deadline = args->number_or("deadline", 0.0, 0.0, 1e7);
  for (const Status& s : {server.status(), drive_dir.status(), out_path.status(), period.status(),
                          connect_timeout.status(), deadline.status()}) {
    if (!s.ok()) {
      std::cerr << "surround-replay: " << s.message() << "\n";
      return 2;
    }
  }
  const std::string rate = args->get_or("rate", "max");
  const std::string mode = args->get_or("mode", "replay");
  if (rate != "max" && rate != "recorded") {
    std::cerr << "surround-replay: --rate must be 'recorded' or 'max', got '" << rate << "'\n";
    return 2;
  }
  if (mode != "replay" && mode != "live") {
    std::cerr << "surround-replay: --mode must be 'replay' or 'live', got '" << mode << "'\n";
    return 2;
  }
  const bool quiet = args->has("quiet");

  auto drive = drive::read_drive(*drive_dir);
  if (!drive.ok()) return fail(drive.status().message());
  auto frames = client::DriveFrames::create(std::move(drive).value(), *period);
  if (!frames.ok()) return fail(frames.status().message());
  const std::size_t total = frames->size();

  std::ofstream out(*out_path);
  if (!out) return fail("cannot write '" + *out_path + "'");
  std::ofstream mot;
  if (auto m = args->get("mot-out")) {
    mot.open(*m);
    if (!mot) return fail("cannot write '" + *m + "'");
  }

  auto channel = client::connect(*server, *connect_timeout);
  if (!channel.ok()) return fail(channel.status().message());
  auto stub = v1::Perception::NewStub(*channel);
  grpc::ClientContext context;
  if (*deadline > 0) {
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::milliseconds(static_cast<long>(*deadline * 1000)));
  }
  auto stream = stub->Stream(&context);

  v1::StreamRequest start_request;
  *start_request.mutable_start() = frames->session_start(
      mode == "live" ? v1::SESSION_MODE_LIVE : v1::SESSION_MODE_REPLAY, args->get_or("session-id", ""));
  if (!stream->Write(start_request)) {
    return fail("the server closed the stream at once: " + client::describe(stream->Finish()));
  }
  v1::StreamResponse response;
  if (!stream->Read(&response) || !response.has_session()) {
    return fail("the server did not open a session: " + client::describe(stream->Finish()));
  }
  const std::string session_id = response.session().session_id();
  if (!quiet) std::cerr << "surround-replay: session " << session_id << ", " << total << " frames\n";

  std::atomic<std::size_t> sent{0};
  std::atomic<bool> send_failed{false};
  std::string send_error;
  std::thread writer([&] {
    const auto wall_start = std::chrono::steady_clock::now();
    const TimestampNs t0 = total ? frames->timestamp(0) : 0;
    for (std::size_t i = 0; i < total; ++i) {
      auto frame = frames->frame(i);
      if (!frame.ok()) {
        send_error = frame.status().message();
        send_failed = true;
        break;
      }
      if (rate == "recorded") {
        std::this_thread::sleep_until(wall_start + std::chrono::nanoseconds(frames->timestamp(i) - t0));
      }
      v1::StreamRequest request;
      *request.mutable_frame() = std::move(frame).value();
      if (!stream->Write(request)) break;  // the server ended the stream; Finish says why
      sent = i + 1;
    }
    stream->WritesDone();
  });

  std::size_t received = 0, dropped = 0, tracks_max = 0;
  const auto start = std::chrono::steady_clock::now();
  auto last_progress = start;
  while (stream->Read(&response)) {
    if (!response.has_result()) continue;
    const v1::PerceptionResult& r = response.result();
    out << client::result_to_json_line(r) << "\n";
    if (mot.is_open()) {
      for (const auto& line : client::motchallenge_lines(r, frames->drive().camera)) mot << line << "\n";
    }
    ++received;
    dropped += r.dropped() ? 1 : 0;
    tracks_max = std::max<std::size_t>(tracks_max, r.tracks_size());
    const auto now = std::chrono::steady_clock::now();
    if (!quiet && now - last_progress > std::chrono::seconds(2)) {
      last_progress = now;
      const double secs = std::chrono::duration<double>(now - start).count();
      std::fprintf(stderr, "surround-replay: %zu/%zu results (%.0f%%), %.1f frames/s\n", received, total,
                   100.0 * received / std::max<std::size_t>(total, 1), received / std::max(secs, 1e-9));
    }
  }
  writer.join();
  grpc::Status status = stream->Finish();
  out.flush();
  if (send_failed) return fail("stopped after " + std::to_string(sent.load()) + " frames: " + send_error);
  if (!status.ok()) {
    return fail("the server ended the stream after " + std::to_string(received) + " of " + std::to_string(total) +
                " results: " + client::describe(status) + " (results so far are in " + *out_path + ")");
  }
  if (received != total) {
    return fail("got " + std::to_string(received) + " results for " + std::to_string(total) + " frames");
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!quiet) {
    std::fprintf(stderr, "surround-replay: %zu results in %.1f s (%.1f frames/s), %zu dropped, up to %zu tracks; wrote %s\n",
                 received, secs, received / std::max(secs, 1e-9), dropped, tracks_max, out_path->c_str());
  }
  return 0;
}
