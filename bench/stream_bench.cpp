// surround-bench-stream: round-trip latency per frame (p50, p99) and throughput of the server on
// loopback TCP with 704x480 JPEG frames (plus CAN and a 20-object lidar scan per frame), for 1 and
// 4 concurrent streams. The server runs in this process on 127.0.0.1 with its default pipeline.
//
//   build/bin/surround-bench-stream [--frames N] [--streams 1,4] [--json FILE]
//
// Two measurements per stream count:
//   lockstep: each stream sends a frame and waits for its result (latency = round trip);
//   pipelined: each stream sends as fast as flow control allows (throughput).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "cli_args.hpp"
#include "surround/v1/perception_service.grpc.pb.h"
#include "surround_server.hpp"

namespace {

using Clock = std::chrono::steady_clock;

std::string make_jpeg(int seed) {
  // A road-like 704x480 image: sky, asphalt with noise and lane marks, a few boxes.
  cv::Mat img(480, 704, CV_8UC3);
  cv::rectangle(img, {0, 0, 704, 200}, {200, 170, 140}, cv::FILLED);
  cv::rectangle(img, {0, 200, 704, 280}, {90, 90, 90}, cv::FILLED);
  cv::RNG rng(seed);
  cv::Mat noise(img.size(), CV_8UC3);
  rng.fill(noise, cv::RNG::NORMAL, 0, 12);
  img += noise;
  cv::line(img, {330, 200}, {120, 480}, {230, 230, 230}, 6);
  cv::line(img, {374, 200}, {600, 480}, {230, 230, 230}, 6);
  for (int i = 0; i < 4; ++i) {
    cv::rectangle(img, cv::Rect(200 + 80 * i, 230 + 10 * i, 60 + 10 * i, 45 + 8 * i), {40.0 + 30 * i, 50, 160}, cv::FILLED);
  }
  std::vector<std::uint8_t> buf;
  cv::imencode(".jpg", img, buf, {cv::IMWRITE_JPEG_QUALITY, 90});
  return std::string(buf.begin(), buf.end());
}

surround::v1::StreamRequest make_frame(int i, const std::string& jpeg) {
  using namespace surround;
  v1::StreamRequest r;
  v1::SensorFrame* f = r.mutable_frame();
  const std::int64_t t = 1'000'000'000LL + static_cast<std::int64_t>(i) * 40'000'000LL;  // 25 Hz
  f->set_timestamp_ns(t);
  f->mutable_camera()->set_camera_id("front");
  f->mutable_camera()->set_encoded(jpeg);
  v1::CanSample* c = f->add_can();
  c->set_timestamp_ns(t);
  c->set_speed(25.0);
  v1::ObjectScan* s = f->add_scans();
  s->set_timestamp_ns(t);
  s->set_kind(v1::SENSOR_KIND_LIDAR);
  s->set_sensor_id("lidar_front");
  for (int k = 0; k < 20; ++k) {
    v1::ObjectMeasurement* o = s->add_objects();
    o->set_object_id(k);
    o->mutable_position()->set_x(-7.4 + 3.7 * (k % 5));
    o->mutable_position()->set_z(10.0 + 8.0 * (k / 5) + 0.5 * i * 0.04);  // slowly pulling away
    auto* v = o->mutable_relative_velocity();
    v->set_x(0);
    v->set_z(0.5);
    o->set_width(1.8);
    o->set_length(4.5);
  }
  return r;
}

struct Run {
  std::vector<double> latencies;  // [s]
  double wall = 0;                // [s]
  std::size_t frames = 0;
  bool ok = true;
  std::string error;
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double idx = p / 100.0 * (v.size() - 1);
  const auto lo = static_cast<std::size_t>(idx);
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (idx - lo);
}

Run run_streams(const std::string& address, int streams, int frames, bool lockstep,
                const std::vector<std::string>& jpegs) {
  using namespace surround;
  Run run;
  std::mutex mu;
  const auto start = Clock::now();
  std::vector<std::thread> threads;
  for (int s = 0; s < streams; ++s) {
    threads.emplace_back([&, s] {
      // One channel per stream, as separate clients would have.
      grpc::ChannelArguments args;
      args.SetMaxSendMessageSize(64 << 20);
      args.SetMaxReceiveMessageSize(64 << 20);
      args.SetInt("surround.bench.stream", s);
      auto channel = grpc::CreateCustomChannel(address, grpc::InsecureChannelCredentials(), args);
      auto stub = v1::Perception::NewStub(channel);
      grpc::ClientContext ctx;
      ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::minutes(10));
      auto stream = stub->Stream(&ctx);
      v1::StreamRequest start_req;
      start_req.mutable_start()->set_mode(v1::SESSION_MODE_REPLAY);
      stream->Write(start_req);
      v1::StreamResponse resp;
      stream->Read(&resp);
      std::vector<double> lat;
      std::vector<Clock::time_point> sent(frames);
      std::size_t received = 0;
      if (lockstep) {
        for (int i = 0; i < frames; ++i) {
          auto req = make_frame(i, jpegs[i % jpegs.size()]);
          sent[i] = Clock::now();
          if (!stream->Write(req) || !stream->Read(&resp)) break;
          lat.push_back(std::chrono::duration<double>(Clock::now() - sent[i]).count());
          ++received;
        }
        stream->WritesDone();
        while (stream->Read(&resp)) {
        }
      } else {
        std::thread writer([&] {
          for (int i = 0; i < frames; ++i) {
            auto req = make_frame(i, jpegs[i % jpegs.size()]);
            sent[i] = Clock::now();
            if (!stream->Write(req)) break;
          }
          stream->WritesDone();
        });
        while (stream->Read(&resp)) {
          if (!resp.has_result()) continue;
          lat.push_back(std::chrono::duration<double>(Clock::now() - sent[resp.result().frame_index()]).count());
          ++received;
        }
        writer.join();
      }
      grpc::Status st = stream->Finish();
      std::lock_guard lock(mu);
      run.latencies.insert(run.latencies.end(), lat.begin(), lat.end());
      run.frames += received;
      if (!st.ok() || received != static_cast<std::size_t>(frames)) {
        run.ok = false;
        run.error = st.error_message().empty() ? "missing results" : st.error_message();
      }
    });
  }
  for (auto& t : threads) t.join();
  run.wall = std::chrono::duration<double>(Clock::now() - start).count();
  return run;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace surround;
  auto args = cli::Args::parse(argc, argv, {{"frames"}, {"streams"}, {"json"}, {"threads"}, {"help", false}});
  if (!args.ok()) {
    std::fprintf(stderr, "surround-bench-stream: %s\n", args.status().message().c_str());
    return 2;
  }
  if (args->has("help")) {
    std::printf("usage: surround-bench-stream [--frames N (300)] [--streams LIST (1,4)] [--threads N (2)] [--json FILE]\n");
    return 0;
  }
  auto frames = args->integer_or("frames", 300, 10, 1000000);
  auto threads = args->integer_or("threads", 2, 1, 256);
  if (!frames.ok() || !threads.ok()) {
    std::fprintf(stderr, "surround-bench-stream: %s\n", (!frames.ok() ? frames.status() : threads.status()).message().c_str());
    return 2;
  }
  std::vector<int> stream_counts;
  {
    std::stringstream ss(args->get_or("streams", "1,4"));
    std::string item;
    while (std::getline(ss, item, ',')) {
      const int n = std::atoi(item.c_str());
      if (n < 1 || n > 64) {
        std::fprintf(stderr, "surround-bench-stream: --streams takes counts in [1, 64], got '%s'\n", item.c_str());
        return 2;
      }
      stream_counts.push_back(n);
    }
  }
  auto config = server::server_config_from_yaml("server:\n  listen: \"127.0.0.1:0\"\n", "bench");
  config->server.worker_threads = static_cast<int>(*threads);
  auto srv = server::SurroundServer::start(*config);
  if (!srv.ok()) {
    std::fprintf(stderr, "surround-bench-stream: %s\n", srv.status().message().c_str());
    return 1;
  }
  std::vector<std::string> jpegs;
  for (int i = 0; i < 8; ++i) jpegs.push_back(make_jpeg(i));
  const unsigned cores = std::thread::hardware_concurrency();
  std::printf("# surround-bench-stream: %lld frames per stream, 704x480 JPEG (%zu bytes) + CAN + 20 lidar objects,\n",
              static_cast<long long>(*frames), jpegs[0].size());
  std::printf("# server in-process on %s, %lld pipeline threads, %u hardware threads\n\n", (*srv)->address().c_str(),
              static_cast<long long>(*threads), cores);
  std::printf("| streams | mode | p50 round trip [ms] | p99 round trip [ms] | throughput [frames/s] |\n");
  std::printf("|---|---|---|---|---|\n");
  std::ostringstream json;
  json << "{\"frames_per_stream\":" << *frames << ",\"hardware_threads\":" << cores << ",\"runs\":[";
  bool first = true, all_ok = true;
  for (int n : stream_counts) {
    run_streams((*srv)->address(), n, 20, true, jpegs);  // warm-up
    for (bool lockstep : {true, false}) {
      Run r = run_streams((*srv)->address(), n, static_cast<int>(*frames), lockstep, jpegs);
      const double p50 = percentile(r.latencies, 50) * 1e3, p99 = percentile(r.latencies, 99) * 1e3;
      const double fps = r.frames / r.wall;
      std::printf("| %d | %s | %.2f | %.2f | %.1f |%s\n", n, lockstep ? "lockstep" : "pipelined", p50, p99, fps,
                  r.ok ? "" : (" FAILED: " + r.error).c_str());
      all_ok = all_ok && r.ok;
      json << (first ? "" : ",") << "{\"streams\":" << n << ",\"mode\":\"" << (lockstep ? "lockstep" : "pipelined")
           << "\",\"p50_ms\":" << p50 << ",\"p99_ms\":" << p99 << ",\"frames_per_s\":" << fps << ",\"ok\":"
           << (r.ok ? "true" : "false") << "}";
      first = false;
    }
  }
  json << "]}\n";
  if (auto path = args->get("json")) {
    std::ofstream(*path) << json.str();
  }
  (*srv)->shutdown(1.0);
  return all_ok ? 0 : 1;
}
