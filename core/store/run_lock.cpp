#include "core/store/run_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <utility>

#include "core/store/bad_store_error.hpp"

namespace evocpg::store {

namespace {

std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "an unknown host";
  return name;
}

std::string contents(int descriptor) {
  std::string text(512, '\0');
  const ssize_t read = pread(descriptor, text.data(), text.size(), 0);
  text.resize(read > 0 ? static_cast<std::size_t>(read) : 0);
  return text;
}

// "pid N on HOST" from the holder's "N HOST\n". The holder writes it just after taking the
// lock, so a refusal that comes in between waits for that write, briefly.
std::string holder_of(int descriptor) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  std::string text = contents(descriptor);
  while (text.find('\n') == std::string::npos && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    text = contents(descriptor);
  }
  const std::size_t space = text.find(' ');
  const std::size_t end = text.find('\n');
  if (space == std::string::npos || end == std::string::npos || end < space) {
    return "another process";
  }
  return "pid " + text.substr(0, space) + " on " + text.substr(space + 1, end - space - 1);
}

[[noreturn]] void fail(const std::filesystem::path& file, const char* what) {
  throw BadStoreError(file.string() + ": cannot " + what + ": " + std::strerror(errno));
}

}  // namespace

std::filesystem::path RunLock::file(const std::filesystem::path& directory) {
  return directory / "writer.lock";
}

bool RunLock::held(const std::filesystem::path& directory) {
  const std::filesystem::path path = file(directory);
  struct stat lock_file {};
  if (::stat(path.c_str(), &lock_file) != 0) return false;
  std::ifstream locks("/proc/locks");
  if (!locks) {
    // Without the kernel's table, a shared lock taken and released at once: a writer starting
    // in that instant would be refused, so this is only the last resort.
    const int descriptor = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (descriptor < 0) return false;
    const bool taken = flock(descriptor, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
    ::close(descriptor);
    return taken;
  }
  // The holder's pid, as it wrote it: on a stacked file system (overlayfs) the table names
  // the device underneath, so an entry of this inode is taken as this file's when either
  // its device or its pid matches.
  std::string holder_pid;
  if (std::ifstream text(path); text) text >> holder_pid;
  std::string line;
  while (std::getline(locks, line)) {
    // "1: FLOCK  ADVISORY  WRITE 1234 fe:00:5408778 0 EOF"; a waiter's line has "->" first.
    std::istringstream fields(line);
    std::string number, kind, mode, access, pid, where;
    fields >> number >> kind;
    if (kind != "FLOCK") continue;
    fields >> mode >> access >> pid >> where;
    unsigned major_number = 0, minor_number = 0;
    unsigned long long inode = 0;
    if (std::sscanf(where.c_str(), "%x:%x:%llu", &major_number, &minor_number, &inode) != 3) {
      continue;
    }
    if (inode != lock_file.st_ino) continue;
    const bool same_device =
        major_number == major(lock_file.st_dev) && minor_number == minor(lock_file.st_dev);
    if (same_device || pid == holder_pid) return true;
  }
  return false;
}

RunLock::RunLock(const std::filesystem::path& directory) {
  if (!std::filesystem::is_directory(directory)) {
    throw BadStoreError(directory.string() + ": no run here (no such directory)");
  }
  const std::filesystem::path path = file(directory);
  // Close-on-exec: spawned workers must not inherit the lock, or it would outlive this
  // process.
  descriptor_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (descriptor_ < 0) fail(path, "open the lock file");
  if (flock(descriptor_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    if (error != EWOULDBLOCK) {
      ::close(descriptor_);
      errno = error;
      fail(path, "lock");
    }
    const std::string holder = holder_of(descriptor_);
    ::close(descriptor_);
    throw BadStoreError(directory.string() + " is being written by " + holder +
                        "; wait until it ends, or stop it");
  }
  const std::string text = std::to_string(getpid()) + " " + host_name() + "\n";
  if (ftruncate(descriptor_, 0) != 0 ||
      pwrite(descriptor_, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size())) {
    const int error = errno;
    ::close(descriptor_);
    errno = error;
    fail(path, "write the lock file");
  }
}

RunLock::~RunLock() {
  // Closing releases the lock. The file stays: a process that opened it just before a removal
  // could then lock the removed file while a third locks a new one, two writers at once.
  if (descriptor_ >= 0) ::close(descriptor_);
}

RunLock::RunLock(RunLock&& other) noexcept : descriptor_(std::exchange(other.descriptor_, -1)) {}

RunLock& RunLock::operator=(RunLock&& other) noexcept {
  if (this != &other) {
    if (descriptor_ >= 0) ::close(descriptor_);
    descriptor_ = std::exchange(other.descriptor_, -1);
  }
  return *this;
}

}  // namespace evocpg::store
