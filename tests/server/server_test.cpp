#include <cmath>
#include <thread>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "grpc/health/v1/health.grpc.pb.h"
#include "server_fixture.hpp"

namespace surround::server {
namespace {

using testing::deadline_in;
using testing::frame_request;
using testing::RunningServer;
using testing::start_request;
using testing::test_config;

struct StreamOutcome {
  v1::SessionInfo session;
  std::vector<v1::PerceptionResult> results;
  grpc::Status status;
};

// Sends the requests, closes the request side, reads everything, returns what came back.
StreamOutcome run_stream(v1::Perception::Stub& stub, const std::vector<v1::StreamRequest>& requests,
                         double deadline = 30.0) {
  StreamOutcome out;
  grpc::ClientContext ctx;
  ctx.set_deadline(deadline_in(deadline));
  auto stream = stub.Stream(&ctx);
  std::thread writer([&] {
    for (const auto& r : requests) {
      if (!stream->Write(r)) break;
    }
    stream->WritesDone();
  });
  v1::StreamResponse response;
  while (stream->Read(&response)) {
    if (response.has_session()) out.session = response.session();
    if (response.has_result()) out.results.push_back(response.result());
  }
  writer.join();
  out.status = stream->Finish();
  return out;
}

std::vector<v1::StreamRequest> target_drive(int frames, double speed = 0.0) {
  std::vector<v1::StreamRequest> r{start_request()};
  for (int i = 0; i < frames; ++i) r.push_back(frame_request(1.0 + 0.1 * i, speed, 2.0, 20.0));
  return r;
}

TEST(PerceptionServer, StreamAnswersEveryFrameInOrderWithTracks) {
  RunningServer s(test_config());
  StreamOutcome out = run_stream(*s.stub, target_drive(40));
  ASSERT_TRUE(out.status.ok()) << out.status.error_message();
  EXPECT_FALSE(out.session.session_id().empty());
  ASSERT_EQ(out.results.size(), 40u);
  for (std::size_t i = 0; i < out.results.size(); ++i) {
    EXPECT_EQ(out.results[i].frame_index(), i);
    EXPECT_EQ(out.results[i].session_id(), out.session.session_id());
    EXPECT_FALSE(out.results[i].dropped());
  }
  // A stationary object seen from a stationary ego: one confirmed track where it is.
  const auto& last = out.results.back();
  ASSERT_EQ(last.tracks_size(), 1);
  EXPECT_NEAR(last.tracks(0).position().x(), 2.0, 0.2);
  EXPECT_NEAR(last.tracks(0).position().z(), 20.0, 0.2);
  EXPECT_EQ(last.tracks(0).covariance_size(), 16);
  EXPECT_TRUE(last.valid().tracks());
  EXPECT_TRUE(last.valid().ego_motion());
  std::vector<std::string> stages;
  for (const auto& t : last.timings()) stages.push_back(t.stage());
  EXPECT_NE(std::find(stages.begin(), stages.end(), "tracking"), stages.end());
}

TEST(PerceptionServer, TwoWatchersGetIdenticalResults) {
  RunningServer s(test_config());
  grpc::ClientContext ctx;
  ctx.set_deadline(deadline_in(30));
  auto stream = s.stub->Stream(&ctx);
  ASSERT_TRUE(stream->Write(start_request(v1::SESSION_MODE_REPLAY, "watched")));
  v1::StreamResponse first;
  ASSERT_TRUE(stream->Read(&first));
  ASSERT_EQ(first.session().session_id(), "watched");

  struct WatchRun {
    grpc::ClientContext ctx;
    std::unique_ptr<grpc::ClientReader<v1::WatchResponse>> reader;
    std::vector<v1::PerceptionResult> results;
    grpc::Status status;
  };
  WatchRun watchers[2];
  for (auto& w : watchers) {
    w.ctx.set_deadline(deadline_in(30));
    v1::WatchRequest req;
    req.set_session_id("watched");
    w.reader = s.stub->Watch(&w.ctx, req);
    v1::WatchResponse info;
    ASSERT_TRUE(w.reader->Read(&info));  // the watcher is registered once its SessionInfo arrives
    ASSERT_TRUE(info.has_session());
    EXPECT_EQ(info.session().session_id(), "watched");
  }
  std::vector<std::thread> readers;
  for (auto& w : watchers) {
    readers.emplace_back([&w] {
      v1::WatchResponse r;
      while (w.reader->Read(&r)) {
        if (r.has_result()) w.results.push_back(r.result());
      }
      w.status = w.reader->Finish();
    });
  }
  std::vector<v1::PerceptionResult> own;
  std::thread reader([&] {
    v1::StreamResponse r;
    while (stream->Read(&r)) {
      if (r.has_result()) own.push_back(r.result());
    }
  });
  auto frames = target_drive(25);
  for (std::size_t i = 1; i < frames.size(); ++i) ASSERT_TRUE(stream->Write(frames[i]));
  stream->WritesDone();
  reader.join();
  ASSERT_TRUE(stream->Finish().ok());
  for (auto& t : readers) t.join();
  ASSERT_EQ(own.size(), 25u);
  for (auto& w : watchers) {
    EXPECT_TRUE(w.status.ok()) << w.status.error_message();
    ASSERT_EQ(w.results.size(), own.size());
    for (std::size_t i = 0; i < own.size(); ++i) {
      EXPECT_EQ(w.results[i].SerializeAsString(), own[i].SerializeAsString()) << "result " << i;
    }
  }
}

TEST(PerceptionServer, HealthServiceReportsServing) {
  RunningServer s(test_config());
  auto health = grpc::health::v1::Health::NewStub(s.channel);
  for (const char* service : {"", "surround.v1.Perception"}) {
    grpc::ClientContext ctx;
    ctx.set_deadline(deadline_in(5));
    grpc::health::v1::HealthCheckRequest req;
    req.set_service(service);
    grpc::health::v1::HealthCheckResponse resp;
    ASSERT_TRUE(health->Check(&ctx, req, &resp).ok()) << service;
    EXPECT_EQ(resp.status(), grpc::health::v1::HealthCheckResponse::SERVING) << service;
  }
}

TEST(PerceptionServer, ListSessionsShowsARunningSessionAndForgetsItAfter) {
  RunningServer s(test_config());
  {
    grpc::ClientContext ctx;
    ctx.set_deadline(deadline_in(10));
    auto stream = s.stub->Stream(&ctx);
    ASSERT_TRUE(stream->Write(start_request(v1::SESSION_MODE_LIVE, "listed")));
    v1::StreamResponse r;
    ASSERT_TRUE(stream->Read(&r));
    EXPECT_TRUE(s.wait_for_session("listed", [](const v1::SessionInfo& i) { return i.mode() == v1::SESSION_MODE_LIVE; }));
    stream->WritesDone();
    while (stream->Read(&r)) {
    }
    ASSERT_TRUE(stream->Finish().ok());
  }
  grpc::ClientContext ctx;
  ctx.set_deadline(deadline_in(5));
  v1::ListSessionsResponse list;
  ASSERT_TRUE(s.stub->ListSessions(&ctx, {}, &list).ok());
  for (const auto& i : list.sessions()) EXPECT_NE(i.session_id(), "listed");
}

// ---- bad input: a clear status, results already produced are kept, the server lives on ----

void expect_server_still_serves(RunningServer& s) {
  StreamOutcome ok = run_stream(*s.stub, target_drive(3));
  EXPECT_TRUE(ok.status.ok()) << ok.status.error_message();
  EXPECT_EQ(ok.results.size(), 3u);
}

TEST(PerceptionServerBadInput, FrameBeforeSessionStartIsInvalidArgument) {
  RunningServer s(test_config());
  StreamOutcome out = run_stream(*s.stub, {frame_request(1.0)});
  EXPECT_EQ(out.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(out.status.error_message().find("first StreamRequest must be a SessionStart"), std::string::npos)
      << out.status.error_message();
  expect_server_still_serves(s);
}

TEST(PerceptionServerBadInput, NanValueNamesTheFieldAndKeepsEarlierResults) {
  RunningServer s(test_config());
  auto requests = target_drive(5);
  auto bad = frame_request(2.0);
  bad.mutable_frame()->mutable_can(0)->set_speed(std::nan(""));
  requests.push_back(bad);
  StreamOutcome out = run_stream(*s.stub, requests);
  EXPECT_EQ(out.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(out.status.error_message().find("frame 5: can[0]"), std::string::npos) << out.status.error_message();
  EXPECT_NE(out.status.error_message().find("nan"), std::string::npos) << out.status.error_message();
  EXPECT_EQ(out.results.size(), 5u);  // nothing already produced is lost
  expect_server_still_serves(s);
}

TEST(PerceptionServerBadInput, InfiniteObjectPositionIsRejected) {
  RunningServer s(test_config());
  auto requests = target_drive(2);
  auto bad = frame_request(2.0);
  bad.mutable_frame()->mutable_scans(0)->mutable_objects(0)->mutable_position()->set_z(INFINITY);
  requests.push_back(bad);
  StreamOutcome out = run_stream(*s.stub, requests);
  EXPECT_EQ(out.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(out.status.error_message().find("objects[0].position"), std::string::npos) << out.status.error_message();
  EXPECT_EQ(out.results.size(), 2u);
}

TEST(PerceptionServerBadInput, TimestampGoingBackwardsIsOutOfRange) {
  RunningServer s(test_config());
  auto requests = target_drive(4);
  requests.push_back(frame_request(1.05));  // earlier than frame 3 (t = 1.3 s)
  StreamOutcome out = run_stream(*s.stub, requests);
  EXPECT_EQ(out.status.error_code(), grpc::StatusCode::OUT_OF_RANGE);
  EXPECT_NE(out.status.error_message().find("goes backwards"), std::string::npos) << out.status.error_message();
  EXPECT_EQ(out.results.size(), 4u);
  expect_server_still_serves(s);
}

TEST(PerceptionServerBadInput, UndecodableImageIsInvalidArgumentAfterEarlierResults) {
  RunningServer s(test_config());
  auto requests = target_drive(3);
  auto bad = frame_request(2.0);
  bad.mutable_frame()->mutable_camera()->set_camera_id("front");
  bad.mutable_frame()->mutable_camera()->set_encoded("this is not a JPEG");
  requests.push_back(bad);
  StreamOutcome out = run_stream(*s.stub, requests);
  EXPECT_EQ(out.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(out.status.error_message().find("could not be decoded"), std::string::npos) << out.status.error_message();
  EXPECT_EQ(out.results.size(), 3u);
  expect_server_still_serves(s);
}

TEST(PerceptionServerBadInput, RawImageWhoseSizeDoesNotMatchIsRejected) {
  RunningServer s(test_config());
  auto requests = target_drive(1);
  auto bad = frame_request(2.0);
  v1::RawImage* raw = bad.mutable_frame()->mutable_camera()->mutable_raw();
  raw->set_width(64);
  raw->set_height(48);
  raw->set_stride(64 * 3);
  raw->set_format(v1::PIXEL_FORMAT_BGR8);
  raw->set_data(std::string(100, '\0'));
  requests.push_back(bad);
  StreamOutcome out = run_stream(*s.stub, requests);
  EXPECT_EQ(out.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(out.status.error_message().find("stride * height"), std::string::npos) << out.status.error_message();
  EXPECT_EQ(out.results.size(), 1u);
}

TEST(PerceptionServerBadInput, OversizedMessageIsResourceExhausted) {
  ServerConfig config = test_config();
  config.server.max_message_bytes = 256 * 1024;
  RunningServer s(config);
  auto requests = target_drive(2);
  auto big = frame_request(2.0);
  big.mutable_frame()->mutable_camera()->set_encoded(std::string(512 * 1024, 'x'));
  requests.push_back(big);
  StreamOutcome out = run_stream(*s.stub, requests);
  EXPECT_EQ(out.status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << out.status.error_message();
  EXPECT_FALSE(out.status.error_message().empty());
  expect_server_still_serves(s);
}

TEST(PerceptionServerBadInput, WatchingAnUnknownSessionIsNotFound) {
  RunningServer s(test_config());
  grpc::ClientContext ctx;
  ctx.set_deadline(deadline_in(5));
  v1::WatchRequest req;
  req.set_session_id("no-such-session");
  auto reader = s.stub->Watch(&ctx, req);
  v1::WatchResponse r;
  EXPECT_FALSE(reader->Read(&r));
  grpc::Status st = reader->Finish();
  EXPECT_EQ(st.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_NE(st.error_message().find("no-such-session"), std::string::npos);
}

TEST(PerceptionServerBadInput, DuplicateSessionIdAndBadIdAreRejected) {
  RunningServer s(test_config());
  grpc::ClientContext ctx;
  ctx.set_deadline(deadline_in(10));
  auto stream = s.stub->Stream(&ctx);
  ASSERT_TRUE(stream->Write(start_request(v1::SESSION_MODE_REPLAY, "taken")));
  v1::StreamResponse r;
  ASSERT_TRUE(stream->Read(&r));
  StreamOutcome dup = run_stream(*s.stub, {start_request(v1::SESSION_MODE_REPLAY, "taken")});
  EXPECT_EQ(dup.status.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_NE(dup.status.error_message().find("already running"), std::string::npos);
  StreamOutcome bad = run_stream(*s.stub, {start_request(v1::SESSION_MODE_REPLAY, "no spaces/allowed")});
  EXPECT_EQ(bad.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  stream->WritesDone();
  while (stream->Read(&r)) {
  }
  EXPECT_TRUE(stream->Finish().ok());
}

TEST(PerceptionServerBadInput, BadCalibrationNamesTheField) {
  RunningServer s(test_config());
  auto start = start_request();
  auto* cam = start.mutable_start()->mutable_camera();
  cam->set_width(704);
  cam->set_height(480);
  cam->set_fx(-5);
  cam->set_fy(600);
  cam->set_cx(352);
  cam->set_cy(240);
  cam->set_height_above_ground(1.3);
  StreamOutcome out = run_stream(*s.stub, {start});
  EXPECT_EQ(out.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(out.status.error_message().find("fx"), std::string::npos) << out.status.error_message();
}

// ---- modes, flow control, cancellation ----

TEST(PerceptionServerModes, LiveModeDropsTheOldestWaitingFramesAndSaysSo) {
  ServerConfig config = test_config();
  config.server.live_queue_capacity = 2;
  auto gate = std::make_shared<testing::GatedPipeline::Gate>();
  auto entered = gate->entered_first.get_future();
  RunningServer s(config, testing::gated_factory(gate));
  grpc::ClientContext ctx;
  ctx.set_deadline(deadline_in(30));
  auto stream = s.stub->Stream(&ctx);
  ASSERT_TRUE(stream->Write(start_request(v1::SESSION_MODE_LIVE, "live")));
  v1::StreamResponse r;
  ASSERT_TRUE(stream->Read(&r));
  ASSERT_TRUE(stream->Write(frame_request(1.0)));
  ASSERT_EQ(entered.wait_for(std::chrono::seconds(10)), std::future_status::ready);  // frame 0 is being processed
  for (int i = 1; i <= 10; ++i) ASSERT_TRUE(stream->Write(frame_request(1.0 + 0.04 * i)));
  ASSERT_TRUE(s.wait_for_session("live", [](const v1::SessionInfo& i) { return i.frames_received() == 11; }));
  gate->opener.set_value();
  stream->WritesDone();
  std::vector<v1::PerceptionResult> results;
  while (stream->Read(&r)) {
    if (r.has_result()) results.push_back(r.result());
  }
  ASSERT_TRUE(stream->Finish().ok());
  ASSERT_EQ(results.size(), 11u);  // one result per frame, in order, dropped ones included
  for (std::size_t i = 0; i < results.size(); ++i) {
    EXPECT_EQ(results[i].frame_index(), i);
    const bool expect_dropped = i >= 1 && i <= 8;  // the 8 oldest of the 10 waiting frames
    EXPECT_EQ(results[i].dropped(), expect_dropped) << "frame " << i;
  }
  EXPECT_EQ(results.back().dropped_frames_total(), 8u);
}

TEST(PerceptionServerModes, ReplayModeStopsReadingInsteadOfDropping) {
  ServerConfig config = test_config();
  config.server.replay_max_in_flight = 3;
  auto gate = std::make_shared<testing::GatedPipeline::Gate>();
  auto entered = gate->entered_first.get_future();
  RunningServer s(config, testing::gated_factory(gate));
  grpc::ClientContext ctx;
  ctx.set_deadline(deadline_in(30));
  auto stream = s.stub->Stream(&ctx);
  ASSERT_TRUE(stream->Write(start_request(v1::SESSION_MODE_REPLAY, "replay")));
  v1::StreamResponse r;
  ASSERT_TRUE(stream->Read(&r));
  std::thread writer([&] {
    for (int i = 0; i < 12; ++i) stream->Write(frame_request(1.0 + 0.04 * i));
    stream->WritesDone();
  });
  ASSERT_EQ(entered.wait_for(std::chrono::seconds(10)), std::future_status::ready);
  ASSERT_TRUE(s.wait_for_session("replay", [](const v1::SessionInfo& i) { return i.frames_received() == 3; }));
  // While the pipeline is stuck, the server must not read past its in-flight limit.
  EXPECT_FALSE(s.wait_for_session("replay", [](const v1::SessionInfo& i) { return i.frames_received() > 3; }, 0.5));
  gate->opener.set_value();
  std::vector<v1::PerceptionResult> results;
  while (stream->Read(&r)) {
    if (r.has_result()) results.push_back(r.result());
  }
  writer.join();
  ASSERT_TRUE(stream->Finish().ok());
  ASSERT_EQ(results.size(), 12u);
  for (const auto& res : results) EXPECT_FALSE(res.dropped());
}

TEST(PerceptionServerModes, ReplayFlowControlNeverReordersFrames) {
  // Stress for a race once found by surround-bench-stream: a read resumed by a finished write
  // overtook the frame still being submitted, and the pipeline saw CAN time go backwards. The
  // window is narrow, so this test does not reproduce the old bug reliably; it guards the ordering.
  ServerConfig config = test_config();
  config.server.replay_max_in_flight = 1;
  RunningServer s(config);
  std::vector<StreamOutcome> outcomes(3);
  std::vector<std::thread> streams;
  cv::Mat image(240, 320, CV_8UC3);
  cv::randu(image, 0, 255);  // noise: slow to decode, so reads and writes interleave
  std::vector<std::uint8_t> jpeg;
  cv::imencode(".jpg", image, jpeg);
  auto requests = target_drive(300, 10.0);
  for (std::size_t i = 1; i < requests.size(); ++i) {
    requests[i].mutable_frame()->mutable_camera()->set_encoded(jpeg.data(), jpeg.size());
  }
  for (auto& o : outcomes) streams.emplace_back([&s, &o, &requests] { o = run_stream(*s.stub, requests); });
  for (auto& t : streams) t.join();
  for (const auto& o : outcomes) {
    ASSERT_TRUE(o.status.ok()) << o.status.error_message();
    ASSERT_EQ(o.results.size(), 300u);
    for (std::size_t i = 0; i < o.results.size(); ++i) ASSERT_EQ(o.results[i].frame_index(), i);
  }
}

TEST(PerceptionServerModes, ClientDeadlineCancelsTheStreamAndTheServerLivesOn) {
  auto gate = std::make_shared<testing::GatedPipeline::Gate>();
  RunningServer s(test_config(), testing::gated_factory(gate));
  {
    grpc::ClientContext ctx;
    ctx.set_deadline(deadline_in(0.5));
    auto stream = s.stub->Stream(&ctx);
    ASSERT_TRUE(stream->Write(start_request(v1::SESSION_MODE_REPLAY, "short")));
    stream->Write(frame_request(1.0));
    v1::StreamResponse r;
    while (stream->Read(&r)) {
    }
    EXPECT_EQ(stream->Finish().error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
  }
  gate->opener.set_value();
  grpc::ClientContext ctx;
  ctx.set_deadline(deadline_in(5));
  v1::ListSessionsResponse list;
  EXPECT_TRUE(s.stub->ListSessions(&ctx, {}, &list).ok());
}

}  // namespace
}  // namespace surround::server
