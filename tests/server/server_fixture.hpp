// Test doubles and helpers for the in-process server tests.
#pragma once

#include <chrono>
#include <future>
#include <memory>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>
#include <grpcpp/grpcpp.h>

#include "surround/v1/perception_service.grpc.pb.h"
#include "surround_server.hpp"

namespace surround::server::testing {

inline std::chrono::system_clock::time_point deadline_in(double seconds) {
  return std::chrono::system_clock::now() + std::chrono::milliseconds(static_cast<long>(seconds * 1000));
}

// A pipeline that blocks in process() until the test opens its gate: makes back-pressure and
// dropping deterministic.
class GatedPipeline final : public pipeline::Pipeline {
 public:
  struct Gate {
    std::promise<void> entered_first;  // set when the first frame enters process()
    std::promise<void> opener;         // declared before `open`, which is made from it
    std::shared_future<void> open;
    bool entered = false;
    Gate() : open(opener.get_future().share()) {}
  };
  explicit GatedPipeline(std::shared_ptr<Gate> gate) : gate_(std::move(gate)) {}
  Result<PerceptionResult> process(const pipeline::FrameInput& frame) override {
    if (!gate_->entered) {
      gate_->entered = true;
      gate_->entered_first.set_value();
    }
    gate_->open.wait();
    PerceptionResult r;
    r.frame_index = frame.frame_index;
    r.timestamp_ns = frame.timestamp_ns;
    r.tracks_valid = true;
    return r;
  }
  Status absorb_can_only(const pipeline::FrameInput&) override { return Status::ok_status(); }
  const cv::Mat& last_image() const override { return image_; }

 private:
  std::shared_ptr<Gate> gate_;
  cv::Mat image_;
};

inline PipelineFactory gated_factory(std::shared_ptr<GatedPipeline::Gate> gate) {
  return [gate](const pipeline::PipelineParams&, const std::optional<camera::PinholeCamera>&)
             -> Result<std::unique_ptr<pipeline::Pipeline>> { return std::unique_ptr<pipeline::Pipeline>(new GatedPipeline(gate)); };
}

inline ServerConfig test_config() {
  auto config = server_config_from_yaml("server:\n  listen: \"127.0.0.1:0\"\n", "test");
  EXPECT_TRUE(config.ok()) << config.status().to_string();
  return *config;
}

struct RunningServer {
  std::unique_ptr<SurroundServer> server;
  std::shared_ptr<grpc::Channel> channel;
  std::unique_ptr<v1::Perception::Stub> stub;

  explicit RunningServer(const ServerConfig& config, PipelineFactory factory = default_pipeline_factory()) {
    auto s = SurroundServer::start(config, std::move(factory));
    if (!s.ok()) throw std::runtime_error(s.status().to_string());
    server = std::move(s).value();
    grpc::ChannelArguments args;
    args.SetMaxSendMessageSize(64 * 1024 * 1024);
    args.SetMaxReceiveMessageSize(64 * 1024 * 1024);
    channel = grpc::CreateCustomChannel(server->address(), grpc::InsecureChannelCredentials(), args);
    stub = v1::Perception::NewStub(channel);
  }

  // Polls ListSessions (each call with a deadline) until pred holds or `seconds` pass.
  template <typename Pred>
  bool wait_for_session(const std::string& id, Pred pred, double seconds = 10.0) {
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(seconds * 1000));
    while (std::chrono::steady_clock::now() < give_up) {
      grpc::ClientContext ctx;
      ctx.set_deadline(deadline_in(2));
      v1::ListSessionsResponse list;
      if (stub->ListSessions(&ctx, {}, &list).ok()) {
        for (const auto& s : list.sessions()) {
          if (s.session_id() == id && pred(s)) return true;
        }
      }
      std::this_thread::yield();
    }
    return false;
  }
};

inline v1::StreamRequest start_request(v1::SessionMode mode = v1::SESSION_MODE_REPLAY, const std::string& id = "") {
  v1::StreamRequest r;
  r.mutable_start()->set_mode(mode);
  r.mutable_start()->set_session_id(id);
  return r;
}

// A frame at time t [s] with one CAN sample (ego at `speed`) and one lidar scan holding one
// object at (x, z).
inline v1::StreamRequest frame_request(double t, double speed = 0.0, double x = 2.0, double z = 20.0) {
  v1::StreamRequest r;
  v1::SensorFrame* f = r.mutable_frame();
  const auto ns = static_cast<std::int64_t>(t * 1e9);
  f->set_timestamp_ns(ns);
  v1::CanSample* c = f->add_can();
  c->set_timestamp_ns(ns);
  c->set_speed(speed);
  v1::ObjectScan* s = f->add_scans();
  s->set_timestamp_ns(ns);
  s->set_kind(v1::SENSOR_KIND_LIDAR);
  s->set_sensor_id("lidar_front");
  v1::ObjectMeasurement* o = s->add_objects();
  o->set_object_id(7);
  o->mutable_position()->set_x(x);
  o->mutable_position()->set_z(z);
  o->set_width(1.8);
  o->set_length(4.5);
  o->set_heading(0.0);
  return r;
}

}  // namespace surround::server::testing
