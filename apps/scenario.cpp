#include "apps/scenario.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "aircraft/airframe.hpp"

namespace aw::apps {
namespace {

struct ControlInfo {
  const char* name;
  Control control;
  double lo;
  double hi;
};

// The range each control may take; a scenario value outside it is an error at load time.
constexpr ControlInfo control_table[] = {
    {"elevator", Control::elevator, -1.0, 1.0},      {"aileron", Control::aileron, -1.0, 1.0},
    {"rudder", Control::rudder, -1.0, 1.0},          {"throttle", Control::throttle, 0.0, 1.0},
    {"flaps_deg", Control::flaps_deg, -90.0, 90.0},  {"brake_left", Control::brake_left, 0.0, 1.0},
    {"brake_right", Control::brake_right, 0.0, 1.0}, {"brakes", Control::brakes, 0.0, 1.0},
    {"pitch_trim", Control::pitch_trim, -1.0, 1.0},
};

const ControlInfo& info(Control c) {
  for (const ControlInfo& i : control_table) {
    if (i.control == c) return i;
  }
  return control_table[0];
}

Control parse_control(const YamlMap& m, const std::string& key) {
  const auto name = m.get<std::string>(key);
  for (const ControlInfo& i : control_table) {
    if (name == i.name) return i.control;
  }
  std::string known;
  for (const ControlInfo& i : control_table)
    known += std::string(known.empty() ? "" : ", ") + i.name;
  m.fail(key, "unknown control '" + name + "' (known: " + known + ")");
}

// Reads one control value and checks it against the control's range.
double control_value(const YamlMap& m, const std::string& key, Control c, bool amplitude) {
  const ControlInfo& i = info(c);
  if (!amplitude) return m.in_range(key, i.lo, i.hi);
  const double span = i.hi - i.lo;
  return m.in_range(key, -span, span);
}

double get_control(const aircraft::ControlInputs& u, Control c) {
  switch (c) {
    case Control::elevator: return u.elevator;
    case Control::aileron: return u.aileron;
    case Control::rudder: return u.rudder;
    case Control::throttle: return u.throttle;
    case Control::flaps_deg: return u.flaps_deg;
    case Control::brake_left:
    case Control::brakes: return u.brake_left;
    case Control::brake_right: return u.brake_right;
    case Control::pitch_trim: return u.pitch_trim;
  }
  return 0.0;
}

void put_control(aircraft::ControlInputs& u, Control c, double v) {
  const ControlInfo& i = info(c);
  v = std::clamp(v, i.lo, i.hi);
  switch (c) {
    case Control::elevator: u.elevator = v; break;
    case Control::aileron: u.aileron = v; break;
    case Control::rudder: u.rudder = v; break;
    case Control::throttle: u.throttle = v; break;
    case Control::flaps_deg: u.flaps_deg = v; break;
    case Control::brake_left: u.brake_left = v; break;
    case Control::brake_right: u.brake_right = v; break;
    case Control::brakes:
      u.brake_left = v;
      u.brake_right = v;
      break;
    case Control::pitch_trim: u.pitch_trim = v; break;
  }
}

aircraft::ControlInputs read_controls(const YamlMap& m) {
  aircraft::ControlInputs u;
  for (const ControlInfo& i : control_table) {
    if (m.has(i.name)) put_control(u, i.control, control_value(m, i.name, i.control, false));
  }
  m.finish();
  return u;
}

InitialCondition read_initial(const YamlMap& m) {
  InitialCondition ic;
  ic.lat_deg = m.in_range("lat_deg", -90.0, 90.0);
  ic.lon_deg = m.in_range("lon_deg", -180.0, 360.0);
  ic.alt_m = m.in_range("alt_m", -500.0, 30000.0);
  ic.alt_line = m.line_of("alt_m");
  const auto euler = m.array<3>("euler_deg");
  ic.roll_deg = euler[0];
  ic.pitch_deg = euler[1];
  ic.heading_deg = euler[2];
  if (std::abs(ic.pitch_deg) >= 90.0) m.fail("euler_deg", "pitch must lie within (-90, 90) deg");
  if (m.has("velocity_ned_mps") && m.has("airspeed_mps")) {
    m.fail("airspeed_mps", "give either velocity_ned_mps or airspeed_mps, not both");
  }
  // Bounds far beyond any aircraft's, which keep a typo (1e8) from reaching the integrator.
  const auto bounded = [&](const char* key, double bound, const char* unit) {
    const auto v = m.array<3>(key);
    for (const double x : v) {
      if (!(std::abs(x) <= bound)) {
        m.fail(key,
               fmt::format("each component must lie in [-{0}, {0}] {1} (got {2})", bound, unit, x));
      }
    }
    return v;
  };
  if (m.has("velocity_ned_mps")) ic.velocity_ned_mps = bounded("velocity_ned_mps", 1000.0, "m/s");
  if (m.has("airspeed_mps")) ic.airspeed_mps = m.in_range("airspeed_mps", 0.0, 1000.0);
  if (m.has("body_rates_dps")) ic.body_rates_dps = bounded("body_rates_dps", 1000.0, "deg/s");
  const auto trim = m.get_or<std::string>("trim", "none");
  if (m.has("trim")) ic.trim_line = m.line_of("trim");
  if (trim == "none") {
    ic.trim = InitialTrim::none;
  } else if (trim == "level") {
    ic.trim = InitialTrim::level;
    if (!ic.airspeed_mps) m.fail("trim", "trim: level needs airspeed_mps");
    if (!(*ic.airspeed_mps > 0.0)) m.fail("airspeed_mps", "trim: level needs a positive airspeed");
  } else if (trim == "ground") {
    ic.trim = InitialTrim::ground;
  } else {
    m.fail("trim", "must be none, level or ground (got '" + trim + "')");
  }
  if (m.has("flight_path_deg")) {
    if (ic.trim != InitialTrim::level) m.fail("flight_path_deg", "needs trim: level");
    ic.flight_path_deg = m.in_range("flight_path_deg", -30.0, 30.0);
  }
  if (m.has("ground_elevation_m"))
    ic.ground_elevation_m = m.in_range("ground_elevation_m", -500.0, 30000.0);
  // The ground trim puts the aircraft on its gear; any other start must have its CG above
  // the ground (the simulator's default elevation is 0 then).
  if (ic.trim != InitialTrim::ground && ic.alt_m < ic.ground_m()) {
    m.fail("alt_m",
           fmt::format("{} m puts the CG below the ground, at {} m", ic.alt_m, ic.ground_m()));
  }
  if (auto c = m.optional_map("controls")) {
    ic.controls = read_controls(*c);
    if (c->has("flaps_deg")) ic.flaps_line = c->line_of("flaps_deg");
  }
  m.finish();
  return ic;
}

// The keys that name an input's shape, in InputShape's order.
constexpr const char* shape_names[] = {"set", "ramp", "step", "sine", "doublet"};

// The time's upper bound, the last frame's start, is read_scenario's check.
ControlInput read_input(const YamlMap& m) {
  ControlInput in;
  in.t_s = m.non_negative("t_s");
  in.control = parse_control(m, "control");
  int found = 0;
  for (int k = 0; k < 5; ++k) {
    if (m.has(shape_names[k])) {
      ++found;
      in.shape = static_cast<InputShape>(k);
    }
  }
  if (found != 1) m.fail("exactly one of set, ramp, step, sine or doublet is needed");
  const std::string shape = shape_names[static_cast<int>(in.shape)];
  const bool additive = in.shape == InputShape::step || in.shape == InputShape::sine ||
                        in.shape == InputShape::doublet;
  in.value = control_value(m, shape, in.control, additive);
  in.line = m.line_of(shape);
  switch (in.shape) {
    case InputShape::set: break;
    case InputShape::step: in.duration_s = m.get_or<double>("duration_s", 0.0); break;
    case InputShape::ramp:
    case InputShape::doublet: in.duration_s = m.positive("duration_s"); break;
    case InputShape::sine:
      in.duration_s = m.positive("duration_s");
      in.frequency_hz = m.positive("frequency_hz");
      break;
  }
  if (in.duration_s < 0.0) m.fail("duration_s", "must not be negative");
  m.finish();
  return in;
}

// As read_input, the upper bound is read_scenario's.
Event read_event(const YamlMap& m) {
  Event e;
  e.t_s = m.non_negative("t_s");
  const auto kind = m.get<std::string>("event");
  if (kind == "release_brakes") {
    e.kind = EventKind::release_brakes;
  } else if (kind == "pause") {
    e.kind = EventKind::pause;
  } else if (kind == "resume") {
    e.kind = EventKind::resume;
  } else if (kind == "park") {
    e.kind = EventKind::park;
  } else if (kind == "turbulence") {
    e.kind = EventKind::turbulence;
    e.turbulence_level = m.get<std::string>("level");
    const auto& l = e.turbulence_level;
    if (l != "off" && l != "light" && l != "moderate" && l != "severe") {
      m.fail("level", "must be off, light, moderate or severe (got '" + l + "')");
    }
  } else if (kind == "wind") {
    e.kind = EventKind::wind;
    e.wind_from_deg = m.in_range("from_deg", 0.0, 360.0);
    e.wind_speed_mps = m.in_range("speed_mps", 0.0, 100.0);
  } else {
    m.fail("event", "unknown event '" + kind +
                        "' (known: release_brakes, pause, resume, park, "
                        "turbulence, wind)");
  }
  m.finish();
  return e;
}

Expectation read_expectation(const YamlMap& m) {
  Expectation x;
  x.line = m.line_of("column");
  x.column = m.get<std::string>("column");
  x.min = m.get_optional<double>("min");
  x.max = m.get_optional<double>("max");
  x.max_abs = m.get_optional<double>("max_abs");
  x.after_s = m.get_or<double>("after_s", 0.0);
  if (!x.min && !x.max && !x.max_abs) m.fail("needs at least one of min, max, max_abs");
  if (x.max_abs && *x.max_abs < 0.0) m.fail("max_abs", "must not be negative");
  if (x.min && x.max && *x.min > *x.max) m.fail("min", "is above max");
  m.finish();
  return x;
}

std::filesystem::path resolve(const YamlMap& m, const std::string& key,
                              const std::filesystem::path& folder) {
  const std::filesystem::path p = m.get<std::string>(key);
  const std::filesystem::path full = p.is_absolute() ? p : folder / p;
  if (!std::filesystem::exists(full)) m.fail(key, "no such file: " + full.string());
  if (!std::filesystem::is_regular_file(full)) m.fail(key, "not a file: " + full.string());
  return full.lexically_normal();
}

}  // namespace

const char* to_string(Control control) {
  return info(control).name;
}

const char* to_string(InputShape shape) {
  return shape_names[static_cast<int>(shape)];
}

Scenario read_scenario(const YamlMap& root, const std::filesystem::path& folder) {
  Scenario s;
  s.file = root.file();
  s.description = root.get_or<std::string>("description", "");
  s.aircraft = resolve(root, "aircraft", folder);
  s.washout = resolve(root, "washout", folder);
  s.platform = resolve(root, "platform", folder);
  s.duration_s = root.in_range("duration_s", 0.0, 86400.0);
  s.rate_hz = root.in_range("rate_hz", 20.0, 1000.0);
  s.initial = read_initial(root.map("initial"));
  // Each frame applies what falls since the last frame's start; what is timed after the
  // last frame would never take effect (time 0 is applied before the first).
  const std::int64_t frames = frame_count(s.duration_s, s.rate_hz);
  const double last_frame_s = frames > 0 ? frame_start_s(frames - 1, s.rate_hz) : 0.0;
  const auto reached = [&](const YamlMap& m, double t_s) {
    if (t_s <= last_frame_s + 1e-9) return;
    m.fail("t_s", "at " + format_number(t_s) + " s it comes after the last frame, at " +
                      format_number(last_frame_s) + " s (duration_s " +
                      format_number(s.duration_s) + " at " + format_number(s.rate_hz) +
                      " Hz): it would never take effect");
  };
  if (root.has("inputs")) {
    const YamlList l = root.list("inputs");
    for (std::size_t i = 0; i < l.size(); ++i) {
      s.inputs.push_back(read_input(l.map(i)));
      s.inputs.back().index = static_cast<int>(i);
      reached(l.map(i), s.inputs.back().t_s);
    }
  }
  if (root.has("events")) {
    const YamlList l = root.list("events");
    for (std::size_t i = 0; i < l.size(); ++i) {
      s.events.push_back(read_event(l.map(i)));
      reached(l.map(i), s.events.back().t_s);
      // Releasing the brakes is a control input as well: both brakes go to zero then.
      if (s.events.back().kind == EventKind::release_brakes) {
        s.inputs.push_back({s.events.back().t_s, Control::brakes, InputShape::set, 0.0, 0.0, 0.0});
      }
    }
  }
  if (const auto runway = root.optional_map("runway")) {
    s.runway = aircraft::read_runway_params(*runway);
    s.runway_line = root.line_of("runway");
  }
  if (root.has("expect")) {
    const YamlList l = root.list("expect");
    for (std::size_t i = 0; i < l.size(); ++i) {
      s.expect.push_back(read_expectation(l.map(i)));
      // A log row is stamped with its frame's end; a check from after the scenario's last
      // row on (its last frame's end) would apply to the park alone, or to nothing.
      const double after_s = s.expect.back().after_s;
      const double last_row_s = static_cast<double>(frames) / s.rate_hz;
      if (!(after_s >= 0.0)) {
        l.map(i).fail("after_s", "must not be negative (got " + format_number(after_s) + ")");
      }
      if (!(after_s <= last_row_s + 1e-9)) {
        l.map(i).fail("after_s", "must lie in [0, " + format_number(last_row_s) +
                                     "], the scenario's log rows (duration_s " +
                                     format_number(s.duration_s) + " at " +
                                     format_number(s.rate_hz) + " Hz): " + format_number(after_s) +
                                     " would check none of them");
      }
    }
  }
  root.finish();
  std::stable_sort(s.inputs.begin(), s.inputs.end(),
                   [](const ControlInput& a, const ControlInput& b) { return a.t_s < b.t_s; });
  std::stable_sort(s.events.begin(), s.events.end(),
                   [](const Event& a, const Event& b) { return a.t_s < b.t_s; });
  return s;
}

Scenario load_scenario(const std::filesystem::path& file) {
  const YamlMap root = YamlMap::load_file(file);
  return read_scenario(root, file.parent_path());
}

aircraft::Aircraft on_scenario_runway(const Scenario& scenario, aircraft::Aircraft aircraft) {
  if (!scenario.runway) return aircraft;
  // The gear's runway is part of the force model's parameters (a rough runway adds the
  // rolled distance to the model's states), so the model is rebuilt with it.
  const auto* airframe = dynamic_cast<const aircraft::Airframe*>(aircraft.forces.get());
  if (airframe == nullptr || !airframe->params().gear) {
    throw std::runtime_error(scenario.file + ":" + std::to_string(scenario.runway_line) +
                             ": runway: the aircraft " + scenario.aircraft.string() +
                             " has no landing gear to roll on it");
  }
  aircraft::AirframeParams p = airframe->params();
  p.gear->runway = *scenario.runway;
  aircraft.forces = std::make_shared<aircraft::Airframe>(std::move(p));
  return aircraft;
}

aircraft::ControlInputs controls_at(const Scenario& scenario, double t_s) {
  aircraft::ControlInputs u = scenario.initial.controls;
  // Base values: sets and ramps in time order, each starting from the value before it.
  for (const ControlInput& in : scenario.inputs) {
    if (in.t_s > t_s) break;
    if (in.shape == InputShape::set) {
      put_control(u, in.control, in.value);
    } else if (in.shape == InputShape::ramp) {
      const double from = get_control(u, in.control);
      const double f = std::min(1.0, (t_s - in.t_s) / in.duration_s);
      put_control(u, in.control, from + f * (in.value - from));
    }
  }
  // Additive shapes on top of the base, while active.
  aircraft::ControlInputs out = u;
  for (const ControlInput& in : scenario.inputs) {
    if (in.t_s > t_s) break;
    const double dt = t_s - in.t_s;
    double add = 0.0;
    switch (in.shape) {
      case InputShape::set:
      case InputShape::ramp: continue;
      case InputShape::step:
        if (in.duration_s == 0.0 || dt < in.duration_s) add = in.value;
        break;
      case InputShape::sine:
        if (dt < in.duration_s)
          add = in.value * std::sin(2.0 * std::numbers::pi * in.frequency_hz * dt);
        break;
      case InputShape::doublet:
        if (dt < in.duration_s) add = (dt < 0.5 * in.duration_s) ? in.value : -in.value;
        break;
    }
    put_control(out, in.control, get_control(out, in.control) + add);
  }
  return out;
}

std::int64_t frame_count(double duration_s, double rate_hz) {
  return std::max<std::int64_t>(
      0, static_cast<std::int64_t>(std::ceil((duration_s - 1e-9) * rate_hz)));
}

double frame_start_s(std::int64_t k, double rate_hz) {
  return static_cast<double>(k) / rate_hz;
}

std::vector<Event> events_between(const Scenario& scenario, double t0_s, double t1_s) {
  std::vector<Event> out;
  for (const Event& e : scenario.events) {
    if (e.t_s > t0_s && e.t_s <= t1_s) out.push_back(e);
  }
  return out;
}

}  // namespace aw::apps
