// A session: one client's stream of frames through its own pipeline, fanned out to watchers.
//
// Frames are processed in order on a strand of the shared Boost.Asio thread pool, so sessions
// run in parallel while each session's frames stay serial. In live mode the oldest frame still
// waiting is dropped when the queue is over capacity; it still gets its (dropped) result, in order.
#pragma once

#include <atomic>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>

#include <boost/asio/strand.hpp>
#include <boost/asio/thread_pool.hpp>

#include "surround/pipeline/pipeline.hpp"
#include "surround/v1/perception_service.pb.h"

namespace surround::server {

using PipelineFactory = std::function<Result<std::unique_ptr<pipeline::Pipeline>>(
    const pipeline::PipelineParams&, const std::optional<camera::PinholeCamera>&)>;

// Receives the session's output for its own client (the Stream reactor implements it).
class ResultSink {
 public:
  virtual ~ResultSink() = default;
  // Exactly one call per submitted frame, in frame order: a result, or the error that stopped it.
  virtual void on_frame_done(std::uint64_t frame_index, Result<v1::PerceptionResult> result) = 0;
};

// A Watch stream following the session.
class Watcher {
 public:
  virtual ~Watcher() = default;
  virtual void on_result(const v1::PerceptionResult& result, const std::shared_ptr<const v1::CameraImage>& camera) = 0;
  virtual void on_session_end() = 0;
  virtual bool wants_camera() const = 0;
};

class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(std::string id, const v1::SessionStart& start, std::unique_ptr<pipeline::Pipeline> pipeline,
          boost::asio::thread_pool& pool, int live_queue_capacity);
  ~Session();

  const std::string& id() const { return id_; }
  v1::SessionMode mode() const { return mode_; }
  v1::SessionInfo info() const;

  void set_sink(ResultSink* sink);  // nullptr detaches (the stream is gone)
  // Queues a validated frame. `camera` is the frame's image as received (for watchers).
  void submit(pipeline::FrameInput frame, std::shared_ptr<const v1::CameraImage> camera);
  // Stops processing what is still queued (the client cancelled).
  void cancel();
  // Watchers get every result produced after add_watcher until end() or remove_watcher.
  void add_watcher(Watcher* watcher);
  void remove_watcher(Watcher* watcher);
  // The stream is over: watchers finish once they have sent what they have.
  void end();

 private:
  struct Entry {
    pipeline::FrameInput input;
    std::shared_ptr<const v1::CameraImage> camera;
    std::chrono::steady_clock::time_point received;
    bool dropped = false;
  };
  void process_next();

  const std::string id_;
  const v1::SessionMode mode_;
  const std::string description_;
  const std::int64_t created_unix_ns_;
  std::optional<v1::CameraCalibration> camera_calibration_;
  std::unique_ptr<pipeline::Pipeline> pipeline_;  // used only on the strand
  boost::asio::strand<boost::asio::thread_pool::executor_type> strand_;
  const std::size_t live_queue_capacity_;

  std::mutex queue_mu_;
  std::deque<Entry> queue_;

  std::mutex sink_mu_;  // guards sink_ and watchers_; taken before a sink's or watcher's own lock
  ResultSink* sink_ = nullptr;
  std::set<Watcher*> watchers_;
  bool ended_ = false;

  std::atomic<bool> cancelled_{false};
  std::atomic<std::uint64_t> frames_received_{0};
  std::atomic<std::uint64_t> results_sent_{0};
  std::atomic<std::uint64_t> dropped_{0};
};

// The sessions running now, by id.
class SessionRegistry {
 public:
  explicit SessionRegistry(int max_sessions) : max_sessions_(max_sessions) {}
  // Reserves `requested` (or a fresh id if empty); errors: a bad or taken id, too many sessions.
  Result<std::string> reserve(const std::string& requested);
  void attach(const std::shared_ptr<Session>& session);
  void release(const std::string& id);
  std::shared_ptr<Session> find(const std::string& id) const;
  std::vector<std::shared_ptr<Session>> all() const;

 private:
  const int max_sessions_;
  mutable std::mutex mu_;
  std::map<std::string, std::weak_ptr<Session>> sessions_;
  std::uint64_t next_id_ = 1;
};

}  // namespace surround::server
