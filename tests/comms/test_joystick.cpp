#include <doctest/doctest.h>

#include <SDL.h>

#include <cmath>
#include <limits>
#include <string>

#include "comms/input_mapping.hpp"
#include "comms/joystick.hpp"

using aw::comms::AxisShape;
using aw::comms::InputMapping;
using aw::comms::Joystick;
using aw::comms::JoystickSnapshot;
using aw::comms::MappingMemory;
using aw::comms::PilotCommands;
using aw::comms::shape_bipolar;
using aw::comms::shape_unipolar;

namespace {

// A joystick SDL simulates in software (SDL_JoystickAttachVirtual): the test moves its
// axes and buttons, the Joystick under test sees a device like any USB stick.
class VirtualStick {
 public:
  VirtualStick(int axes, int buttons) {
    const int index = SDL_JoystickAttachVirtual(SDL_JOYSTICK_TYPE_GAMECONTROLLER, axes, buttons, 0);
    REQUIRE_MESSAGE(index >= 0, SDL_GetError());
    handle_ = SDL_JoystickOpen(index);
    REQUIRE_MESSAGE(handle_ != nullptr, SDL_GetError());
    instance_ = SDL_JoystickInstanceID(handle_);
  }
  ~VirtualStick() { unplug(); }
  VirtualStick(const VirtualStick&) = delete;
  VirtualStick& operator=(const VirtualStick&) = delete;

  void axis(int i, Sint16 value) { REQUIRE(SDL_JoystickSetVirtualAxis(handle_, i, value) == 0); }
  void button(int i, bool down) {
    REQUIRE(SDL_JoystickSetVirtualButton(handle_, i, down ? 1 : 0) == 0);
  }
  void unplug() {
    if (handle_ == nullptr) return;
    SDL_JoystickClose(handle_);
    handle_ = nullptr;
    for (int i = 0; i < SDL_NumJoysticks(); ++i) {
      if (SDL_JoystickGetDeviceInstanceID(i) == instance_) SDL_JoystickDetachVirtual(i);
    }
  }

 private:
  SDL_Joystick* handle_ = nullptr;
  SDL_JoystickID instance_ = -1;
};

InputMapping test_mapping() {
  return aw::comms::read_input_mapping(aw::YamlMap::load_string(R"(
axes:
  elevator: {axis: 1, invert: true, dead_zone: 0.1, expo: 0.5}
  aileron:  {axis: 0, dead_zone: 0.0, expo: 0.0}
  rudder:   {axis: 3, invert: true}
  throttle: {axis: 2, invert: true}
buttons:
  brakes: 0
  flaps_up: 4
  flaps_down: 5
  pause: 7
flaps:
  detents_deg: [0, 10, 20]
)",
                                                                "test.yaml"));
}

// The header's equations, written out for one magnitude: dead zone d, then expo e.
double expected_shape(double magnitude, double d, double e) {
  if (magnitude <= d) return 0.0;
  const double y = (magnitude - d) / (1.0 - d);
  return (1.0 - e) * y + e * y * y * y;
}

