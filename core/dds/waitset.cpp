#include "core/dds/waitset.hpp"

#include <algorithm>

namespace evocpg::dds {

WaitSet::WaitSet(dds_entity_t participant)
    : waitset_(dds_create_waitset(participant), "dds_create_waitset") {}

void WaitSet::attach(dds_entity_t entity) {
  check(dds_waitset_attach(waitset_.get(), entity, static_cast<dds_attach_t>(entity)),
        "dds_waitset_attach");
}

void WaitSet::detach(dds_entity_t entity) {
  // Deleting an entity detaches it already; detaching it again is not an error for us.
  dds_waitset_detach(waitset_.get(), entity);
}

int WaitSet::wait(std::chrono::nanoseconds timeout) {
  const dds_duration_t relative = std::max<dds_duration_t>(0, timeout.count());
  // Callers handle every source after each wake-up, so which ones triggered is not needed.
  const dds_return_t count = dds_waitset_wait(waitset_.get(), nullptr, 0, relative);
  return check(count, "dds_waitset_wait");
}

int WaitSet::wait(std::chrono::nanoseconds timeout, std::span<dds_attach_t> triggered) {
  const dds_duration_t relative = std::max<dds_duration_t>(0, timeout.count());
  const dds_return_t count =
      dds_waitset_wait(waitset_.get(), triggered.data(), triggered.size(), relative);
  return check(count, "dds_waitset_wait");
}

GuardCondition::GuardCondition(dds_entity_t participant)
    : condition_(dds_create_guardcondition(participant), "dds_create_guardcondition") {}

void GuardCondition::trigger() {
  check(dds_set_guardcondition(condition_.get(), true), "dds_set_guardcondition");
}

void GuardCondition::reset() {
  check(dds_set_guardcondition(condition_.get(), false), "dds_set_guardcondition");
}

bool GuardCondition::triggered() const {
  bool value = false;
  check(dds_read_guardcondition(condition_.get(), &value), "dds_read_guardcondition");
  return value;
}

}  // namespace evocpg::dds
