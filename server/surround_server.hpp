// The Surround gRPC server: the Perception service, grpc.health.v1.Health and reflection.
#pragma once

#include <memory>
#include <string>

#include <grpcpp/grpcpp.h>

#include "server_config.hpp"
#include "session.hpp"

namespace surround::server {

// The pipeline every session gets unless a test substitutes one.
PipelineFactory default_pipeline_factory();

class SurroundServer {
 public:
  // Binds config.server.listen and starts serving; errors say what could not be bound.
  static Result<std::unique_ptr<SurroundServer>> start(const ServerConfig& config,
                                                       PipelineFactory factory = default_pipeline_factory());
  ~SurroundServer();

  int port() const { return port_; }
  const std::string& address() const { return address_; }  // HOST:PORT actually bound
  // A channel to this server inside the process (no network).
  std::shared_ptr<grpc::Channel> in_process_channel();
  // Stops accepting calls, lets running ones finish for up to `grace` [s], then cancels them.
  void shutdown(double grace);
  void wait();

 private:
  SurroundServer() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int port_ = 0;
  std::string address_;
};

}  // namespace surround::server
