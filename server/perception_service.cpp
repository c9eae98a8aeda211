#include "perception_service.hpp"

#include <deque>

#include "convert.hpp"

namespace surround::server {

namespace {

grpc::StatusCode to_grpc_code(StatusCode c) {
  switch (c) {
    case StatusCode::kOk: return grpc::StatusCode::OK;
    case StatusCode::kInvalidArgument: return grpc::StatusCode::INVALID_ARGUMENT;
    case StatusCode::kNotFound: return grpc::StatusCode::NOT_FOUND;
    case StatusCode::kOutOfRange: return grpc::StatusCode::OUT_OF_RANGE;
    case StatusCode::kFailedPrecondition: return grpc::StatusCode::FAILED_PRECONDITION;
    case StatusCode::kDataLoss: return grpc::StatusCode::DATA_LOSS;
    case StatusCode::kUnavailable: return grpc::StatusCode::UNAVAILABLE;
    case StatusCode::kInternal: return grpc::StatusCode::INTERNAL;
  }
  return grpc::StatusCode::UNKNOWN;
}

grpc::Status to_grpc(const Status& s) { return s.ok() ? grpc::Status::OK : grpc::Status(to_grpc_code(s.code()), s.message()); }

// One client's Stream: reads frames (pausing in replay mode when too many await their results),
// writes the session's results in order, and finishes once every accepted frame is answered.
class StreamReactor final : public grpc::ServerBidiReactor<v1::StreamRequest, v1::StreamResponse>,
                            public ResultSink {
 public:
  StreamReactor(PerceptionService& service, grpc::CallbackServerContext* context)
      : service_(service), context_(context) {
    reading_ = true;
    StartRead(&request_);
  }

  void OnReadDone(bool ok) override {
    std::unique_lock lock(mu_);
    reading_ = false;
    if (finished_) return;
    if (!ok) {  // the client closed its side (or the call broke)
      input_closed_ = true;
      finish_if_done(lock);
      return;
    }
    if (pending_error_) {  // after an error, frames still in flight on the wire are ignored
      finish_if_done(lock);
      return;
    }
    if (!session_) {
      handle_start(lock);
      return;
    }
    if (!request_.has_frame()) {
      fail(lock, invalid_argument("session " + session_->id() +
                                  ": after the first message every StreamRequest must hold a frame (SessionStart may come only once)"));
      return;
    }
    const std::uint64_t index = next_frame_index_;
    auto frame = frame_from_proto(request_.frame(), index);
    Status valid = frame.ok() ? pipeline::validate_frame(*frame, last_timestamp_) : frame.status();
    if (!valid.ok()) {
      fail(lock, valid.with_context("session " + session_->id()));
      return;
    }
    ++next_frame_index_;
    last_timestamp_ = frame->timestamp_ns;
    ++in_flight_;
    std::shared_ptr<const v1::CameraImage> camera;
    if (request_.frame().has_camera()) {
      camera = std::make_shared<v1::CameraImage>(std::move(*request_.mutable_frame()->mutable_camera()));
    }
    // Submitted under the lock: a read resumed by OnWriteDone must not overtake this frame.
    session_->submit(std::move(*frame), std::move(camera));
    const bool pause = session_->mode() == v1::SESSION_MODE_REPLAY &&
                       in_flight_ >= static_cast<std::size_t>(service_.config().server.replay_max_in_flight);
    read_paused_ = pause;
    if (!pause) reading_ = true;
    lock.unlock();
    if (!pause) StartRead(&request_);
  }

  void OnWriteDone(bool ok) override {
    std::unique_lock lock(mu_);
    writing_ = false;
    if (!ok) {  // the client is gone
      cancelled_ = true;
      outbox_.clear();
      finish_if_done(lock);
      return;
    }
    if (outbox_.front().has_result()) --in_flight_;
    outbox_.pop_front();
    if (read_paused_ && !pending_error_ && !input_closed_ && !finished_ &&
        in_flight_ < static_cast<std::size_t>(service_.config().server.replay_max_in_flight)) {
      read_paused_ = false;
      reading_ = true;
      lock.unlock();
      StartRead(&request_);
      lock.lock();
    }
    write_next(lock);
    finish_if_done(lock);
  }

  void OnCancel() override {
    std::unique_lock lock(mu_);
    cancelled_ = true;
    if (session_) session_->cancel();
    if (!writing_) outbox_.clear();
    finish_if_done(lock);
  }

  void OnDone() override {
    std::shared_ptr<Session> session;
    {
      std::lock_guard lock(mu_);
      session = session_;
    }
    if (session) session->set_sink(nullptr);
    delete this;
  }

  // ResultSink: called on the session's strand.
  void on_frame_done(std::uint64_t frame_index, Result<v1::PerceptionResult> result) override {
    std::unique_lock lock(mu_);
    if (finished_ || cancelled_) return;
    if (!result.ok()) {
      --in_flight_;
      if (!pending_error_) pending_error_ = result.status().with_context("session " + session_->id());
      finish_if_done(lock);
      return;
    }
    v1::StreamResponse response;
    *response.mutable_result() = std::move(result).value();
    outbox_.push_back(std::move(response));
    write_next(lock);
  }

 private:
  void handle_start(std::unique_lock<std::mutex>& lock) {
    if (!request_.has_start()) {
      fail(lock, invalid_argument("the first StreamRequest must be a SessionStart (got a frame before the session was opened)"));
      return;
    }
    const v1::SessionStart& start = request_.start();
    if (start.mode() != v1::SESSION_MODE_REPLAY && start.mode() != v1::SESSION_MODE_LIVE) {
      fail(lock, invalid_argument("SessionStart.mode must be SESSION_MODE_REPLAY or SESSION_MODE_LIVE"));
      return;
    }
    std::optional<camera::PinholeCamera> cam;
    if (start.has_camera()) {
      auto c = camera_from_proto(start.camera());
      if (!c.ok()) {
        fail(lock, c.status().with_context("SessionStart"));
        return;
      }
      cam = *c;
    }
    auto id = service_.registry().reserve(start.session_id());
    if (!id.ok()) {
      fail(lock, id.status());
      return;
    }
    reserved_id_ = *id;
    auto pipeline = service_.pipeline_factory()(service_.config().pipeline, cam);
    if (!pipeline.ok()) {
      fail(lock, pipeline.status().with_context("creating the pipeline"));
      return;
    }
    session_ = std::make_shared<Session>(*id, start, std::move(pipeline).value(), service_.pool(),
                                         service_.config().server.live_queue_capacity);
    session_->set_sink(this);
    service_.registry().attach(session_);
    v1::StreamResponse info;
    *info.mutable_session() = session_->info();
    outbox_.push_back(std::move(info));
    write_next(lock);
    reading_ = true;
    lock.unlock();
    StartRead(&request_);
  }

  // Records the first error; the stream ends with it once every frame already accepted is answered.
  void fail(std::unique_lock<std::mutex>& lock, Status status) {
    if (!pending_error_) pending_error_ = std::move(status);
    finish_if_done(lock);
  }

  void write_next(std::unique_lock<std::mutex>& lock) {
    if (writing_ || outbox_.empty() || finished_ || cancelled_) return;
    writing_ = true;
    const v1::StreamResponse* next = &outbox_.front();  // deque: stable while we push_back
    lock.unlock();
    StartWrite(next);
    lock.lock();
  }

  void finish_if_done(std::unique_lock<std::mutex>& lock) {
    if (finished_ || writing_) return;
    grpc::Status status;
    if (cancelled_) {
      status = grpc::Status(grpc::StatusCode::CANCELLED, "the client cancelled the stream or its deadline passed");
    } else {
      const bool drained = in_flight_ == 0 && outbox_.empty();
      if (!drained) return;
      if (pending_error_) {
        status = to_grpc(*pending_error_);
      } else if (!input_closed_) {
        return;
      }
    }
    finished_ = true;
    // The session ends now (not at OnDone): a client that sees the status no longer finds it listed.
    if (session_) {
      session_->cancel();
      session_->end();
    }
    if (!reserved_id_.empty()) service_.registry().release(reserved_id_);
    lock.unlock();
    Finish(status);
    lock.lock();
  }

  PerceptionService& service_;
  grpc::CallbackServerContext* context_;
  v1::StreamRequest request_;

  std::mutex mu_;
  std::shared_ptr<Session> session_;
  std::string reserved_id_;
  std::deque<v1::StreamResponse> outbox_;
  std::size_t in_flight_ = 0;  // frames accepted whose result is not yet written
  std::uint64_t next_frame_index_ = 0;
  std::optional<TimestampNs> last_timestamp_;
  std::optional<Status> pending_error_;
  bool reading_ = false;
  bool read_paused_ = false;
  bool writing_ = false;
  bool input_closed_ = false;
  bool cancelled_ = false;
  bool finished_ = false;
};

// One Watch stream: its own bounded queue of results, written in order.
class WatchReactor final : public grpc::ServerWriteReactor<v1::WatchResponse>, public Watcher {
 public:
  WatchReactor(PerceptionService& service, const v1::WatchRequest& request)
      : include_camera_(request.include_camera()),
        capacity_(static_cast<std::size_t>(service.config().server.watcher_queue_capacity)) {
    session_ = service.registry().find(request.session_id());
    if (!session_) {
      finished_ = true;
      Finish(grpc::Status(grpc::StatusCode::NOT_FOUND, "no running session has id '" + request.session_id() +
                                                           "' (ListSessions shows the running ones)"));
      return;
    }
    v1::WatchResponse first;
    *first.mutable_session() = session_->info();
    {
      std::lock_guard lock(mu_);
      outbox_.push_back(std::move(first));
    }
    // Registered before the SessionInfo goes out: a client that has read it gets every later result.
    session_->add_watcher(this);
    std::unique_lock lock(mu_);
    write_next(lock);
    finish_if_done(lock);
  }

