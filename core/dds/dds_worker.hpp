#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "core/config/config.hpp"
#include "core/eval/objective.hpp"

namespace evocpg::dds {

// Builds the objective a run's effective config describes. core/dds does not know the
// objectives; the program that runs a worker supplies this (evocpg: make_problem).
using ObjectiveFactory = std::function<std::unique_ptr<Objective>(const config::Config&)>;

struct DdsWorkerOptions {
  int domain = 0;
  std::string dds_config;  // Cyclone XML or file:// URI; empty: CYCLONEDDS_URI
  int slots = 2;           // tasks accepted at once per master, over its runs (2: one prefetched)
  int threads = 1;         // evaluations running at once
  // A security directory (`evocpg security init`): the worker joins only masters of its CA,
  // as its worker/ identity. Empty: DDS Security off.
  std::filesystem::path security;
};

// The `evocpg worker` loop: discovers announced pools and runs, joins every pool of its
// protocol and build and, in it, every run it can compute exactly (config hash reproduced
// from the announced config, an objective it can build), evaluates tasks with evaluate_task
// on `threads` threads and sends the results back. Refusals are logged with their reason.
class DdsWorker {
 public:
  // Announced configs are read against `schema`, the program's, which must outlive this.
  DdsWorker(DdsWorkerOptions options, const config::Schema& schema,
            ObjectiveFactory make_objective);
  ~DdsWorker();
  DdsWorker(const DdsWorker&) = delete;
  DdsWorker& operator=(const DdsWorker&) = delete;

  // Serves runs until request_stop(); then disposes its state in every pool (so masters
  // re-queue its tasks at once) and returns.
  void run();
  // Safe from any thread (e.g. one waiting for SIGINT/SIGTERM).
  void request_stop();

  const std::string& id() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace evocpg::dds
