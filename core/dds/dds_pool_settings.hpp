#pragma once

#include <filesystem>
#include <string>

namespace evocpg::dds {

// How a master's DDS pool finds, trusts and supervises its workers: plain data, the
// evaluator.* keys bound to it (run/evaluator_settings.cpp) and its initialisers their
// defaults. It needs no Cyclone, so a build without DDS still reads those keys.
struct DdsPoolSettings {
  int domain = 0;
  std::string dds_config;  // Cyclone XML or file:// URI; empty: CYCLONEDDS_URI
  // A security directory (`evocpg security init`): only workers of its CA are heard, as its
  // master/ identity. Empty: DDS Security off.
  std::filesystem::path security;
  int min_workers = 1;  // the first batch waits until this many workers have joined
  // The first batch fails, saying what to check (discovery_failure_message), when no worker
  // has joined the run this long after it began; 0 waits for ever.
  double discovery_timeout_s = 30.0;
  double lease_s = 1.0;  // liveliness lease workers offer: how soon a crash is noticed
  int max_attempts = 3;  // distinct workers that started a task may lose it before it is FAILED
  // A worker holding tasks that returns nothing for max(timeout_min_s, timeout_factor x the
  // longest evaluation seen so far) is taken as hung; before any evaluation has been seen the
  // limit is initial_timeout_s.
  double timeout_factor = 10.0;
  double timeout_min_s = 2.0;
  double initial_timeout_s = 60.0;
  // Backup tasks (SchedulerPolicy): once nothing is queued, idle workers get second copies
  // of tasks expected to finish sooner there, or running longer than backup_after x the
  // batch's median evaluation (and two leases); the first result wins.
  bool backups = true;
  double backup_after = 2.0;
  // Results verified by a second computation (TaskScheduler::start_batch): the fraction of
  // the tasks chosen (chosen_for_verification).
  double verify = 0.0;
};

}  // namespace evocpg::dds
