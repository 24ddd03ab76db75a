// The pilot's joystick through SDL2's joystick subsystem (SDL_INIT_JOYSTICK only: no
// window, no video driver, so it runs headless). Background events are allowed
// (SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS), because AeroWorks has no window to focus,
// and SDL installs no signal handlers (SDL_HINT_NO_SIGNAL_HANDLERS): the program's own
// SIGINT handling stays in charge.
//
// Hot-plug: the first device whose name contains the mapping's device_name_contains is
// opened, at start or when it is plugged in later; when it is unplugged, the next
// matching device present is opened, or none. poll() turns the device into a
// JoystickSnapshot each frame, and map_controls (comms/input_mapping.hpp) turns that into
// PilotCommands.
#pragma once

#include <SDL_joystick.h>

#include <cstdint>
#include <memory>
#include <string>

#include "comms/input_mapping.hpp"

namespace aw::comms {

// SDL's joystick subsystem, initialised for the object's lifetime (SDL counts users).
class SdlJoystickSubsystem {
 public:
  // Throws std::runtime_error naming the SDL call and SDL's error text.
  SdlJoystickSubsystem();
  ~SdlJoystickSubsystem();
  SdlJoystickSubsystem(SdlJoystickSubsystem&& other) noexcept;
  SdlJoystickSubsystem& operator=(SdlJoystickSubsystem&&) = delete;
  SdlJoystickSubsystem(const SdlJoystickSubsystem&) = delete;
  SdlJoystickSubsystem& operator=(const SdlJoystickSubsystem&) = delete;

 private:
  bool active_ = true;
};

struct JoystickCounters {
  std::uint64_t opened = 0;     // devices taken into use
  std::uint64_t unplugged = 0;  // the device in use went away
};

class Joystick {
 public:
  // Starts SDL's joystick subsystem and opens a matching device if one is present.
  explicit Joystick(std::string name_contains = "");

  // Handles plug and unplug events, then reads the device in use. Call once per frame.
  const JoystickSnapshot& poll();

  bool connected() const { return device_ != nullptr; }
  const std::string& device_name() const { return device_name_; }
  const JoystickCounters& counters() const { return counters_; }

 private:
  struct CloseJoystick {
    void operator()(SDL_Joystick* j) const;
  };

  void open_first_match();
  bool matches(int device_index) const;

  SdlJoystickSubsystem sdl_;
  std::string name_contains_;
  std::unique_ptr<SDL_Joystick, CloseJoystick> device_;
  std::int32_t instance_id_ = -1;
  std::string device_name_;
  JoystickSnapshot snapshot_;
  JoystickCounters counters_;
};

}  // namespace aw::comms
