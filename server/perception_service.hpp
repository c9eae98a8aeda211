// surround.v1.Perception on gRPC's callback API: one reactor class per streaming RPC.
#pragma once

#include <memory>

#include <boost/asio/thread_pool.hpp>

#include "server_config.hpp"
#include "session.hpp"
#include "surround/v1/perception_service.grpc.pb.h"

namespace surround::server {

class PerceptionService final : public v1::Perception::CallbackService {
 public:
  PerceptionService(const ServerConfig& config, PipelineFactory factory);
  ~PerceptionService() override;

  grpc::ServerBidiReactor<v1::StreamRequest, v1::StreamResponse>* Stream(grpc::CallbackServerContext* context) override;
  grpc::ServerWriteReactor<v1::WatchResponse>* Watch(grpc::CallbackServerContext* context,
                                                     const v1::WatchRequest* request) override;
  grpc::ServerUnaryReactor* ListSessions(grpc::CallbackServerContext* context, const v1::ListSessionsRequest* request,
                                         v1::ListSessionsResponse* response) override;

  SessionRegistry& registry() { return registry_; }
  const ServerConfig& config() const { return config_; }
  const PipelineFactory& pipeline_factory() const { return factory_; }
  boost::asio::thread_pool& pool() { return pool_; }

 private:
  ServerConfig config_;
  PipelineFactory factory_;
  boost::asio::thread_pool pool_;
  SessionRegistry registry_;
};

}  // namespace surround::server
