#include "aircraft/trim.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "aircraft/airframe.hpp"
#include "aircraft/attitude.hpp"
#include "aircraft/earth_frames.hpp"
#include "aircraft/equations_of_motion.hpp"
#include "aircraft/newton_solver.hpp"
#include "common/units.hpp"

namespace aw::aircraft {
namespace {

// The unknowns a trim solves for, in the order they sit in the solver's vector.
enum class Unknown {
  alpha,
  theta,
  throttle,
  elevator,
  phi,
  beta,
  aileron,
  rudder,
  altitude,
  creep
};

struct Formulation {
  std::vector<Unknown> unknowns;
  bool gamma_constraint = false;  // the flight-path residual is part of the system
  bool lateral = false;           // v, p, r residuals are part of the system
};

// The controls a trim solves for, within their travel (normalised: throttle 0..1, surfaces
// -1..1) give or take margin.
constexpr double kTravelMargin = 1e-3;
bool within_travel(const ControlInputs& u, double margin) {
  return u.throttle >= -margin && u.throttle <= 1.0 + margin &&
         std::abs(u.elevator) <= 1.0 + margin && std::abs(u.aileron) <= 1.0 + margin &&
         std::abs(u.rudder) <= 1.0 + margin;
}

// The first control beyond its travel (give or take margin) and its value, in words; empty
// if none is.
std::string beyond_travel(const ControlInputs& u, double margin) {
  const struct {
    const char* name;
    double value, lo;
  } controls[] = {{"throttle", u.throttle, 0.0},
                  {"elevator", u.elevator, -1.0},
                  {"aileron", u.aileron, -1.0},
                  {"rudder", u.rudder, -1.0}};
  for (const auto& c : controls) {
    if (!(c.value >= c.lo - margin && c.value <= 1.0 + margin)) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "%s %.4g (travel [%g, 1])", c.name, c.value, c.lo);
      return buf;
    }
  }
  return {};
}

// The controls within their travel: where the force model clamps them anyway.
ControlInputs clamped_to_travel(ControlInputs u) {
  u.throttle = std::clamp(u.throttle, 0.0, 1.0);
  u.elevator = std::clamp(u.elevator, -1.0, 1.0);
  u.aileron = std::clamp(u.aileron, -1.0, 1.0);
  u.rudder = std::clamp(u.rudder, -1.0, 1.0);
  return u;
}

// Points of the gear pressed into the ground: a flight trim there is not a flight.
int gear_points_on_ground(const Aircraft& aircraft, const FlightCondition& fc) {
  const auto* airframe = dynamic_cast<const Airframe*>(aircraft.forces.get());
  if (airframe == nullptr || !airframe->params().gear) return 0;
  const GearParams& gear = *airframe->params().gear;
  int n = 0;
  for (const ContactPoint& c : gear.points) {
    if (contact_height_m(gear, c, fc, aircraft.params.mass.cg_ref_m, 0.0) < 0.0) ++n;
  }
  return n;
}

Formulation formulate(const TrimTarget& t) {
  Formulation f;
  if (t.kind == TrimKind::ground) {
    // The wheels' friction is regularised (it grows with the slip over slip_speed_mps), so
    // thrust against set brakes is held at a creep speed, not at rest: without it the
    // trim would miss the brakes' force and its pitching moment, and the aircraft would
    // rock forward onto its nose wheel when the run starts.
    f.unknowns = {Unknown::altitude, Unknown::theta, Unknown::phi, Unknown::creep};
    return f;
  }
  f.unknowns = {Unknown::alpha, Unknown::theta, Unknown::elevator};
  if (!t.throttle) {
    f.unknowns.push_back(Unknown::throttle);
    f.gamma_constraint = true;
  }
  f.lateral = true;
  // Straight flight and pull-ups hold the wings level and solve sideslip; turns hold zero
  // sideslip (coordinated) and solve the bank; a sideslip trim holds its beta.
  const bool bank_solved = t.kind == TrimKind::turn || t.kind == TrimKind::sideslip;
  f.unknowns.push_back(bank_solved ? Unknown::phi : Unknown::beta);
  f.unknowns.push_back(Unknown::aileron);
  f.unknowns.push_back(Unknown::rudder);
  return f;
}

double typical(Unknown u) {
  switch (u) {
    case Unknown::alpha:
    case Unknown::theta:
    case Unknown::beta: return 0.1;
    case Unknown::phi: return 0.5;
    case Unknown::throttle:
    case Unknown::elevator:
    case Unknown::aileron:
    case Unknown::rudder: return 0.5;
    case Unknown::altitude: return 0.1;
    case Unknown::creep: return 0.01;
  }
  return 1.0;
}

