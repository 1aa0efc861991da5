#include "tests/core/store/command.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

namespace evocpg::testing {

std::filesystem::path evocpg_executable() {
  return std::filesystem::path(EVOCPG_BINARY_DIR) / "experiments" / "evocpg";
}

Command::Command(const std::vector<std::string>& arguments, const std::filesystem::path& log,
                 const std::vector<std::string>& launcher, const std::filesystem::path& program) {
  std::vector<std::string> argv_text = launcher;
  argv_text.push_back(program.string());
  argv_text.insert(argv_text.end(), arguments.begin(), arguments.end());
  const std::string executable = argv_text.front();
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    dup2(out, STDOUT_FILENO);
    dup2(out, STDERR_FILENO);
    std::vector<char*> argv;
    for (auto& a : argv_text) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(executable.c_str(), argv.data());
    _exit(127);
  }
}

Command::~Command() {
  if (!reaped_) kill_hard();
}

namespace {

// The processes `pid` started (spawned workers run in process groups of their own).
std::vector<pid_t> children_of(pid_t pid) {
  std::vector<pid_t> children;
  const std::filesystem::path tasks = "/proc/" + std::to_string(pid) + "/task";
  std::error_code error;
  for (const auto& task : std::filesystem::directory_iterator(tasks, error)) {
    std::ifstream in(task.path() / "children");
    for (pid_t child = 0; in >> child;) children.push_back(child);
  }
  return children;
}

}  // namespace

void Command::kill_hard() {
  if (reaped_) return;
  // Stopped first, so it cannot start another process between the listing and the kill.
  int status = 0;
  kill(pid_, SIGSTOP);
  waitpid(pid_, &status, WUNTRACED);
  const std::vector<pid_t> children = children_of(pid_);
  kill(pid_, SIGKILL);
  waitpid(pid_, &status, 0);
  reaped_ = true;
  // What the killed master leaves behind would serve the next attempt too; stopping it keeps
  // every attempt's workers its own and leaves nothing running after the test.
  for (const pid_t child : children) kill(child, SIGKILL);
}

int Command::wait() {
  int status = 0;
  waitpid(pid_, &status, 0);
  reaped_ = true;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

int run_evocpg(const std::vector<std::string>& arguments, const std::filesystem::path& log,
               const std::filesystem::path& program) {
  Command command(arguments, log, {}, program);
  return command.wait();
}

std::filesystem::path fresh_test_directory(const std::string& prefix) {
  const std::filesystem::path directory =
      std::filesystem::temp_directory_path() /
      (prefix + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(directory);
  std::filesystem::create_directories(directory);
  return directory;
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

int use_loopback_domain() {
  const std::string uri = "file://" + std::string(EVOCPG_SOURCE_DIR) + "/configs/dds/loopback.xml";
  setenv("CYCLONEDDS_URI", uri.c_str(), 1);
  // Tests that run at once must not share a domain (a worker joins every pool it hears), on
  // this machine whatever build tree they belong to: each holds an exclusive lock on its
  // domain's file until its process ends, crashed or not, and a taken domain is skipped.
  const std::filesystem::path locks = "/tmp/evocpg-test-dds-domains";
  std::filesystem::create_directories(locks);
  std::random_device device;
  const int first = std::uniform_int_distribution<int>(1, 230)(device);
  for (int offset = 0; offset < 230; ++offset) {
    const int domain = 1 + (first - 1 + offset) % 230;
    const std::string lock = (locks / std::to_string(domain)).string();
    const int fd = open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) continue;
    if (flock(fd, LOCK_EX | LOCK_NB) == 0) return domain;  // fd stays open: the lock is held
    close(fd);
  }
  throw std::runtime_error("every DDS domain is taken by a test of this machine");
}

}  // namespace evocpg::testing
