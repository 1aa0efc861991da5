#include "run/stop_signal.hpp"

#include <chrono>
#include <csignal>
#include <thread>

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

bool wait_unless_stopped(double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (stop_requested.cancelled()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return !stop_requested.cancelled();
}

}  // namespace evocpg