// A point of the search: every quantity that defines the candidate state.
struct Candidate {
  double alpha = 0.05, beta = 0.0, theta = 0.05, phi = 0.0, altitude = 0.0;
  double creep_mps = 0.0;  // ground trims: forward speed at which the friction holds the thrust
  ControlInputs controls;
};

Candidate from_vector(const Formulation& f, const Candidate& base, const Eigen::VectorXd& x) {
  Candidate c = base;
  for (std::size_t i = 0; i < f.unknowns.size(); ++i) {
    const double v = x[static_cast<Eigen::Index>(i)];
    switch (f.unknowns[i]) {
      case Unknown::alpha: c.alpha = v; break;
      case Unknown::theta: c.theta = v; break;
      case Unknown::throttle: c.controls.throttle = v; break;
      case Unknown::elevator: c.controls.elevator = v; break;
      case Unknown::phi: c.phi = v; break;
      case Unknown::beta: c.beta = v; break;
      case Unknown::aileron: c.controls.aileron = v; break;
      case Unknown::rudder: c.controls.rudder = v; break;
      case Unknown::altitude: c.altitude = v; break;
      case Unknown::creep: c.creep_mps = v; break;
    }
  }
  return c;
}

Eigen::VectorXd to_vector(const Formulation& f, const Candidate& c) {
  Eigen::VectorXd x(static_cast<Eigen::Index>(f.unknowns.size()));
  for (std::size_t i = 0; i < f.unknowns.size(); ++i) {
    double v = 0.0;
    switch (f.unknowns[i]) {
      case Unknown::alpha: v = c.alpha; break;
      case Unknown::theta: v = c.theta; break;
      case Unknown::throttle: v = c.controls.throttle; break;
      case Unknown::elevator: v = c.controls.elevator; break;
      case Unknown::phi: v = c.phi; break;
      case Unknown::beta: v = c.beta; break;
      case Unknown::aileron: v = c.controls.aileron; break;
      case Unknown::rudder: v = c.controls.rudder; break;
      case Unknown::altitude: v = c.altitude; break;
      case Unknown::creep: v = c.creep_mps; break;
    }
    x[static_cast<Eigen::Index>(i)] = v;
  }
  return x;
}

// Body rates relative to the Earth for constant Euler rates (phi_dot = 0): Stevens &
// Lewis eq. 1.4-4 solved for P, Q, R.
Eigen::Vector3d body_rates(double phi, double theta, double theta_dot, double psi_dot) {
  return {-psi_dot * std::sin(theta),
          theta_dot * std::cos(phi) + psi_dot * std::sin(phi) * std::cos(theta),
          -theta_dot * std::sin(phi) + psi_dot * std::cos(phi) * std::cos(theta)};
}

InitialCondition initial_condition(const TrimTarget& t, const Candidate& c) {
  InitialCondition ic;
  ic.position = {t.lat_rad, t.lon_rad, t.kind == TrimKind::ground ? c.altitude : t.altitude_m};
  ic.attitude = {c.phi, c.theta, t.heading_rad};
  ic.velocity_axes = InitialCondition::VelocityAxes::body;
  if (t.kind == TrimKind::ground) {
    ic.velocity_mps = {c.creep_mps, 0.0, 0.0};
  } else {
    const double v = t.airspeed_mps;
    ic.velocity_mps = {v * std::cos(c.alpha) * std::cos(c.beta), v * std::sin(c.beta),
                       v * std::sin(c.alpha) * std::cos(c.beta)};
  }
  const double psi_dot = t.kind == TrimKind::turn ? t.turn_rate_radps : 0.0;
  const double theta_dot = t.kind == TrimKind::pull_up ? t.pull_up_radps : 0.0;
  ic.omega_b_radps = body_rates(c.phi, c.theta, theta_dot, psi_dot);
  return ic;
}

Environment trim_environment(const TrimTarget& t) {
  Environment env;
  env.flat_origin = {t.lat_rad, t.lon_rad, 0.0};
  env.ground_elevation_m = t.ground_elevation_m;
  return env;
}

// Everything a candidate implies: state, model states and the motion it produces.
struct Evaluated {
  InitialCondition ic;
  RigidBodyState state;
  std::vector<double> model_x;
  MotionEvaluation motion;
};

