#include "comms/input_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace aw::comms {
namespace {

// An integer key in lo..hi, named in the error when it is not.
int read_index(const YamlMap& map, std::string_view key, int hi) {
  const int v = map.get<int>(key);
  if (v < 0 || v > hi) {
    map.fail(key,
             "must be an index in 0.." + std::to_string(hi) + " (got " + std::to_string(v) + ")");
  }
  return v;
}

AxisBinding read_axis(const YamlMap& axes, std::string_view name) {
  const YamlMap m = axes.map(name);
  AxisBinding b;
  b.axis = read_index(m, "axis", max_axes - 1);
  b.shape.invert = m.get_or<bool>("invert", false);
  b.shape.dead_zone = m.has("dead_zone") ? m.in_range("dead_zone", 0.0, 0.5) : 0.0;
  b.shape.expo = m.has("expo") ? m.in_range("expo", 0.0, 1.0) : 0.0;
  m.finish();
  return b;
}

int optional_button(const YamlMap& buttons, std::string_view name) {
  return buttons.has(name) ? read_index(buttons, name, max_buttons - 1) : -1;
}

double finite_or_zero(double x) {
  return std::isfinite(x) ? x : 0.0;
}

// Dead zone then expo on a magnitude in 0..1 (header equations).
double shape_magnitude(double a, const AxisShape& s) {
  if (a <= s.dead_zone) return 0.0;
  const double y = std::min((a - s.dead_zone) / (1.0 - s.dead_zone), 1.0);
  return (1.0 - s.expo) * y + s.expo * y * y * y;
}

bool button(const JoystickSnapshot& snap, int index) {
  return index >= 0 && static_cast<std::size_t>(index) < snap.buttons.size() &&
         snap.buttons[static_cast<std::size_t>(index)];
}

// The bound axis in -1..1, or 0 when unbound or the device has fewer axes.
double axis(const JoystickSnapshot& snap, const AxisBinding& b) {
  if (b.axis < 0 || static_cast<std::size_t>(b.axis) >= snap.axes.size()) return 0.0;
  return normalised_axis(snap.axes[static_cast<std::size_t>(b.axis)]);
}

}  // namespace

InputMapping read_input_mapping(const YamlMap& root) {
  InputMapping m;
  m.device_name_contains = root.get_or<std::string>("device_name_contains", "");

  const YamlMap axes = root.map("axes");
  m.elevator = read_axis(axes, "elevator");
  m.aileron = read_axis(axes, "aileron");
  m.rudder = read_axis(axes, "rudder");
  m.throttle = read_axis(axes, "throttle");
  if (axes.has("brakes")) m.brakes = read_axis(axes, "brakes");
  axes.finish();

  if (const auto buttons = root.optional_map("buttons")) {
    m.brakes_button = optional_button(*buttons, "brakes");
    m.flaps_up_button = optional_button(*buttons, "flaps_up");
    m.flaps_down_button = optional_button(*buttons, "flaps_down");
    m.pause_button = optional_button(*buttons, "pause");
    buttons->finish();
  }

  if (const auto flaps = root.optional_map("flaps")) {
    m.flap_detents_deg = flaps->numbers("detents_deg");
    if (m.flap_detents_deg.empty()) flaps->fail("detents_deg", "needs at least one detent");
    for (std::size_t i = 0; i < m.flap_detents_deg.size(); ++i) {
      const double d = m.flap_detents_deg[i];
      if (d < 0.0 || d > 90.0) flaps->fail("detents_deg", "each detent must lie in 0..90 deg");
      if (i > 0 && !(d > m.flap_detents_deg[i - 1])) {
        flaps->fail("detents_deg", "detents must increase strictly");
      }
    }
    flaps->finish();
  }
  root.finish();
  return m;
}

InputMapping load_input_mapping(const std::filesystem::path& file) {
  return read_input_mapping(YamlMap::load_file(file));
}

double normalised_axis(std::int16_t raw) {
  return std::clamp(static_cast<double>(raw) / 32767.0, -1.0, 1.0);
}

double shape_bipolar(double x, const AxisShape& shape) {
  x = std::clamp(finite_or_zero(x), -1.0, 1.0);
  if (shape.invert) x = -x;
  const double out = shape_magnitude(std::abs(x), shape);
  return x < 0.0 ? -out : out;
}

double shape_unipolar(double x, const AxisShape& shape) {
  if (!std::isfinite(x)) return 0.0;  // idle and brakes off, not the lever's mid-point
  x = std::clamp(x, -1.0, 1.0);
  if (shape.invert) x = -x;
  return shape_magnitude((x + 1.0) / 2.0, shape);
}

PilotCommands map_controls(const InputMapping& mapping, const JoystickSnapshot& snap,
                           MappingMemory& memory) {
  PilotCommands out;
  const std::size_t last_detent = mapping.flap_detents_deg.size() - 1;
  memory.flap_detent = std::min(memory.flap_detent, last_detent);
  if (!snap.connected) {
    // Forget held buttons: a re-plugged device starts with fresh edges.
    memory.pause_was_down = memory.flaps_up_was_down = memory.flaps_down_was_down = false;
    out.throttle = memory.throttle;
    out.flaps_deg = mapping.flap_detents_deg[memory.flap_detent];
    return out;
  }
  out.device_connected = true;
  out.elevator = shape_bipolar(axis(snap, mapping.elevator), mapping.elevator.shape);
  out.aileron = shape_bipolar(axis(snap, mapping.aileron), mapping.aileron.shape);
  out.rudder = shape_bipolar(axis(snap, mapping.rudder), mapping.rudder.shape);
  out.throttle = mapping.throttle.axis >= 0
                     ? shape_unipolar(axis(snap, mapping.throttle), mapping.throttle.shape)
                     : 0.0;
  memory.throttle = out.throttle;
  if (mapping.brakes.axis >= 0) {
    out.brakes = shape_unipolar(axis(snap, mapping.brakes), mapping.brakes.shape);
  }
  if (button(snap, mapping.brakes_button)) out.brakes = 1.0;

  // Buttons act on the press, not while held.
  const bool up = button(snap, mapping.flaps_up_button);
  const bool down = button(snap, mapping.flaps_down_button);
  const bool pause = button(snap, mapping.pause_button);
  if (down && !memory.flaps_down_was_down && memory.flap_detent < last_detent) {
    ++memory.flap_detent;
  }
  if (up && !memory.flaps_up_was_down && memory.flap_detent > 0) --memory.flap_detent;
  out.pause_pressed = pause && !memory.pause_was_down;
  memory.flaps_up_was_down = up;
  memory.flaps_down_was_down = down;
  memory.pause_was_down = pause;
  out.flaps_deg = mapping.flap_detents_deg[memory.flap_detent];
  return out;
}

}  // namespace aw::comms
