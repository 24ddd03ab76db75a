#include "apps/monitor_line.hpp"

#include <doctest/doctest.h>

#include <cstring>
#include <limits>
#include <string>

using namespace aw::apps;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

bool only_printable_ascii(const std::string& s) {
  for (const char c : s) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte > 0x7e) return false;
  }
  return true;
}

AeroWorks_AircraftState aircraft(double t, double alt, double tas, double roll, double pitch,
                                 double hdg) {
  AeroWorks_AircraftState a{};
  a.time_s = t;
  a.altitude_m = alt;
  a.airspeed_mps = tas;
  a.euler_rad[0] = roll;
  a.euler_rad[1] = pitch;
  a.euler_rad[2] = hdg;
  return a;
}

AeroWorks_PlatformState platform(double x, double y, double z, double r, double p, double w) {
  AeroWorks_PlatformState s{};
  s.position_w_m[0] = x;
  s.position_w_m[1] = y;
  s.position_w_m[2] = z;
  s.attitude_w_rad[0] = r;
  s.attitude_w_rad[1] = p;
  s.attitude_w_rad[2] = w;
  return s;
}

AeroWorks_SimStatus fault(const char* text) {
  AeroWorks_SimStatus s{};
  s.mode = AeroWorks_SIM_FAULT;
  s.com_connected = true;
  std::strncpy(s.fault_text, text, sizeof s.fault_text - 1);
  return s;
}

}  // namespace

TEST_CASE("peer text is shown as printable ASCII, cut to its length") {
  CHECK(printable("gear \x1b]0;owned\x07\r\nup\x1b[2J\x7f\x9b", 80) == "gear ?]0;owned???up?[2J??");
  CHECK(printable("ground impact", 6) == "ground");
  CHECK(printable("", 80).empty());
}

TEST_CASE("numbers keep their width, and one not finite or too wide is ---") {
  CHECK(fixed(12345.6, 7, 1) == "12345.6");
  CHECK(fixed(-3.25, 7, 1) == "   -3.2");
  CHECK(fixed(123456.7, 7, 1) == "    ---");
  CHECK(fixed(1e308, 7, 1) == "    ---");
  CHECK(fixed(-1e308, 7, 1) == "    ---");
  CHECK(fixed(nan, 5, 1) == "  ---");
  CHECK(fixed(inf, 5, 1) == "  ---");
  CHECK(fixed(-inf, 6, 3) == "   ---");
  CHECK(fixed(0.5, 6, 3) == " 0.500");
}

TEST_CASE("a hostile sample gives one bounded line of printable characters") {
  const auto a = aircraft(12.5, 1e308, nan, inf, -1e308, 0.5);
  const auto p = platform(0.01, -1e308, nan, 0.0, 1e300, -inf);
  const auto s = fault("\x1b]0;owned\x07\r\nrm -rf\x1b[2J\x9b");
  const std::string line = monitor_line(a, p, s, true);
  CHECK(line ==
        "t     12.50 s  alt     --- m  TAS   --- m/s  roll    --- pitch   --- hdg  28.6 deg"
        " | pose W  0.010    ---    --- m   0.0   ---   --- deg | COM FAULT: "
        "?]0;owned???rm -rf?[2J?");
  CHECK(only_printable_ascii(line));
}

TEST_CASE("hostile numbers do not change the width of the line") {
  auto s = fault("");
  s.out_of_range = true;
  // A fault text filling the whole array, without a terminator.
  std::memset(s.fault_text, '\n', sizeof s.fault_text);
  const std::string tame = monitor_line(aircraft(1, 2, 3, 0.1, 0.2, 0.3),
                                        platform(0.01, 0.02, 0.03, 0.1, 0.2, 0.3), s, false);
  const std::string wild = monitor_line(aircraft(1e308, -1e308, inf, nan, 1e300, -inf),
                                        platform(1e308, -1e308, inf, nan, 1e300, -inf), s, false);
  CHECK(wild.size() == tame.size());
  // 82 characters of aircraft, 54 of platform, " | COM OUT OF RANGE" without COM (" | ---"
  // and 13), " FAULT: " and 80 characters, " | NO SIMULATOR".
  CHECK(wild.size() == 82 + 54 + 6 + 13 + 8 + 80 + 15);
  CHECK(wild.size() <= max_monitor_line_chars);
  CHECK(only_printable_ascii(wild));
  // The text shown is the array's 80 characters at most, every newline a '?'.
  CHECK(wild.ends_with(" FAULT: " + std::string(max_fault_chars, '?') + " | NO SIMULATOR"));
}

TEST_CASE("without samples each part says so, and a paused simulator shows PAUSE") {
  AeroWorks_SimStatus s{};
  s.mode = AeroWorks_SIM_RUNNING;
  CHECK(monitor_line(std::nullopt, std::nullopt, s, true) == "aircraft: -- | platform: -- | ---");
  s.mode = AeroWorks_SIM_PAUSED;
  CHECK(monitor_line(std::nullopt, std::nullopt, s, true) ==
        "aircraft: -- | platform: -- | --- PAUSE");
  s.mode = AeroWorks_SIM_PARKING;
  CHECK(monitor_line(std::nullopt, std::nullopt, s, true) ==
        "aircraft: -- | platform: -- | --- PARKING");
  s.mode = AeroWorks_SIM_PARKED;
  CHECK(monitor_line(std::nullopt, std::nullopt, s, true) ==
        "aircraft: -- | platform: -- | --- PARKED");
}