Evaluated evaluate(const Aircraft& aircraft, const Environment& env, const TrimTarget& t,
                   const Candidate& c) {
  Evaluated e;
  e.ic = initial_condition(t, c);
  e.state = rigid_body_state_from(aircraft.params, e.ic);
  const std::size_t n = aircraft.forces ? aircraft.forces->state_size() : 0;
  e.model_x.assign(n, 0.0);
  std::vector<double> model_xdot(n, 0.0);
  if (aircraft.forces) {
    const FlightCondition fc = flight_condition(aircraft.params, env, 0.0, e.state);
    aircraft.forces->initial_state_at(fc, c.controls, e.model_x);
  }
  e.motion = evaluate_motion(aircraft.params, aircraft.forces.get(), env, 0.0, e.state, e.model_x,
                             c.controls, model_xdot);
  return e;
}

void residuals(const Formulation& f, const TrimTarget& t, const Evaluated& e, Eigen::VectorXd& r) {
  const RigidBodyRates& d = e.motion.rates;
  Eigen::Index i = 0;
  if (t.kind == TrimKind::ground) {
    // At rest: vertical acceleration in NED, pitch and roll accelerations.
    const Eigen::Vector3d a_ned = e.motion.condition.r_nb * d.v_b_dot_mps2;
    r[i++] = a_ned.z();
    r[i++] = d.omega_dot_b_radps2.y();
    r[i++] = d.omega_dot_b_radps2.x();
    r[i++] = d.v_b_dot_mps2.x();
    return;
  }
  r[i++] = d.v_b_dot_mps2.x();
  r[i++] = d.v_b_dot_mps2.z();
  r[i++] = d.omega_dot_b_radps2.y();
  if (f.gamma_constraint) {
    const Eigen::Vector3d v_ned = e.motion.condition.v_ned_mps;
    r[i++] = (v_ned.z() + t.airspeed_mps * std::sin(t.gamma_rad)) / t.airspeed_mps;
  }
  r[i++] = d.v_b_dot_mps2.y();
  r[i++] = d.omega_dot_b_radps2.x();
  r[i++] = d.omega_dot_b_radps2.z();
}

double typical_residual(std::size_t index, const Formulation& f, const TrimTarget& t) {
  if (t.kind == TrimKind::ground) return index == 0 ? 0.1 : 0.1;
  const bool gamma_row = f.gamma_constraint && index == 3;
  return gamma_row ? 0.01 : 0.1;
}

// Lift and drag: the aerodynamic force in wind axes (Stevens & Lewis 2.3).
void fill_report(const Aircraft& aircraft, const Environment& env, const TrimTarget& t,
                 const Evaluated& e, TrimResult& r) {
  const auto* airframe = dynamic_cast<const Airframe*>(aircraft.forces.get());
  const FlightCondition& fc = e.motion.condition;
  std::vector<double> xdot(e.model_x.size(), 0.0);
  r.qbar_pa = 0.5 * fc.air.density_kgpm3 * fc.v_air_b_mps.squaredNorm();
  // At rest (or creeping) the forces are ~0 N and the coefficients a ratio of rounding.
  r.cl = r.cd = r.cm_cg = std::numeric_limits<double>::quiet_NaN();
  if (airframe == nullptr) return;
  const AirframeOutputs out = airframe->outputs(fc, r.controls, e.model_x, xdot);
  const double a = r.alpha_rad, b = r.beta_rad;
  const Eigen::Vector3d x_w(std::cos(a) * std::cos(b), std::sin(b), std::sin(a) * std::cos(b));
  const Eigen::Vector3d z_w(-std::sin(a), 0.0, std::cos(a));
  const Eigen::Vector3d y_w = z_w.cross(x_w);
  const Eigen::Vector3d f_aero = out.aero.force_b_n;
  r.lift_n = -f_aero.dot(z_w);
  r.drag_n = -f_aero.dot(x_w);
  r.side_force_n = f_aero.dot(y_w);
  for (double thrust : out.thrust_n) r.thrust_n += thrust;
  const ReferenceGeometry& ref = airframe->params().aero.reference;
  const double qs = r.qbar_pa * ref.wing_area_m2;
  if (r.qbar_pa >= kMinCoefficientQbarPa && qs > 0.0) {
    r.cl = r.lift_n / qs;
    r.cd = r.drag_n / qs;
    r.cm_cg = out.total.moment_b_nm.y() / (qs * ref.chord_m);
  }
  r.elevator_rad = out.surfaces[Surface::elevator];
  r.aileron_rad = out.surfaces[Surface::aileron];
  r.rudder_rad = out.surfaces[Surface::rudder];
  (void)env;
  (void)t;
}

