// Which controls fly the aircraft this frame, and what happens when their source goes.
//
// Priorities, highest first (the one place they are written):
//   1. DDS ControlInput  (aeroworks run --dds)       an external cockpit
//   2. joystick          (aeroworks run --joystick)  a stick on this host, via SDL2
//   3. scenario script   (the scenario's inputs)     always there
// The highest-priority source that is live drives. A DDS source is live while its writer
// is alive (liveliness lease, comms/dds/qos.hpp) and it delivered an acceptable sample in
// the last stale_s; a joystick while its device is plugged in.
//
// Lost input. Until an external source (1 or 2) has driven, the script flies. Once one
// has, the script is no fallback: with no external source live the last controls are held
// (health `holding`); after lost_timeout_s without one the platform washes out to neutral
// (health `lost`: the caller calls Simulator::input_lost()); when a source is live again
// it drives at once and the platform blends back into the cue (Simulator::input_restored()).
// An outside simulator's MotionInput (--source dds-motion) follows the same hold, then
// wash-out rule (hold_motion).
//
// Controls of an external source: the pedals, aileron, throttle, flaps and brakes replace
// the script's; the stick moves the elevator about the script's (trimmed) elevator,
// clamped to -1..1, and the script's pitch trim stays, so a centred stick keeps the
// scenario's trimmed flight. DDS stick signs (IDL: + aft, + right, + right pedal) are
// turned into the aircraft's (DESIGN.md: + elevator = trailing edge down, and so on):
// elevator = script - pitch_stick, aileron = -roll_stick, rudder = -rudder_pedal.
//
// Times are simulation seconds (dt_s per frame); in a real-time run they are wall seconds.
// Pure logic: the caller reads the devices and the network.
#pragma once

#include <optional>
#include <string>

#include "aeroworks_topics.h"
#include "aircraft/force_model.hpp"
#include "apps/simulator.hpp"
#include "comms/input_mapping.hpp"

namespace aw::apps {

// What drove the frame (log.csv column input_source holds the number).
enum class InputSource { script = 0, joystick = 1, dds_control = 2, dds_motion = 3 };
// The state of the driving link (log.csv column input_health holds the number).
enum class LinkHealth { live = 0, holding = 1, lost = 2 };

const char* to_string(InputSource source);
const char* to_string(LinkHealth health);

struct InputTimeouts {
  double lost_timeout_s = 2.0;  // holding -> wash out to neutral
  double stale_s = 0.5;         // a DDS source without an accepted sample this long is not live
};

// One link's health over time; shared by the control arbiter and the motion hold.
struct LinkMonitor {
  LinkHealth health = LinkHealth::live;
  bool engaged = false;  // the source has been live at least once
  double without_s = 0.0;
};
struct LinkEvents {
  bool lost_now = false;      // call Simulator::input_lost() this frame
  bool restored_now = false;  // call Simulator::input_restored() this frame
};
LinkEvents update_link(LinkMonitor& link, bool live, double lost_timeout_s, double dt_s);

enum class PauseRequest { none, pause, resume, toggle };

// One external source's reading this frame.
struct SourceReading {
  bool live = false;
  aircraft::ControlInputs controls;
  PauseRequest pause = PauseRequest::none;
};

struct ArbiterInputs {
  aircraft::ControlInputs script;
  SourceReading joystick;  // not configured: never live
  SourceReading dds;       // not configured: never live
};

struct ArbiterState {
  LinkMonitor link;
  InputSource source = InputSource::script;
  aircraft::ControlInputs held;
};

struct ArbiterDecision {
  aircraft::ControlInputs controls;
  InputSource source = InputSource::script;
  LinkHealth health = LinkHealth::live;
  LinkEvents events;
  bool source_changed = false;
  PauseRequest pause = PauseRequest::none;  // from the driving source only
};

ArbiterDecision arbitrate(const InputTimeouts& timeouts, ArbiterState& state,
                          const ArbiterInputs& in, double dt_s);

// The controls of a DDS ControlInput sample (already accepted by check_input) or of the
// joystick, on top of this frame's script controls (see the header comment).
aircraft::ControlInputs controls_from(const AeroWorks_ControlInput& in,
                                      const aircraft::ControlInputs& script);
aircraft::ControlInputs controls_from(const comms::PilotCommands& in,
                                      const aircraft::ControlInputs& script);

// --source dds-motion: the outside simulator's cue, held when its writer goes.
struct MotionHoldState {
  LinkMonitor link;
  ExternalCue held;  // at rest until the first sample
};
struct MotionDecision {
  ExternalCue cue;
  LinkHealth health = LinkHealth::live;
  LinkEvents events;
};
// sample: this frame's accepted sample when the link is live, nothing otherwise.
MotionDecision hold_motion(const InputTimeouts& timeouts, MotionHoldState& state,
                           const std::optional<ExternalCue>& sample, bool live, double dt_s);
ExternalCue cue_from(const AeroWorks_MotionInput& in);

// "joystick lost: holding the last controls" and the like, for the run's event list;
// nothing when the frame changed nothing.
std::optional<std::string> describe(InputSource source, LinkHealth before, LinkHealth now,
                                    double lost_timeout_s);

}  // namespace aw::apps