  bool wants_camera() const override { return include_camera_; }

  void on_result(const v1::PerceptionResult& result, const std::shared_ptr<const v1::CameraImage>& camera) override {
    std::unique_lock lock(mu_);
    if (finished_ || ended_) return;
    if (outbox_.size() >= capacity_) {
      overflowed_ = true;
      ended_ = true;
      outbox_.clear();
      finish_if_done(lock);
      return;
    }
    v1::WatchResponse response;
    *response.mutable_result() = result;
    if (camera) *response.mutable_camera() = *camera;
    outbox_.push_back(std::move(response));
    write_next(lock);
  }

  void on_session_end() override {
    std::unique_lock lock(mu_);
    ended_ = true;
    finish_if_done(lock);
  }

  void OnWriteDone(bool ok) override {
    std::unique_lock lock(mu_);
    writing_ = false;
    if (!ok) {
      cancelled_ = true;
      outbox_.clear();
    } else if (!outbox_.empty()) {
      outbox_.pop_front();
    }
    write_next(lock);
    finish_if_done(lock);
  }

  void OnCancel() override {
    std::unique_lock lock(mu_);
    cancelled_ = true;
    if (!writing_) outbox_.clear();
    finish_if_done(lock);
  }

  void OnDone() override {
    if (session_) session_->remove_watcher(this);
    delete this;
  }