// Wind-axis lift (Stevens & Lewis 2.3) of the airframe at a candidate.
double lift_n(const Aircraft& aircraft, const Airframe& airframe, const Environment& env,
              const TrimTarget& t, const Candidate& c) {
  const Evaluated e = evaluate(aircraft, env, t, c);
  std::vector<double> xdot(e.model_x.size(), 0.0);
  const AirframeOutputs out = airframe.outputs(e.motion.condition, c.controls, e.model_x, xdot);
  const Eigen::Vector3d z_w(-std::sin(c.alpha), 0.0, std::cos(c.alpha));
  return -out.aero.force_b_n.dot(z_w);
}

// Lift slope at the final iterate: zero or negative means the wing is past its maximum lift.
bool past_maximum_lift(const Aircraft& aircraft, const Environment& env, const TrimTarget& t,
                       Candidate c) {
  const auto* airframe = dynamic_cast<const Airframe*>(aircraft.forces.get());
  if (airframe == nullptr) return false;
  const double lift = lift_n(aircraft, *airframe, env, t, c);
  c.alpha += 0.5 * units::deg;
  return lift_n(aircraft, *airframe, env, t, c) <= lift;
}

std::string quantity_text(double v, const char* unit) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.4g %s", v, unit);
  return buf;
}

// The load factor (lift over weight) a manoeuvre needs: 1/cos(phi) in a level coordinated
// turn, cos(gamma) + V theta_dot / g in a pull-up, cos(gamma) otherwise.
double needed_load_factor(const TrimTarget& t) {
  constexpr double g = units::g0;
  if (t.kind == TrimKind::turn) return std::hypot(1.0, t.turn_rate_radps * t.airspeed_mps / g);
  if (t.kind == TrimKind::pull_up)
    return std::cos(t.gamma_rad) + t.airspeed_mps * t.pull_up_radps / g;
  return std::cos(t.gamma_rad);
}

// The largest load factor the wing and full thrust give at this speed: lift plus the
// thrust's share normal to the flight path, from -4 to 30 deg of angle of attack.
double greatest_load_factor(const Aircraft& aircraft, const Airframe& airframe,
                            const Environment& env, const TrimTarget& t, Candidate c) {
  c.controls.throttle = 1.0;
  double best = -std::numeric_limits<double>::infinity();
  for (int k = 0; k <= 34; ++k) {
    c.alpha = (-4.0 + k) * units::deg;
    c.theta = c.alpha + t.gamma_rad;
    const Evaluated e = evaluate(aircraft, env, t, c);
    std::vector<double> xdot(e.model_x.size(), 0.0);
    const AirframeOutputs out = airframe.outputs(e.motion.condition, c.controls, e.model_x, xdot);
    const Eigen::Vector3d z_w(-std::sin(c.alpha), 0.0, std::cos(c.alpha));
    double thrust = 0.0;
    for (double f : out.thrust_n) thrust += f;
    const double normal = -out.aero.force_b_n.dot(z_w) + thrust * std::sin(c.alpha);
    if (std::isfinite(normal)) best = std::max(best, normal);
  }
  return best / (aircraft.params.mass.mass_kg * units::g0);
}

