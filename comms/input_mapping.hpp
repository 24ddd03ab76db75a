// From joystick readings to pilot commands: the axis and button mapping of
// data/input/*.yaml and the shaping of each axis.
//
// A raw axis reading r (SDL: -32768..32767) becomes x = clamp(r / 32767, -1, 1), then
//   inversion:  x -> -x
//   dead zone d (a fraction of full travel, 0 <= d < 0.5), applied to |x| so the output
//   starts from 0 at the edge of the zone and still reaches 1 at full travel:
//     y = 0 for |x| <= d,  y = sign(x) (|x| - d) / (1 - d) otherwise
//   expo e (0 <= e <= 1), the usual radio-control curve, softer near centre, same ends:
//     out = (1 - e) y + e y^3
// Stick and pedal axes are bipolar (-1..1). Throttle and brake axes are unipolar: after
// inversion x is mapped to u = (x + 1) / 2 in 0..1 and the dead zone sits at u = 0.
// All values are dimensionless fractions of travel, except flap detents in degrees.
//
// Signs follow DESIGN.md (Stevens & Lewis): +elevator = trailing edge down (stick pushed,
// nose down), +aileron = right aileron down (rolls left), +rudder = trailing edge left
// (yaws left). The YAML file's `invert` flags turn a stick's own directions into these.
//
// Pure functions and plain structs: no SDL here (comms/joystick.hpp reads the device).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/yaml_reader.hpp"

namespace aw::comms {

// What the pilot commands this frame; neutral when no device is connected.
struct PilotCommands {
  double elevator = 0.0;       // -1..1, + = trailing edge down
  double aileron = 0.0;        // -1..1, + = right aileron down
  double rudder = 0.0;         // -1..1, + = trailing edge left
  double throttle = 0.0;       // 0..1
  double brakes = 0.0;         // 0..1
  double flaps_deg = 0.0;      // the selected flap detent
  bool pause_pressed = false;  // true in the one frame the pause button went down
  bool device_connected = false;
};

struct AxisShape {
  bool invert = false;
  double dead_zone = 0.0;  // fraction of full travel, 0..0.5
  double expo = 0.0;       // 0 = linear, 1 = cubic
};

struct AxisBinding {
  int axis = -1;  // SDL axis number; -1 = not bound
  AxisShape shape;
};

struct InputMapping {
  std::string device_name_contains;  // pick the first device whose name contains this
  AxisBinding elevator;
  AxisBinding aileron;
  AxisBinding rudder;
  AxisBinding throttle;
  AxisBinding brakes;      // optional: a brake axis (toe brakes, a lever)
  int brakes_button = -1;  // optional: full brakes while held
  int flaps_up_button = -1;
  int flaps_down_button = -1;
  int pause_button = -1;
  std::vector<double> flap_detents_deg{0.0};  // increasing; the first is flaps up
};

inline constexpr int max_axes = 64;
inline constexpr int max_buttons = 128;

// Reads a mapping file through the strict YAML reader; throws aw::YamlError naming file,
// line and key for anything missing, unknown or out of range.
InputMapping load_input_mapping(const std::filesystem::path& file);
InputMapping read_input_mapping(const YamlMap& root);

// The device's state as read this frame.
struct JoystickSnapshot {
  bool connected = false;
  std::vector<std::int16_t> axes;
  std::vector<bool> buttons;
};

// What the mapping remembers between frames: button edges and the flap detent.
struct MappingMemory {
  std::size_t flap_detent = 0;
  bool pause_was_down = false;
  bool flaps_up_was_down = false;
  bool flaps_down_was_down = false;
  double throttle = 0.0;  // held while the device is away
};

double normalised_axis(std::int16_t raw);                 // r / 32767, clamped to -1..1
double shape_bipolar(double x, const AxisShape& shape);   // -1..1; NaN gives 0
double shape_unipolar(double x, const AxisShape& shape);  // 0..1;  NaN gives 0

// One frame's commands. With no device, the stick, pedals and brakes are neutral, the
// throttle and flaps keep their last setting (a dropped USB cable must not cut the engine
// or retract the flaps), and device_connected is false.
PilotCommands map_controls(const InputMapping& mapping, const JoystickSnapshot& snapshot,
                           MappingMemory& memory);

}  // namespace aw::comms
