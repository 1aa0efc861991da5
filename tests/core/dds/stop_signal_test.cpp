// The first SIGINT/SIGTERM stops a run at once, whatever it is doing: waiting for DDS workers
// that never come or are gone, or in the middle of a generation of long walks. The generation
// in progress is not committed, the run is `interrupted` with exit status 130, and its resume
// ends as the uninterrupted run, bit for bit.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <thread>

#include "core/dds/dds_evaluator.hpp"
#include "core/eval/local_evaluator.hpp"
#include "core/store/run_reader.hpp"
#include "core/store/store_schema.hpp"
#include "objectives/problem.hpp"
#include "run/evocpg_schema.hpp"
#include "tests/core/dds/dds_test_support.hpp"
#include "tests/core/store/run_history.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;
using std::chrono::seconds;

const std::string f1_config = std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/f1.yaml";
const std::string fig8_config = std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/fig8.yaml";
const std::string loopback = std::string(EVOCPG_SOURCE_DIR) + "/configs/dds/loopback.xml";

store::RunSummary summary_of(const fs::path& directory) {
  return store::RunReader(directory).summary();
}

std::size_t occurrences(const std::string& text, const std::string& part) {
  std::size_t count = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++count;
  return count;
}

class StopSignal : public DdsTest {
 protected:
  std::vector<std::string> dds_settings(int min_workers) const {
    return {"evaluator.kind=dds", "evaluator.min_workers=" + std::to_string(min_workers),
            "evaluator.domain=" + std::to_string(domain_), "evaluator.dds_config=" + loopback};
  }

