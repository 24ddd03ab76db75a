// aeroworks trim: equilibrium and linear analysis from the command line (thesis 6.3).
//   aeroworks trim --aircraft FILE --airspeed V --altitude H [--gamma A] [--turn-rate R]
//                  [--pull-up R] [--sideslip A] [--throttle T] [--ground] [--xcg F]
//                  [--sweep airspeed=MIN:MAX:STEP] [--modes] [--format table|json|csv]
// Numbers are SI unless they carry a unit suffix (kt, ft, ft/s, deg, deg/s, rad/s).
#include <fmt/core.h>
#include <fmt/ranges.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "aircraft/airframe.hpp"
#include "aircraft/trim.hpp"
#include "apps/commands.hpp"
#include "apps/csv_log.hpp"
#include "apps/plots.hpp"
#include "apps/signals.hpp"
#include "common/units.hpp"

namespace aw::apps {
namespace {

using aircraft::TrimKind;
using aircraft::TrimResult;
using aircraft::TrimTarget;
using units::Dimension;

struct TrimOptions {
  std::string aircraft_file;
  std::string airspeed = "0", altitude = "0", gamma = "0", turn_rate, pull_up, sideslip;
  std::optional<double> throttle, xcg;
  double flaps_deg = 0.0;
  std::string lat = "0", lon = "0", heading = "0";
  bool ground = false, modes = false;
  std::string sweep;
  std::string format = "table";
  std::string out_dir = ".";
  // Which of the options with a default the command line gave.
  bool airspeed_given = false, altitude_given = false, gamma_given = false, out_given = false;
};

struct Sweep {
  std::string variable;  // airspeed, altitude or gamma
  std::vector<double> values;
};

double quantity(const std::string& option, const std::string& text, Dimension d) {
  try {
    return units::parse_quantity(text, d);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError(option, e.what());
  }
}

// A value of an option within [lo, hi], shown in the option's display unit (to_si each).
double within(const std::string& option, const char* what, double v, double lo, double hi,
              double to_si, const char* unit) {
  if (!(v >= lo * to_si && v <= hi * to_si)) {
    throw CLI::ValidationError(option, fmt::format("{} {:g} {} is outside [{:g}, {:g}] {}", what,
                                                   v / to_si, unit, lo, hi, unit));
  }
  return v;
}

// The range a trim variable may take, from the command line or a sweep: beyond any
// aircraft's flight envelope, and within the atmosphere's table. Given in the unit the
// README and the other angles' refusals use (deg for gamma), to_si each.
struct VariableRange {
  double lo, hi;
  double to_si;
  const char* unit;
};
VariableRange range_of(const std::string& variable) {
  if (variable == "altitude") return {-500.0, 30000.0, 1.0, "m"};
  if (variable == "gamma") return {-90.0, 90.0, units::deg, "deg"};
  return {0.0, 1000.0, 1.0, "m/s"};
}
double checked(const std::string& option, const std::string& variable, double v) {
  const VariableRange r = range_of(variable);
  return within(option, variable.c_str(), v, r.lo, r.hi, r.to_si, r.unit);
}

Sweep parse_sweep(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos)
    throw CLI::ValidationError("--sweep", "expected VARIABLE=MIN:MAX:STEP");
  Sweep s;
  s.variable = text.substr(0, eq);
  Dimension d = Dimension::speed;
  if (s.variable == "altitude") {
    d = Dimension::length;
  } else if (s.variable == "gamma") {
    d = Dimension::angle;
  } else if (s.variable != "airspeed") {
    throw CLI::ValidationError("--sweep", "unknown sweep variable '" + s.variable +
                                              "': the known ones are airspeed, altitude and gamma");
  }
  std::vector<std::string> parts;
  std::string rest = text.substr(eq + 1);
  for (std::size_t p; (p = rest.find(':')) != std::string::npos; rest = rest.substr(p + 1)) {
    parts.push_back(rest.substr(0, p));
  }
  parts.push_back(rest);
  if (parts.size() != 3) throw CLI::ValidationError("--sweep", "expected VARIABLE=MIN:MAX:STEP");
  const double lo = checked("--sweep", s.variable, quantity("--sweep", parts[0], d));
  const double hi = checked("--sweep", s.variable, quantity("--sweep", parts[1], d));
  const double step = quantity("--sweep", parts[2], d);
  if (!(step > 0.0) || !(hi >= lo))
    throw CLI::ValidationError("--sweep", "needs MIN <= MAX and STEP > 0");
  if (s.variable == "airspeed" && !(lo > 0.0))
    throw CLI::ValidationError("--sweep", "a flight trim needs a positive airspeed: MIN > 0");
  // Counted in doubles: a step too small for the span gives a count beyond any integer.
  const double count = std::floor((hi - lo) / step + 1e-9) + 1.0;
  if (!(count <= 10000.0)) throw CLI::ValidationError("--sweep", "more than 10000 points");
  const auto n = static_cast<std::size_t>(count);
  for (std::size_t i = 0; i < n; ++i) s.values.push_back(lo + static_cast<double>(i) * step);
  return s;
}

// Steady sideslip within the aerodynamic data (the F-16's tables end at 30 deg of beta), and
// turn rates beyond any aircraft's sustained turn (a fighter's is about 20 deg/s).
constexpr double kMaxSideslipDeg = 30.0;
constexpr double kMaxTurnRateDegps = 60.0;

TrimTarget target_of(const TrimOptions& o, const std::string& swept) {
  TrimTarget t;
  t.airspeed_mps =
      checked("--airspeed", "airspeed", quantity("--airspeed", o.airspeed, Dimension::speed));
  t.altitude_m =
      checked("--altitude", "altitude", quantity("--altitude", o.altitude, Dimension::length));
  t.gamma_rad = checked("--gamma", "gamma", quantity("--gamma", o.gamma, Dimension::angle));
  t.lat_rad = within("--lat", "latitude", quantity("--lat", o.lat, Dimension::angle), -90.0, 90.0,
                     units::deg, "deg");
  t.lon_rad = within("--lon", "longitude", quantity("--lon", o.lon, Dimension::angle), -180.0,
                     180.0, units::deg, "deg");
  t.heading_rad = quantity("--heading", o.heading, Dimension::angle);
  t.throttle = o.throttle;
  t.flaps_deg = o.flaps_deg;
  int kinds = 0;
  if (!o.turn_rate.empty()) {
    t.kind = TrimKind::turn;
    t.turn_rate_radps = within("--turn-rate", "turn rate",
                               quantity("--turn-rate", o.turn_rate, Dimension::angular_rate),
                               -kMaxTurnRateDegps, kMaxTurnRateDegps, units::deg, "deg/s");
    ++kinds;
  }
  if (!o.pull_up.empty()) {
    t.kind = TrimKind::pull_up;
    t.pull_up_radps = quantity("--pull-up", o.pull_up, Dimension::angular_rate);
    ++kinds;
  }
  if (!o.sideslip.empty()) {
    t.kind = TrimKind::sideslip;
    t.beta_rad =
        within("--sideslip", "sideslip", quantity("--sideslip", o.sideslip, Dimension::angle),
               -kMaxSideslipDeg, kMaxSideslipDeg, units::deg, "deg");
    ++kinds;
  }
  if (o.ground) {
    t.kind = TrimKind::ground;
    ++kinds;
  }
  if (kinds > 1) {
    throw CLI::ValidationError("--turn-rate/--pull-up/--sideslip/--ground",
                               "choose one flight condition");
  }
  if (t.kind != TrimKind::ground && !(t.airspeed_mps > 0.0) && swept != "airspeed") {
    throw CLI::ValidationError("--airspeed", "a flight trim needs a positive airspeed");
  }
  return t;
}

// Options that would have no effect in the combination given are refused, not ignored.
void refuse_conflicts(const TrimOptions& o, const std::optional<Sweep>& sweep) {
  if (o.ground) {
    const auto no_effect = [](const std::string& option, const char* why) {
      throw CLI::ValidationError(option, std::string("has no effect with --ground: ") + why);
    };
    if (o.airspeed_given) no_effect("--airspeed", "at rest the speed is the creep speed solved");
    if (o.altitude_given) no_effect("--altitude", "the aircraft stands on the ground at 0 m");
    if (o.gamma_given) no_effect("--gamma", "the aircraft does not fly a flight path");
    if (o.modes) no_effect("--modes", "the modes are those of a flight trim");
    if (sweep) no_effect("--sweep", "airspeed, altitude and flight-path angle are not trimmed");
  }
  if (o.throttle && o.gamma_given) {
    throw CLI::ValidationError("--gamma",
                               "has no effect with --throttle: the flight-path angle is solved");
  }
  if (sweep) {
    if (o.throttle && sweep->variable == "gamma") {
      throw CLI::ValidationError(
          "--sweep", "gamma cannot be swept with --throttle: the flight-path angle is solved");
    }
    const bool given = sweep->variable == "airspeed"   ? o.airspeed_given
                       : sweep->variable == "altitude" ? o.altitude_given
                                                       : o.gamma_given;
    if (given) {
      throw CLI::ValidationError("--sweep", "sweeps " + sweep->variable + ": give --sweep or --" +
                                                sweep->variable + ", not both");
    }
  } else if (o.out_given) {
    throw CLI::ValidationError("--out", "only a --sweep writes files");
  }
  if (o.modes && o.format == "csv") {
    throw CLI::ValidationError("--modes", "the modes are printed as table or json, not csv");
  }
}

// The flap deflections the aircraft's data allow (an aircraft without flaps: only 0).
void check_flaps(const aircraft::Aircraft& aircraft, double flaps_deg) {
  const std::string problem = aircraft::flap_setting_problem(aircraft, flaps_deg);
  if (!problem.empty()) throw CLI::ValidationError("--flaps", problem);
}

void set_swept(TrimTarget& t, const std::string& variable, double v) {
  if (variable == "airspeed") t.airspeed_mps = v;
  if (variable == "altitude") t.altitude_m = v;
  if (variable == "gamma") t.gamma_rad = v;
}

const char* kind_name(TrimKind k) {
  switch (k) {
    case TrimKind::straight: return "straight";
    case TrimKind::turn: return "turn";
    case TrimKind::pull_up: return "pull-up";
    case TrimKind::sideslip: return "sideslip";
    case TrimKind::ground: return "ground";
  }
  return "?";
}

struct Point {
  TrimTarget target;
  TrimResult result;
  std::optional<aircraft::LinearModel> linear;
};

// Coefficients and ratios mean something only with air flowing: at (near) zero dynamic
// pressure they are NaN, printed n/a (JSON: null).
bool has_coefficients(const TrimResult& r) {
  return r.qbar_pa >= aircraft::kMinCoefficientQbarPa && std::isfinite(r.cl);
}
double lift_over_drag(const TrimResult& r) {
  return has_coefficients(r) && r.drag_n != 0.0 ? r.lift_n / r.drag_n
                                                : std::numeric_limits<double>::quiet_NaN();
}

nlohmann::json to_json(const Point& p) {
  const TrimResult& r = p.result;
  const auto deg = [](double rad) { return units::to_deg(rad); };
  nlohmann::json j = {
      {"condition", kind_name(p.target.kind)},
      {"airspeed_mps", p.target.airspeed_mps},
      {"altitude_m", p.target.altitude_m},
      {"flaps_deg", p.target.flaps_deg},
      {"gamma_deg", deg(r.gamma_rad)},
      {"alpha_deg", deg(r.alpha_rad)},
      {"beta_deg", deg(r.beta_rad)},
      {"theta_deg", deg(r.theta_rad)},
      {"phi_deg", deg(r.phi_rad)},
      {"throttle", r.controls.throttle},
      {"elevator", r.controls.elevator},
      {"aileron", r.controls.aileron},
      {"rudder", r.controls.rudder},
      {"elevator_deg", deg(r.elevator_rad)},
      {"aileron_deg", deg(r.aileron_rad)},
      {"rudder_deg", deg(r.rudder_rad)},
      {"thrust_n", r.thrust_n},
      {"lift_n", r.lift_n},
      {"drag_n", r.drag_n},
      {"cl", r.cl},
      {"cd", r.cd},
      {"l_over_d", lift_over_drag(r)},
      {"cm_cg", r.cm_cg},
      {"qbar_pa", r.qbar_pa},
      {"residual_norm", r.residual_norm},
      {"iterations", r.iterations},
      {"converged", r.converged},
      {"message", r.message},
  };
  if (p.linear) {
    nlohmann::json modes = nlohmann::json::array();
    for (const aircraft::Mode& m : p.linear->modes) {
      modes.push_back({{"name", m.name},
                       {"real", m.real},
                       {"imag", m.imag},
                       {"wn_rad_s", m.wn_rad_s},
                       {"zeta", m.zeta},
                       {"period_s", m.period_s},
                       {"time_constant_s", m.time_constant_s},
                       {"time_to_double_s", m.time_to_double_s}});
    }
    j["modes"] = modes;
    // What the reduction to the rigid body eliminated (actuators, filters, engine).
    nlohmann::json eliminated = nlohmann::json::array();
    for (const aircraft::Mode& m : p.linear->force_model_modes) {
      eliminated.push_back({{"real", m.real}, {"imag", m.imag}, {"wn_rad_s", m.wn_rad_s}});
    }
    j["force_model_modes"] = eliminated;
    j["reduction_converged"] = p.linear->reduction_converged;
  }
  return j;
}

void print_table(const Point& p, const std::string& aircraft_name) {
  const TrimResult& r = p.result;
  const auto deg = [](double rad) { return units::to_deg(rad); };
  fmt::print("{} — {} trim at {:.2f} m/s TAS, {:.0f} m, flaps {:g} deg: {}\n", aircraft_name,
             kind_name(p.target.kind), p.target.airspeed_mps, p.target.altitude_m,
             p.target.flaps_deg, r.converged ? "converged" : "FAILED");
  if (!r.converged) fmt::print("  {}\n", r.message);
  fmt::print(
      "  alpha {:8.3f} deg   beta {:8.3f} deg   theta {:8.3f} deg   phi {:8.3f} deg   gamma "
      "{:7.3f} deg\n",
      deg(r.alpha_rad), deg(r.beta_rad), deg(r.theta_rad), deg(r.phi_rad), deg(r.gamma_rad));
  fmt::print(
      "  throttle {:.4f}   elevator {:+.3f} deg   aileron {:+.3f} deg   rudder {:+.3f} deg\n",
      r.controls.throttle, deg(r.elevator_rad), deg(r.aileron_rad), deg(r.rudder_rad));
  const bool coefficients = has_coefficients(r);
  const double l_over_d = lift_over_drag(r);
  fmt::print("  thrust {:.1f} N   lift {:.1f} N   drag {:.1f} N   L/D {}\n", r.thrust_n, r.lift_n,
             r.drag_n, std::isfinite(l_over_d) ? fmt::format("{:.2f}", l_over_d) : "n/a");
  fmt::print("  CL {}   CD {}   Cm(CG) {}   qbar {:.1f} Pa\n",
             coefficients ? fmt::format("{:.4f}", r.cl) : "n/a",
             coefficients ? fmt::format("{:.5f}", r.cd) : "n/a",
             coefficients ? fmt::format("{:.2e}", r.cm_cg) : "n/a", r.qbar_pa);
  fmt::print("  residual {:.2e} after {} iterations\n", r.residual_norm, r.iterations);
  if (p.linear) {
    fmt::print("  {:<22} {:>10} {:>10} {:>9} {:>8} {:>9} {:>10}\n", "mode", "real", "imag",
               "wn rad/s", "zeta", "period s", "T/T2 s");
    // A real mode has no period, a divergent one no time constant (it doubles instead), a
    // neutral one neither: those are NaN, printed n/a.
    const auto seconds = [](double s) {
      return std::isfinite(s) ? fmt::format("{:.3f}", s) : std::string("n/a");
    };
    for (const aircraft::Mode& m : p.linear->modes) {
      const bool doubles = std::isfinite(m.time_to_double_s);
      fmt::print("  {:<22} {:>10.4f} {:>10.4f} {:>9.4f} {:>8.4f} {:>9} {:>10}{}\n", m.name, m.real,
                 m.imag, m.wn_rad_s, m.zeta, seconds(m.period_s),
                 seconds(doubles ? m.time_to_double_s : m.time_constant_s),
                 doubles ? " (doubles)" : "");
    }
    for (const aircraft::Mode& m : p.linear->force_model_modes) {
      fmt::print("  {:<22} {:>10.4f} {:>10.4f} {:>9.4f}   (eliminated)\n", m.name, m.real, m.imag,
                 m.wn_rad_s);
    }
    if (!p.linear->reduction_converged) {
      fmt::print("  the force model's states are held at trim: no slow subspace was found\n");
    }
  }
}

const std::vector<std::string> csv_columns{
    "airspeed_mps", "altitude_m", "gamma_deg",     "alpha_deg",    "beta_deg",
    "theta_deg",    "phi_deg",    "throttle",      "elevator_deg", "aileron_deg",
    "rudder_deg",   "thrust_n",   "lift_n",        "drag_n",       "cl",
    "cd",           "cm_cg",      "residual_norm", "iterations",   "converged"};

// A point that did not converge is no equilibrium: its row keeps what was asked (airspeed,
// altitude, and gamma where the target fixes it), Newton's residual and iterations and
// converged 0, and its other values are NaN, so that neither the sweep's plot nor a
// spreadsheet draws Newton's last iterate as a trim (the table and JSON still give it).
// Whether the target fixes the flight-path angle (a given throttle solves for it, and a
// trim on the ground has none).
bool fixes_gamma(const TrimTarget& t) {
  return !t.throttle && t.kind != TrimKind::ground;
}

std::vector<double> csv_row(const Point& p) {
  const TrimResult& r = p.result;
  const auto deg = [](double rad) { return units::to_deg(rad); };
  if (!r.converged) {
    const double none = std::numeric_limits<double>::quiet_NaN();
    const bool gamma_given = fixes_gamma(p.target);
    std::vector<double> row(csv_columns.size(), none);
    const auto set = [&](const std::string& column, double v) {
      const auto at = std::find(csv_columns.begin(), csv_columns.end(), column);
      row[static_cast<std::size_t>(at - csv_columns.begin())] = v;
    };
    set("airspeed_mps", p.target.airspeed_mps);
    set("altitude_m", p.target.altitude_m);
    set("gamma_deg", gamma_given ? deg(p.target.gamma_rad) : none);
    set("residual_norm", r.residual_norm);
    set("iterations", static_cast<double>(r.iterations));
    set("converged", 0.0);
    return row;
  }
  return {p.target.airspeed_mps,
          p.target.altitude_m,
          deg(r.gamma_rad),
          deg(r.alpha_rad),
          deg(r.beta_rad),
          deg(r.theta_rad),
          deg(r.phi_rad),
          r.controls.throttle,
          deg(r.elevator_rad),
          deg(r.aileron_rad),
          deg(r.rudder_rad),
          r.thrust_n,
          r.lift_n,
          r.drag_n,
          r.cl,
          r.cd,
          r.cm_cg,
          r.residual_norm,
          static_cast<double>(r.iterations),
          r.converged ? 1.0 : 0.0};
}

int run_trim(const TrimOptions& o) {
  std::optional<Sweep> sweep;
  if (!o.sweep.empty()) sweep = parse_sweep(o.sweep);
  refuse_conflicts(o, sweep);
  const TrimTarget base = target_of(o, sweep ? sweep->variable : std::string());
  const aircraft::Aircraft aircraft = aircraft::load_aircraft(o.aircraft_file, o.xcg);
  check_flaps(aircraft, o.flaps_deg);
  const std::filesystem::path dir = o.out_dir;
  if (sweep) prepare_out_folder(dir);  // made and tried before any point is trimmed
  std::vector<Point> points;
  const std::vector<double> values = sweep ? sweep->values : std::vector<double>{0.0};
  std::optional<TrimResult> previous;
  for (double v : values) {
    Point p;
    p.target = base;
    if (sweep) set_swept(p.target, sweep->variable, v);
    // Each point of a sweep starts from its converged neighbour: continuation.
    p.result = aircraft::trim(aircraft, p.target, previous);
    if (p.result.converged) previous = p.result;
    if (o.modes && p.result.converged && p.target.kind != TrimKind::ground) {
      p.linear = aircraft::linearise(aircraft, p.target, p.result);
    }
    points.push_back(std::move(p));
  }

  if (o.format == "json") {
    nlohmann::json all = nlohmann::json::array();
    for (const Point& p : points) all.push_back(to_json(p));
    fmt::print("{}\n", (points.size() == 1 ? all[0] : all).dump(2));
  } else if (o.format == "csv") {
    fmt::print("{}\n", fmt::join(csv_columns, ","));
    for (const Point& p : points) fmt::print("{}\n", fmt::join(csv_row(p), ","));
  } else {
    for (const Point& p : points) print_table(p, aircraft.params.name);
  }

  if (sweep) {
    const std::filesystem::path csv = dir / "trim_sweep.csv";
    // Every point, as on stdout: one that did not converge has converged 0 and no values
    // (csv_row), which gnuplot leaves undrawn while the axis still spans the whole sweep.
    {
      CsvLog log(csv, csv_columns);
      for (const Point& p : points) log.row(csv_row(p));
    }
    const std::string x_column = sweep->variable == "airspeed"   ? "airspeed_mps"
                                 : sweep->variable == "altitude" ? "altitude_m"
                                                                 : "gamma_deg";
    // A gap at the end of a sweep looks like the end of the sweep: the axis says so.
    const auto not_converged = std::count_if(points.begin(), points.end(),
                                             [](const Point& p) { return !p.result.converged; });
    const std::string x_label =
        not_converged == 0 ? x_column
                           : fmt::format("{} ({} of {} points did not converge and are not drawn)",
                                         x_column, not_converged, points.size());
    const std::vector<PlotPanel> panels{{"Throttle", "-", {"throttle"}},
                                        {"Angle of attack", "deg", {"alpha_deg"}},
                                        {"Elevator", "deg", {"elevator_deg"}},
                                        {"Pitch attitude", "deg", {"theta_deg"}}};
    // A stop signal while gnuplot draws ends the drawing, with no half-drawn image left,
    // and then the process (main); before it, one ends the program at once, as always.
    install_stop_handlers();
    std::string error;
    if (!draw_plots(csv, dir, "trim_sweep", panels, error, {x_column, x_label, "linespoints"},
                    [] { return stop_requested(); })) {
      fmt::print(stderr, "aeroworks trim: no plot: {}\n", error);
    } else if (o.format == "table") {
      fmt::print("sweep written to {} and plotted in {}/trim_sweep.png, .svg\n", csv.string(),
                 dir.string());
    }
  }

  int failed = 0;
  for (const Point& p : points) {
    if (!p.result.converged) {
      ++failed;
      // The asked flight-path angle too, where the target fixes one: a gamma sweep's
      // failures would otherwise read alike.
      const bool gamma_given = fixes_gamma(p.target);
      fmt::print(stderr, "aeroworks trim: {:.4g} m/s, {:.0f} m{}: {}\n", p.target.airspeed_mps,
                 p.target.altitude_m,
                 gamma_given ? fmt::format(", gamma {:.4g} deg", units::to_deg(p.target.gamma_rad))
                             : std::string(),
                 p.result.message);
    }
  }
  return failed == 0 ? 0 : 1;
}

}  // namespace

