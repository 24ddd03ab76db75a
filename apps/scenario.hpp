// Scenario files (data/scenarios/*.yaml): what to fly, for how long, and what the pilot
// does when. A scenario names its aircraft, washout and platform files, the frame rate and
// duration, the initial condition, a time-tagged list of control inputs and events, and
// optional `expect` limits that make the run fail when a logged signal crosses them. It may
// also give the runway's surface (roughness), which replaces the aircraft file's.
//
// Control inputs combine as a flight-test engineer writes them: `set` and `ramp` define a
// piecewise-linear base value for a control; `step`, `sine` and `doublet` add to that base
// while active. All times are seconds of simulation time from the start of the run.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "aircraft/aircraft_params.hpp"
#include "aircraft/force_model.hpp"
#include "aircraft/landing_gear.hpp"
#include "common/yaml_reader.hpp"

namespace aw::apps {

enum class Control {
  elevator,
  aileron,
  rudder,
  throttle,
  flaps_deg,
  brake_left,
  brake_right,
  brakes,  // both brakes at once
  pitch_trim
};

enum class InputShape { set, ramp, step, sine, doublet };

struct ControlInput {
  double t_s = 0.0;
  Control control = Control::elevator;
  InputShape shape = InputShape::set;
  double value = 0.0;         // set: the value; ramp: the final value; others: amplitude
  double duration_s = 0.0;    // ramp, doublet, sine; step: 0 = held to the end
  double frequency_hz = 0.0;  // sine
  int line = 0;               // of its value in the scenario file, for messages
  int index = -1;             // its place in the file's inputs list; -1: added by an event
};

enum class EventKind { release_brakes, pause, resume, turbulence, wind, park };

struct Event {
  double t_s = 0.0;
  EventKind kind = EventKind::pause;
  std::string turbulence_level;  // turbulence: off | light | moderate | severe
  double wind_from_deg = 0.0;    // wind: direction the wind blows from, true north
  double wind_speed_mps = 0.0;
};

// A limit on one log column, checked over the whole run (or after after_s).
struct Expectation {
  std::string column;
  std::optional<double> min;
  std::optional<double> max;
  std::optional<double> max_abs;
  double after_s = 0.0;
  int line = 0;  // where it was written, for the failure message
};

enum class InitialTrim { none, level, ground };

struct InitialCondition {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double alt_m = 0.0;
  int alt_line = 0;  // where alt_m was written, for errors found once the aircraft exists
  double roll_deg = 0.0;
  double pitch_deg = 0.0;
  double heading_deg = 0.0;
  std::optional<std::array<double, 3>> velocity_ned_mps;
  std::optional<double> airspeed_mps;
  std::array<double, 3> body_rates_dps{0.0, 0.0, 0.0};
  InitialTrim trim = InitialTrim::none;
  int trim_line = 0;  // where trim was written, for a trim that fails once the aircraft exists
  // trim: level only: the flight-path angle to trim on, positive climbing (an approach
  // on a 3 deg glide path is -3).
  double flight_path_deg = 0.0;
  // Height of the ground (runway) above the ellipsoid; default: alt_m for a ground start,
  // else 0.
  std::optional<double> ground_elevation_m;
  aircraft::ControlInputs controls;  // controls at t = 0, before any input
  int flaps_line = 0;                // of controls.flaps_deg, where given

  // ground_elevation_m or its default.
  double ground_m() const {
    return ground_elevation_m.value_or(trim == InitialTrim::ground ? alt_m : 0.0);
  }
};

struct Scenario {
  std::string file;
  std::string description;
  std::filesystem::path aircraft;  // resolved against the scenario file's folder
  std::filesystem::path washout;
  std::filesystem::path platform;
  double duration_s = 60.0;
  double rate_hz = 40.0;
  InitialCondition initial;
  std::vector<ControlInput> inputs;  // sorted by time
  std::vector<Event> events;         // sorted by time
  std::vector<Expectation> expect;
  // The runway's surface, when the scenario chooses it: it replaces the aircraft file's
  // gear.runway (the airfield belongs to the scenario, the gear to the aircraft).
  std::optional<aircraft::RunwayParams> runway;
  int runway_line = 0;
};

// Reads and validates a scenario; throws YamlError naming file, key and line. Paths to
// the aircraft, washout and platform files are resolved relative to the scenario file.
Scenario load_scenario(const std::filesystem::path& file);
Scenario read_scenario(const YamlMap& root, const std::filesystem::path& folder);

// The aircraft as the scenario flies it: its gear on the scenario's runway, if the
// scenario names one. Throws, naming the scenario's line, if the aircraft has no gear.
aircraft::Aircraft on_scenario_runway(const Scenario& scenario, aircraft::Aircraft aircraft);

// The run's frames: frame k starts at exactly k / rate_hz (no running sum to drift), and a
// run of duration_s has frame_count of them, those that start before its end.
std::int64_t frame_count(double duration_s, double rate_hz);
double frame_start_s(std::int64_t k, double rate_hz);

// The controls at time t: the initial controls, then every input in order.
aircraft::ControlInputs controls_at(const Scenario& scenario, double t_s);

// The events whose time lies in (t0, t1]: what a frame from t0 to t1 must apply.
std::vector<Event> events_between(const Scenario& scenario, double t0_s, double t1_s);

const char* to_string(Control control);
const char* to_string(InputShape shape);  // its key in a scenario's inputs

}  // namespace aw::apps
