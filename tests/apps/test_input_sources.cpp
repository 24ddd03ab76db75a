// The input arbitration of apps/input_sources.hpp: priorities, hold, wash-out timeout and
// return, fed with values and live flags; then a joystick SDL simulates in software
// (SDL_JoystickAttachVirtual) as a real source, plugged and unplugged.
#include <doctest/doctest.h>

#include <SDL.h>

#include <memory>

#include "apps/input_sources.hpp"
#include "comms/joystick.hpp"

using namespace aw::apps;

namespace {

aw::aircraft::ControlInputs with_aileron(double a) {
  aw::aircraft::ControlInputs u;
  u.aileron = a;
  return u;
}

SourceReading live(double aileron) {
  return {true, with_aileron(aileron), PauseRequest::none};
}

// dt = 0.25 s and a 2 s timeout: the timeout falls exactly on the 8th frame.
constexpr double dt = 0.25;
InputTimeouts timeouts() {
  InputTimeouts t;
  t.lost_timeout_s = 2.0;
  return t;
}

}  // namespace

TEST_CASE("priority: DDS ControlInput over the joystick over the scenario script") {
  ArbiterState state;
  ArbiterInputs in;
  in.script = with_aileron(0.1);
  in.joystick = live(0.3);
  in.dds = live(0.5);
  ArbiterDecision d = arbitrate(timeouts(), state, in, dt);
  CHECK(d.source == InputSource::dds_control);
  CHECK(d.controls.aileron == 0.5);

  in.dds.live = false;  // the cockpit goes; the joystick is still there: it drives at once
  d = arbitrate(timeouts(), state, in, dt);
  CHECK(d.source == InputSource::joystick);
  CHECK(d.controls.aileron == 0.3);
  CHECK(d.health == LinkHealth::live);
  CHECK(d.source_changed);
  CHECK_FALSE(d.events.lost_now);

  in.dds.live = true;  // the cockpit returns and takes over again
  d = arbitrate(timeouts(), state, in, dt);
  CHECK(d.source == InputSource::dds_control);
  CHECK(d.controls.aileron == 0.5);
}

TEST_CASE("until an external source has been live the script flies, and nothing is lost") {
  ArbiterState state;
  ArbiterInputs in;
  in.script = with_aileron(-0.2);
  in.dds.controls = with_aileron(0.9);  // configured, but its writer is not live
  for (int k = 0; k < 100; ++k) {
    const ArbiterDecision d = arbitrate(timeouts(), state, in, dt);
    CHECK(d.source == InputSource::script);
    CHECK(d.controls.aileron == -0.2);
    CHECK(d.health == LinkHealth::live);
    CHECK_FALSE(d.events.lost_now);
  }
}

TEST_CASE("a lost source holds its last controls, washes out after the timeout, returns") {
  ArbiterState state;
  ArbiterInputs in;
  in.script = with_aileron(0.0);
  in.dds = live(0.7);
  (void)arbitrate(timeouts(), state, in, dt);

  in.dds = {};  // writer gone: not live, whatever the reader last had
  in.dds.controls = with_aileron(-1.0);
  int lost_frames = 0;
  for (int k = 1; k <= 12; ++k) {
    const ArbiterDecision d = arbitrate(timeouts(), state, in, dt);
    CAPTURE(k);
    CHECK(d.controls.aileron == 0.7);  // held, neither the script nor the stale value
    CHECK(d.source == InputSource::dds_control);
    // 2 s / 0.25 s = 8 frames after the loss the platform washes out, once.
    CHECK(d.events.lost_now == (k == 8));
    CHECK(d.health == (k < 8 ? LinkHealth::holding : LinkHealth::lost));
    lost_frames += d.events.lost_now ? 1 : 0;
  }
  CHECK(lost_frames == 1);

  in.dds = live(0.2);
  ArbiterDecision d = arbitrate(timeouts(), state, in, dt);
  CHECK(d.events.restored_now);
  CHECK(d.health == LinkHealth::live);
  CHECK(d.controls.aileron == 0.2);
  d = arbitrate(timeouts(), state, in, dt);
  CHECK_FALSE(d.events.restored_now);  // once

  // Back before the timeout: no wash-out and nothing to restore.
  in.dds.live = false;
  for (int k = 0; k < 7; ++k) CHECK_FALSE(arbitrate(timeouts(), state, in, dt).events.lost_now);
  in.dds.live = true;
  d = arbitrate(timeouts(), state, in, dt);
  CHECK_FALSE(d.events.restored_now);
  CHECK(d.health == LinkHealth::live);
}

TEST_CASE("only the driving source may pause the simulation") {
  ArbiterState state;
  ArbiterInputs in;
  in.dds = live(0.0);
  in.joystick = live(0.0);
  in.joystick.pause = PauseRequest::toggle;
  CHECK(arbitrate(timeouts(), state, in, dt).pause == PauseRequest::none);
  in.dds.pause = PauseRequest::pause;
  CHECK(arbitrate(timeouts(), state, in, dt).pause == PauseRequest::pause);
  in.dds.live = false;
  CHECK(arbitrate(timeouts(), state, in, dt).pause == PauseRequest::toggle);
}

