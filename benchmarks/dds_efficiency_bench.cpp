// dds_efficiency_bench: parallel efficiency of distributed evaluation on this machine. The
// same fixed set of f2 walks (configs/paper/fig8.yaml, walk.duration shortened) evaluated
// by one in-process LocalEvaluator on one thread, and by two `evocpg worker` processes of
// one thread each on loopback; efficiency = T_local / (2 x T_dds). Reports; asserts nothing.
// The walks' gains are spread over their ranges, so some fall early and the walks differ in
// length, as in a generation; --same walks the config's own gains every time (no feedback, no
// fall), so every walk costs the same and what is lost is the evaluator's own overhead.
//   dds_efficiency_bench [--walk=SECONDS] [--walks=N] [--same] [google benchmark flags]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/dds/dds_evaluator.hpp"
#include "core/eval/local_evaluator.hpp"
#include "objectives/problem.hpp"
#include "run/evocpg_schema.hpp"
#include "tests/core/dds/dds_test_support.hpp"

namespace {

using namespace evocpg;
using namespace evocpg::testing;
namespace fs = std::filesystem;

std::string walk_duration = "3";
std::size_t walks = 16;
bool same_walks = false;

std::vector<Task> bench_tasks(const config::Config& config, std::size_t count,
                              std::uint64_t generation) {
  std::vector<Task> tasks = spread_tasks(config, count, generation);
  if (same_walks) {
    const Problem problem = make_problem(config);
    for (Task& task : tasks) task.values = current_values(config, problem);
  }
  return tasks;
}

config::Config fig8() {
  return config::Config::load(std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/fig8.yaml",
                              {"walk.duration=" + walk_duration}, evocpg::evocpg_schema());
}

// Each walk's own wall time on one thread, from the single-thread local run: what any
// scheduler of two workers has to pack.
std::vector<double> task_seconds;
// The same walks' wall times as the DDS workers measured them, per slots setting: more than
// task_seconds means the walks themselves ran slower, not that a worker sat idle.
std::map<int, double> dds_walk_seconds;

void f2_local(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const config::Config config = fig8();
  const Problem problem = make_problem(config);
  const std::vector<Task> tasks = bench_tasks(config, walks, 0);
  LocalEvaluator evaluator(*problem.objective, threads);
  for (auto _ : state) {
    const std::vector<TaskResult> results = evaluator.evaluate(tasks, Cancellation::never());
    if (threads == 1) {
      task_seconds.clear();
      for (const TaskResult& result : results) task_seconds.push_back(result.wall_time_s);
    }
    benchmark::DoNotOptimize(results);
  }
  state.counters["walks_per_s"] =
      benchmark::Counter(static_cast<double>(walks), benchmark::Counter::kIsIterationInvariantRate);
}

// Two workers of one thread each; `slots` tasks held at once per worker (2: one
// prefetched, which saves a round trip per task but may leave one worker idle at the end).
void f2_dds(benchmark::State& state) {
  const int slots = static_cast<int>(state.range(0));
  const int domain = use_loopback_domain();
  const config::Config config = fig8();
  const std::vector<Task> tasks = bench_tasks(config, walks, 0);
  dds::DdsEvaluatorOptions options;
  options.domain = domain;
  options.min_workers = 2;
  dds::DdsEvaluator evaluator(config, make_problem(config).objective->failure_fitness(), options);
  std::vector<ChildProcess> workers;
  for (int i = 0; i < 2; ++i) {
    workers.emplace_back(
        evocpg_executable(),
        std::vector<std::string>{"worker", "--domain", std::to_string(domain), "--slots",
                                 std::to_string(slots), "--threads", "1"},
        fs::temp_directory_path() / "evocpg-efficiency-bench.log");
  }
  // Joining, matching and each worker's first objective build stay out of the timing.
  evaluator.evaluate(spread_tasks(config, 2, 1), Cancellation::never());
  for (auto _ : state) {
    const std::vector<TaskResult> results = evaluator.evaluate(tasks, Cancellation::never());
    double total = 0.0;
    for (const TaskResult& result : results) total += result.wall_time_s;
    dds_walk_seconds[slots] = total;
    benchmark::DoNotOptimize(results);
  }
  state.counters["walks_per_s"] =
      benchmark::Counter(static_cast<double>(walks), benchmark::Counter::kIsIterationInvariantRate);
  for (ChildProcess& worker : workers) {
    worker.signal(SIGTERM);
    worker.wait();
  }
}

// The console report, and the mean wall time of each benchmark's repetitions, from which
// the efficiency follows once both have run.
// The end of the last walk when each of two workers takes the next walk as soon as it is free.
double makespan_on_two(const std::vector<double>& seconds) {
  std::array<double, 2> busy_until{0.0, 0.0};
  for (double t : seconds) *std::min_element(busy_until.begin(), busy_until.end()) += t;
  return std::max(busy_until[0], busy_until[1]);
}

class EfficiencyReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Iteration || run.iterations == 0) continue;
      const std::string& args = run.run_name.args;
      Mean& mean = seconds_[run.run_name.function_name + (args.empty() ? "" : "/" + args)];
      mean.sum += run.real_accumulated_time / static_cast<double>(run.iterations);
      ++mean.count;
    }
    ConsoleReporter::ReportRuns(runs);
  }

  void print_efficiency() const {
    const auto local = seconds_.find("f2_local/threads:1");
    if (local == seconds_.end()) return;
    const double t_local = local->second.value();
    std::printf("\n%zu f2 walks of %s s: local, 1 thread: %.3f s\n", walks, walk_duration.c_str(),
                t_local);
    const auto local2 = seconds_.find("f2_local/threads:2");
    if (local2 != seconds_.end()) {
      std::printf(
          "local, 2 threads: %.3f s, efficiency T_local / (2 T) = %.4f (this machine's "
          "ceiling, no DDS)\n",
          local2->second.value(), t_local / (2.0 * local2->second.value()));
    }
    if (!task_seconds.empty()) {
      double total = 0.0;
      for (double t : task_seconds) total += t;
      std::vector<double> longest_first = task_seconds;
      std::sort(longest_first.rbegin(), longest_first.rend());
      std::printf(
          "walks take %.3f to %.3f s; packing them on 2 workers: in batch order (a pull "
          "queue) bounds the efficiency at %.4f, longest first at %.4f\n",
          *std::min_element(task_seconds.begin(), task_seconds.end()), longest_first.front(),
          total / (2.0 * makespan_on_two(task_seconds)),
          total / (2.0 * makespan_on_two(longest_first)));
    }
    for (const auto& [name, mean] : seconds_) {
      if (!name.starts_with("f2_dds")) continue;
      std::printf("%s (2 workers x 1 thread): %.3f s, efficiency T_local / (2 T_dds) = %.4f\n",
                  name.c_str(), mean.value(), t_local / (2.0 * mean.value()));
      const int slots = std::stoi(name.substr(name.rfind(':') + 1));
      const auto walked = dds_walk_seconds.find(slots);
      if (walked != dds_walk_seconds.end() && !task_seconds.empty()) {
        double local_walks = 0.0;
        for (double t : task_seconds) local_walks += t;
        std::printf(
            "  its walks took %.3f s in the workers (%.3f s on one local thread): %.1f %% "
            "of the batch time idle on the two workers\n",
            walked->second, local_walks, 100.0 * (1.0 - walked->second / (2.0 * mean.value())));
      }
    }
  }

 private:
  struct Mean {
    double sum = 0.0;
    int count = 0;
    double value() const { return sum / count; }
  };
  std::map<std::string, Mean> seconds_;
};

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    const std::string_view argument(argv[i]);
    if (argument.starts_with("--walk=")) {
      walk_duration = std::string(argument.substr(7));
    } else if (argument == "--same") {
      same_walks = true;
    } else if (argument.starts_with("--walks=")) {
      walks = std::stoul(std::string(argument.substr(8)));
    } else {
      rest.push_back(argv[i]);
    }
  }
  int count = static_cast<int>(rest.size());
  benchmark::Initialize(&count, rest.data());
  // One timed batch per repetition: a batch already lasts many seconds.
  benchmark::RegisterBenchmark("f2_local", f2_local)
      ->ArgName("threads")
      ->Arg(1)
      ->Arg(2)
      ->Iterations(1)
      ->Repetitions(3)
      ->Unit(benchmark::kSecond);
  benchmark::RegisterBenchmark("f2_dds", f2_dds)
      ->ArgName("slots")
      ->Arg(1)
      ->Arg(2)
      ->Iterations(1)
      ->Repetitions(3)
      ->Unit(benchmark::kSecond);
  EfficiencyReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_efficiency();
  benchmark::Shutdown();
  return 0;
}
