#include "apps/status_line.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace aw::apps {
namespace {

std::string badge(const char* text, const char* ansi, bool on, bool colour) {
  if (!colour)
    return on ? fmt::format("[{}]", text)
              : std::string(std::char_traits<char>::length(text) + 2, ' ');
  // Off: grey, as the thesis's indicators in their normal state.
  return fmt::format("\x1b[{}m {} \x1b[0m", on ? ansi : "90", text);
}

}  // namespace

std::string format_status(const StatusView& v, bool colour) {
  const char* com_text = "COM";
  const char* com_ansi = "30;42";  // black on green
  bool com_on = true;
  switch (v.com) {
    case ComState::connected: break;
    case ComState::stalled: com_ansi = "30;43"; break;
    case ComState::disconnected: com_ansi = "97;41"; break;
    case ComState::reconnecting: com_ansi = "30;43"; break;
    case ComState::off: com_on = false; break;
  }
  std::string com = colour ? badge(com_text, com_ansi, com_on, true)
                           : fmt::format("[COM {}]", v.com == ComState::connected      ? "ok  "
                                                     : v.com == ComState::stalled      ? "full"
                                                     : v.com == ComState::disconnected ? "down"
                                                     : v.com == ComState::reconnecting ? "wait"
                                                                                       : "off ");
  // The aircraft's part, or as wide a note that an outside simulator moves the platform.
  const std::string aircraft =
      v.aircraft_flies
          ? fmt::format("alt {:7.1f} m  TAS {:5.1f} m/s  att {:+6.1f} {:+5.1f} {:5.1f} deg  ",
                        v.alt_m, v.airspeed_mps, v.roll_deg, v.pitch_deg, v.heading_deg)
          : fmt::format("{:<58}", "motion from the DDS MotionInput");
  std::string line = fmt::format(
      "t {:7.2f} s  {}plat {:+.3f} {:+.3f} {:+.3f} m {:+5.1f} {:+5.1f} {:+5.1f} deg  {} {} {}",
      v.t_s, aircraft, v.plat_x_m, v.plat_y_m, v.plat_z_m, v.plat_roll_deg, v.plat_pitch_deg,
      v.plat_yaw_deg, com, badge("OUT OF RANGE", "97;41", v.out_of_range, colour),
      v.parking  ? badge("PARKING", "30;43", true, colour)
      : v.parked ? badge("PARKED", "30;43", true, colour)
                 : badge("PAUSE", "30;43", v.paused, colour));
  if (!v.fault.empty()) line += fmt::format("  FAULT: {}", v.fault);
  return line;
}

std::string format_progress(double t_s, double duration_s, int width) {
  const double f = duration_s > 0.0 ? std::clamp(t_s / duration_s, 0.0, 1.0) : 1.0;
  const int filled = static_cast<int>(f * width + 0.5);
  return fmt::format(
      "[{}{}] {:3.0f}% {:.1f}/{:.1f} s", std::string(static_cast<std::size_t>(filled), '#'),
      std::string(static_cast<std::size_t>(width - filled), '.'), 100.0 * f, t_s, duration_s);
}

}  // namespace aw::apps