// Names the limit that stops a failed trim, from where the search ended; why is the
// solver's own reason, residual its scaled residual there.
std::string explain_failure(const Aircraft& aircraft, const Environment& env, const TrimTarget& t,
                            const Candidate& c, const std::string& why, double residual) {
  char residual_text[48];
  std::snprintf(residual_text, sizeof residual_text, "; scaled residual %.2g remains", residual);
  const std::string newton = "Newton did not converge: " + why + residual_text;
  if (t.kind == TrimKind::ground) {
    if (std::abs(c.creep_mps) > 0.5) {
      return "the wheels' friction cannot hold the thrust at throttle " +
             quantity_text(c.controls.throttle, "(set the brakes or reduce power)") + " (" + why +
             ")";
    }
    return "no resting attitude on the gear (" + newton + ")";
  }
  const std::string speed = quantity_text(t.airspeed_mps, "m/s");
  const bool stalled = past_maximum_lift(aircraft, env, t, c);
  const auto at_limit = [](double x, double lo, double hi) {
    return x <= lo + 1e-6 || x >= hi - 1e-6;
  };
  if (const Evaluated e = evaluate(aircraft, env, t, c);
      gear_points_on_ground(aircraft, e.motion.condition) > 0) {
    return "the gear touches the ground at " + quantity_text(t.altitude_m, "m") + " (ground at " +
           quantity_text(t.ground_elevation_m, "m") + "): a flight trim needs height (" + why + ")";
  }
  // A turn or pull-up may need more lift than the wing (and the thrust) can give at any
  // angle of attack: then neither power nor the controls are the limit.
  if (const auto* airframe = dynamic_cast<const Airframe*>(aircraft.forces.get());
      airframe && (t.kind == TrimKind::turn || t.kind == TrimKind::pull_up)) {
    const double needed = needed_load_factor(t);
    const double greatest = greatest_load_factor(aircraft, *airframe, env, t, c);
    if (greatest < needed) {
      char buf[160];
      std::snprintf(
          buf, sizeof buf,
          "this %s needs a load factor of %.3g g, and the wing and full thrust give at most "
          "%.3g g at %s",
          t.kind == TrimKind::turn ? "turn" : "pull-up", needed, greatest, speed.c_str());
      return buf + std::string(" (") + why + ")";
    }
  }
  std::string what;
  if (!t.throttle) {
    // Where the solver stopped says little about why: the same flight at full and at idle
    // power (gamma then free) says whether the power runs out, and at which end.
    TrimTarget full = t;
    full.throttle = 1.0;
    const TrimResult at_full = trim(aircraft, full);
    std::optional<TrimResult> at_idle;
    if (!(at_full.converged && at_full.gamma_rad < t.gamma_rad)) {
      TrimTarget idle = t;
      idle.throttle = 0.0;
      at_idle = trim(aircraft, idle);
    }
    if (at_full.converged && at_full.gamma_rad < t.gamma_rad) {
      char buf[96];
      std::snprintf(buf, sizeof buf, " needs more power than is available (full power: %.2f deg)",
                    at_full.gamma_rad / units::deg);
      what = "throttle saturates at 1.0: " + speed + buf;
    } else if (at_idle && at_idle->converged && at_idle->gamma_rad > t.gamma_rad) {
      char buf[64];
      std::snprintf(buf, sizeof buf, " (idle: %.2f deg)", at_idle->gamma_rad / units::deg);
      what = "throttle saturates at 0.0: the drag at " + speed +
             " cannot hold this flight-path angle" + buf;
    } else if (!at_full.converged &&
               (stalled || at_full.message.find("stall") != std::string::npos)) {
      what = "throttle saturates at 1.0: " + speed + " is below the power-on stall speed";
    }
  }
  if (!what.empty()) {
  } else if (at_limit(c.controls.elevator, -1.0, 1.0)) {
    what = "the elevator reaches its limit" +
           std::string(stalled ? ": " + speed + " is below the stall speed" : "");
  } else if (stalled) {
    what = "the wing is past its maximum lift: " + speed + " is below the stall speed";
  } else if (at_limit(c.controls.aileron, -1.0, 1.0) || at_limit(c.controls.rudder, -1.0, 1.0)) {
    what = "the lateral controls reach their limits";
  }
  return what.empty() ? newton : what + " (" + why + ")";
}

