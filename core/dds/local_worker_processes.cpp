#include "core/dds/local_worker_processes.hpp"

#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace evocpg::dds {

namespace {

// Waits for `pid` to exit until `deadline` (a pidfd becomes readable when its process
// exits); true when it has exited and been reaped.
bool reap_before(pid_t pid, std::chrono::steady_clock::time_point deadline) {
  // Through syscall(): Debian 12's <sys/pidfd.h> declares pidfd_open without C linkage.
  const int descriptor = static_cast<int>(syscall(SYS_pidfd_open, pid, 0));
  if (descriptor >= 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    pollfd exited{descriptor, POLLIN, 0};
    poll(&exited, 1, static_cast<int>(std::max<long long>(0, left.count())));
    close(descriptor);
  }
  return waitpid(pid, nullptr, WNOHANG) != 0;
}

void stop(const std::vector<pid_t>& pids, std::chrono::milliseconds grace) {
  for (const pid_t pid : pids) kill(pid, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + grace;
  for (const pid_t pid : pids) {
    if (!reap_before(pid, deadline)) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
  }
}

}  // namespace

LocalWorkerProcesses::LocalWorkerProcesses(const std::filesystem::path& executable,
                                           const std::vector<std::string>& arguments, int count,
                                           std::chrono::milliseconds grace)
    : grace_(grace) {
  std::vector<std::string> words{executable.string()};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  // Each child gets its own process group, so a Ctrl-C meant for the master (which then
  // finishes its generation) does not also take the workers that generation needs.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  for (int i = 0; i < count; ++i) {
    pid_t pid = 0;
    const int error = posix_spawn(&pid, argv[0], nullptr, &attributes, argv.data(), environ);
    if (error != 0) {
      posix_spawnattr_destroy(&attributes);
      stop(pids_, grace_);
      throw std::runtime_error("cannot start " + executable.string() + ": " + std::strerror(error));
    }
    pids_.push_back(pid);
  }
  posix_spawnattr_destroy(&attributes);
}

LocalWorkerProcesses::~LocalWorkerProcesses() {
  stop(pids_, grace_);
}

}  // namespace evocpg::dds
