// surround-server: the Surround perception service.
#include <csignal>
#include <iostream>

#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>

#include "surround_server.hpp"

int main(int argc, char** argv) {
  using namespace surround::server;
  std::vector<std::string> args(argv + 1, argv + argc);
  auto cl = parse_server_command_line(args, "deploy/config/server.yaml");
  if (!cl.ok()) {
    std::cerr << "surround-server: " << cl.status().message() << "\n";
    return 2;
  }
  if (cl->help) {
    std::cout << server_usage();
    return 0;
  }
  auto server = SurroundServer::start(cl->config);
  if (!server.ok()) {
    std::cerr << "surround-server: " << server.status().message() << "\n";
    return 1;
  }
  std::cout << "listening on " << (*server)->address() << std::endl;
  std::cerr << "surround-server: config " << (cl->config.config_path.empty() ? "<built-in defaults>" : cl->config.config_path)
            << ", " << cl->config.server.worker_threads << " pipeline threads; SIGINT/SIGTERM to stop\n";

  boost::asio::io_context io;
  boost::asio::signal_set signals(io, SIGINT, SIGTERM);
  int received = 0;
  signals.async_wait([&](const boost::system::error_code& ec, int signo) {
    if (!ec) received = signo;
  });
  io.run();
  std::cerr << "surround-server: signal " << received << ", draining running streams for up to "
            << cl->config.server.shutdown_grace << " s\n";
  (*server)->shutdown(cl->config.server.shutdown_grace);
  std::cerr << "surround-server: stopped\n";
  return 0;
}
