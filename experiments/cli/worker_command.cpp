#include <pthread.h>
#include <signal.h>

#include <filesystem>
#include <thread>

#include "core/dds/cyclone_config.hpp"
#include "core/dds/dds_worker.hpp"
#include "experiments/cli/commands.hpp"
#include "objectives/problem.hpp"
#include "run/evocpg_schema.hpp"

namespace evocpg::cli {

void add_worker(CLI::App& app, WorkerArgs& args) {
  CLI::App* command = app.add_subcommand(
      "worker", "Evaluate candidates of any DDS run this build can compute exactly");
  command->add_option("--domain", args.domain, "DDS domain id")
      ->check(CLI::Range(0, 230))
      ->capture_default_str();
  command
      ->add_option("--slots", args.slots,
                   "Tasks accepted at once per master, over its runs (2: one prefetched)")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  command->add_option("--threads", args.threads, "Evaluations running at once")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  command->add_option("--dds-config", args.dds_config,
                      "Cyclone DDS XML configuration file, used instead of CYCLONEDDS_URI (as a "
                      "master's evaluator.dds_config is)");
  command->add_option("--security", args.security,
                      "Security directory (evocpg security init): DDS Security with its worker "
                      "identity; only masters of its CA are served");
}

int worker_command(const WorkerArgs& args) {
  // SIGINT and SIGTERM are blocked before any thread exists (Cyclone's included) and taken
  // by one thread with sigwait, which may then call into DDS: a signal handler could not.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  dds::DdsWorkerOptions options;
  options.domain = args.domain;
  options.slots = args.slots;
  options.threads = args.threads;
  if (!args.dds_config.empty()) {
    if (!std::filesystem::is_regular_file(args.dds_config)) {
      throw UsageError("--dds-config " + args.dds_config + ": no such file");
    }
    options.dds_config = dds::cyclone_config_of_file(args.dds_config);
  }
  if (!args.security.empty()) {
    if (!std::filesystem::is_directory(args.security)) {
      throw UsageError("--security " + args.security + ": no such directory");
    }
    options.security = std::filesystem::absolute(args.security);
  }
  dds::DdsWorker worker(options, evocpg_schema(), [](const config::Config& config) {
    return make_problem(config).objective;
  });
  std::jthread signal_waiter([&worker, stop_signals] {
    int signal = 0;
    sigwait(&stop_signals, &signal);
    if (signal == SIGTERM || signal == SIGINT) worker.request_stop();
  });
  // However run() ends, the waiter must leave sigwait before it is joined.
  struct WakeWaiter {
    std::jthread& waiter;
    ~WakeWaiter() { pthread_kill(waiter.native_handle(), SIGTERM); }
  } wake{signal_waiter};
  worker.run();
  return 0;
}

}  // namespace evocpg::cli
