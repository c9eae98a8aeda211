#include "grpc_client.hpp"

#include <chrono>

namespace surround::client {

Result<std::shared_ptr<grpc::Channel>> connect(const std::string& address, double timeout) {
  if (address.find(':') == std::string::npos) return invalid_argument("--server '" + address + "' must be HOST:PORT");
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(64 * 1024 * 1024);
  args.SetMaxSendMessageSize(64 * 1024 * 1024);
  auto channel = grpc::CreateCustomChannel(address, grpc::InsecureChannelCredentials(), args);
  const auto deadline = std::chrono::system_clock::now() + std::chrono::milliseconds(static_cast<long>(timeout * 1000));
  if (!channel->WaitForConnected(deadline)) {
    return Status(StatusCode::kUnavailable, "cannot reach a server at " + address + " within " +
                                                std::to_string(static_cast<int>(timeout)) + " s (is surround-server running?)");
  }
  return channel;
}

std::string describe(const grpc::Status& status) {
  static const char* kNames[] = {"OK", "CANCELLED", "UNKNOWN", "INVALID_ARGUMENT", "DEADLINE_EXCEEDED", "NOT_FOUND",
                                 "ALREADY_EXISTS", "PERMISSION_DENIED", "RESOURCE_EXHAUSTED", "FAILED_PRECONDITION",
                                 "ABORTED", "OUT_OF_RANGE", "UNIMPLEMENTED", "INTERNAL", "UNAVAILABLE", "DATA_LOSS",
                                 "UNAUTHENTICATED"};
  const int code = static_cast<int>(status.error_code());
  std::string name = (code >= 0 && code <= 16) ? kNames[code] : "UNKNOWN";
  return status.error_message().empty() ? name : name + ": " + status.error_message();
}

}  // namespace surround::client
