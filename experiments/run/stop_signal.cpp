#include "experiments/run/stop_signal.hpp"

#include <csignal>

namespace evocpg {

Cancellation stop_requested;

namespace {

void request_stop(int signal) {
  if (stop_requested.cancel()) {
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  }
}

}  // namespace

void install_stop_handlers() {
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
}

}  // namespace evocpg
