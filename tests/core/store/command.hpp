#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace evocpg::testing {

std::filesystem::path evocpg_executable();

// `evocpg ARGS` as a child process, output appended to `log`; killed if still running when
// this goes away. A `launcher` (a program and its arguments, e.g. setpriv) runs evocpg;
// `program` replaces evocpg (another build of it, such as an example's).
class Command {
 public:
  Command(const std::vector<std::string>& arguments, const std::filesystem::path& log,
          const std::vector<std::string>& launcher = {},
          const std::filesystem::path& program = evocpg_executable());
  ~Command();
  Command(const Command&) = delete;
  Command& operator=(const Command&) = delete;

  pid_t pid() const { return pid_; }
  // SIGKILL to evocpg, as a crash would; then to the processes it had started.
  void kill_hard();
  // Waits for the exit; the exit status, or -1 when it did not exit normally.
  int wait();

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
};

// Runs `evocpg ARGS` (or `program ARGS`) to completion; its exit status.
int run_evocpg(const std::vector<std::string>& arguments, const std::filesystem::path& log,
               const std::filesystem::path& program = evocpg_executable());

std::string read_text(const std::filesystem::path& file);

// `prefix`-<the running test's name> under the temporary directory, made empty: a test's own
// scratch directory, which concurrent tests never share.
std::filesystem::path fresh_test_directory(const std::string& prefix);

// Points Cyclone at configs/dds/loopback.xml for every child and returns a domain that no
// other test process of this machine holds (held until this process ends), so tests that run
// at once never hear each other.
int use_loopback_domain();

}  // namespace evocpg::testing
