#include "surround_server.hpp"

#include <chrono>

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>

#include "perception_service.hpp"

namespace surround::server {

PipelineFactory default_pipeline_factory() {
  return [](const pipeline::PipelineParams& params, const std::optional<camera::PinholeCamera>& camera) {
    return pipeline::Pipeline::create(params, camera);
  };
}

struct SurroundServer::Impl {
  std::unique_ptr<PerceptionService> service;
  std::unique_ptr<grpc::Server> server;
  bool shut_down = false;
};

Result<std::unique_ptr<SurroundServer>> SurroundServer::start(const ServerConfig& config, PipelineFactory factory) {
  std::unique_ptr<SurroundServer> self(new SurroundServer());
  self->impl_ = std::make_unique<Impl>();
  self->impl_->service = std::make_unique<PerceptionService>(config, std::move(factory));

  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  int selected_port = 0;
  builder.AddListeningPort(config.server.listen, grpc::InsecureServerCredentials(), &selected_port);
  builder.RegisterService(self->impl_->service.get());
  builder.SetMaxReceiveMessageSize(config.server.max_message_bytes);
  builder.SetMaxSendMessageSize(config.server.max_message_bytes);
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIME_MS, static_cast<int>(config.server.keepalive_time * 1000));
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, static_cast<int>(config.server.keepalive_timeout * 1000));
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS, 1);
  builder.AddChannelArgument(GRPC_ARG_HTTP2_MIN_RECV_PING_INTERVAL_WITHOUT_DATA_MS, 5000);
  self->impl_->server = builder.BuildAndStart();
  if (!self->impl_->server || selected_port == 0) {
    return Status(StatusCode::kUnavailable, "cannot listen on '" + config.server.listen +
                                                "': the address is in use, malformed, or not local to this machine");
  }
  self->impl_->server->GetHealthCheckService()->SetServingStatus("surround.v1.Perception", true);
  self->port_ = selected_port;
  const std::string& listen = config.server.listen;
  self->address_ = listen.substr(0, listen.rfind(':')) + ":" + std::to_string(selected_port);
  return self;
}

SurroundServer::~SurroundServer() {
  if (impl_ && !impl_->shut_down) shutdown(0.0);
}

std::shared_ptr<grpc::Channel> SurroundServer::in_process_channel() {
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(impl_->service->config().server.max_message_bytes);
  args.SetMaxSendMessageSize(-1);
  return impl_->server->InProcessChannel(args);
}

void SurroundServer::shutdown(double grace) {
  if (impl_->shut_down) return;
  impl_->shut_down = true;
  if (auto* health = impl_->server->GetHealthCheckService()) health->Shutdown();
  const auto deadline = std::chrono::system_clock::now() +
                        std::chrono::milliseconds(static_cast<long long>(grace * 1000.0));
  impl_->server->Shutdown(deadline);
  impl_->server->Wait();
}

void SurroundServer::wait() { impl_->server->Wait(); }

}  // namespace surround::server
