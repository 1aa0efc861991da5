#pragma once

#include <dds/dds.h>

#include <chrono>
#include <span>

#include "core/dds/entity.hpp"

namespace evocpg::dds {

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
  // The same, and `triggered` receives those entities (each attached with itself as its
  // dds_attach_t); when more triggered than it has room for, it is filled and the return
  // value says how many there were.
  int wait(std::chrono::nanoseconds timeout, std::span<dds_attach_t> triggered);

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
  void reset();
  dds_entity_t get() const { return condition_.get(); }

 private:
  Entity condition_;
};

}  // namespace evocpg::dds
