// One owned Cyclone DDS entity handle (participant, topic, writer, reader, waitset,
// condition). Move-only; dds_delete() on destruction. Deleting a participant deletes its
// children, so a child whose parent went first is already gone: that result is ignored.
#pragma once

#include <dds/dds.h>

#include <utility>

namespace aw::comms::dds {

class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept {
    if (this != &other) {
      reset();
      handle_ = std::exchange(other.handle_, 0);
    }
    return *this;
  }
  ~Entity() { reset(); }

  dds_entity_t get() const { return handle_; }
  explicit operator bool() const { return handle_ > 0; }

  void reset() {
    if (handle_ > 0) (void)dds_delete(handle_);
    handle_ = 0;
  }

 private:
  dds_entity_t handle_ = 0;
};

}  // namespace aw::comms::dds
