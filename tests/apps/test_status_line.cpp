#include <doctest/doctest.h>

#include <csignal>

#include "apps/signals.hpp"
#include "apps/status_line.hpp"

using namespace aw::apps;

TEST_CASE("indicators show the state they stand for") {
  StatusView v;
  v.com = ComState::disconnected;
  v.out_of_range = true;
  const std::string plain = format_status(v, false);
  CHECK(plain.find("[COM down]") != std::string::npos);
  CHECK(plain.find("[OUT OF RANGE]") != std::string::npos);
  CHECK(plain.find("[PAUSE]") == std::string::npos);
  v.paused = true;
  v.fault = "ground impact";
  CHECK(format_status(v, false).find("[PAUSE]") != std::string::npos);
  CHECK(format_status(v, false).find("FAULT: ground impact") != std::string::npos);
  // In colour the disconnected COM badge is red (41), PAUSE yellow (43).
  CHECK(format_status(v, true).find("\x1b[97;41m COM ") != std::string::npos);
  CHECK(format_status(v, true).find("\x1b[30;43m PAUSE ") != std::string::npos);
  // Parking pauses the aircraft while the platform still moves: said as such.
  v.parking = true;
  CHECK(format_status(v, false).find("[PARKING]") != std::string::npos);
  CHECK(format_status(v, false).find("PAUSE") == std::string::npos);
  // Parked at the end of a run: the aircraft is frozen, but nothing was paused.
  v.parking = false;
  v.parked = true;
  CHECK(format_status(v, false).find("[PARKED]") != std::string::npos);
  CHECK(format_status(v, false).find("PAUSE") == std::string::npos);
  // A link whose output stays full: connected, but taking nothing; yellow.
  v.com = ComState::stalled;
  CHECK(format_status(v, false).find("[COM full]") != std::string::npos);
  CHECK(format_status(v, true).find("\x1b[30;43m COM ") != std::string::npos);
}

TEST_CASE("with an outside simulator's motion the line names it, not the idle aircraft") {
  StatusView v;
  v.alt_m = 1000.0;
  v.airspeed_mps = 50.0;
  const std::string flying = format_status(v, false);
  v.aircraft_flies = false;
  const std::string outside = format_status(v, false);
  CHECK(flying.find("alt  1000.0 m") != std::string::npos);
  CHECK(outside.find("alt ") == std::string::npos);
  CHECK(outside.find("TAS") == std::string::npos);
  CHECK(outside.find("motion from the DDS MotionInput") != std::string::npos);
  // The platform's part stays in its column.
  CHECK(outside.find("plat ") == flying.find("plat "));
}

TEST_CASE("progress bar fills in proportion and clamps") {
  CHECK(format_progress(30.0, 60.0, 10) == "[#####.....]  50% 30.0/60.0 s");
  CHECK(format_progress(90.0, 60.0, 4) == "[####] 100% 90.0/60.0 s");
}

TEST_CASE("SIGTERM becomes a stop request, not a death") {
  install_stop_handlers();
  clear_stop_request();
  CHECK_FALSE(stop_requested());
  std::raise(SIGTERM);
  CHECK(stop_requested());
  clear_stop_request();
}
