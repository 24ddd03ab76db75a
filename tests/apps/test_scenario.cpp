#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "aircraft/airframe.hpp"
#include "apps/scenario.hpp"

using namespace aw::apps;

namespace {

// A folder holding the three files a scenario names (contents are not read here).
std::filesystem::path scenario_folder() {
  const auto dir = std::filesystem::temp_directory_path() / "aw_test_scenario";
  std::filesystem::create_directories(dir);
  for (const char* f : {"plane.yaml", "washout.yaml", "platform.yaml"})
    std::ofstream(dir / f) << "x: 1\n";
  return dir;
}

Scenario parse(const std::string& extra) {
  const std::string text =
      "aircraft: plane.yaml\nwashout: washout.yaml\nplatform: platform.yaml\n"
      "duration_s: 30\nrate_hz: 40\n"
      "initial:\n  lat_deg: 49.15\n  lon_deg: 16.69\n  alt_m: 237\n"
      "  euler_deg: [0, 0, 276]\n  velocity_ned_mps: [0, 0, 0]\n"
      "  controls: {throttle: 0.8, brakes: 1}\n" +
      extra;
  return read_scenario(aw::YamlMap::load_string(text, "s.yaml"), scenario_folder());
}

std::string error_of(const std::string& extra) {
  try {
    (void)parse(extra);
  } catch (const aw::YamlError& e) {
    return e.what();
  }
  return "no error";
}

// The error of a scenario with this aircraft path and these initial keys (from line 10).
std::string initial_error(const std::string& initial, const std::string& aircraft = "plane.yaml") {
  const std::string text =
      "aircraft: '" + aircraft +
      "'\nwashout: washout.yaml\nplatform: platform.yaml\n"
      "duration_s: 30\nrate_hz: 40\n"
      "initial:\n  lat_deg: 49.15\n  lon_deg: 16.69\n  euler_deg: [0, 0, 0]\n" +
      initial;
  try {
    (void)read_scenario(aw::YamlMap::load_string(text, "s.yaml"), scenario_folder());
  } catch (const aw::YamlError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("paths resolve against the scenario's folder and initial controls hold") {
  const Scenario s = parse("");
  CHECK(s.aircraft == (scenario_folder() / "plane.yaml").lexically_normal());
  const auto u = controls_at(s, 10.0);
  CHECK(u.throttle == 0.8);
  CHECK(u.brake_left == 1.0);
  CHECK(u.brake_right == 1.0);
}

TEST_CASE("set, ramp, step, sine and doublet give their textbook shapes") {
  const Scenario s = parse(
      "inputs:\n"
      "  - {t_s: 1, control: elevator, set: -0.2}\n"
      "  - {t_s: 2, control: elevator, ramp: 0.2, duration_s: 4}\n"
      "  - {t_s: 3, control: aileron, step: 0.5, duration_s: 1}\n"
      "  - {t_s: 10, control: rudder, sine: 0.3, frequency_hz: 0.5, duration_s: 4}\n"
      "  - {t_s: 20, control: aileron, doublet: 0.4, duration_s: 2}\n");
  CHECK(controls_at(s, 0.5).elevator == 0.0);
  CHECK(controls_at(s, 1.5).elevator == -0.2);
  CHECK(controls_at(s, 4.0).elevator == doctest::Approx(0.0));  // half-way up the ramp
  CHECK(controls_at(s, 7.0).elevator == doctest::Approx(0.2));
  CHECK(controls_at(s, 3.5).aileron == 0.5);
  CHECK(controls_at(s, 4.5).aileron == 0.0);
  CHECK(controls_at(s, 10.5).rudder == doctest::Approx(0.3));  // quarter period of 2 s
  CHECK(controls_at(s, 11.5).rudder == doctest::Approx(-0.3));
  CHECK(controls_at(s, 14.5).rudder == 0.0);
  CHECK(controls_at(s, 20.5).aileron == 0.4);
  CHECK(controls_at(s, 21.5).aileron == -0.4);
  CHECK(controls_at(s, 22.5).aileron == 0.0);
}

TEST_CASE("an additive input never drives a control beyond its range") {
  const Scenario s = parse("inputs:\n  - {t_s: 1, control: throttle, step: 0.5}\n");
  CHECK(controls_at(s, 2.0).throttle == 1.0);
}

TEST_CASE("releasing the brakes is an event and a control input at once") {
  const Scenario s =
      parse("events:\n  - {t_s: 5, event: release_brakes}\n  - {t_s: 8, event: pause}\n");
  CHECK(controls_at(s, 4.9).brake_left == 1.0);
  CHECK(controls_at(s, 5.0).brake_right == 0.0);
  CHECK(events_between(s, 4.975, 5.0).size() == 1);
  CHECK(events_between(s, 5.0, 5.025).empty());
  CHECK(events_between(s, 0.0, 30.0).size() == 2);
}

TEST_CASE("bad scenarios fail before the first frame, naming file, line and key") {
  CHECK(error_of("inputs:\n  - {t_s: 1, control: elevatr, set: 0.1}\n") ==
        "s.yaml:14: inputs[0].control: unknown control 'elevatr' (known: elevator, aileron, "
        "rudder, throttle, flaps_deg, brake_left, brake_right, brakes, pitch_trim)");
  CHECK(error_of("inputs:\n  - {t_s: 1, control: throttle, set: 1.5}\n") ==
        "s.yaml:14: inputs[0].set: must lie in [0, 1] (got 1.5)");
  CHECK(error_of("inputs:\n  - {t_s: -1, control: throttle, set: 1}\n") ==
        "s.yaml:14: inputs[0].t_s: must not be negative (got -1)");
  CHECK(error_of("events:\n  - {t_s: .nan, event: pause}\n") ==
        "s.yaml:14: events[0].t_s: must be a finite number");
  CHECK(error_of("events:\n  - {t_s: 1, event: explode}\n").find("unknown event 'explode'") !=
        std::string::npos);
  CHECK(error_of("expect:\n  - {column: alt_m}\n") ==
        "s.yaml:14: expect[0]: needs at least one of min, max, max_abs");
  // 30 s at 40 Hz: log rows at the frames' ends, 0.025 to 30 s; a check from after the
  // last on could check none of them. From 30 s on it checks the last.
  CHECK(error_of("expect:\n  - {column: alt_m, min: 0, after_s: 100}\n") ==
        "s.yaml:14: expect[0].after_s: must lie in [0, 30], the scenario's log rows "
        "(duration_s 30 at 40 Hz): 100 would check none of them");
  CHECK(error_of("expect:\n  - {column: alt_m, min: 0, after_s: 30}\n") == "no error");
  CHECK(error_of("expect:\n  - {column: alt_m, min: 0, after_s: -1}\n") ==
        "s.yaml:14: expect[0].after_s: must not be negative (got -1)");
  CHECK(error_of("durations_s: 3\n") == "s.yaml:13: durations_s: unknown key");
}

TEST_CASE("an input or event timed after the last frame is refused: it would never happen") {
  // 30 s at 40 Hz: frames at 0, 0.025, ... 29.975 s, each taking what fell since the last.
  CHECK(error_of("events:\n  - {t_s: 30, event: pause}\n") ==
        "s.yaml:14: events[0].t_s: at 30 s it comes after the last frame, at 29.975 s "
        "(duration_s 30 at 40 Hz): it would never take effect");
  CHECK(error_of("inputs:\n  - {t_s: 29.99, control: throttle, set: 1}\n") ==
        "s.yaml:14: inputs[0].t_s: at 29.99 s it comes after the last frame, at 29.975 s "
        "(duration_s 30 at 40 Hz): it would never take effect");
  CHECK(error_of("inputs:\n  - {t_s: 99, control: throttle, set: 1}\n") ==
        "s.yaml:14: inputs[0].t_s: at 99 s it comes after the last frame, at 29.975 s "
        "(duration_s 30 at 40 Hz): it would never take effect");
  CHECK(error_of("events:\n  - {t_s: 29.975, event: pause}\n") == "no error");
  CHECK(error_of("inputs:\n  - {t_s: 0, control: throttle, set: 1}\n") == "no error");
}

TEST_CASE("a scenario's runway replaces the aircraft's and must be a runway one can roll on") {
  const Scenario s = parse("runway: {roughness_amplitude_m: 0.02, roughness_wavelength_m: 4}\n");
  REQUIRE(s.runway);
  CHECK(s.runway->roughness_amplitude_m == 0.02);
  CHECK(s.runway->roughness_wavelength_m == 4.0);
  CHECK(s.runway_line == 13);
  CHECK(!parse("").runway);
  CHECK(error_of("runway: {roughness_amplitude_m: 0.8}\n") ==
        "s.yaml:13: runway.roughness_amplitude_m: must lie in [0, 0.5]");
  CHECK(error_of("runway: {roughness_wavelength_m: 0}\n").find("runway.roughness_wavelength_m") !=
        std::string::npos);
  CHECK(error_of("runway: {bumps: 3}\n") == "s.yaml:13: runway.bumps: unknown key");

  // Applied to the SportStar, whose own runway is smooth: a rough runway adds the rolled
  // distance to the force model's states and the gear sees the new profile.
  const std::filesystem::path data = AW_SOURCE_DIR "/data/aircraft";
  const auto smooth = aw::aircraft::load_aircraft(data / "sportstar.yaml");
  const auto rough = on_scenario_runway(s, smooth);
  CHECK(rough.forces->state_size() == smooth.forces->state_size() + 1);
  const auto* airframe = dynamic_cast<const aw::aircraft::Airframe*>(rough.forces.get());
  REQUIRE(airframe != nullptr);
  CHECK(airframe->params().gear->runway.roughness_amplitude_m == 0.02);
  CHECK(on_scenario_runway(parse(""), smooth).forces == smooth.forces);  // nothing to change

  // A rigid body has no wheels: the scenario's line is named.
  Scenario bare = s;
  bare.aircraft = data / "rigid-body.yaml";
  try {
    (void)on_scenario_runway(bare, aw::aircraft::load_aircraft(bare.aircraft));
    FAIL("a runway for an aircraft without gear was accepted");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("s.yaml:13: runway: ") != std::string::npos);
  }
}

TEST_CASE("a flight-path angle belongs to a level trim, within +/-30 deg") {
  const std::string trimmed =
      "initial:\n  lat_deg: 49.15\n  lon_deg: 16.69\n  alt_m: 300\n  euler_deg: [0, 0, 276]\n"
      "  airspeed_mps: 28\n  trim: level\n";
  const auto with = [&](const std::string& extra) {
    std::string text =
        "aircraft: plane.yaml\nwashout: washout.yaml\nplatform: platform.yaml\n"
        "duration_s: 30\nrate_hz: 40\n" +
        trimmed + extra;
    return read_scenario(aw::YamlMap::load_string(text, "s.yaml"), scenario_folder());
  };
  CHECK(with("  flight_path_deg: -3\n").initial.flight_path_deg == -3.0);
  CHECK(with("").initial.flight_path_deg == 0.0);
  CHECK_THROWS_WITH_AS(with("  flight_path_deg: -45\n"),
                       "s.yaml:13: initial.flight_path_deg: must lie in [-30, 30] (got -45)",
                       aw::YamlError);
  CHECK(error_of("  flight_path_deg: -3\n").find("initial.flight_path_deg: needs trim: level") !=
        std::string::npos);
}

TEST_CASE("an initial state no aircraft could be in fails by key before the first frame") {
  CHECK(initial_error("  alt_m: 1000\n  ground_elevation_m: 5000\n") ==
        "s.yaml:10: initial.alt_m: 1000 m puts the CG below the ground, at 5000 m");
  CHECK(initial_error("  alt_m: -20\n") ==
        "s.yaml:10: initial.alt_m: -20 m puts the CG below the ground, at 0 m");
  CHECK(initial_error("  alt_m: 1000\n  ground_elevation_m: 5000\n  trim: ground\n") ==
        "no error");  // the ground trim puts it on its gear
  CHECK(initial_error("  alt_m: 100\n  velocity_ned_mps: [1e8, 0, 0]\n") ==
        "s.yaml:11: initial.velocity_ned_mps: each component must lie in [-1000, 1000] m/s "
        "(got 100000000)");
  CHECK(initial_error("  alt_m: 100\n  body_rates_dps: [0, 1e300, 0]\n") ==
        "s.yaml:11: initial.body_rates_dps: each component must lie in [-1000, 1000] deg/s "
        "(got 1e+300)");
  CHECK(initial_error("  alt_m: 100\n  airspeed_mps: 0\n  trim: level\n") ==
        "s.yaml:11: initial.airspeed_mps: trim: level needs a positive airspeed");
  CHECK(initial_error("  alt_m: 100\n  trim: ~\n") == "no error");  // no value: the default
  CHECK(initial_error("  alt_m: 100\n", "") ==
        "s.yaml:1: aircraft: not a file: " + scenario_folder().string() + "/");
}
