#include "apps/input_sources.hpp"

#include <fmt/core.h>

#include <algorithm>

namespace aw::apps {

const char* to_string(InputSource source) {
  switch (source) {
    case InputSource::script: return "scenario script";
    case InputSource::joystick: return "joystick";
    case InputSource::dds_control: return "DDS ControlInput";
    case InputSource::dds_motion: return "DDS MotionInput";
  }
  return "?";
}

const char* to_string(LinkHealth health) {
  switch (health) {
    case LinkHealth::live: return "live";
    case LinkHealth::holding: return "holding";
    case LinkHealth::lost: return "lost";
  }
  return "?";
}

LinkEvents update_link(LinkMonitor& link, bool live, double lost_timeout_s, double dt_s) {
  LinkEvents e;
  if (live) {
    e.restored_now = link.health == LinkHealth::lost;
    link = {LinkHealth::live, true, 0.0};
    return e;
  }
  if (!link.engaged) return e;  // never heard: nothing to lose
  link.without_s += dt_s;
  if (link.health != LinkHealth::lost && link.without_s >= lost_timeout_s) {
    link.health = LinkHealth::lost;
    e.lost_now = true;
  } else if (link.health == LinkHealth::live) {
    link.health = LinkHealth::holding;
  }
  return e;
}

ArbiterDecision arbitrate(const InputTimeouts& timeouts, ArbiterState& state,
                          const ArbiterInputs& in, double dt_s) {
  ArbiterDecision d;
  const InputSource before = state.source;
  // The priorities of the header comment, in order.
  const SourceReading* driver = nullptr;
  InputSource chosen = InputSource::script;
  if (in.dds.live) {
    driver = &in.dds;
    chosen = InputSource::dds_control;
  } else if (in.joystick.live) {
    driver = &in.joystick;
    chosen = InputSource::joystick;
  }
  d.events = update_link(state.link, driver != nullptr, timeouts.lost_timeout_s, dt_s);
  if (driver != nullptr) {
    state.source = chosen;
    state.held = driver->controls;
    d.controls = driver->controls;
    d.pause = driver->pause;
  } else if (!state.link.engaged) {
    state.source = InputSource::script;
    d.controls = in.script;
  } else {
    d.controls = state.held;  // the lost source stays named as the one being held
  }
  d.source = state.source;
  d.health = state.link.health;
  d.source_changed = state.source != before;
  return d;
}

aircraft::ControlInputs controls_from(const AeroWorks_ControlInput& in,
                                      const aircraft::ControlInputs& script) {
  aircraft::ControlInputs u = script;
  u.elevator = std::clamp(script.elevator - in.pitch_stick, -1.0, 1.0);
  u.aileron = -in.roll_stick;
  u.rudder = -in.rudder_pedal;
  u.throttle = in.throttle;
  u.flaps_deg = in.flaps_deg;
  u.brake_left = in.brake_left;
  u.brake_right = in.brake_right;
  return u;
}

aircraft::ControlInputs controls_from(const comms::PilotCommands& in,
                                      const aircraft::ControlInputs& script) {
  aircraft::ControlInputs u = script;
  // The mapping already gives the aircraft's signs.
  u.elevator = std::clamp(script.elevator + in.elevator, -1.0, 1.0);
  u.aileron = in.aileron;
  u.rudder = in.rudder;
  u.throttle = in.throttle;
  u.flaps_deg = in.flaps_deg;
  u.brake_left = in.brakes;
  u.brake_right = in.brakes;
  return u;
}

MotionDecision hold_motion(const InputTimeouts& timeouts, MotionHoldState& state,
                           const std::optional<ExternalCue>& sample, bool live, double dt_s) {
  MotionDecision d;
  d.events = update_link(state.link, live, timeouts.lost_timeout_s, dt_s);
  if (live && sample) state.held = *sample;
  d.cue = state.held;
  d.health = state.link.health;
  return d;
}

ExternalCue cue_from(const AeroWorks_MotionInput& in) {
  ExternalCue c;
  c.f_head_b_mps2 = {in.f_head_body_mps2[0], in.f_head_body_mps2[1], in.f_head_body_mps2[2]};
  c.omega_b_radps = {in.omega_head_body_radps[0], in.omega_head_body_radps[1],
                     in.omega_head_body_radps[2]};
  c.paused = in.pause;
  return c;
}

std::optional<std::string> describe(InputSource source, LinkHealth before, LinkHealth now,
                                    double lost_timeout_s) {
  if (before == now) return std::nullopt;
  switch (now) {
    case LinkHealth::holding:
      return fmt::format("{} lost: holding its last values", to_string(source));
    case LinkHealth::lost:
      return fmt::format("{} lost for {:.1f} s: platform washes out to neutral", to_string(source),
                         lost_timeout_s);
    case LinkHealth::live:
      return fmt::format(
          "{} back: {}", to_string(source),
          before == LinkHealth::lost ? "the platform blends back into the cue" : "it drives again");
  }
  return std::nullopt;
}

}  // namespace aw::apps
