#include "tests/core/dds/dds_test_support.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "core/eval/local_evaluator.hpp"
#include "core/eval/seeding.hpp"
#include "objectives/problem.hpp"
#include "run/evocpg_schema.hpp"

extern char** environ;

namespace evocpg::testing {

std::filesystem::path crashing_worker_executable() {
  return std::filesystem::path(EVOCPG_BINARY_DIR) / "tests" / "core" / "dds" /
         "dds_crashing_worker";
}

std::filesystem::path eavesdropper_executable() {
  return std::filesystem::path(EVOCPG_BINARY_DIR) / "tests" / "core" / "dds" / "dds_eavesdropper";
}

ChildProcess::ChildProcess(const std::filesystem::path& executable,
                           const std::vector<std::string>& arguments,
                           const std::filesystem::path& log_file) {
  std::vector<std::string> words{executable.string()};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND,
                                   0644);
  posix_spawn_file_actions_adddup2(&actions, 2, 1);
  const int error = posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) throw std::runtime_error("cannot start " + words[0] + ": " + strerror(error));
}

ChildProcess::~ChildProcess() {
  if (pid_ <= 0) return;
  kill(pid_, SIGCONT);
  kill(pid_, SIGKILL);
  waitpid(pid_, nullptr, 0);
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept : pid_(other.pid_) {
  other.pid_ = -1;
}

void ChildProcess::signal(int number) const {
  kill(pid_, number);
}

int ChildProcess::wait() {
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
  return status;
}

std::optional<int> ChildProcess::wait_for(std::chrono::milliseconds timeout) {
  // A pidfd becomes readable when its process exits. Through syscall(): Debian 12's
  // <sys/pidfd.h> declares pidfd_open without C linkage.
  const int descriptor = static_cast<int>(syscall(SYS_pidfd_open, pid_, 0));
  if (descriptor < 0) throw std::runtime_error(std::string("pidfd_open: ") + strerror(errno));
  pollfd exited{descriptor, POLLIN, 0};
  const int ready = poll(&exited, 1, static_cast<int>(timeout.count()));
  close(descriptor);
  if (ready <= 0) return std::nullopt;
  return wait();
}

ChildProcess start_worker(int domain, const std::filesystem::path& log_file, int slots,
                          const std::filesystem::path& security) {
  std::vector<std::string> arguments{"worker", "--domain", std::to_string(domain), "--slots",
                                     std::to_string(slots)};
  if (!security.empty()) arguments.insert(arguments.end(), {"--security", security.string()});
  return ChildProcess(evocpg_executable(), arguments, log_file);
}

ChildProcess start_crashing_worker(int domain, const std::filesystem::path& log_file, int slots) {
  return ChildProcess(crashing_worker_executable(),
                      {"--domain", std::to_string(domain), "--slots", std::to_string(slots)},
                      log_file);
}

ChildProcess start_slow_worker(int domain, const std::filesystem::path& log_file,
                               std::chrono::milliseconds slowness) {
  return ChildProcess(
      crashing_worker_executable(),
      {"--domain", std::to_string(domain), "--slow-ms", std::to_string(slowness.count())},
      log_file);
}

ChildProcess start_corrupt_worker(int domain, const std::filesystem::path& log_file) {
  return ChildProcess(crashing_worker_executable(),
                      {"--domain", std::to_string(domain), "--corrupt", "1"}, log_file);
}

pid_t pid_of_worker(const std::string& worker_id) {
  const auto last = worker_id.rfind('-');
  const auto before = worker_id.rfind('-', last - 1);
  return static_cast<pid_t>(std::stol(worker_id.substr(before + 1, last - before - 1)));
}

bool wait_for_text(const std::filesystem::path& file, const std::string& text,
                   std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (read_text(file).find(text) != std::string::npos) return true;
    if (std::chrono::steady_clock::now() > deadline) return false;
    // A log file offers nothing to wait on; re-reading it every few ms bounds the wait.
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

config::Config paper_f1(const std::vector<std::string>& overrides) {
  return config::Config::load(std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/f1.yaml", overrides,
                              evocpg::evocpg_schema());
}

config::Config dejong2() {
  return config::Config::load(std::string(EVOCPG_SOURCE_DIR) + "/configs/benchmarks/dejong_f2.yaml",
                              {}, evocpg::evocpg_schema());
}

std::vector<Task> spread_tasks(const config::Config& config, std::size_t count,
                               std::uint64_t generation) {
  const Problem problem = make_problem(config);
  const auto run_seed = static_cast<std::uint64_t>(config.integer("seed"));
  std::vector<Task> tasks(count);
  for (std::size_t i = 0; i < count; ++i) {
    tasks[i].index = i;
    for (const auto& parameter : problem.space.parameters) {
      // A low-discrepancy walk through each parameter's range, distinct per parameter.
      const double offset = static_cast<double>(tasks[i].values.size()) * 0.381966;
      double fraction = static_cast<double>(i) * 0.618034 + offset;
      fraction -= static_cast<double>(static_cast<long>(fraction));
      tasks[i].values.push_back(parameter.min + fraction * (parameter.max - parameter.min));
    }
    tasks[i].seed = derive_seed(run_seed, generation, i);
  }
  return tasks;
}

std::vector<TaskResult> local_results(const config::Config& config,
                                      const std::vector<Task>& tasks) {
  const Problem problem = make_problem(config);
  LocalEvaluator local(*problem.objective, 1);
  return local.evaluate(tasks, Cancellation::never());
}

std::string differences(const std::vector<TaskResult>& expected,
                        const std::vector<TaskResult>& actual) {
  std::ostringstream out;
  if (expected.size() != actual.size()) {
    out << expected.size() << " results expected, " << actual.size() << " returned";
    return out.str();
  }
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const Evaluation& e = expected[i].evaluation;
    const Evaluation& a = actual[i].evaluation;
    if (std::memcmp(&e.fitness, &a.fitness, sizeof(double)) != 0 || e.status != a.status ||
        e.reason != a.reason || e.metrics != a.metrics) {
      out.precision(17);
      out << "task " << i << ": expected " << e.fitness << " (" << to_string(e.status) << "), got "
          << a.fitness << " (" << to_string(a.status) << ", '" << a.reason << "', from "
          << actual[i].worker << ")\n";
    }
  }
  return out.str();
}

std::size_t count_events(const std::vector<dds::DdsEvent>& events, dds::DdsEventKind kind) {
  std::size_t n = 0;
  for (const auto& event : events) n += event.kind == kind ? 1 : 0;
  return n;
}

std::string progress_line(std::size_t generation, long of) {
  char line[64];
  // Counted as every count of generations is: generation 0 included.
  std::snprintf(line, sizeof line, "gen %4zu/%ld ", generation + 1, of + 1);
  return line;
}

std::string generation_differences(const nlohmann::json& expected, const nlohmann::json& actual) {
  std::string out;
  const auto& want = expected["evaluations"];
  const auto& got = actual["evaluations"];
  for (std::size_t i = 0; i < std::max(want.size(), got.size()); ++i) {
    if (i < want.size() && i < got.size() && want[i] == got[i]) continue;
    out +=
        "  candidate " + std::to_string(i) + ": expected " +
        (i < want.size() ? want[i]["status"].dump() + " " + want[i]["fitness"].dump() : "nothing") +
        ", got " +
        (i < got.size() ? got[i]["status"].dump() + " " + got[i]["fitness"].dump() + " " +
                              got[i]["reason"].dump()
                        : "nothing") +
        "\n";
  }
  if (out.empty()) out = "  the evaluations are equal; the optimiser's state differs\n";
  return out;
}

void DdsTest::SetUp() {
  domain_ = use_loopback_domain();
  logs_ = std::filesystem::temp_directory_path() /
          std::string("evocpg-dds-")
              .append(::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(logs_);
  std::filesystem::create_directories(logs_);
}

void DdsTest::TearDown() {
  if (!HasFailure()) std::filesystem::remove_all(logs_);
}

}  // namespace evocpg::testing
