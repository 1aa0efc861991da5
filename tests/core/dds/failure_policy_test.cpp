// The failure policy (README, Distributed evaluation) with real worker processes on loopback:
// crashes, hangs, poison tasks and late joiners all leave the results bit-identical to a
// local evaluation.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "core/dds/dds_evaluator.hpp"
#include "objectives/problem.hpp"
#include "tests/core/dds/crash_marker.hpp"
#include "tests/core/dds/dds_test_support.hpp"

namespace evocpg::testing {
namespace {

using dds::DdsEvent;
using dds::DdsEventKind;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

// Sets an environment variable, which the evaluator's participant and the workers started
// meanwhile inherit, until it goes away.
class ScopedEnvironment {
 public:
  ScopedEnvironment(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnvironment() {
    if (old_) {
      ::setenv(name_, old_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }
  ScopedEnvironment(const ScopedEnvironment&) = delete;
  ScopedEnvironment& operator=(const ScopedEnvironment&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

class FailurePolicy : public DdsTest {
 protected:
  dds::DdsEvaluatorOptions options() {
    dds::DdsEvaluatorOptions o;
    o.domain = domain_;
    o.on_event = [this](const DdsEvent& event) {
      events_.push_back(event);
      if (react_) react_(event);
    };
    return o;
  }

  std::vector<DdsEvent> events_;
  std::function<void(const DdsEvent&)> react_;
};

TEST_F(FailurePolicy, RepeatedlySigkilledWorkersLeaveTheResultUnchanged) {
  const config::Config config = paper_f1();
  const Problem problem = make_problem(config);
  dds::DdsEvaluatorOptions o = options();
  // Each killed worker's tasks must come back through the queue, which a copy running
  // elsewhere would make unnecessary.
  o.backups = false;
  dds::DdsEvaluator evaluator(config, problem.objective->failure_fitness(), o);
  std::vector<ChildProcess> workers;
  for (int i = 0; i < 3; ++i)
    workers.push_back(start_worker(domain_, log(std::string("w").append(std::to_string(i)))));

  // Every 40th accepted result, kill the worker that was just sent a task (so it dies
  // mid-task) and start a replacement.
  std::size_t accepted = 0;
  std::string last_sent_to;
  std::vector<Clock::time_point> kills;
  int spawned = 3;
  // How long a replacement takes from its start to joining the run: the machine's current
  // speed at starting a process and discovering it, which also paces the noticing of a loss.
  std::optional<Clock::time_point> replacement_started;
  Clock::duration slowest_join{0};
  react_ = [&](const DdsEvent& event) {
    if (event.kind == DdsEventKind::worker_joined && replacement_started) {
      slowest_join = std::max(slowest_join, event.time - *replacement_started);
      replacement_started.reset();
    }
    if (event.kind == DdsEventKind::task_sent) last_sent_to = event.worker_id;
    if (event.kind != DdsEventKind::result_accepted || ++accepted % 40 != 0) return;
    kill(pid_of_worker(last_sent_to), SIGKILL);
    kills.push_back(event.time);
    replacement_started = Clock::now();
    workers.push_back(
        start_worker(domain_, log(std::string("w").append(std::to_string(spawned++)))));
  };
  for (std::uint64_t generation = 0; generation < 4; ++generation) {
    const std::vector<Task> tasks = spread_tasks(config, 60, generation);
    const std::vector<TaskResult> results = evaluator.evaluate(tasks, Cancellation::never());
    EXPECT_EQ(differences(local_results(config, tasks), results), "")
        << "generation " << generation;
  }
  ASSERT_GE(kills.size(), 4u);
  EXPECT_GE(count_events(events_, DdsEventKind::worker_lost), kills.size() - 1)
      << "a killed worker was not noticed";
  // A worker killed just after a task was sent may not have started it yet: that task goes
  // back without counting as an attempt.
  EXPECT_GE(count_events(events_, DdsEventKind::task_requeued) +
                count_events(events_, DdsEventKind::task_returned),
            kills.size() - 1);
  EXPECT_EQ(count_events(events_, DdsEventKind::task_failed), 0u);
  // Each loss is noticed within the 1 s lease plus discovery slack: 1.5 s on an idle machine,
  // twice the slowest join on one so loaded that starting and discovering a worker is slower.
  const auto slack = std::max<Clock::duration>(std::chrono::milliseconds(1500), 2 * slowest_join);
  const auto bound = std::chrono::seconds(1) + slack;
  RecordProperty("loss_bound_s", std::to_string(std::chrono::duration<double>(bound).count()));
  std::size_t lost_seen = 0;
  for (std::size_t k = 0; k < kills.size(); ++k) {
    for (const DdsEvent& event : events_) {
      if (event.kind == DdsEventKind::worker_lost && event.time > kills[k] &&
          event.time - kills[k] < bound) {
        ++lost_seen;
        break;
      }
    }
  }
  EXPECT_GE(lost_seen, kills.size() - 1) << "losses not noticed within the lease";
}

TEST_F(FailurePolicy, SigstoppedWorkerTimesOutAndItsLateResultIsDropped) {
  const config::Config config = paper_f1();
  const Problem problem = make_problem(config);
  dds::DdsEvaluatorOptions o = options();
  // Leases far longer than any timeout this test can see leave the hang to the timeout derived
  // from observed evaluation times: ten times an f1 evaluation, milliseconds in a Release
  // build but seconds under a sanitizer on a loaded machine, past the 5 s participant lease
  // of loopback.xml. The worker is continued as soon as the timeout fires, so the leases'
  // length costs no time.
  o.lease_s = 600.0;
  const ScopedEnvironment long_participant_lease(
      "CYCLONEDDS_URI", std::string(std::getenv("CYCLONEDDS_URI")) +
                            ",<Discovery><LeaseDuration>600 s</LeaseDuration></Discovery>");
  o.timeout_min_s = 0.3;
  o.min_workers = 2;
  // This follows the hung worker's tasks alone: backups would add the other worker's copies,
  // dropped when an original answers first.
  o.backups = false;
  dds::DdsEvaluator evaluator(config, problem.objective->failure_fitness(), o);
  ChildProcess a = start_worker(domain_, log("a"));
  ChildProcess b = start_worker(domain_, log("b"));

  std::size_t accepted = 0;
  std::optional<std::string> stopped;
  bool continued = false;
  react_ = [&](const DdsEvent& event) {
    if (event.kind == DdsEventKind::result_accepted) ++accepted;
    if (event.kind == DdsEventKind::task_sent && accepted >= 10 && !stopped) {
      kill(pid_of_worker(event.worker_id), SIGSTOP);
      stopped = event.worker_id;
    }
    // Continued as soon as the timeout has fired, so the hang lasts as long as the timeout
    // however slow the machine is, and stays far inside every DDS lease.
    if (event.kind == DdsEventKind::worker_timed_out && stopped && event.worker_id == *stopped &&
        !continued) {
      kill(pid_of_worker(*stopped), SIGCONT);
      continued = true;
    }
  };
  const std::vector<Task> first = spread_tasks(config, 80, 0);
  EXPECT_EQ(
      differences(local_results(config, first), evaluator.evaluate(first, Cancellation::never())),
      "");
  ASSERT_TRUE(stopped.has_value());
  if (!continued) kill(pid_of_worker(*stopped), SIGCONT);

  const auto of_stopped = [&](DdsEventKind kind) {
    std::size_t n = 0;
    for (const auto& e : events_) n += e.kind == kind && e.worker_id == *stopped ? 1 : 0;
    return n;
  };
  EXPECT_EQ(of_stopped(DdsEventKind::worker_timed_out), 1u);
  // Stopped right after a send, it may not have started that task: it goes back without
  // counting as an attempt.
  EXPECT_GE(of_stopped(DdsEventKind::task_requeued) + of_stopped(DdsEventKind::task_returned), 1u);
  EXPECT_EQ(of_stopped(DdsEventKind::worker_lost), 0u) << "the lease, not the timeout, fired";

  // The resumed worker finishes what it held; those results are late and dropped, and it
  // is fed again afterwards.
  const std::vector<Task> second = spread_tasks(config, 40, 1);
  EXPECT_EQ(
      differences(local_results(config, second), evaluator.evaluate(second, Cancellation::never())),
      "");
  EXPECT_GE(of_stopped(DdsEventKind::result_dropped), 1u);
  for (const auto& e : events_) {
    if (e.kind == DdsEventKind::result_dropped) {
      EXPECT_EQ(e.worker_id, *stopped);
      EXPECT_NE(e.detail.find("late"), std::string::npos) << e.detail;
    }
  }
}

// A pool with a slow machine: at the end of each batch the idle workers take copies of the
// slow worker's tasks, and win some. No copy changes a result or counts as an attempt.
TEST_F(FailurePolicy, BackupsOfASlowWorkersTasksNeverChangeAResultNorCountAsAttempts) {
  const config::Config config = paper_f1();
  const Problem problem = make_problem(config);
  dds::DdsEvaluatorOptions o = options();
  o.min_workers = 3;
  dds::DdsEvaluator evaluator(config, problem.objective->failure_fitness(), o);
  ChildProcess a = start_worker(domain_, log("a"));
  ChildProcess b = start_worker(domain_, log("b"));
  ChildProcess slow = start_slow_worker(domain_, log("slow"), std::chrono::milliseconds(300));
  for (std::uint64_t batch = 0; batch < 4; ++batch) {
    const std::vector<Task> tasks = spread_tasks(config, 12, batch);
    EXPECT_EQ(
        differences(local_results(config, tasks), evaluator.evaluate(tasks, Cancellation::never())),
        "")
        << "batch " << batch;
  }
  std::size_t won = 0;
  for (const auto& e : events_) {
    won += e.kind == DdsEventKind::result_accepted && e.detail == "backup" ? 1 : 0;
  }
  EXPECT_GE(count_events(events_, DdsEventKind::backup_sent), 1u);
  EXPECT_GE(won, 1u) << "a copy on a fast worker beats a 300 ms evaluation";
  EXPECT_EQ(count_events(events_, DdsEventKind::task_requeued), 0u);
  EXPECT_EQ(count_events(events_, DdsEventKind::task_failed), 0u);
  EXPECT_EQ(count_events(events_, DdsEventKind::worker_timed_out), 0u);
}

TEST_F(FailurePolicy, TaskLostOnMaxAttemptsWorkersIsRecordedFailed) {
  const config::Config config = dejong2();
  const Problem problem = make_problem(config);
  dds::DdsEvaluatorOptions o = options();
  o.min_workers = 4;
  dds::DdsEvaluator evaluator(config, problem.objective->failure_fitness(), o);
  std::vector<ChildProcess> workers;
  for (int i = 0; i < 4; ++i) {
    workers.push_back(
        start_crashing_worker(domain_, log(std::string("w").append(std::to_string(i)))));
  }
  std::vector<Task> tasks = spread_tasks(config, 12, 0);
  constexpr std::size_t poisoned = 5;
  tasks[poisoned].values[0] = crash_marker;

  std::vector<TaskResult> results = evaluator.evaluate(tasks, Cancellation::never());
  const Evaluation& failed = results[poisoned].evaluation;
  EXPECT_EQ(failed.status, EvalStatus::failed);
  EXPECT_EQ(failed.fitness, problem.objective->failure_fitness());
  EXPECT_NE(failed.reason.find("lost on 3 workers"), std::string::npos) << failed.reason;
  EXPECT_EQ(count_events(events_, DdsEventKind::task_failed), 1u);
  EXPECT_EQ(count_events(events_, DdsEventKind::worker_lost), 3u);

  // Every other task is computed as a local evaluator computes it.
  std::vector<TaskResult> expected = local_results(config, tasks);
  expected[poisoned] = results[poisoned];
  EXPECT_EQ(differences(expected, results), "");
}

// Two poison tasks and one worker at a time with two slots: each worker starts one poison
// and dies on it with the other still queued behind it. Only the started task may count the
// crash against itself, so each poison is lost on max_attempts workers of its own, and every
// crash is blamed on exactly one task.
TEST_F(FailurePolicy, CrashCountsOnlyAgainstTheTaskTheWorkerHadStarted) {
  const config::Config config = dejong2();
  const Problem problem = make_problem(config);
  dds::DdsEvaluatorOptions o = options();
  dds::DdsEvaluator evaluator(config, problem.objective->failure_fitness(), o);
  std::vector<ChildProcess> workers;
  const auto start_next = [&] {
    workers.push_back(start_crashing_worker(
        domain_, log(std::string("w").append(std::to_string(workers.size()))), 2));
  };
  start_next();
  // Replacing each lost worker at once keeps exactly one in the run. Past twice the crashes
  // the policy allows, a worker that computes the markers like any value ends the batch, so
  // a policy that never fails a poison task shows as a wrong result instead of a hang.
  const std::size_t crashes_allowed = 2 * static_cast<std::size_t>(o.max_attempts);
  react_ = [&](const DdsEvent& event) {
    if (event.kind != DdsEventKind::worker_lost) return;
    if (workers.size() <= crashes_allowed) {
      start_next();
    } else {
      workers.push_back(start_worker(domain_, log("computes-markers"), 2));
    }
  };
  std::vector<Task> tasks = spread_tasks(config, 10, 0);
  const std::vector<std::size_t> poisoned{0, 1};
  for (const std::size_t p : poisoned) tasks[p].values[0] = crash_marker;

  const std::vector<TaskResult> results = evaluator.evaluate(tasks, Cancellation::never());
  std::set<std::string> blamed;
  for (const std::size_t p : poisoned) {
    const Evaluation& failed = results[p].evaluation;
    EXPECT_EQ(failed.status, EvalStatus::failed) << "task " << p;
    EXPECT_NE(failed.reason.find("lost on 3 workers"), std::string::npos) << failed.reason;
    for (const DdsEvent& event : events_) {
      if (event.kind == DdsEventKind::worker_lost &&
          failed.reason.find(event.worker_id) != std::string::npos) {
        EXPECT_TRUE(blamed.insert(event.worker_id).second)
            << event.worker_id
            << " is blamed for both poison tasks: " << results[0].evaluation.reason << " | "
            << results[1].evaluation.reason;
      }
    }
  }
  EXPECT_EQ(blamed.size(), 2 * static_cast<std::size_t>(o.max_attempts));
  EXPECT_EQ(count_events(events_, DdsEventKind::worker_lost),
            2 * static_cast<std::size_t>(o.max_attempts));
  EXPECT_EQ(count_events(events_, DdsEventKind::task_failed), poisoned.size());

  std::vector<TaskResult> expected = local_results(config, tasks);
  for (const std::size_t p : poisoned) expected[p] = results[p];
  EXPECT_EQ(differences(expected, results), "");
}

TEST_F(FailurePolicy, WorkerJoiningMidGenerationGetsWorkWithinOneSecond) {
  const config::Config config = paper_f1();
  const Problem problem = make_problem(config);
  dds::DdsEvaluator evaluator(config, problem.objective->failure_fitness(), options());
  ChildProcess first = start_worker(domain_, log("first"));
  std::optional<ChildProcess> late;
  std::string first_id;
  Clock::time_point started_late;
  std::optional<Clock::time_point> first_task_of_late;
  std::optional<Clock::time_point> late_joined;
  std::size_t accepted = 0;
  react_ = [&](const DdsEvent& event) {
    if (event.kind == DdsEventKind::worker_joined && first_id.empty()) first_id = event.worker_id;
    if (event.kind == DdsEventKind::worker_joined && late && event.worker_id != first_id) {
      late_joined = event.time;
    }
    if (event.kind == DdsEventKind::result_accepted && ++accepted == 10) {
      started_late = Clock::now();
      late.emplace(start_worker(domain_, log("late")));
    }
    if (event.kind == DdsEventKind::task_sent && late && event.worker_id != first_id &&
        !first_task_of_late) {
      first_task_of_late = event.time;
    }
  };
  // Generations until the late worker has had a task: on a fast machine the first worker
  // may finish a generation before the late one has even started.
  const Clock::time_point give_up = Clock::now() + std::chrono::minutes(2);
  for (int generation = 0; !first_task_of_late && Clock::now() < give_up; ++generation) {
    const std::vector<Task> tasks = spread_tasks(config, 200, generation);
    EXPECT_EQ(
        differences(local_results(config, tasks), evaluator.evaluate(tasks, Cancellation::never())),
        "");
  }
  ASSERT_TRUE(first_task_of_late.has_value()) << "the late worker never got a task";
  ASSERT_TRUE(late_joined.has_value());
  // From the master's first sight of the worker: starting a process and discovering it are
  // the machine's pace, not the master's.
  const double delay = std::chrono::duration<double>(*first_task_of_late - *late_joined).count();
  EXPECT_LT(delay, 1.0) << "from joining the run to its first task";
  RecordProperty("late_worker_first_task_s", std::to_string(delay));
  RecordProperty(
      "late_worker_start_to_join_s",
      std::to_string(std::chrono::duration<double>(*late_joined - started_late).count()));
}

TEST_F(FailurePolicy, CleanlyStoppedWorkerHandsBackItsTasksAtOnce) {
  const config::Config config = paper_f1();
  const Problem problem = make_problem(config);
  dds::DdsEvaluatorOptions o = options();
  o.lease_s = 30.0;  // only the dispose can tell the master this quickly
  o.min_workers = 2;
  dds::DdsEvaluator evaluator(config, problem.objective->failure_fitness(), o);
  ChildProcess a = start_worker(domain_, log("a"));
  ChildProcess b = start_worker(domain_, log("b"));
  std::optional<Clock::time_point> terminated;
  std::size_t accepted = 0;
  react_ = [&](const DdsEvent& event) {
    if (event.kind == DdsEventKind::result_accepted && ++accepted == 10) {
      kill(pid_of_worker(event.worker_id), SIGTERM);
      terminated = event.time;
    }
  };
  const std::vector<Task> tasks = spread_tasks(config, 80, 0);
  EXPECT_EQ(
      differences(local_results(config, tasks), evaluator.evaluate(tasks, Cancellation::never())),
      "");
  ASSERT_TRUE(terminated.has_value());
  ASSERT_EQ(count_events(events_, DdsEventKind::worker_left), 1u);
  EXPECT_EQ(count_events(events_, DdsEventKind::worker_lost), 0u);
  for (const auto& e : events_) {
    if (e.kind == DdsEventKind::worker_left) {
      EXPECT_LT(std::chrono::duration<double>(e.time - *terminated).count(), 1.0);
    }
  }
}

}  // namespace
}  // namespace evocpg::testing