// A first guess: the lift coefficient level flight needs, at a nominal lift slope.
Candidate first_guess(const Aircraft& aircraft, const Environment& env, const TrimTarget& t) {
  Candidate c;
  c.controls.flaps_deg = t.flaps_deg;
  c.controls.throttle = t.throttle.value_or(0.5);
  c.beta = t.kind == TrimKind::sideslip ? t.beta_rad : 0.0;
  if (t.kind == TrimKind::ground) {
    c.controls.throttle = t.throttle.value_or(0.0);
    c.controls.brake_left = t.brake_left;
    c.controls.brake_right = t.brake_right;
    // Level, at the height where the gear carries the weight: bisection on the vertical
    // acceleration between a height with every wheel in the air and one well compressed,
    // so Newton starts on the branch of the aircraft standing on its wheels.
    c.theta = 0.0;
    c.alpha = 0.0;
    double lowest = 1.0;
    if (const auto* a = dynamic_cast<const Airframe*>(aircraft.forces.get());
        a && a->params().gear) {
      lowest = -1e9;
      for (const ContactPoint& p : a->params().gear->points) {
        lowest = std::max(lowest, (p.position_m - aircraft.params.mass.cg_ref_m).z());
      }
    }
    double above = env.ground_elevation_m + lowest + 0.5,
           below = env.ground_elevation_m + lowest - 0.5;
    for (int i = 0; i < 60 && above - below > 1e-6; ++i) {
      c.altitude = 0.5 * (above + below);
      const Evaluated e = evaluate(aircraft, env, t, c);
      const double a_down = (e.motion.condition.r_nb * e.motion.rates.v_b_dot_mps2).z();
      (a_down > 0.0 ? above : below) = c.altitude;  // still falling: the rest is lower
    }
    c.altitude = 0.5 * (above + below);
    return c;
  }
  double cl_needed = 0.5;
  if (const auto* a = dynamic_cast<const Airframe*>(aircraft.forces.get())) {
    const double rho = air_state(aircraft.params.atmosphere, t.altitude_m).density_kgpm3;
    const double qs =
        0.5 * rho * t.airspeed_mps * t.airspeed_mps * a->params().aero.reference.wing_area_m2;
    const double g = aircraft.params.earth.model == EarthModel::flat
                         ? aircraft.params.earth.gravity_mps2
                         : 9.80665;
    if (qs > 0.0) cl_needed = aircraft.params.mass.mass_kg * g / qs;
  }
  c.alpha = std::clamp(cl_needed / 5.0, -0.1, 0.5);  // CL_alpha ~ 5 per radian
  if (t.kind == TrimKind::turn) {
    const double g = 9.80665;
    c.phi = std::atan(t.turn_rate_radps * t.airspeed_mps / g);
  }
  // The nominal slope ignores the camber and the flaps: a cambered wing with 30 deg of flap
  // at 1.2 V_S needs perhaps 6 deg where CL/5 says 15, past the stall, and Newton started
  // there climbs the back of the lift curve. So the lift curve itself is walked up, the
  // elevator at neutral, to the first angle whose lift carries the load factor the flight
  // needs (1/cos(phi) in a turn). If none up to 26 deg does (the F-16 slow, where thrust
  // carries part of the weight), the nominal guess stands.
  if (const auto* a = dynamic_cast<const Airframe*>(aircraft.forces.get()); a && cl_needed > 0.0) {
    const double needed = aircraft.params.mass.mass_kg * 9.80665 * std::cos(t.gamma_rad) /
                          std::max(std::cos(c.phi), 0.1);
    Candidate probe = c;
    double prev_alpha = 0.0, prev_lift = 0.0;
    for (int k = 0; k <= 30; ++k) {
      probe.alpha = (-4.0 + k) * units::deg;
      probe.theta = probe.alpha + t.gamma_rad;
      const double lift = lift_n(aircraft, *a, env, t, probe);
      if (!std::isfinite(lift)) continue;
      if (lift >= needed) {
        // Linear between the last two angles: within a fraction of a degree of the root.
        c.alpha = k == 0 ? probe.alpha
                         : prev_alpha + (probe.alpha - prev_alpha) * (needed - prev_lift) /
                                            (lift - prev_lift);
        break;
      }
      prev_alpha = probe.alpha;
      prev_lift = lift;
    }
  }
  c.theta = c.alpha + t.gamma_rad;
  return c;
}

}  // namespace