  // `evocpg ARGS` to its end; its exit status (-1 if it did not exit normally).
  int evocpg(const std::vector<std::string>& arguments, const std::string& name) {
    ChildProcess process(evocpg_executable(), arguments, log(name));
    const int status = process.wait();
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  // Sends `signal` to `run` and waits for its exit: how long that took, and the status.
  std::pair<Clock::duration, int> stop(ChildProcess& run, int signal) {
    const auto sent = Clock::now();
    run.signal(signal);
    // Far beyond the bound the callers assert, so a slow exit is measured, not cut off.
    const std::optional<int> status = run.wait_for(seconds(20));
    const Clock::duration took = Clock::now() - sent;
    if (!status) return {took, -1};
    return {took, WIFEXITED(*status) ? WEXITSTATUS(*status) : -1};
  }

  // The interrupted run in `out`, resumed with two spawned workers, must end as `reference`.
  void expect_resume_gives(const fs::path& out, const fs::path& reference) {
    ASSERT_EQ(evocpg({"resume", out.string(), "evaluator.spawn=2"}, "resume"), 0)
        << read_text(log("resume"));
    EXPECT_EQ(run_history(out), run_history(reference));
    EXPECT_EQ(run_summary(out), run_summary(reference));
  }

  void interrupt_while_no_worker_joined(int signal) {
    const std::vector<std::string> run{"run", f1_config, "qea.generations=5", "seed=8"};
    const fs::path reference = logs_ / "reference";
    std::vector<std::string> local = run;
    local.insert(local.end(), {"--out", reference.string()});
    ASSERT_EQ(evocpg(local, "reference"), 0) << read_text(log("reference"));

    const fs::path out = logs_ / "out";
    std::vector<std::string> dds = run;
    const std::vector<std::string> settings = dds_settings(2);
    dds.insert(dds.end(), settings.begin(), settings.end());
    dds.insert(dds.end(), {"--out", out.string()});
    ChildProcess waiting(evocpg_executable(), dds, log("run"));
    ASSERT_TRUE(wait_for_text(log("run"), "waiting for 2 DDS workers", milliseconds(60000)))
        << read_text(log("run"));

    const auto [took, status] = stop(waiting, signal);
    EXPECT_EQ(status, 130) << read_text(log("run"));
    EXPECT_LT(took, seconds(1)) << "exit " << std::chrono::duration<double>(took).count()
                                << " s after it";
    ASSERT_NE(status, -1);
    EXPECT_EQ(summary_of(out).status, "interrupted");
    EXPECT_EQ(summary_of(out).generations, 0);
    expect_resume_gives(out, reference);
  }
};

TEST_F(StopSignal, SigintEndsADdsRunWaitingForWorkersWithinASecond) {
  interrupt_while_no_worker_joined(SIGINT);
}

TEST_F(StopSignal, SigtermEndsADdsRunWaitingForWorkersWithinASecond) {
  interrupt_while_no_worker_joined(SIGTERM);
}

TEST_F(StopSignal, SigtermEndsADdsRunWhoseWorkersAreAllGoneWithinASecond) {
  const std::vector<std::string> run{"run", f1_config, "qea.generations=40", "seed=9"};
  const fs::path reference = logs_ / "reference";
  std::vector<std::string> local = run;
  local.insert(local.end(), {"--out", reference.string()});
  ASSERT_EQ(evocpg(local, "reference"), 0) << read_text(log("reference"));

  std::vector<ChildProcess> workers;
  workers.push_back(start_worker(domain_, log("w0")));
  workers.push_back(start_worker(domain_, log("w1")));
  const fs::path out = logs_ / "out";
  std::vector<std::string> dds = run;
  const std::vector<std::string> settings = dds_settings(2);
  dds.insert(dds.end(), settings.begin(), settings.end());
  dds.insert(dds.end(), {"--out", out.string()});
  ChildProcess master(evocpg_executable(), dds, log("run"));
  ASSERT_TRUE(eventually([&] { return committed_generations(out) > 0; }, seconds(60)))
      << read_text(log("run"));
  for (ChildProcess& worker : workers) {
    worker.signal(SIGKILL);
    worker.wait();
  }
  // Both losses noticed (each worker's liveliness lease ran out): the master has no worker.
  ASSERT_TRUE(
      eventually([&] { return occurrences(read_text(log("run")), " lost (") >= 2; }, seconds(60)))
      << read_text(log("run"));
  const int committed = committed_generations(out);
  ASSERT_LT(committed, 41) << "the run finished before its workers were killed";

  const auto [took, status] = stop(master, SIGTERM);
  EXPECT_EQ(status, 130) << read_text(log("run"));
  EXPECT_LT(took, seconds(1)) << "exit " << std::chrono::duration<double>(took).count()
                              << " s after it";
  ASSERT_NE(status, -1);
  EXPECT_EQ(summary_of(out).status, "interrupted");
  EXPECT_EQ(summary_of(out).generations, committed);
  expect_resume_gives(out, reference);
}

// Seconds the walk of `values` (by default the config's own gains) takes on this machine,
// now; it must walk to the end, not fall.
double walk_seconds(const config::Config& config, std::vector<double> values = {}) {
  const Problem problem = make_problem(config);
  if (values.empty()) values = current_values(config, problem);
  const auto start = Clock::now();
  const Evaluation walked = problem.objective->evaluate(values, 0, Cancellation::never());
  const double took = std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_EQ(walked.status, EvalStatus::ok) << walked.reason;
  EXPECT_EQ(walked.metrics.at("fell"), 0.0) << walked.reason;
  return took;
}

TEST_F(StopSignal, SigtermAbandonsAGenerationOfLongWalksWithinTwoSeconds) {
  constexpr auto bound = seconds(2);
  // A generation must outlast the bound by far, so that finishing it could not pass the test:
  // two threads walk population x 2 candidates, each taking what one walk takes here.
  std::vector<std::string> overrides{"walk.duration=3", "qea.generations=1", "seed=2",
                                     "qea.observations=2", "evaluator.jobs=2"};
  const double walk =
      walk_seconds(config::Config::load(fig8_config, overrides, evocpg::evocpg_schema()));
  const int population = static_cast<int>(std::ceil(3.0 * 2.0 / walk));
  overrides.push_back("qea.population=" + std::to_string(population));
  std::vector<std::string> run{"run", fig8_config};
  run.insert(run.end(), overrides.begin(), overrides.end());

  const fs::path reference = logs_ / "reference";
  std::vector<std::string> whole = run;
  whole.insert(whole.end(), {"--out", reference.string()});
  ASSERT_EQ(evocpg(whole, "reference"), 0) << read_text(log("reference"));
  // Measured, not estimated: walks that fall end early.
  const double generation_1 = store::RunReader(reference).history().at(1).wall_time_s;
  ASSERT_GT(generation_1, 1.5 * std::chrono::duration<double>(bound).count())
      << "a generation too short to tell abandoning it from finishing it";

  const fs::path out = logs_ / "out";
  run.insert(run.end(), {"--out", out.string()});
  ChildProcess walking(evocpg_executable(), run, log("run"));
  // Generation 1 starts as soon as generation 0 is committed.
  ASSERT_TRUE(eventually([&] { return committed_generations(out) == 1; }, seconds(120)))
      << read_text(log("run"));
  const auto [took, status] = stop(walking, SIGTERM);
  EXPECT_EQ(status, 130) << read_text(log("run"));
  EXPECT_LT(took, bound) << "exit " << std::chrono::duration<double>(took).count()
                         << " s after it, in a generation of " << generation_1 << " s";
  ASSERT_NE(status, -1);
  EXPECT_EQ(summary_of(out).status, "interrupted");
  EXPECT_EQ(summary_of(out).generations, 1) << "the interrupted generation was committed";
  ASSERT_EQ(evocpg({"resume", out.string()}, "resume"), 0) << read_text(log("resume"));
  EXPECT_EQ(run_history(out), run_history(reference));
  EXPECT_EQ(run_summary(out), run_summary(reference));
}

// A run cancelled while a worker walks one of its tasks: the master returns at once, and once
// the run has ended the worker drops that walk and is free for the next run long before the
// walk would have finished.
TEST_F(StopSignal, AWorkerAbandonsTheTaskOfARunThatEnded) {
  // The worker is given a walk ten times as long as the one timed here. Everything after the
  // cancellation (the next run's discovery, its walk) runs at the pace of the moment, which on a
  // loaded machine may be far slower than when the walk was timed; the walk the worker drops
  // leaves room for that, and costs nothing unless it is not dropped.
  constexpr double timed_duration_s = 20;
  constexpr double longer = 10;
  const config::Config timed_walk = config::Config::load(
      fig8_config, {"walk.duration=" + std::to_string(timed_duration_s)}, evocpg::evocpg_schema());
  const config::Config long_walk = config::Config::load(
      fig8_config, {"walk.duration=" + std::to_string(longer * timed_duration_s)},
      evocpg::evocpg_schema());
  const config::Config short_walk =
      config::Config::load(fig8_config, {"walk.duration=0.5"}, evocpg::evocpg_schema());
  // The config's own gains: a walk to the end (other gains may fall early).
  const std::vector<Task> walked{{0, current_values(long_walk, make_problem(long_walk)), 0}};
  const double walk = walk_seconds(timed_walk, walked[0].values);
  // Half the long walk's length at the pace just timed: a bound that holds even if the
  // worker walks twice as fast as this process did.
  const double walk_would_end_after_s = longer * walk / 2;
  ChildProcess worker(evocpg_executable(),
                      {"worker", "--domain", std::to_string(domain_), "--slots", "1"}, log("w"));
  dds::DdsEvaluatorOptions options;
  options.domain = domain_;
  // Set on the evaluating thread, read on this one.
  constexpr Clock::time_point not_started = Clock::time_point::min();
  std::atomic<Clock::time_point> started{not_started};
  options.on_event = [&](const dds::DdsEvent& event) {
    if (event.kind == dds::DdsEventKind::task_started) started = event.time;
  };
  {
    const Problem problem = make_problem(long_walk);
    dds::DdsEvaluator evaluator(long_walk, problem.objective->failure_fitness(), options);
    Cancellation cancellation;
    std::optional<Clock::time_point> returned;
    std::jthread evaluating([&] {
      EXPECT_THROW(evaluator.evaluate(walked, cancellation), Cancelled);
      returned = Clock::now();
    });
    ASSERT_TRUE(eventually([&] { return started.load() != not_started; }, seconds(60)));
    // Well into the walk, with most of it still to go.
    std::this_thread::sleep_until(started.load() + std::chrono::duration_cast<Clock::duration>(
                                                       std::chrono::duration<double>(walk / 4)));
    const auto cancelled = Clock::now();
    cancellation.cancel();
    evaluating.join();
    ASSERT_TRUE(returned.has_value());
    EXPECT_LT(*returned - cancelled, milliseconds(500));
  }  // the run ends: its announcement is disposed
  const Clock::time_point walk_would_end =
      started.load() + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(walk_would_end_after_s));

  options.on_event = nullptr;
  const Problem problem = make_problem(short_walk);
  dds::DdsEvaluator next_run(short_walk, problem.objective->failure_fitness(), options);
  const std::vector<Task> tasks{{0, current_values(short_walk, problem), 0}};
  const std::vector<TaskResult> results = next_run.evaluate(tasks, Cancellation::never());
  const Clock::time_point next_run_done = Clock::now();
  // Wall times aside (they are metrics of an f2 walk), the local result.
  const Evaluation expected = local_results(short_walk, tasks).at(0).evaluation;
  EXPECT_EQ(results.at(0).evaluation.fitness, expected.fitness);
  EXPECT_EQ(results.at(0).evaluation.status, expected.status);
  EXPECT_LT(next_run_done, walk_would_end)
      << "the next run ended over " << walk_would_end_after_s << " s after the worker began the "
      << "ended run's walk: half what that walk takes at the pace of the timed walk, " << longer
      << " times shorter, of " << walk << " s";
  EXPECT_NE(read_text(log("w")).find("abandoned task"), std::string::npos) << read_text(log("w"));
}

}  // namespace
}  // namespace evocpg::testing
