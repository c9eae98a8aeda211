// Server parameters: deploy/config/server.yaml (section `server`), then command-line flags.
#pragma once

#include <string>
#include <vector>

#include "surround/common/status.hpp"
#include "surround/pipeline/pipeline.hpp"

namespace surround::server {

struct ServerParams {
  std::string listen = "127.0.0.1:50051";  // HOST:PORT; port 0 = pick a free one
  int max_message_bytes = 8 * 1024 * 1024; // [bytes] fits a raw 1920x1080 BGR frame (6.2 MB) and its sensors
  double keepalive_time = 30.0;            // [s] between keepalive pings on idle connections
  double keepalive_timeout = 10.0;         // [s] to wait for a ping's answer
  int worker_threads = 2;                  // pipeline thread-pool size
  double shutdown_grace = 5.0;             // [s] running streams may finish after SIGINT/SIGTERM
  int replay_max_in_flight = 8;            // replay: frames read but not yet answered before reading pauses
  int live_queue_capacity = 4;             // live: frames that may wait for the pipeline
  int watcher_queue_capacity = 512;        // results a watcher may lag behind before it is dropped
  int max_sessions = 64;                   // concurrent sessions
};

struct ServerConfig {
  ServerParams server;
  pipeline::PipelineParams pipeline;
  std::string config_path;  // the file read, empty when built-in defaults were used
};

// Loads a YAML file with sections `server`, `pipeline` and `tracker`; every error names the key.
Result<ServerConfig> load_server_config(const std::string& path);
Result<ServerConfig> server_config_from_yaml(const std::string& yaml, const std::string& origin);

// Command line: returns the config with flags applied over the file named by --config (or the
// default file if it exists), or an error naming the bad flag. `help` is set on --help.
struct CommandLine {
  ServerConfig config;
  bool help = false;
};
Result<CommandLine> parse_server_command_line(const std::vector<std::string>& args, const std::string& default_config);
std::string server_usage();

}  // namespace surround::server
