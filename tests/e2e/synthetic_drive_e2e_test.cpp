// End to end: a seeded synthetic drive (sensor models -> drive on disk) replayed through a real
// server on loopback, the tracks scored against the ground truth.
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>
#include <grpcpp/grpcpp.h>

#include "drive_frames.hpp"
#include "results_io.hpp"
#include "surround/sim/drive_export.hpp"
#include "surround/sim/scenario.hpp"
#include "surround/v1/perception_service.grpc.pb.h"
#include "surround_server.hpp"
#include "track_evaluation.hpp"

namespace surround {
namespace {

struct Replayed {
  std::vector<v1::PerceptionResult> results;
  grpc::Status status;
  std::size_t frames = 0;
  drive::Drive drive;
};

std::filesystem::path fresh_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("surround_e2e_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

Replayed replay_synthetic(const std::string& preset, std::uint64_t seed, double duration) {
  Replayed out;
  auto config = sim::preset(preset, seed);
  EXPECT_TRUE(config.ok()) << config.status().to_string();
  sim::DriveOptions options;
  options.duration = duration;
  const auto dir = fresh_dir(preset);
  auto summary = sim::write_drive(*config, options, dir.string());
  EXPECT_TRUE(summary.ok()) << summary.status().to_string();
  auto drive = drive::read_drive(dir.string());
  EXPECT_TRUE(drive.ok()) << drive.status().to_string();
  out.drive = *drive;
  auto frames = client::DriveFrames::create(std::move(drive).value());
  EXPECT_TRUE(frames.ok());
  out.frames = frames->size();

  auto server_config = server::server_config_from_yaml("server:\n  listen: \"127.0.0.1:0\"\n", "e2e");
  auto srv = server::SurroundServer::start(*server_config);
  EXPECT_TRUE(srv.ok()) << srv.status().to_string();
  auto stub = v1::Perception::NewStub(grpc::CreateChannel((*srv)->address(), grpc::InsecureChannelCredentials()));
  grpc::ClientContext ctx;
  ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::minutes(5));
  auto stream = stub->Stream(&ctx);
  v1::StreamRequest start;
  *start.mutable_start() = frames->session_start(v1::SESSION_MODE_REPLAY, "e2e");
  EXPECT_TRUE(stream->Write(start));
  std::thread writer([&] {
    for (std::size_t i = 0; i < frames->size(); ++i) {
      auto f = frames->frame(i);
      if (!f.ok()) break;
      v1::StreamRequest r;
      *r.mutable_frame() = std::move(f).value();
      if (!stream->Write(r)) break;
    }
    stream->WritesDone();
  });
  v1::StreamResponse response;
  while (stream->Read(&response)) {
    if (response.has_result()) out.results.push_back(response.result());
  }
  writer.join();
  out.status = stream->Finish();
  (*srv)->shutdown(1.0);
  std::filesystem::remove_all(dir);
  return out;
}

void expect_tracks_match_truth(const std::string& preset, double max_rmse, double min_mota, double max_switch_rate) {
  Replayed r = replay_synthetic(preset, 7, 20.0);
  ASSERT_TRUE(r.status.ok()) << r.status.error_message();
  ASSERT_EQ(r.results.size(), r.frames);  // every frame answered, in order
  for (std::size_t i = 0; i < r.results.size(); ++i) ASSERT_EQ(r.results[i].frame_index(), i);
  auto m = client::evaluate_tracks(r.results, r.drive, client::TrackEvaluationParams{});
  ASSERT_TRUE(m.ok()) << m.status().to_string();
  ::testing::Test::RecordProperty("position_rmse_m", std::to_string(m->position_rmse));
  ::testing::Test::RecordProperty("mota", std::to_string(m->mota));
  ::testing::Test::RecordProperty("identity_switches", m->identity_switches);
  std::printf("%s: position RMSE %.3f m, MOTA %.3f, %d identity switches over %d matches\n", preset.c_str(),
              m->position_rmse, m->mota, m->identity_switches, m->matches);
  EXPECT_GT(m->ground_truth_count, 200) << "the scenario should have traffic to track";
  EXPECT_LT(m->position_rmse, max_rmse);
  EXPECT_GT(m->mota, min_mota);
  EXPECT_LE(m->identity_switches, max_switch_rate * m->matches);
}

TEST(SyntheticDriveEndToEnd, FreeFlowTracksMatchGroundTruth) { expect_tracks_match_truth("free-flow", 0.25, 0.9, 0.005); }

TEST(SyntheticDriveEndToEnd, DenseTrafficTracksMatchGroundTruth) { expect_tracks_match_truth("dense", 0.3, 0.65, 0.02); }

TEST(SyntheticDriveEndToEnd, ResultsSurviveTheJsonLinesRoundTrip) {
  Replayed r = replay_synthetic("urban", 3, 4.0);
  ASSERT_TRUE(r.status.ok());
  ASSERT_FALSE(r.results.empty());
  for (const auto& res : r.results) {
    auto back = client::result_from_json_line(client::result_to_json_line(res));
    ASSERT_TRUE(back.ok()) << back.status().to_string();
    EXPECT_EQ(back->SerializeAsString(), res.SerializeAsString());
  }
}

}  // namespace
}  // namespace surround
