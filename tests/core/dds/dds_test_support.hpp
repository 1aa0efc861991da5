#pragma once

#include <gtest/gtest.h>
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/dds/dds_event.hpp"
#include "core/eval/evaluator.hpp"
#include "tests/core/store/command.hpp"

namespace evocpg::testing {

// use_loopback_domain(), evocpg_executable() and read_text() are tests/core/store/command.hpp's.

// A test on its own loopback domain, with a log directory named after it that is kept when
// the test fails.
class DdsTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  std::filesystem::path log(const std::string& name) const { return logs_ / (name + ".log"); }

  int domain_ = 0;
  std::filesystem::path logs_;
};

std::filesystem::path crashing_worker_executable();
std::filesystem::path eavesdropper_executable();

// A child process, SIGKILLed and reaped when it goes away unless it was waited for.
class ChildProcess {
 public:
  ChildProcess(const std::filesystem::path& executable, const std::vector<std::string>& arguments,
               const std::filesystem::path& log_file);
  ~ChildProcess();
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&&) = delete;
  ChildProcess(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  void signal(int number) const;
  // Waits for the exit; returns its status as waitpid gives it.
  int wait();
  // The same, but gives up after `timeout` (the process keeps running): nullopt then.
  std::optional<int> wait_for(std::chrono::milliseconds timeout);

 private:
  pid_t pid_ = -1;
};

// `evocpg worker --domain D --slots S [--security DIR]`, logging to `log_file`.
ChildProcess start_worker(int domain, const std::filesystem::path& log_file, int slots = 2,
                          const std::filesystem::path& security = {});
ChildProcess start_crashing_worker(int domain, const std::filesystem::path& log_file,
                                   int slots = 1);
// A worker of the same build whose every evaluation takes `slowness` longer: a slow machine.
ChildProcess start_slow_worker(int domain, const std::filesystem::path& log_file,
                               std::chrono::milliseconds slowness);

// A worker of the same build whose every fitness is one ulp off: a faulty host, or one that
// lies.
ChildProcess start_corrupt_worker(int domain, const std::filesystem::path& log_file);

// The pid in a worker id ("<host>-<pid>-<random>").
pid_t pid_of_worker(const std::string& worker_id);

// Waits until `file` contains `text` or `timeout` passes; true when it does.
bool wait_for_text(const std::filesystem::path& file, const std::string& text,
                   std::chrono::milliseconds timeout);

config::Config paper_f1(const std::vector<std::string>& overrides = {});
config::Config dejong2();

// `count` tasks spread over the config's search space, seeded as the run loop seeds them.
std::vector<Task> spread_tasks(const config::Config& config, std::size_t count,
                               std::uint64_t generation = 0);

// What a LocalEvaluator on one thread returns for `tasks`.
std::vector<TaskResult> local_results(const config::Config& config, const std::vector<Task>& tasks);

// Fitness, status, reason and metrics bit for bit; empty when equal, else what differs.
std::string differences(const std::vector<TaskResult>& expected,
                        const std::vector<TaskResult>& actual);

std::size_t count_events(const std::vector<dds::DdsEvent>& events, dds::DdsEventKind kind);

// The progress line `evocpg run` prints once generation `generation` of a run of
// qea.generations=`of` is committed.
std::string progress_line(std::size_t generation, long of);

// What differs between two generations of run_history, evaluation by evaluation: the full
// JSON of a generation is too long to read in a failure message.
std::string generation_differences(const nlohmann::json& expected, const nlohmann::json& actual);

}  // namespace evocpg::testing
