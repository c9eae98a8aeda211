#include "session.hpp"

#include <chrono>
#include <random>

#include <boost/asio/post.hpp>

#include "convert.hpp"

namespace surround::server {

Session::Session(std::string id, const v1::SessionStart& start, std::unique_ptr<pipeline::Pipeline> pipeline,
                 boost::asio::thread_pool& pool, int live_queue_capacity)
    : id_(std::move(id)),
      mode_(start.mode()),
      description_(start.description()),
      created_unix_ns_(std::chrono::duration_cast<std::chrono::nanoseconds>(
                           std::chrono::system_clock::now().time_since_epoch())
                           .count()),
      pipeline_(std::move(pipeline)),
      strand_(boost::asio::make_strand(pool.get_executor())),
      live_queue_capacity_(start.live_queue_capacity() > 0 ? start.live_queue_capacity()
                                                           : static_cast<std::uint32_t>(live_queue_capacity)) {
  if (start.has_camera()) camera_calibration_ = start.camera();
}

Session::~Session() = default;

v1::SessionInfo Session::info() const {
  v1::SessionInfo info;
  info.set_session_id(id_);
  info.set_mode(mode_);
  info.set_created_unix_ns(created_unix_ns_);
  info.set_frames_received(frames_received_.load());
  info.set_results_sent(results_sent_.load());
  info.set_dropped_frames(dropped_.load());
  info.set_description(description_);
  {
    std::lock_guard lock(const_cast<std::mutex&>(sink_mu_));
    info.set_watchers(static_cast<std::uint32_t>(watchers_.size()));
  }
  if (camera_calibration_) *info.mutable_camera() = *camera_calibration_;
  return info;
}

void Session::set_sink(ResultSink* sink) {
  std::lock_guard lock(sink_mu_);
  sink_ = sink;
}

void Session::submit(pipeline::FrameInput frame, std::shared_ptr<const v1::CameraImage> camera) {
  frames_received_.fetch_add(1);
  {
    std::lock_guard lock(queue_mu_);
    queue_.push_back(Entry{std::move(frame), std::move(camera), std::chrono::steady_clock::now(), false});
    if (mode_ == v1::SESSION_MODE_LIVE) {
      // Frames not yet started; drop the oldest of them while over capacity.
      std::size_t waiting = 0;
      for (const Entry& e : queue_) waiting += e.dropped ? 0 : 1;
      for (Entry& e : queue_) {
        if (waiting <= live_queue_capacity_) break;
        if (e.dropped) continue;
        e.dropped = true;
        e.camera.reset();
        e.input.camera.reset();  // free the image now; CAN stays to keep ego motion exact
        --waiting;
      }
    }
  }
  boost::asio::post(strand_, [self = shared_from_this()] { self->process_next(); });
}

void Session::process_next() {
  Entry entry;
  {
    std::lock_guard lock(queue_mu_);
    if (queue_.empty()) return;
    entry = std::move(queue_.front());
    queue_.pop_front();
  }
  if (cancelled_.load()) return;

  Result<v1::PerceptionResult> out = internal_error("unset");
  if (entry.dropped) {
    const std::uint64_t total = dropped_.fetch_add(1) + 1;
    Status s = pipeline_->absorb_can_only(entry.input);
    if (!s.ok()) {
      out = s.with_context("frame " + std::to_string(entry.input.frame_index));
    } else {
      PerceptionResult r;
      r.frame_index = entry.input.frame_index;
      r.timestamp_ns = entry.input.timestamp_ns;
      r.dropped = true;
      r.dropped_frames_total = total;
      v1::PerceptionResult p;
      result_to_proto(r, &p);
      out = std::move(p);
    }
  } else {
    auto r = pipeline_->process(entry.input);
    if (!r.ok()) {
      out = r.status();
    } else {
      r->dropped_frames_total = dropped_.load();
      v1::PerceptionResult p;
      result_to_proto(*r, &p);
      out = std::move(p);
    }
  }
  if (out.ok()) {
    out->set_session_id(id_);
    out->set_latency(std::chrono::duration<double>(std::chrono::steady_clock::now() - entry.received).count());
    results_sent_.fetch_add(1);
  }

  std::lock_guard lock(sink_mu_);
  if (out.ok()) {
    for (Watcher* w : watchers_) w->on_result(*out, w->wants_camera() ? entry.camera : nullptr);
  }
  if (sink_) sink_->on_frame_done(entry.input.frame_index, std::move(out));
}

void Session::cancel() { cancelled_.store(true); }

void Session::add_watcher(Watcher* watcher) {
  std::lock_guard lock(sink_mu_);
  if (ended_) {
    watcher->on_session_end();
    return;
  }
  watchers_.insert(watcher);
}

void Session::remove_watcher(Watcher* watcher) {
  std::lock_guard lock(sink_mu_);
  watchers_.erase(watcher);
}

void Session::end() {
  // Runs after every queued frame: post behind them on the strand.
  boost::asio::post(strand_, [self = shared_from_this()] {
    std::lock_guard lock(self->sink_mu_);
    self->ended_ = true;
    for (Watcher* w : self->watchers_) w->on_session_end();
    self->watchers_.clear();
  });
}

Result<std::string> SessionRegistry::reserve(const std::string& requested) {
  std::lock_guard lock(mu_);
  if (static_cast<int>(sessions_.size()) >= max_sessions_) {
    return Status(StatusCode::kUnavailable,
                  "the server already runs " + std::to_string(max_sessions_) + " sessions (server.max_sessions)");
  }
  std::string id = requested;
  if (id.empty()) {
    static thread_local std::mt19937_64 rng{std::random_device{}()};
    char buf[32];
    std::snprintf(buf, sizeof buf, "s%llu-%06llx", static_cast<unsigned long long>(next_id_++),
                  static_cast<unsigned long long>(rng() & 0xffffff));
    id = buf;
  } else {
    if (id.size() > 64) return invalid_argument("session_id is longer than 64 characters");
    for (char c : id) {
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) {
        return invalid_argument("session_id '" + id + "' may only hold letters, digits, '-', '_' and '.'");
      }
    }
  }
  if (sessions_.count(id)) return Status(StatusCode::kFailedPrecondition, "session_id '" + id + "' is already running");
  sessions_[id] = std::weak_ptr<Session>();
  return id;
}

void SessionRegistry::attach(const std::shared_ptr<Session>& session) {
  std::lock_guard lock(mu_);
  sessions_[session->id()] = session;
}

void SessionRegistry::release(const std::string& id) {
  std::lock_guard lock(mu_);
  sessions_.erase(id);
}

std::shared_ptr<Session> SessionRegistry::find(const std::string& id) const {
  std::lock_guard lock(mu_);
  auto it = sessions_.find(id);
  return it == sessions_.end() ? nullptr : it->second.lock();
}

std::vector<std::shared_ptr<Session>> SessionRegistry::all() const {
  std::lock_guard lock(mu_);
  std::vector<std::shared_ptr<Session>> out;
  for (const auto& [id, w] : sessions_) {
    if (auto s = w.lock()) out.push_back(s);
  }
  return out;
}

}  // namespace surround::server
