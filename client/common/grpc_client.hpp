// Connecting to a Surround server from the command-line clients.
#pragma once

#include <memory>
#include <string>

#include <grpcpp/grpcpp.h>

#include "surround/common/status.hpp"

namespace surround::client {

// A channel to HOST:PORT that is connected within `timeout` [s], or an error that says the
// server is not reachable there.
Result<std::shared_ptr<grpc::Channel>> connect(const std::string& address, double timeout);

std::string describe(const grpc::Status& status);  // "INVALID_ARGUMENT: message"

}  // namespace surround::client
