#pragma once

#include <dds/dds.h>

#include <chrono>

#include "core/dist/entity.hpp"

namespace evocpg::dist {

// A Cyclone waitset: blocks the calling thread until an attached condition or entity
// status triggers. Workers and the master wait here rather than in listener callbacks,
// which run on Cyclone's own threads.
class WaitSet {
 public:
  explicit WaitSet(dds_entity_t participant);

  void attach(dds_entity_t entity);
  void detach(dds_entity_t entity);
  // Waits at most `timeout`; returns how many attached entities triggered (0: timed out).
  int wait(std::chrono::nanoseconds timeout);

  dds_entity_t get() const { return waitset_.get(); }

 private:
  Entity waitset_;
};

// A condition another thread sets to wake a waitset (a stop request).
class GuardCondition {
 public:
  explicit GuardCondition(dds_entity_t participant);
  void trigger();
  bool triggered() const;
  dds_entity_t get() const { return condition_.get(); }

 private:
  Entity condition_;
};

}  // namespace evocpg::dist
