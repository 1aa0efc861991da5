// dds_bench: what distributed evaluation costs on this machine, with real `evocpg worker`
// processes on loopback. Reports numbers; asserts nothing.
//   throughput: a near-null objective (De Jong F1, ~0.1 us) with 1, 2 and 4 workers
//   overhead:   one worker, one slot: the full cycle master -> worker -> master per task
//               (`--security`: with DDS Security, a set of `evocpg security init` in /tmp)
//   requeue:    SIGKILL of a worker holding a task until the master re-queues it
//   verify:     what evaluator.verify costs at F = 0.05 and 0.2 against 0, in alternation
//               (`dds_bench verify [ROUNDS]`): two workers, batches of the sleep objective
//               (10-30 ms a task, 64 a batch) and of the null objective
// `dds_bench overhead [REPEATS] [--security]` runs only the overhead line, REPEATS times (1),
// so that two builds, or security off and on, can be compared in alternation.
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/dds/dds_evaluator.hpp"
#include "core/dds/security_authority.hpp"
#include "objectives/problem.hpp"
#include "run/evocpg_schema.hpp"
#include "tests/core/dds/dds_test_support.hpp"

namespace {

using namespace evocpg;
using namespace evocpg::testing;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

config::Config null_objective() {
  return config::Config::load(std::string(EVOCPG_SOURCE_DIR) + "/configs/benchmarks/dejong_f1.yaml",
                              {}, evocpg::evocpg_schema());
}

double process_cpu_s() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// User and system time of a child still running (waitpid's rusage needs it to have exited).
double child_cpu_s(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const auto close = text.rfind(')');  // the command name may hold spaces
  if (close == std::string::npos) return 0.0;
  std::istringstream fields(text.substr(close + 2));
  std::string field;
  double ticks = 0.0;
  for (int i = 3; fields >> field && i <= 15; ++i) {
    if (i == 14 || i == 15) ticks += std::stod(field);  // utime, stime
  }
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

// A security directory of `evocpg security init` for `domain`, made anew in /tmp.
fs::path security_directory(int domain) {
  const fs::path directory = fs::temp_directory_path() / "evocpg-bench-security";
  fs::remove_all(directory);
  dds::create_security_directory(directory, domain, dds::valid_for(std::chrono::days(1)));
  return directory;
}

void throughput(int workers, int slots, std::size_t tasks_per_batch, bool secure = false) {
  const int domain = use_loopback_domain();
  const config::Config config = null_objective();
  dds::DdsEvaluatorOptions options;
  options.domain = domain;
  options.min_workers = workers;
  if (secure) options.security = security_directory(domain);
  dds::DdsEvaluator evaluator(config, make_problem(config).objective->failure_fitness(), options);
  std::vector<ChildProcess> processes;
  for (int i = 0; i < workers; ++i) {
    processes.push_back(start_worker(domain, fs::temp_directory_path() / "evocpg-bench.log", slots,
                                     options.security));
  }
  evaluator.evaluate(spread_tasks(config, 500, 0),
                     Cancellation::never());  // joins, matching, warm caches
  const std::vector<Task> tasks = spread_tasks(config, tasks_per_batch, 1);
  double workers_cpu_start = 0.0;
  for (const ChildProcess& p : processes) workers_cpu_start += child_cpu_s(p.pid());
  const double master_cpu_start = process_cpu_s();
  const auto start = Clock::now();
  const std::vector<TaskResult> results = evaluator.evaluate(tasks, Cancellation::never());
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  const double master_cpu = process_cpu_s() - master_cpu_start;
  double workers_cpu = -workers_cpu_start;
  for (const ChildProcess& p : processes) workers_cpu += child_cpu_s(p.pid());
  double evaluating = 0.0;
  for (const auto& r : results) evaluating += r.wall_time_s;
  const double n = static_cast<double>(tasks.size());
  std::printf(
      "null objective, %d worker(s), %d slot(s)%s: %8.0f tasks/s, %6.1f us per task "
      "(%.2f us of it evaluating); CPU per task: master %.1f us, workers %.1f us\n",
      workers, slots, secure ? ", DDS Security" : "", n / elapsed, 1e6 * elapsed / n,
      1e6 * evaluating / n, 1e6 * master_cpu / n, 1e6 * workers_cpu / n);
}

void kill_to_requeue(double lease_s) {
  const int domain = use_loopback_domain();
  const config::Config config = config::Config::load(
      std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/f1.yaml", {}, evocpg::evocpg_schema());
  std::optional<Clock::time_point> killed;
  std::optional<Clock::time_point> requeued;
  std::size_t accepted = 0;
  dds::DdsEvaluatorOptions options;
  options.domain = domain;
  options.min_workers = 2;
  options.lease_s = lease_s;
  options.on_event = [&](const dds::DdsEvent& event) {
    if (event.kind == dds::DdsEventKind::result_accepted) ++accepted;
    if (event.kind == dds::DdsEventKind::task_sent && accepted >= 20 && !killed) {
      kill(pid_of_worker(event.worker_id), SIGKILL);
      killed = Clock::now();
    }
    const bool back_in_queue = event.kind == dds::DdsEventKind::task_requeued ||
                               event.kind == dds::DdsEventKind::task_returned;
    if (back_in_queue && killed && !requeued) {
      requeued = event.time;
    }
  };
  dds::DdsEvaluator evaluator(config, make_problem(config).objective->failure_fitness(), options);
  std::vector<ChildProcess> processes;
  for (int i = 0; i < 2; ++i) {
    processes.push_back(start_worker(domain, fs::temp_directory_path() / "evocpg-bench.log"));
  }
  evaluator.evaluate(spread_tasks(config, 200, 0), Cancellation::never());
  if (killed && requeued) {
    std::printf("lease %.2f s: SIGKILL to re-queue %.3f s\n", lease_s,
                std::chrono::duration<double>(*requeued - *killed).count());
  } else {
    std::printf("lease %.2f s: no re-queue observed\n", lease_s);
  }
}

// Wall time of `batches` batches of `tasks` on two workers at verify fraction `fraction`, and
// the master's CPU per task.
struct VerifyCost {
  double wall_s = 0.0;
  double master_cpu_us = 0.0;
  int verified = 0;
};

VerifyCost verify_cost(const config::Config& config, double fraction, std::size_t tasks,
                       int batches) {
  const int domain = use_loopback_domain();
  const Problem problem = make_problem(config);
  int verified = 0;
  dds::DdsEvaluatorOptions options;
  options.domain = domain;
  options.min_workers = 2;
  options.verify = fraction;
  options.verifier = problem.objective.get();
  options.on_event = [&](const dds::DdsEvent& event) {
    if (event.kind == dds::DdsEventKind::result_verified) ++verified;
  };
  dds::DdsEvaluator evaluator(config, problem.objective->failure_fitness(), options);
  std::vector<ChildProcess> processes;
  for (int i = 0; i < 2; ++i) {
    processes.push_back(start_worker(domain, fs::temp_directory_path() / "evocpg-bench.log"));
  }
  evaluator.evaluate(spread_tasks(config, 64, 0), Cancellation::never());  // joins, warm caches
  verified = 0;
  const double cpu_start = process_cpu_s();
  const auto start = Clock::now();
  for (int b = 1; b <= batches; ++b) {
    evaluator.evaluate(spread_tasks(config, tasks, static_cast<std::uint64_t>(b)),
                       Cancellation::never());
  }
  VerifyCost cost;
  cost.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  cost.master_cpu_us = 1e6 * (process_cpu_s() - cpu_start) /
                       static_cast<double>(tasks * static_cast<std::size_t>(batches));
  cost.verified = verified;
  return cost;
}

double median_of(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

void verify_rounds(int rounds) {
  const config::Config sleep =
      config::Config::load(std::string(EVOCPG_SOURCE_DIR) + "/configs/benchmarks/sleep.yaml",
                           {"sleep.min_ms=10", "sleep.max_ms=30"}, evocpg::evocpg_schema());
  const config::Config null = null_objective();
  const std::vector<double> fractions{0.0, 0.05, 0.2};
  std::map<double, std::vector<double>> sleep_ratio;
  std::map<double, std::vector<double>> null_ratio;
  for (int round = 0; round < rounds; ++round) {
    std::map<double, VerifyCost> sleeping;
    std::map<double, VerifyCost> nulls;
    for (const double f : fractions) {
      sleeping[f] = verify_cost(sleep, f, 64, 5);
      nulls[f] = verify_cost(null, f, 2000, 1);
      std::printf(
          "round %d, verify %.2f: sleep objective %.3f s for 5 x 64 tasks (%d verified); null "
          "objective %.1f us per task (%d verified), master CPU %.1f us per task\n",
          round, f, sleeping[f].wall_s, sleeping[f].verified, 1e6 * nulls[f].wall_s / 2000.0,
          nulls[f].verified, nulls[f].master_cpu_us);
      std::fflush(stdout);
    }
    for (const double f : {0.05, 0.2}) {
      sleep_ratio[f].push_back(sleeping[f].wall_s / sleeping[0.0].wall_s);
      null_ratio[f].push_back(nulls[f].wall_s / nulls[0.0].wall_s);
    }
  }
  for (const double f : {0.05, 0.2}) {
    std::printf(
        "verify %.2f against 0, medians of %d rounds: sleep objective x%.3f, null objective "
        "x%.3f\n",
        f, rounds, median_of(sleep_ratio[f]), median_of(null_ratio[f]));
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "verify") {
    verify_rounds(argc > 2 ? std::atoi(argv[2]) : 5);
    return 0;
  }
  if (argc > 1 && std::string(argv[1]) == "overhead") {
    const int repeats = argc > 2 ? std::atoi(argv[2]) : 1;
    const bool secure = argc > 3 && std::string(argv[3]) == "--security";
    for (int r = 0; r < repeats; ++r) throughput(1, 1, 5000, secure);
    return 0;
  }
  throughput(1, 1, 5000);
  for (const int workers : {1, 2, 4}) throughput(workers, 2, 20000);
  for (const int workers : {1, 2, 4}) throughput(workers, 8, 20000);
  for (const double lease : {1.0, 0.3}) {
    for (int repeat = 0; repeat < 3; ++repeat) kill_to_requeue(lease);
  }
  return 0;
}