TrimResult trim(const Aircraft& aircraft, const TrimTarget& target,
                const std::optional<TrimResult>& guess) {
  if (!(target.airspeed_mps > 0.0) && target.kind != TrimKind::ground) {
    throw std::invalid_argument("trim: airspeed must be positive");
  }
  // Without forces nothing balances the weight; without gear nothing carries it at rest.
  const auto* airframe = dynamic_cast<const Airframe*>(aircraft.forces.get());
  if (!aircraft.forces ||
      (target.kind == TrimKind::ground && airframe && !airframe->params().gear)) {
    TrimResult r;
    r.message = !aircraft.forces ? "the aircraft has no force model (no aerodynamics, propulsion "
                                   "or gear in its data file): nothing balances its weight"
                                 : "the aircraft has no landing gear (no gear section in its data "
                                   "file): it cannot rest on the ground";
    r.residual_norm = std::numeric_limits<double>::infinity();
    r.cl = r.cd = r.cm_cg = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  const Environment env = trim_environment(target);
  const Formulation f = formulate(target);
  Candidate base = first_guess(aircraft, env, target);
  if (guess && guess->converged) {
    base.alpha = guess->alpha_rad;
    base.theta = guess->theta_rad;
    base.phi =
        target.kind == TrimKind::turn || target.kind == TrimKind::sideslip ? guess->phi_rad : 0.0;
    base.controls = guess->controls;
    base.controls.flaps_deg = target.flaps_deg;
    if (target.throttle) base.controls.throttle = *target.throttle;
  }

  const auto n = static_cast<Eigen::Index>(f.unknowns.size());
  Eigen::VectorXd x_scale(n), f_scale(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    x_scale[i] = typical(f.unknowns[static_cast<std::size_t>(i)]);
    f_scale[i] = typical_residual(static_cast<std::size_t>(i), f, target);
  }
  std::string refused;  // why the residual last refused a point
  const Residual residual = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    const Candidate c = from_vector(f, base, x);
    // An aircraft resting on its wheels is within a few degrees of level; attitudes far
    // from that (standing on the nose or a wing tip) are other equilibria of the contact
    // model, kept out of the search as points it may not step to.
    if (target.kind == TrimKind::ground && (std::abs(c.theta) > 0.35 || std::abs(c.phi) > 0.35)) {
      refused = "the steps leave the attitudes (within 20 deg of level) of an aircraft at rest";
      return false;
    }
    // Beyond a control's travel the force model clamps it, the residual stops changing
    // with it and the Jacobian turns singular: such points are refused too, so the line
    // search shortens a Newton step that would leave the travel (a trim at 0.77 throttle
    // from a start at 0.5 may first step past full throttle).
    if (target.kind != TrimKind::ground && !within_travel(c.controls, kTravelMargin)) {
      refused =
          "the steps take a control beyond its travel: " + beyond_travel(c.controls, kTravelMargin);
      return false;
    }
    const Evaluated e = evaluate(aircraft, env, target, c);
    if (target.kind != TrimKind::ground &&
        gear_points_on_ground(aircraft, e.motion.condition) > 0) {
      refused = "the steps put the gear into the ground";
      return false;
    }
    residuals(f, target, e, r);
    if (!r.allFinite()) {
      refused = "the accelerations are not finite there (the model's data end)";
      return false;
    }
    return true;
  };
  NewtonOptions options;
  options.residual_tolerance = 1e-9;
  const NewtonResult solved = solve_newton(residual, to_vector(f, base), x_scale, f_scale, options);

  Candidate c = from_vector(f, base, solved.x);
  // Controls beyond their travel are not an equilibrium the aircraft can fly.
  const bool within_limits = within_travel(c.controls, 1e-9);
  const std::string beyond = beyond_travel(c.controls, 1e-9);
  // Newton may end up to kTravelMargin beyond the travel; the force model clamps the
  // controls there, and so does the report.
  c.controls = clamped_to_travel(c.controls);
  TrimResult r;
  r.iterations = solved.iterations;
  r.residual_norm = solved.residual_norm;
  r.alpha_rad = c.alpha;
  r.beta_rad = c.beta;
  r.theta_rad = c.theta;
  r.phi_rad = c.phi;
  r.controls = c.controls;
  // Near the root the finite-difference Jacobian meets the model's rounding (gear contact,
  // table kinks), and the line search may stall there: a residual this small is an
  // equilibrium all the same (1e-6 of the scale is 1e-7 m/s^2).
  const double accept = target.kind == TrimKind::ground ? 1e-5 : 1e-7;
  r.converged = (solved.converged || solved.residual_norm <= accept) && within_limits;
  std::string why = solved.message;
  if (!within_limits) {
    why = "it ends with a control beyond its travel: " + beyond;
  } else if (solved.evaluation_failed && !refused.empty()) {
    why += ": " + refused;
  }
  r.message = r.converged ? (solved.converged
                                 ? solved.message
                                 : std::string("converged: residual below the acceptance level"))
                          : explain_failure(aircraft, env, target, c, why, solved.residual_norm);
  const Evaluated e = evaluate(aircraft, env, target, c);
  r.initial = e.ic;
  r.state = e.state;
  r.model_x = e.model_x;
  const Eigen::Vector3d v_ned = e.motion.condition.v_ned_mps;
  r.gamma_rad = target.kind == TrimKind::ground || target.airspeed_mps <= 0.0
                    ? 0.0
                    : std::asin(std::clamp(-v_ned.z() / target.airspeed_mps, -1.0, 1.0));
  fill_report(aircraft, env, target, e, r);
  return r;
}