TEST_CASE("DDS stick signs become the aircraft's and the stick moves about the script's trim") {
  AeroWorks_ControlInput c{};
  c.roll_stick = 1.0;     // full right: right wing down
  c.pitch_stick = 0.5;    // half aft: nose up
  c.rudder_pedal = -1.0;  // full left pedal: nose left
  c.throttle = 0.6;
  c.flaps_deg = 20.0;
  c.brake_left = 0.25;
  c.brake_right = 0.75;
  aw::aircraft::ControlInputs script;
  script.elevator = -0.08;  // the scenario's trimmed elevator
  script.pitch_trim = 0.01;
  const auto u = controls_from(c, script);
  // DESIGN.md: + aileron = right aileron down (rolls left); + elevator = trailing edge down
  // (nose down); + rudder = trailing edge left (yaws left).
  CHECK(u.aileron == -1.0);
  CHECK(u.elevator == doctest::Approx(-0.58));  // half aft from the trimmed -0.08
  CHECK(u.rudder == 1.0);
  CHECK(u.throttle == 0.6);
  CHECK(u.flaps_deg == 20.0);
  CHECK(u.brake_left == 0.25);
  CHECK(u.brake_right == 0.75);
  // A centred stick keeps the scenario's elevator and trim; full aft stops at -1.
  c.pitch_stick = 0.0;
  const auto centred = controls_from(c, script);
  CHECK(centred.elevator == script.elevator);
  CHECK(centred.pitch_trim == script.pitch_trim);
  c.pitch_stick = 1.0;
  CHECK(controls_from(c, script).elevator == -1.0);
  c.pitch_stick = -1.0;
  CHECK(controls_from(c, script).elevator == doctest::Approx(0.92));
}

TEST_CASE("MotionInput: at rest before the first sample, held when lost, then washed out") {
  MotionHoldState state;
  MotionDecision d = hold_motion(timeouts(), state, std::nullopt, false, dt);
  CHECK(d.cue.f_head_b_mps2.z() == doctest::Approx(-9.80665));  // at rest: (0, 0, -g)
  CHECK(d.cue.f_head_b_mps2.head<2>().norm() == 0.0);
  CHECK(d.health == LinkHealth::live);

  ExternalCue surge;
  surge.f_head_b_mps2 = {2.0, 0.0, -9.80665};
  d = hold_motion(timeouts(), state, surge, true, dt);
  CHECK(d.cue.f_head_b_mps2.x() == 2.0);
  for (int k = 1; k <= 8; ++k) {
    d = hold_motion(timeouts(), state, std::nullopt, false, dt);
    CHECK(d.cue.f_head_b_mps2.x() == 2.0);
    CHECK(d.events.lost_now == (k == 8));
  }
  CHECK(d.health == LinkHealth::lost);
  d = hold_motion(timeouts(), state, surge, true, dt);
  CHECK(d.events.restored_now);
}

TEST_CASE("a virtual joystick drives when plugged in and its controls are held when unplugged") {
  aw::comms::Joystick joystick;
  const aw::comms::InputMapping mapping =
      aw::comms::load_input_mapping(std::string(AW_SOURCE_DIR) + "/data/input/default.yaml");
  aw::comms::MappingMemory memory;
  ArbiterState state;
  ArbiterInputs in;
  in.script = with_aileron(0.0);
  const auto frame = [&] {
    const auto p = aw::comms::map_controls(mapping, joystick.poll(), memory);
    in.joystick.live = p.device_connected;
    in.joystick.controls = controls_from(p, in.script);
    in.joystick.pause = p.pause_pressed ? PauseRequest::toggle : PauseRequest::none;
    return arbitrate(timeouts(), state, in, dt);
  };
  CHECK(frame().source == InputSource::script);  // nothing plugged in yet

  const int index = SDL_JoystickAttachVirtual(SDL_JOYSTICK_TYPE_GAMECONTROLLER, 6, 16, 0);
  REQUIRE_MESSAGE(index >= 0, SDL_GetError());
  SDL_Joystick* stick = SDL_JoystickOpen(index);
  REQUIRE(stick != nullptr);
  const SDL_JoystickID id = SDL_JoystickInstanceID(stick);
  (void)frame();  // the plug-in event
  // default.yaml: aileron on axis 0, inverted (stick right reads +, commands right roll).
  REQUIRE(SDL_JoystickSetVirtualAxis(stick, 0, 32767) == 0);
  ArbiterDecision d = frame();
  CHECK(d.source == InputSource::joystick);
  CHECK(d.controls.aileron == doctest::Approx(-1.0));  // right roll: right aileron up
  // default.yaml: pause on button 7, a toggle on the press only.
  REQUIRE(SDL_JoystickSetVirtualButton(stick, 7, 1) == 0);
  CHECK(frame().pause == PauseRequest::toggle);
  CHECK(frame().pause == PauseRequest::none);  // still held down
  REQUIRE(SDL_JoystickSetVirtualButton(stick, 7, 0) == 0);
  CHECK(frame().pause == PauseRequest::none);

  SDL_JoystickClose(stick);
  for (int i = 0; i < SDL_NumJoysticks(); ++i) {
    if (SDL_JoystickGetDeviceInstanceID(i) == id) SDL_JoystickDetachVirtual(i);
  }
  for (int k = 1; k <= 8; ++k) {
    d = frame();
    CHECK(d.controls.aileron == doctest::Approx(-1.0));  // held, not a centred stick
    CHECK(d.events.lost_now == (k == 8));
  }
  CHECK(d.health == LinkHealth::lost);
}