std::string error_of(const std::string& yaml) {
  try {
    aw::comms::read_input_mapping(aw::YamlMap::load_string(yaml, "bad.yaml"));
  } catch (const aw::YamlError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("axis shaping: dead zone and expo give the closed-form values") {
  const AxisShape s{false, 0.1, 0.5};
  // x = 0.55: past the zone y = 0.45 / 0.9 = 0.5; expo 0.5: 0.5 * 0.5 + 0.5 * 0.125.
  CHECK(shape_bipolar(0.55, s) == doctest::Approx(0.3125).epsilon(1e-15));
  CHECK(shape_bipolar(-0.55, s) == doctest::Approx(-0.3125).epsilon(1e-15));
  CHECK(shape_bipolar(0.1, s) == 0.0);  // edge of the zone
  CHECK(shape_bipolar(-0.05, s) == 0.0);
  CHECK(shape_bipolar(1.0, s) == 1.0);  // full travel still reaches full command
  CHECK(shape_bipolar(-1.0, s) == -1.0);
  CHECK(shape_bipolar(3.0, s) == 1.0);  // beyond travel is clamped
  // Inversion mirrors the curve.
  const AxisShape inverted{true, 0.1, 0.5};
  CHECK(shape_bipolar(0.55, inverted) == doctest::Approx(-0.3125).epsilon(1e-15));
  // Expo 1 is the pure cubic; expo 0 without dead zone is the identity.
  CHECK(shape_bipolar(0.5, AxisShape{false, 0.0, 1.0}) == 0.125);
  CHECK(shape_bipolar(0.3, AxisShape{}) == 0.3);
}

TEST_CASE("axis shaping is odd, monotonic and continuous at the dead-zone edge") {
  const AxisShape s{false, 0.08, 0.3};
  double previous = -1.0;
  for (int i = -1000; i <= 1000; ++i) {
    const double x = i / 1000.0;
    const double out = shape_bipolar(x, s);
    CHECK(out == doctest::Approx(-shape_bipolar(-x, s)).epsilon(1e-15));
    CHECK(out >= previous);
    CHECK(std::abs(out) <= 1.0);
    previous = out;
  }
  CHECK(shape_bipolar(0.08 + 1e-9, s) < 1e-8);
}

TEST_CASE("unipolar axes: a lever from -1..1 becomes 0..1, dead zone at the bottom") {
  const AxisShape s{false, 0.1, 0.0};
  CHECK(shape_unipolar(-1.0, s) == 0.0);
  CHECK(shape_unipolar(1.0, s) == 1.0);
  // x = 0 is u = 0.5: (0.5 - 0.1) / 0.9 = 4/9.
  CHECK(shape_unipolar(0.0, s) == doctest::Approx(4.0 / 9.0).epsilon(1e-15));
  CHECK(shape_unipolar(-0.85, s) == 0.0);                         // u = 0.075, inside the zone
  CHECK(shape_unipolar(-1.0, AxisShape{true, 0.0, 0.0}) == 1.0);  // inverted lever
}

TEST_CASE("a NaN or infinite reading gives a neutral command, never NaN") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(shape_bipolar(nan, AxisShape{}) == 0.0);
  CHECK(shape_unipolar(nan, AxisShape{}) == 0.0);
  CHECK(shape_bipolar(std::numeric_limits<double>::infinity(), AxisShape{}) == 0.0);
}

TEST_CASE("raw SDL readings normalise to -1..1") {
  CHECK(aw::comms::normalised_axis(32767) == 1.0);
  CHECK(aw::comms::normalised_axis(-32768) == -1.0);  // one count more than +full: clamped
  CHECK(aw::comms::normalised_axis(0) == 0.0);
  CHECK(aw::comms::normalised_axis(-32767) == -1.0);
}

TEST_CASE("buttons act on the press: flaps step through detents, pause fires once") {
  const InputMapping m = test_mapping();
  MappingMemory memory;
  JoystickSnapshot snap{true, std::vector<std::int16_t>(4, 0), std::vector<bool>(8, false)};
  auto press = [&](int b, bool down) {
    snap.buttons[static_cast<std::size_t>(b)] = down;
    return aw::comms::map_controls(m, snap, memory);
  };
  CHECK(press(5, true).flaps_deg == 10.0);
  CHECK(press(5, true).flaps_deg == 10.0);  // held: no further step
  press(5, false);
  press(5, true);
  press(5, false);
  press(5, true);  // a third press at the last detent stays there
  CHECK(press(5, false).flaps_deg == 20.0);
  CHECK(press(4, true).flaps_deg == 10.0);

  CHECK(press(7, true).pause_pressed);
  CHECK_FALSE(press(7, true).pause_pressed);
  CHECK_FALSE(press(7, false).pause_pressed);
  CHECK(press(7, true).pause_pressed);

  CHECK(press(0, true).brakes == 1.0);
  CHECK(press(0, false).brakes == 0.0);
}

TEST_CASE("the shipped mapping loads and every axis has a sane shape") {
  const InputMapping m = aw::comms::load_input_mapping("data/input/default.yaml");
  for (const auto* b : {&m.elevator, &m.aileron, &m.rudder, &m.throttle}) {
    CHECK(b->axis >= 0);
    CHECK(b->shape.dead_zone < 0.2);
  }
  CHECK(m.flap_detents_deg.front() == 0.0);
  CHECK(m.pause_button >= 0);
}

TEST_CASE("a bad mapping file is refused with file, line and key") {
  CHECK(error_of("axes:\n  elevator: {axis: 1, expoo: 0.3}\n") ==
        "bad.yaml:2: axes.elevator.expoo: unknown key");
  const std::string dead = error_of(
      "axes:\n  elevator: {axis: 1}\n  aileron: {axis: 0}\n  rudder: {axis: 3}\n"
      "  throttle: {axis: 2, dead_zone: 0.7}\n");
  CHECK(dead.find("bad.yaml:5: axes.throttle.dead_zone: must lie in [0, 0.5]") == 0);
  CHECK(error_of("axes:\n  elevator: {axis: 1}\n").find("axes.aileron: required section") !=
        std::string::npos);
  CHECK(error_of("axes:\n  elevator: {axis: -2}\n").find("axes.elevator.axis: must be an index") !=
        std::string::npos);
  const std::string flaps = error_of(
      "axes:\n  elevator: {axis: 1}\n  aileron: {axis: 0}\n  rudder: {axis: 3}\n"
      "  throttle: {axis: 2}\nflaps:\n  detents_deg: [0, 20, 10]\n");
  CHECK(flaps.find("flaps.detents_deg: detents must increase") != std::string::npos);
}

TEST_CASE("virtual joystick: axes map through inversion, dead zone and expo") {
  Joystick joystick;
  VirtualStick stick(6, 16);
  const InputMapping m = test_mapping();
  MappingMemory memory;
  joystick.poll();
  REQUIRE(joystick.connected());

  stick.axis(1, -16384);  // stick pushed half way
  stick.axis(0, 32767);   // full right
  stick.axis(3, -32768);  // full left twist
  stick.axis(2, -32768);  // throttle lever fully forward
  const PilotCommands c = aw::comms::map_controls(m, joystick.poll(), memory);
  CHECK(c.device_connected);
  // Elevator: inverted, so pushed (-) is +; x = 16384 / 32767, dead zone 0.1, expo 0.5.
  CHECK(c.elevator == doctest::Approx(expected_shape(16384.0 / 32767.0, 0.1, 0.5)));
  CHECK(c.elevator > 0.0);
  CHECK(c.aileron == 1.0);
  CHECK(c.rudder == 1.0);
  CHECK(c.throttle == 1.0);

  stick.axis(1, 1000);  // within the 10 % dead zone
  CHECK(aw::comms::map_controls(m, joystick.poll(), memory).elevator == 0.0);
}

TEST_CASE("unplug centres the stick and holds the throttle, re-plug resumes") {
  Joystick joystick;
  const InputMapping m = test_mapping();
  MappingMemory memory;
  CHECK_FALSE(joystick.connected());
  CHECK_FALSE(aw::comms::map_controls(m, joystick.poll(), memory).device_connected);

  auto stick = std::make_unique<VirtualStick>(6, 16);  // plugged in after start
  joystick.poll();
  REQUIRE(joystick.connected());
  CHECK(joystick.device_name().find("Virtual") != std::string::npos);
  stick->axis(0, 32767);
  stick->axis(2, 0);  // half throttle
  stick->button(0, true);
  PilotCommands c = aw::comms::map_controls(m, joystick.poll(), memory);
  CHECK(c.aileron == 1.0);
  CHECK(c.throttle == 0.5);
  CHECK(c.brakes == 1.0);

  stick.reset();  // unplugged
  c = aw::comms::map_controls(m, joystick.poll(), memory);
  CHECK_FALSE(joystick.connected());
  CHECK(joystick.counters().unplugged == 1);
  CHECK_FALSE(c.device_connected);
  CHECK(c.aileron == 0.0);
  CHECK(c.elevator == 0.0);
  CHECK(c.brakes == 0.0);
  CHECK(c.throttle == 0.5);

  VirtualStick again(6, 16);
  again.axis(0, -32767);
  c = aw::comms::map_controls(m, joystick.poll(), memory);
  REQUIRE(joystick.connected());
  CHECK(joystick.counters().opened == 2);
  CHECK(c.device_connected);
  CHECK(c.aileron == -1.0);
}

TEST_CASE("a device whose name does not match is left alone") {
  Joystick picky("Throttle Quadrant");
  VirtualStick stick(6, 16);
  picky.poll();
  CHECK_FALSE(picky.connected());
  Joystick any("vIrTuAl");  // case does not matter
  CHECK(any.connected());
}
