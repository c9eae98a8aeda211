#include "server_config.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "surround/common/config.hpp"

namespace surround::server {

namespace {

// The one list of server keys with their ranges (the file and the flags both go through it).
void read_server_params(ConfigReader& s, ServerParams& p) {
  s.read("listen", p.listen);
  s.read("max_message_bytes", p.max_message_bytes, 64 * 1024, 512 * 1024 * 1024);
  s.read("keepalive_time", p.keepalive_time, 1.0, 7200.0);
  s.read("keepalive_timeout", p.keepalive_timeout, 1.0, 600.0);
  s.read("worker_threads", p.worker_threads, 1, 256);
  s.read("shutdown_grace", p.shutdown_grace, 0.0, 600.0);
  s.read("replay_max_in_flight", p.replay_max_in_flight, 1, 1024);
  s.read("live_queue_capacity", p.live_queue_capacity, 1, 1024);
  s.read("watcher_queue_capacity", p.watcher_queue_capacity, 1, 100000);
  s.read("max_sessions", p.max_sessions, 1, 10000);
}

Result<ServerConfig> from_reader(ConfigReader& cfg, const std::string& path) {
  ServerConfig out;
  out.config_path = path;
  ConfigReader s = cfg.section("server");
  ServerParams& p = out.server;
  read_server_params(s, p);
  auto pipeline = pipeline::load_pipeline_params(cfg);
  if (!pipeline.ok()) return pipeline.status();
  out.pipeline = *pipeline;
  SURROUND_RETURN_IF_ERROR(cfg.finish());
  // pipeline.tracker_config, lane_config, dpdm_config, lcm_config and detection_model name further
  // files, relative to this one.
  SURROUND_RETURN_IF_ERROR(pipeline::load_pipeline_files(cfg, path, out.pipeline));
  if (out.pipeline.enable_detection && !std::filesystem::is_regular_file(out.pipeline.detection_model)) {
    return not_found(path + ": pipeline.detection_model = '" + out.pipeline.detection_model +
                     "' is not a file (a path relative to this config file, or set enable_detection: false)");
  }
  if (p.listen.find(':') == std::string::npos) {
    return invalid_argument(path + ": server.listen = '" + p.listen + "' must be HOST:PORT");
  }
  return out;
}

}  // namespace

Result<ServerConfig> server_config_from_yaml(const std::string& yaml, const std::string& origin) {
  auto cfg = ConfigReader::from_string(yaml, origin);
  if (!cfg.ok()) return cfg.status();
  return from_reader(*cfg, origin);
}

Result<ServerConfig> load_server_config(const std::string& path) {
  auto cfg = ConfigReader::from_file(path);
  if (!cfg.ok()) return cfg.status();
  return from_reader(*cfg, path);
}

std::string server_usage() {
  return R"(usage: surround-server [options]

Runs the Surround perception service (gRPC, package surround.v1).

options:
  --config FILE             YAML config (sections server, pipeline, tracker); default:
                            deploy/config/server.yaml when it exists, else built-in defaults
  --listen HOST:PORT        address to listen on; port 0 picks a free port (printed as
                            "listening on HOST:PORT" on stdout)          [127.0.0.1:50051]
  --max-message-bytes N     largest message accepted [bytes]             [8388608]
  --threads N               pipeline worker threads                      [2]
  --keepalive-time S        seconds between keepalive pings              [30]
  --keepalive-timeout S     seconds to wait for a ping answer            [10]
  --shutdown-grace S        seconds running streams may finish on SIGINT/SIGTERM [5]
  --live-queue N            live mode: frames that may wait              [4]
  --replay-in-flight N      replay mode: frames read ahead of results    [8]
  --max-sessions N          concurrent sessions                          [64]
  --help                    this text
Flags override the config file.
)";
}

Result<CommandLine> parse_server_command_line(const std::vector<std::string>& args, const std::string& default_config) {
  CommandLine cl;
  std::string config_path;
  std::vector<std::pair<std::string, std::string>> overrides;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      cl.help = true;
      return cl;
    }
    static const std::vector<std::string> kValued = {"--config", "--listen", "--max-message-bytes", "--threads",
                                                     "--keepalive-time", "--keepalive-timeout", "--shutdown-grace",
                                                     "--live-queue", "--replay-in-flight", "--max-sessions"};
    std::string name = a, value;
    bool has_inline = false;
    if (auto eq = a.find('='); a.rfind("--", 0) == 0 && eq != std::string::npos) {
      name = a.substr(0, eq);
      value = a.substr(eq + 1);
      has_inline = true;
    }
    if (std::find(kValued.begin(), kValued.end(), name) == kValued.end()) {
      return invalid_argument("unknown option '" + a + "' (see --help)");
    }
    if (!has_inline) {
      if (i + 1 >= args.size()) return invalid_argument("option " + name + " needs a value");
      value = args[++i];
    }
    if (name == "--config") {
      config_path = value;
    } else {
      overrides.emplace_back(name, value);
    }
  }
  if (config_path.empty() && !default_config.empty() && std::filesystem::exists(default_config)) {
    config_path = default_config;
  }
  // Flags become a YAML overlay so that they are validated exactly like the file's keys.
  std::ostringstream overlay;
  overlay << "server:\n";
  static const std::vector<std::pair<std::string, std::string>> kKeys = {
      {"--listen", "listen"}, {"--max-message-bytes", "max_message_bytes"}, {"--threads", "worker_threads"},
      {"--keepalive-time", "keepalive_time"}, {"--keepalive-timeout", "keepalive_timeout"},
      {"--shutdown-grace", "shutdown_grace"}, {"--live-queue", "live_queue_capacity"},
      {"--replay-in-flight", "replay_max_in_flight"}, {"--max-sessions", "max_sessions"}};
  for (const auto& [flag, value] : overrides) {
    for (const auto& [f, key] : kKeys) {
      if (f == flag) overlay << "  " << key << ": \"" << value << "\"\n";
    }
  }
  Result<ServerConfig> base = config_path.empty() ? server_config_from_yaml("{}", "<defaults>")
                                                  : load_server_config(config_path);
  if (!base.ok()) return base.status();
  cl.config = *base;
  if (!overrides.empty()) {
    // Re-read the file with the overlay applied on top of its server section.
    auto flags = ConfigReader::from_string(overlay.str(), "command line");
    if (!flags.ok()) return flags.status();
    ConfigReader s = flags->section("server");
    ServerParams& p = cl.config.server;
    read_server_params(s, p);
    Status st = flags->finish();
    if (!st.ok()) {
      // Name the flag rather than the overlay key.
      std::string msg = st.message();
      for (const auto& [f, key] : kKeys) {
        auto pos = msg.find("server." + key);
        if (pos != std::string::npos) msg.replace(pos, key.size() + 7, f);
      }
      return invalid_argument(msg);
    }
    if (p.listen.find(':') == std::string::npos) {
      return invalid_argument("--listen '" + p.listen + "' must be HOST:PORT");
    }
  }
  return cl;
}

}  // namespace surround::server
