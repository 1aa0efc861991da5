#pragma once

#include <dds/dds.h>

#include <chrono>
#include <string>

namespace evocpg::dds {

// Owns a dds_qos_t. Setters return *this so a policy reads as one expression; Cyclone's
// defaults bite (a reader is BEST_EFFORT, KEEP_LAST 1), so every policy we rely on is set.
class Qos {
 public:
  Qos();
  ~Qos();
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;

  Qos& reliable(std::chrono::milliseconds max_blocking = std::chrono::seconds(1));
  Qos& keep_all();
  Qos& keep_last(int depth);
  Qos& transient_local();
  Qos& liveliness_lease(std::chrono::nanoseconds lease);
  // A writer that goes away without disposing leaves its instances "no writers", not
  // "disposed", so a reader can tell a crash from a clean exit.
  Qos& no_autodispose();
  Qos& partition(const std::string& name);

  const dds_qos_t* get() const { return qos_; }

 private:
  dds_qos_t* qos_;
};

}  // namespace evocpg::dds
