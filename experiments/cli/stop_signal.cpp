#include "experiments/cli/stop_signal.hpp"

#include <csignal>

namespace evocpg::cli {

std::atomic<bool> stop_requested{false};

namespace {

void request_stop(int signal) {
  if (stop_requested.exchange(true)) {
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  }
}

}  // namespace

void install_stop_handlers() {
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
}

}  // namespace evocpg::cli
