#include "apps/monitor_line.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstring>

#include "common/units.hpp"

namespace aw::apps {
namespace {

// An angle in degrees, "---" when the radians are not finite or the degrees do not fit.
std::string degrees(double rad, int width) {
  return fixed(aw::units::to_deg(rad), width, 1);
}

}  // namespace

std::string printable(std::string_view text, std::size_t max_chars) {
  std::string out(text.substr(0, max_chars));
  for (char& c : out) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte > 0x7e) c = '?';
  }
  return out;
}

std::string fixed(double v, int width, int precision) {
  const auto w = static_cast<std::size_t>(width);
  if (std::isfinite(v)) {
    // A finite double needs at most 309 digits before the point: format only those that
    // can fit, so 1e308 costs no 300-character string.
    if (std::abs(v) < std::pow(10.0, width)) {
      std::string s = fmt::format("{:{}.{}f}", v, width, precision);
      if (s.size() <= w) return s;
    }
  }
  return fmt::format("{:>{}}", "---", width);
}

std::string monitor_line(const std::optional<AeroWorks_AircraftState>& aircraft,
                         const std::optional<AeroWorks_PlatformState>& platform,
                         const std::optional<AeroWorks_SimStatus>& status, bool simulator_alive) {
  std::string out;
  if (aircraft) {
    const auto& v = *aircraft;
    out += fmt::format("t {} s  alt {} m  TAS {} m/s  roll {} pitch {} hdg {} deg",
                       fixed(v.time_s, 9, 2), fixed(v.altitude_m, 7, 1),
                       fixed(v.airspeed_mps, 5, 1), degrees(v.euler_rad[0], 6),
                       degrees(v.euler_rad[1], 5), degrees(v.euler_rad[2], 5));
  } else {
    out += "aircraft: --";
  }
  if (platform) {
    const auto& v = *platform;
    // PlatformState's pose as it is published: in the base frame W, z down (the desktop
    // model's neutral is at z -0.107 m), where the run's own line and log give the
    // displacement from neutral. The label says which.
    out += fmt::format(" | pose W {} {} {} m {} {} {} deg", fixed(v.position_w_m[0], 6, 3),
                       fixed(v.position_w_m[1], 6, 3), fixed(v.position_w_m[2], 6, 3),
                       degrees(v.attitude_w_rad[0], 5), degrees(v.attitude_w_rad[1], 5),
                       degrees(v.attitude_w_rad[2], 5));
  } else {
    out += " | platform: --";
  }
  const bool com = (status && status->com_connected) || (platform && platform->com_connected);
  const bool out_of_range =
      (status && status->out_of_range) || (platform && platform->out_of_range);
  out += com ? " | COM" : " | ---";
  if (out_of_range) out += " OUT OF RANGE";
  if (status) {
    switch (status->mode) {
      case AeroWorks_SIM_RUNNING: break;
      case AeroWorks_SIM_PAUSED: out += " PAUSE"; break;
      case AeroWorks_SIM_PARKED: out += " PARKED"; break;
      case AeroWorks_SIM_PARKING: out += " PARKING"; break;
      case AeroWorks_SIM_FAULT: {
        // The array may arrive without its terminator: read no further than its end.
        const std::size_t n = strnlen(status->fault_text, sizeof status->fault_text);
        out += " FAULT: " + printable(std::string_view(status->fault_text, n), max_fault_chars);
        break;
      }
    }
  }
  if (!simulator_alive) out += " | NO SIMULATOR";
  return out;
}

}  // namespace aw::apps
