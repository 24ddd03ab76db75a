#include "comms/joystick.hpp"

#include <SDL.h>

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace aw::comms {
namespace {

// One check for SDL calls that return a negative code on failure.
void check(int rc, const char* call) {
  if (rc < 0) throw std::runtime_error(std::string(call) + ": " + SDL_GetError());
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace

SdlJoystickSubsystem::SdlJoystickSubsystem() {
  // Hints only take effect when set before the subsystem starts.
  SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");
  SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
  check(SDL_InitSubSystem(SDL_INIT_JOYSTICK), "SDL_InitSubSystem(SDL_INIT_JOYSTICK)");
}

SdlJoystickSubsystem::SdlJoystickSubsystem(SdlJoystickSubsystem&& other) noexcept
    : active_(std::exchange(other.active_, false)) {}

SdlJoystickSubsystem::~SdlJoystickSubsystem() {
  if (active_) SDL_QuitSubSystem(SDL_INIT_JOYSTICK);
}

void Joystick::CloseJoystick::operator()(SDL_Joystick* j) const {
  SDL_JoystickClose(j);
}

Joystick::Joystick(std::string name_contains) : name_contains_(lower(std::move(name_contains))) {
  open_first_match();
}

bool Joystick::matches(int device_index) const {
  const char* name = SDL_JoystickNameForIndex(device_index);
  return lower(name != nullptr ? name : "").find(name_contains_) != std::string::npos;
}

void Joystick::open_first_match() {
  const int count = SDL_NumJoysticks();
  for (int i = 0; i < count && !device_; ++i) {
    if (!matches(i)) continue;
    device_.reset(SDL_JoystickOpen(i));
    if (!device_) continue;  // vanished between listing and opening, or busy
    instance_id_ = SDL_JoystickInstanceID(device_.get());
    const char* name = SDL_JoystickName(device_.get());
    device_name_ = name != nullptr ? name : "";
    ++counters_.opened;
  }
}

const JoystickSnapshot& Joystick::poll() {
  SDL_PumpEvents();
  SDL_Event e;
  bool removed = false;
  bool added = false;
  while (SDL_PeepEvents(&e, 1, SDL_GETEVENT, SDL_JOYDEVICEADDED, SDL_JOYDEVICEREMOVED) > 0) {
    if (e.type == SDL_JOYDEVICEADDED) added = true;
    // For a removal, `which` is the instance id of the device that went away.
    if (e.type == SDL_JOYDEVICEREMOVED && device_ && e.jdevice.which == instance_id_) {
      removed = true;
    }
  }
  // Axis and button events are not used (the state is read directly): keep the queue empty.
  SDL_FlushEvents(SDL_JOYAXISMOTION, SDL_JOYBUTTONUP);
  SDL_FlushEvents(SDL_JOYBATTERYUPDATED, SDL_JOYBATTERYUPDATED);

  if (removed || (device_ && !SDL_JoystickGetAttached(device_.get()))) {
    device_.reset();
    instance_id_ = -1;
    device_name_.clear();
    ++counters_.unplugged;
  }
  if (!device_ && (added || removed)) open_first_match();

  snapshot_.connected = device_ != nullptr;
  if (!device_) {
    snapshot_.axes.clear();
    snapshot_.buttons.clear();
    return snapshot_;
  }
  const int axes = std::clamp(SDL_JoystickNumAxes(device_.get()), 0, max_axes);
  const int buttons = std::clamp(SDL_JoystickNumButtons(device_.get()), 0, max_buttons);
  snapshot_.axes.resize(static_cast<std::size_t>(axes));
  snapshot_.buttons.resize(static_cast<std::size_t>(buttons));
  for (int i = 0; i < axes; ++i) {
    snapshot_.axes[static_cast<std::size_t>(i)] = SDL_JoystickGetAxis(device_.get(), i);
  }
  for (int i = 0; i < buttons; ++i) {
    snapshot_.buttons[static_cast<std::size_t>(i)] = SDL_JoystickGetButton(device_.get(), i) != 0;
  }
  return snapshot_;
}

}  // namespace aw::comms