void register_trim_command(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<TrimOptions>();
  CLI::App* cmd =
      app.add_subcommand("trim", "Equilibrium (trim) and linear analysis of an aircraft");
  cmd->add_option("--aircraft", opts->aircraft_file, "Aircraft YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--airspeed", opts->airspeed, "True airspeed (m/s, or kt, ft/s, km/h)");
  cmd->add_option("--altitude", opts->altitude,
                  "Altitude above the ellipsoid or flat datum (m, or ft)");
  cmd->add_option("--gamma", opts->gamma, "Flight-path angle, climb positive (rad, or deg)");
  cmd->add_option("--turn-rate", opts->turn_rate,
                  "Coordinated turn at this heading rate (rad/s, or deg/s)");
  cmd->add_option("--pull-up", opts->pull_up, "Pull-up at this pitch rate (rad/s, or deg/s)");
  cmd->add_option("--sideslip", opts->sideslip, "Steady-heading sideslip angle (rad, or deg)");
  cmd->add_option("--throttle", opts->throttle,
                  "Fix the throttle (0..1) and solve the flight-path angle")
      ->check(finite_range(0.0, 1.0));
  cmd->add_option("--flaps", opts->flaps_deg,
                  "Flap deflection, degrees, within the aircraft's range")
      ->check(finite_range(-90.0, 90.0));
  cmd->add_flag("--ground", opts->ground, "Trim at rest on the landing gear");
  cmd->add_option("--xcg", opts->xcg,
                  "CG position as a fraction of the mean aerodynamic chord the data file defines")
      ->check(finite_range(-1.0, 2.0));
  cmd->add_option("--lat", opts->lat, "Latitude (rad, or deg)");
  cmd->add_option("--lon", opts->lon, "Longitude (rad, or deg)");
  cmd->add_option("--heading", opts->heading, "True heading (rad, or deg)");
  cmd->add_option("--sweep", opts->sweep, "Trim curve: airspeed|altitude|gamma=MIN:MAX:STEP");
  cmd->add_flag("--modes", opts->modes, "Linearise and name the modes");
  cmd->add_option("--format", opts->format, "Output format")
      ->check(CLI::IsMember({"table", "json", "csv"}));
  cmd->add_option("--out", opts->out_dir, "Folder for the sweep's CSV and plots (default: .)")
      ->check(non_empty_name("a folder name"));
  cmd->callback([cmd, opts, &exit_code] {
    opts->airspeed_given = cmd->count("--airspeed") > 0;
    opts->altitude_given = cmd->count("--altitude") > 0;
    opts->gamma_given = cmd->count("--gamma") > 0;
    opts->out_given = cmd->count("--out") > 0;
    exit_code = run_trim(*opts);
  });
}

}  // namespace aw::apps
