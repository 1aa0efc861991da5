#pragma once

#include <dds/dds.h>

#include <stdexcept>
#include <string>

namespace evocpg::dds {

// A Cyclone DDS call that failed: the operation and Cyclone's own text for the code.
class DdsError : public std::runtime_error {
 public:
  DdsError(const std::string& operation, dds_return_t code);
  dds_return_t code() const { return code_; }

 private:
  dds_return_t code_;
};

// Throws DdsError for a negative return code (Cyclone's convention for failure); returns the
// value otherwise, so it wraps both entity creation and plain calls.
dds_return_t check(dds_return_t result, const char* operation);

// Owns one DDS entity (participant, topic, publisher, reader, writer, condition, waitset):
// deleting it deletes its children too, which is what Cyclone's entity tree promises.
class Entity {
 public:
  Entity() = default;
  // Takes ownership of the result of a dds_create_* call; throws DdsError when it failed.
  Entity(dds_entity_t handle, const char* operation);
  ~Entity() { reset(); }

  Entity(Entity&& other) noexcept : handle_(other.release()) {}
  Entity& operator=(Entity&& other) noexcept;
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;

  dds_entity_t get() const { return handle_; }
  explicit operator bool() const { return handle_ > 0; }
  void reset();
  dds_entity_t release();

 private:
  dds_entity_t handle_ = 0;
};

}  // namespace evocpg::dds
