// dist_crashing_worker [--domain D] [--slots N] [--slow-ms T]: an `evocpg worker` (same
// DdsWorker, same objectives) except that a candidate whose first value is crash_marker
// aborts the process, and that each evaluation takes T ms longer. The tests use it to have
// one task fail on every worker that takes it, and to have a slow machine in the pool.
#include <signal.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

#include "core/dist/dds_worker.hpp"
#include "experiments/evocpg_schema.hpp"
#include "objectives/problem.hpp"
#include "tests/dist/crash_marker.hpp"

namespace {

class CrashingObjective final : public evocpg::Objective {
 public:
  CrashingObjective(std::unique_ptr<evocpg::Objective> inner, std::chrono::milliseconds slowness)
      : inner_(std::move(inner)), slowness_(slowness) {}
  evocpg::Evaluation evaluate(std::span<const double> values, std::uint64_t seed,
                              const evocpg::Cancellation& cancellation) const override {
    if (!values.empty() && values[0] == evocpg::testing::crash_marker) std::abort();
    std::this_thread::sleep_for(slowness_);
    return inner_->evaluate(values, seed, cancellation);
  }
  double failure_fitness() const override { return inner_->failure_fitness(); }

 private:
  std::unique_ptr<evocpg::Objective> inner_;
  std::chrono::milliseconds slowness_;
};

}  // namespace

int main(int argc, char** argv) {
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  evocpg::dist::DdsWorkerOptions options;
  std::chrono::milliseconds slowness{0};
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--domain") options.domain = std::stoi(argv[i + 1]);
    if (flag == "--slots") options.slots = std::stoi(argv[i + 1]);
    if (flag == "--slow-ms") slowness = std::chrono::milliseconds(std::stoi(argv[i + 1]));
  }
  evocpg::dist::DdsWorker worker(options, evocpg::evocpg_schema(),
                                 [slowness](const evocpg::config::Config& config) {
                                   return std::make_unique<CrashingObjective>(
                                       evocpg::make_problem(config).objective, slowness);
                                 });
  std::jthread waiter([&worker, stop_signals] {
    int signal = 0;
    sigwait(&stop_signals, &signal);
    worker.request_stop();
  });
  worker.run();
  return 0;
}