LinearModel linearise(const Aircraft& aircraft, const TrimTarget& target, const TrimResult& t) {
  const Environment env = trim_environment(target);
  const RigidBodyState& s0 = t.state;
  const Eigen::Matrix3d r_en = aircraft.params.earth.model == EarthModel::flat
                                   ? Eigen::Matrix3d::Identity()
                                   : ned_to_ecef(target.lat_rad, target.lon_rad);
  const auto m = static_cast<Eigen::Index>(t.model_x.size());
  // x = [u v w p q r phi theta psi north east down], then the force model's own states z,
  // then u = [elevator aileron rudder throttle]: the same evaluate_motion the integrator
  // calls, with the model's states free.
  const auto f = [&](const Eigen::VectorXd& xu) {
    const Eigen::Vector3d v_b = xu.segment<3>(0);
    const Eigen::Vector3d omega_be = xu.segment<3>(3);
    const EulerAngles euler{xu[6], xu[7], xu[8]};
    const Eigen::Vector3d dp_ned = xu.segment<3>(9);
    InitialCondition ic = t.initial;
    ic.attitude = euler;
    ic.velocity_axes = InitialCondition::VelocityAxes::body;
    ic.velocity_mps = v_b;
    ic.omega_b_radps = omega_be;
    RigidBodyState s = rigid_body_state_from(aircraft.params, ic);
    s.position_m = s0.position_m + r_en * dp_ned;
    std::vector<double> model_x(t.model_x.size());
    for (Eigen::Index k = 0; k < m; ++k) model_x[static_cast<std::size_t>(k)] = xu[12 + k];
    ControlInputs u = t.controls;
    u.elevator += xu[12 + m];
    u.aileron += xu[13 + m];
    u.rudder += xu[14 + m];
    u.throttle += xu[15 + m];
    std::vector<double> model_xdot(t.model_x.size(), 0.0);
    const MotionEvaluation e = evaluate_motion(aircraft.params, aircraft.forces.get(), env, 0.0, s,
                                               model_x, u, model_xdot);
    const double sp = std::sin(euler.roll_rad), cp = std::cos(euler.roll_rad);
    const double tt = std::tan(euler.pitch_rad), ct = std::cos(euler.pitch_rad);
    const double p = omega_be.x(), q = omega_be.y(), r = omega_be.z();
    Eigen::VectorXd dx(12 + m);
    dx.segment<3>(0) = e.rates.v_b_dot_mps2;
    dx.segment<3>(3) = e.rates.omega_dot_b_radps2;
    dx[6] = p + tt * (q * sp + r * cp);  // Stevens & Lewis eq. 1.4-4
    dx[7] = q * cp - r * sp;
    dx[8] = (q * sp + r * cp) / ct;
    dx.segment<3>(9) = e.condition.v_ned_mps;
    for (Eigen::Index k = 0; k < m; ++k) dx[12 + k] = model_xdot[static_cast<std::size_t>(k)];
    return dx;
  };
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(16 + m), steps(16 + m);
  x0.segment<3>(0) = t.initial.velocity_mps;
  x0.segment<3>(3) = t.initial.omega_b_radps;
  x0[6] = t.initial.attitude.roll_rad;
  x0[7] = t.initial.attitude.pitch_rad;
  x0[8] = t.initial.attitude.yaw_rad;
  const double v = std::max(target.airspeed_mps, 1.0);
  steps.head<12>() << 1e-4 * v, 1e-4 * v, 1e-4 * v, 1e-5, 1e-5, 1e-5, 1e-5, 1e-5, 1e-5, 0.1, 0.1,
      0.1;
  for (Eigen::Index k = 0; k < m; ++k) {
    x0[12 + k] = t.model_x[static_cast<std::size_t>(k)];
    // Model states are angles (rad), power (%) or speeds (rad/s): a step relative to the
    // value, and 1e-5 of a radian where the value is near zero.
    steps[12 + k] = 1e-5 * std::max(1.0, std::abs(x0[12 + k]));
  }
  steps.tail<4>().setConstant(1e-4);
  const Eigen::MatrixXd j = central_difference_jacobian(f, x0, steps);
  LinearModel lm;
  lm.a_full = j.leftCols(12 + m);
  lm.b_full = j.rightCols(4);
  const ReducedModel reduced = reduce_to_slow_subspace(lm.a_full, lm.b_full, 12);
  lm.a = reduced.a;
  lm.b = reduced.b;
  lm.force_model_modes = reduced.eliminated_modes;
  lm.slowest_eliminated_radps = reduced.slowest_eliminated_radps;
  lm.reduction_converged = reduced.converged;
  const int lon[4] = {0, 2, 4, 7}, lat[4] = {1, 3, 5, 6};
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      lm.a_long(r, c) = lm.a(lon[r], lon[c]);
      lm.a_lat(r, c) = lm.a(lat[r], lat[c]);
    }
  }
  lm.modes = longitudinal_modes(lm.a_long);
  const auto lateral = lateral_modes(lm.a_lat);
  lm.modes.insert(lm.modes.end(), lateral.begin(), lateral.end());
  return lm;
}

}  // namespace aw::aircraft
