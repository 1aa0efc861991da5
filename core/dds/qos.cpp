#include "core/dds/qos.hpp"

#include <new>

namespace evocpg::dds {

Qos::Qos() : qos_(dds_create_qos()) {
  if (!qos_) throw std::bad_alloc();
}

Qos::~Qos() {
  dds_delete_qos(qos_);
}

Qos& Qos::reliable(std::chrono::milliseconds max_blocking) {
  dds_qset_reliability(qos_, DDS_RELIABILITY_RELIABLE, DDS_MSECS(max_blocking.count()));
  return *this;
}

Qos& Qos::keep_all() {
  dds_qset_history(qos_, DDS_HISTORY_KEEP_ALL, 0);
  return *this;
}

Qos& Qos::keep_last(int depth) {
  dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, depth);
  return *this;
}

Qos& Qos::transient_local() {
  dds_qset_durability(qos_, DDS_DURABILITY_TRANSIENT_LOCAL);
  return *this;
}

Qos& Qos::liveliness_lease(std::chrono::nanoseconds lease) {
  dds_qset_liveliness(qos_, DDS_LIVELINESS_AUTOMATIC, lease.count());
  return *this;
}

Qos& Qos::no_autodispose() {
  dds_qset_writer_data_lifecycle(qos_, false);
  return *this;
}

Qos& Qos::partition(const std::string& name) {
  dds_qset_partition1(qos_, name.c_str());
  return *this;
}

}  // namespace evocpg::dds
