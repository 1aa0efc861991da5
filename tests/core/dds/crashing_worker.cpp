// dds_crashing_worker [--domain D] [--slots N] [--slow-ms T] [--corrupt 1]: an `evocpg
// worker` (same DdsWorker, same objectives) except that a candidate whose first value is
// crash_marker aborts the process, that each evaluation takes T ms longer, and with
// --corrupt that every fitness it returns is one ulp off. The tests use it to have one task
// fail on every worker that takes it, to have a slow machine in the pool, and a faulty (or
// lying) one for evaluator.verify to find.
#include <signal.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string>
#include <thread>

#include "core/dds/dds_worker.hpp"
#include "objectives/problem.hpp"
#include "run/evocpg_schema.hpp"
#include "tests/core/dds/crash_marker.hpp"
#include "tests/core/dds/sigterm.hpp"

namespace {

class CrashingObjective final : public evocpg::Objective {
 public:
  CrashingObjective(std::unique_ptr<evocpg::Objective> inner, std::chrono::milliseconds slowness,
                    bool corrupt)
      : inner_(std::move(inner)), slowness_(slowness), corrupt_(corrupt) {}
  evocpg::Evaluation evaluate(std::span<const double> values, std::uint64_t seed,
                              const evocpg::Cancellation& cancellation) const override {
    if (!values.empty() && values[0] == evocpg::testing::crash_marker) std::abort();
    std::this_thread::sleep_for(slowness_);
    evocpg::Evaluation evaluation = inner_->evaluate(values, seed, cancellation);
    if (corrupt_) {
      evaluation.fitness = std::nextafter(evaluation.fitness, HUGE_VAL);
    }
    return evaluation;
  }
  double failure_fitness() const override { return inner_->failure_fitness(); }

 private:
  std::unique_ptr<evocpg::Objective> inner_;
  std::chrono::milliseconds slowness_;
  bool corrupt_;
};

}  // namespace

int main(int argc, char** argv) {
  const sigset_t stop_signals = evocpg::testing::block_sigterm();
  evocpg::dds::DdsWorkerOptions options;
  std::chrono::milliseconds slowness{0};
  bool corrupt = false;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--domain") options.domain = std::stoi(argv[i + 1]);
    if (flag == "--slots") options.slots = std::stoi(argv[i + 1]);
    if (flag == "--slow-ms") slowness = std::chrono::milliseconds(std::stoi(argv[i + 1]));
    if (flag == "--corrupt") corrupt = std::string(argv[i + 1]) == "1";
  }
  evocpg::dds::DdsWorker worker(options, evocpg::evocpg_schema(),
                                [slowness, corrupt](const evocpg::config::Config& config) {
                                  return std::make_unique<CrashingObjective>(
                                      evocpg::make_problem(config).objective, slowness, corrupt);
                                });
  std::jthread waiter([&worker, stop_signals] {
    int signal = 0;
    sigwait(&stop_signals, &signal);
    worker.request_stop();
  });
  worker.run();
  return 0;
}
