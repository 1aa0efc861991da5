#include "core/dds/entity.hpp"

#include <utility>

namespace evocpg::dds {

DdsError::DdsError(const std::string& operation, dds_return_t code)
    : std::runtime_error(operation + ": " + dds_strretcode(code)), code_(code) {}

dds_return_t check(dds_return_t result, const char* operation) {
  if (result < 0) throw DdsError(operation, result);
  return result;
}

Entity::Entity(dds_entity_t handle, const char* operation) : handle_(check(handle, operation)) {}

Entity& Entity::operator=(Entity&& other) noexcept {
  if (this != &other) {
    reset();
    handle_ = other.release();
  }
  return *this;
}

void Entity::reset() {
  // A parent deleted first has already deleted this entity; Cyclone then reports
  // BAD_PARAMETER, which is harmless here.
  if (handle_ > 0) dds_delete(handle_);
  handle_ = 0;
}

dds_entity_t Entity::release() {
  return std::exchange(handle_, 0);
}

}  // namespace evocpg::dds