 private:
  void write_next(std::unique_lock<std::mutex>& lock) {
    if (writing_ || outbox_.empty() || finished_ || cancelled_) return;
    writing_ = true;
    const v1::WatchResponse* next = &outbox_.front();
    lock.unlock();
    StartWrite(next);
    lock.lock();
  }

  void finish_if_done(std::unique_lock<std::mutex>& lock) {
    if (finished_ || writing_) return;
    grpc::Status status;
    if (cancelled_) {
      status = grpc::Status(grpc::StatusCode::CANCELLED, "the watcher cancelled or its deadline passed");
    } else if (overflowed_) {
      status = grpc::Status(grpc::StatusCode::RESOURCE_EXHAUSTED,
                            "this watcher fell more than " + std::to_string(capacity_) +
                                " results behind the session (server.watcher_queue_capacity) and was dropped");
    } else if (ended_ && outbox_.empty()) {
      status = grpc::Status::OK;
    } else {
      return;
    }
    finished_ = true;
    lock.unlock();
    Finish(status);
    lock.lock();
  }

  const bool include_camera_;
  const std::size_t capacity_;
  std::shared_ptr<Session> session_;
  std::mutex mu_;
  std::deque<v1::WatchResponse> outbox_;
  bool writing_ = false;
  bool ended_ = false;
  bool overflowed_ = false;
  bool cancelled_ = false;
  bool finished_ = false;
};

}  // namespace

PerceptionService::PerceptionService(const ServerConfig& config, PipelineFactory factory)
    : config_(config),
      factory_(std::move(factory)),
      pool_(static_cast<std::size_t>(config.server.worker_threads)),
      registry_(config.server.max_sessions) {}

PerceptionService::~PerceptionService() { pool_.join(); }

grpc::ServerBidiReactor<v1::StreamRequest, v1::StreamResponse>* PerceptionService::Stream(
    grpc::CallbackServerContext* context) {
  return new StreamReactor(*this, context);
}

grpc::ServerWriteReactor<v1::WatchResponse>* PerceptionService::Watch(grpc::CallbackServerContext* context,
                                                                      const v1::WatchRequest* request) {
  return new WatchReactor(*this, *request);
}

grpc::ServerUnaryReactor* PerceptionService::ListSessions(grpc::CallbackServerContext* context,
                                                          const v1::ListSessionsRequest* request,
                                                          v1::ListSessionsResponse* response) {
  for (const auto& s : registry_.all()) *response->add_sessions() = s->info();
  auto* reactor = context->DefaultReactor();
  reactor->Finish(grpc::Status::OK);
  return reactor;
}

}  // namespace surround::server
