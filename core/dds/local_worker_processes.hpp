#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace evocpg::dds {

// Child processes started with `executable arguments...` (evaluator.spawn: local
// `evocpg worker`s), stopped with SIGTERM when this object goes away, so that each leaves
// its run cleanly; one that does not exit within `grace` is killed.
class LocalWorkerProcesses {
 public:
  LocalWorkerProcesses(const std::filesystem::path& executable,
                       const std::vector<std::string>& arguments, int count,
                       std::chrono::milliseconds grace = std::chrono::seconds(5));
  ~LocalWorkerProcesses();
  LocalWorkerProcesses(const LocalWorkerProcesses&) = delete;
  LocalWorkerProcesses& operator=(const LocalWorkerProcesses&) = delete;

  const std::vector<pid_t>& pids() const { return pids_; }

 private:
  std::vector<pid_t> pids_;
  std::chrono::milliseconds grace_;
};

}  // namespace evocpg::dds
