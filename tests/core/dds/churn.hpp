#pragma once

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tests/core/dds/dds_test_support.hpp"

namespace evocpg::testing {

// What a flaky cluster does to its workers: SIGKILLs at random moments, each killed worker
// replaced at once, and SIGSTOPs that freeze one for a while. A seed fixes the whole
// schedule, so a failure can be replayed (EVOCPG_CHURN_SEED).
struct ChurnEvent {
  enum class Kind { kill, stop };
  std::chrono::milliseconds at;  // from the start of the schedule
  Kind kind = Kind::kill;
  std::size_t worker = 0;  // slot in the WorkerPool
};

struct ChurnSchedule {
  unsigned seed = 0;
  std::chrono::milliseconds stop_length{0};  // how long a stopped worker stays stopped
  std::vector<ChurnEvent> events;

  std::chrono::milliseconds length() const;
  // One line per event, after the seed that draws the schedule.
  std::string describe() const;
};

struct ChurnShape {
  std::size_t events = 20;
  std::size_t workers = 3;
  std::chrono::milliseconds min_gap{500};
  std::chrono::milliseconds max_gap{2000};
  std::size_t stops = 1;  // of the events, this many are SIGSTOPs, in the first half
  std::chrono::milliseconds stop_length{5000};
};

// `shape` with its gaps stretched to the pace of the machine it runs on. A kill that catches
// a task under way counts one attempt against it, and evaluator.max_attempts such kills make
// it FAILED, as the failure policy says; a churn run equals the fault-free run only while no
// task is caught that often. The chance that a kill catches a given task under way, its
// `evaluation_time` over the mean time between kills of one worker, is held at
// `max_catch_chance` or below, so it is as small in a sanitizer build (an evaluation an order
// of magnitude slower) or on a loaded machine as the shape has it on an idle one.
ChurnShape paced_to(ChurnShape shape, std::chrono::milliseconds evaluation_time,
                    double max_catch_chance = 1.0 / 60.0);

// How long one evaluation of a DDS run takes, from the time between two of its committed
// generations: `generations_apart` generations of `candidates` evaluations, each spread over
// `workers` one-thread workers. Generation overhead counts as evaluation time, so it errs long.
std::chrono::milliseconds evaluation_time(std::chrono::milliseconds between_generations,
                                          long generations_apart, long candidates,
                                          std::size_t workers);

// The events of `shape`, drawn from `seed`; a stopped worker is never killed while stopped.
ChurnSchedule make_churn_schedule(unsigned seed, const ChurnShape& shape);

// EVOCPG_CHURN_SEED when set, else a fresh random seed.
unsigned churn_seed();

// The local reference of a run under churn: waits until it has committed as many of its
// `generations` as `actual` (a run_history) holds, at most `timeout`, stops it, and compares.
// Empty when every generation of `actual` equals the reference's bit for bit, else the first
// that differs and how.
std::string differences_from_reference(const nlohmann::json& actual, ChildProcess& reference,
                                       const std::filesystem::path& reference_log,
                                       const std::filesystem::path& reference_directory,
                                       long generations, std::chrono::milliseconds timeout);

// An integer from the environment variable `name`, or `fallback` when it is not set.
long environment_integer(const char* name, long fallback);

// `size` `evocpg worker` processes on `domain`, one per slot, logging under `logs`.
class WorkerPool {
 public:
  WorkerPool(int domain, std::filesystem::path logs, std::size_t size);

  // SIGKILL, reap, and start a replacement in the same slot at once.
  void kill_and_replace(std::size_t slot);
  void stop(std::size_t slot);
  void resume(std::size_t slot);
  void resume_all();
  std::size_t size() const { return workers_.size(); }

 private:
  ChildProcess start(std::size_t slot);

  int domain_;
  std::filesystem::path logs_;
  std::vector<std::optional<ChildProcess>> workers_;
  std::vector<bool> stopped_;
  std::size_t started_ = 0;
};

// Plays `schedule` on `pool` from now, until its last event (and the end of the last stop)
// or until `process` exits, whichever is first. Returns how many events were played and,
// when the process exited, its wait status.
struct ChurnPlayed {
  std::size_t events = 0;
  std::optional<int> exit_status;
};
ChurnPlayed play_churn(const ChurnSchedule& schedule, WorkerPool& pool, ChildProcess& process);

}  // namespace evocpg::testing
