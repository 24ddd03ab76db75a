// The data files flown by the equations of motion: the C172P standing on its brakes, its
// take-off roll, a symmetric aircraft that never leaves its plane of symmetry, a glide
// whose ratio is the polar's, and a cruise whose track converges at the file's tolerances.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "aircraft/airframe.hpp"
#include "aircraft/simulation.hpp"
#include "aircraft/trim.hpp"
#include "common/units.hpp"

using namespace aw::aircraft;
namespace units = aw::units;

namespace {

constexpr double frame_s = 1.0 / 40.0;

Aircraft load(const std::string& name) {
  return load_aircraft(std::string(AW_SOURCE_DIR) + "/data/aircraft/" + name + ".yaml");
}

// CG height at which the lowest of the given contact points just touches the runway,
// level attitude.
double touching_height(const AirframeParams& p) {
  double h = 0.0;
  for (const ContactPoint& c : p.gear->points) h = std::max(h, c.position_m.z() - p.cg_m.z());
  return h;
}

InitialCondition on_ground(double h_m) {
  InitialCondition ic;
  ic.position.alt_m = h_m;
  ic.velocity_mps = Eigen::Vector3d::Zero();
  ic.omega_b_radps = Eigen::Vector3d::Zero();
  return ic;
}

}  // namespace

TEST_CASE("the C172P and the SportStar stand still on their brakes: -g, no creep in 60 s") {
  for (const char* name : {"c172p", "sportstar"}) {
    CAPTURE(name);
    Aircraft c172 = load(name);
    // A flat Earth, so that 'at rest' is inertial rest and the accelerometer reads -g.
    c172.params.earth.model = EarthModel::flat;
    c172.params.earth.gravity_mps2 = units::g0;
    // The gear's equilibrium, at 1e-6: the SportStar's real-time tolerances (1e-5, 1e-4
    // absolute) leave it 3e-3 m/s^2 from -g.
    c172.params.integrator.rtol = std::min(c172.params.integrator.rtol, 1e-6);
    c172.params.integrator.atol = std::min(c172.params.integrator.atol, 1e-6);
    const auto& af = dynamic_cast<const Airframe&>(*c172.forces);
    ControlInputs u;
    u.brake_left = u.brake_right = 1.0;
    Simulation sim(c172.params, c172.forces, on_ground(touching_height(af.params())), {}, u);
    double t = 0.0;
    for (; t < 10.0; t += frame_s) sim.advance_to(t + frame_s, u);
    const AircraftState settled = sim.state();
    for (; t < 70.0; t += frame_s) sim.advance_to(t + frame_s, u);
    const AircraftState later = sim.state();
    const Eigen::Vector3d g_b = later.q_nb.conjugate() * Eigen::Vector3d(0.0, 0.0, -units::g0);
    std::printf("%s at rest: pitch %.4f deg, f_cg (%.2e, %.2e, %.6f), creep %.3e m in 60 s\n", name,
                units::to_deg(later.euler.pitch_rad), later.f_cg_b_mps2.x(), later.f_cg_b_mps2.y(),
                later.f_cg_b_mps2.z(), (later.position_ned_m - settled.position_ned_m).norm());
    CHECK((later.f_cg_b_mps2 - g_b).norm() < 1e-3);
    CHECK((later.position_ned_m - settled.position_ned_m).norm() < 0.01);
    CHECK(!later.ground_impact);
  }
}

// The engine is JSBSim's IO-320 model (about 2.1 kN of static thrust at about 2540 rpm);
// the roll is the pilot's handbook's to within the stated range, with the handbook's
// short-field flaps 10 and with the flaps up (JSBSim's c172p takes off with either).
TEST_CASE("the C172P at 2400 lb, sea level ISA, full power reaches 55 KIAS in 230-330 m") {
  Aircraft c172 = load("c172p");
  c172.params.mass.mass_kg = 2400.0 * units::lbm;
  // A flat Earth at sea level: a 300 m roll does not feel the Earth's curvature.
  c172.params.earth.model = EarthModel::flat;
  c172.params.earth.gravity_mps2 = units::g0;
  const auto& af = dynamic_cast<const Airframe&>(*c172.forces);
  for (const double flaps_deg : {10.0, 0.0}) {
    CAPTURE(flaps_deg);
    // Full power on the brakes, then release.
    ControlInputs u;
    u.throttle = 1.0;
    u.flaps_deg = flaps_deg;
    ControlInputs hold = u;
    hold.brake_left = hold.brake_right = 1.0;
    Simulation sim(c172.params, c172.forces, on_ground(touching_height(af.params())), {}, hold);
    double t = 0.0;
    for (; t < 5.0; t += frame_s) sim.advance_to(t + frame_s, hold);
    const Eigen::Vector3d start = sim.state().position_ned_m;
    double distance = 0.0;
    const double t0 = t;
    while (sim.state().airspeed_mps < 55.0 * units::kt && t < t0 + 60.0) {
      sim.advance_to(t + frame_s, u);
      t += frame_s;
      distance = (sim.state().position_ned_m - start).head<2>().norm();
    }
    const auto stats = sim.stats();
    std::printf("C172P ground roll to 55 KIAS, flaps %.0f: %.1f m in %.1f s (%ld steps, %ld RHS)\n",
                flaps_deg, distance, t - t0, stats.steps, stats.rhs_evaluations);
    CHECK(sim.state().airspeed_mps >= 55.0 * units::kt);
    CHECK(distance > 230.0);
    CHECK(distance < 330.0);
  }
}

TEST_CASE("symmetric aircraft, symmetric inputs: sideslip stays below 1e-9") {
  // The F-16 without its engine's angular momentum (which couples pitch into yaw) is
  // mirror-symmetric in mass, geometry and data.
  Aircraft f16 = load("f16");
  const auto& af = dynamic_cast<const Airframe&>(*f16.forces);
  AirframeParams p = af.params();
  p.propulsion.jets.at(0).rotor_momentum_b_kgm2ps.setZero();
  auto symmetric = std::make_shared<const Airframe>(p);
  InitialCondition ic;
  // The textbook's sea-level trim at 500 ft/s (Table 3.6-2), over ground far below.
  ic.position.alt_m = 0.0;
  EnvironmentSettings env;
  env.ground_elevation_m = -3000.0;
  ic.velocity_axes = InitialCondition::VelocityAxes::body;
  const double alpha = 2.14 * units::deg;
  ic.velocity_mps = 152.4 * Eigen::Vector3d(std::cos(alpha), 0.0, std::sin(alpha));
  ic.omega_b_radps = Eigen::Vector3d::Zero();
  ic.attitude.pitch_rad = alpha;
  ControlInputs u;
  u.throttle = 0.137;
  Simulation sim(f16.params, symmetric, ic, env, u);
  double worst = 0.0;
  for (double t = 0.0; t < 30.0; t += frame_s) {
    // Trim elevator with a pull of one degree for half a second.
    u.elevator = (-0.756 - ((t > 2.0 && t < 2.5) ? 1.0 : 0.0)) / 25.0;
    sim.advance_to(t + frame_s, u);
    worst = std::max(worst, std::abs(sim.state().beta_rad));
    worst = std::max(worst, std::abs(sim.state().omega_b_radps.x()));
    worst = std::max(worst, std::abs(sim.state().omega_b_radps.z()));
  }
  CHECK(worst < 1e-9);
}

TEST_CASE("an engine-off glide at best L/D has the glide ratio of the SportStar's polar") {
  Aircraft s = load("sportstar");
  const auto& af = dynamic_cast<const Airframe&>(*s.forces);
  AirframeParams p = af.params();
  p.propulsion.pistons.clear();
  auto glider = std::make_shared<const Airframe>(p);
  // The polar's best L/D: CL_wb = sqrt(CD0 / k) (file: CD0 0.028, k 0.054) on the linear
  // part of the lift table (0.257 at 0 deg, 0.686 at 5 deg).
  const double cl_best = std::sqrt(0.028 / 0.054);
  const double alpha_best_deg = (cl_best - 0.257) / (0.686 - 0.257) * 5.0;
  // Elevator for zero pitching moment at that alpha, found on the model by bisection.
  auto cm_at = [&](double elevator) {
    FlightCondition fc;
    fc.altitude_m = fc.height_agl_m = 1500.0;
    const double a = alpha_best_deg * units::deg;
    fc.v_air_b_mps = 40.0 * Eigen::Vector3d(std::cos(a), 0.0, std::sin(a));
    ControlInputs u;
    u.elevator = elevator;
    std::vector<double> x(glider->state_size()), xdot(glider->state_size());
    glider->initial_state_at(fc, u, x);
    return glider->evaluate(fc, u, x, xdot).moment_b_nm.y();
  };
  double lo = -1.0, hi = 1.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (cm_at(mid) > 0.0 ? lo : hi) = mid;
  }
  ControlInputs u;
  u.elevator = 0.5 * (lo + hi);
  InitialCondition ic;
  // Start near the steady glide (V from L = W at the best-L/D lift, ISA at 3000 m) and
  // let the phugoid die out over 15 minutes.
  ic.position.alt_m = 3000.0;
  ic.velocity_axes = InitialCondition::VelocityAxes::body;
  const double a0 = alpha_best_deg * units::deg;
  const double v0 = std::sqrt(2.0 * 600.0 * units::g0 / (0.909 * 10.578 * cl_best));
  ic.velocity_mps = v0 * Eigen::Vector3d(std::cos(a0), 0.0, std::sin(a0));
  ic.omega_b_radps = Eigen::Vector3d::Zero();
  ic.attitude.pitch_rad = a0 - std::atan(1.0 / 12.8);
  Simulation sim(s.params, glider, ic, {}, u);
  double t = 0.0;
  for (; t < 899.0; t += frame_s) sim.advance_to(t + frame_s, u);
  const AircraftState before = sim.state();
  for (; t < 900.0; t += frame_s) sim.advance_to(t + frame_s, u);
  const AircraftState st = sim.state();
  const double glide_ratio = st.v_ned_mps.head<2>().norm() / st.v_ned_mps.z();
  // Descending into denser air the glider slows, and the kinetic energy it gives up pays
  // part of the drag: L/D = cos(gamma) / (sin(gamma) - (dV/dt) / g), gamma the descent angle.
  const double gamma = std::atan(1.0 / glide_ratio);
  const double dv_dt = (st.v_ned_mps.norm() - before.v_ned_mps.norm()) / (st.t_s - before.t_s);
  const double lift_to_drag = std::cos(gamma) / (std::sin(gamma) - dv_dt / units::g0);
  // The polar at the flown alpha and elevator, from the file's tables: CL = CL_wb(alpha) +
  // 0.36 de, CD = 0.028 + 0.054 CL_wb^2 (clean, out of ground effect, no sideslip).
  const double alpha_deg = units::to_deg(st.alpha_rad);
  const double cl_wb = 0.257 + (0.686 - 0.257) * alpha_deg / 5.0;
  const double de = u.elevator * 25.0 * units::deg;
  const double polar = (cl_wb + 0.36 * de) / (0.028 + 0.054 * cl_wb * cl_wb);
  std::printf(
      "SportStar glide: alpha %.3f deg, glide ratio %.4f, L/D flown %.4f, polar %.4f, "
      "(L/D)max %.4f\n",
      alpha_deg, glide_ratio, lift_to_drag, polar, 1.0 / (2.0 * std::sqrt(0.028 * 0.054)));
  CHECK(lift_to_drag == doctest::Approx(polar).epsilon(1e-3));
  CHECK(alpha_deg == doctest::Approx(alpha_best_deg).epsilon(0.02));
}

TEST_CASE("the C172P touches down at 1 m/s sink without a numerical bounce") {
  Aircraft c172 = load("c172p");
  c172.params.earth.model = EarthModel::flat;
  c172.params.earth.gravity_mps2 = units::g0;
  const auto& af = dynamic_cast<const Airframe&>(*c172.forces);
  // Wheels 0.2 m above the runway, level, 25 m/s forward (flaps 30, idle: the wing still
  // carries part of the weight) and sinking at 1 m/s.
  InitialCondition ic = on_ground(touching_height(af.params()) + 0.2);
  ic.velocity_mps = Eigen::Vector3d(25.0, 0.0, 1.0);
  ControlInputs u;
  u.flaps_deg = 30.0;
  Simulation sim(c172.params, c172.forces, ic, {}, u);
  const double start_alt = sim.state().position.alt_m;
  double highest_after_contact = -1e9;
  bool touched = false;
  for (double t = 0.0; t < 10.0; t += frame_s) {
    sim.advance_to(t + frame_s, u);
    const AircraftState st = sim.state();
    touched = touched || st.position.alt_m < touching_height(af.params());
    if (touched) highest_after_contact = std::max(highest_after_contact, st.position.alt_m);
  }
  const auto stats = sim.stats();
  std::printf(
      "C172P touchdown: highest CG after contact %.3f m (start %.3f m), %ld steps, "
      "%ld RHS, %ld root returns in 10 s\n",
      highest_after_contact, start_alt, stats.steps, stats.rhs_evaluations, stats.root_returns);
  CHECK(touched);
  CHECK(!sim.state().ground_impact);
  // Energy only leaves through the dampers and friction: never back up to the start.
  CHECK(highest_after_contact < touching_height(af.params()) + 0.05);
  CHECK(std::abs(sim.state().v_ned_mps.z()) < 0.05);
  CHECK(stats.steps < 20000);
}

TEST_CASE("a cruise at the SportStar's tolerances tracks the converged one to a centimetre") {
  // Trimmed at 50 m/s, 1500 m, then a small elevator step: a phugoid for 300 s, at the
  // file's rtol 1e-5 / atol 1e-4 and at 1e-10. The position is held to atol in metres
  // (state_error_weights): a tolerance relative to the ECEF coordinates (the Earth's
  // radius) let it drift 2.2 m, in 12566 steps.
  Eigen::Vector3d end_m[2];
  long steps[2] = {0, 0};
  for (int run = 0; run < 2; ++run) {
    Aircraft a = load("sportstar");
    if (run == 1) a.params.integrator.rtol = a.params.integrator.atol = 1e-10;
    TrimTarget target;
    target.airspeed_mps = 50.0;
    target.altitude_m = 1500.0;
    target.lat_rad = 49.15 * units::deg;
    target.lon_rad = 16.69 * units::deg;
    target.heading_rad = 57.0 * units::deg;
    const TrimResult trimmed = trim(a, target);
    REQUIRE(trimmed.converged);
    Simulation sim(a.params, a.forces, trimmed.initial, {}, trimmed.controls);
    sim.set_state(0.0, trimmed.state, trimmed.model_x);
    ControlInputs u = trimmed.controls;
    u.elevator -= 0.01;
    for (int k = 1; k <= 300 * 40; ++k) sim.advance_to(k * frame_s, u);
    REQUIRE_FALSE(sim.ground_impact());
    end_m[run] = sim.rigid_body_state().position_m;
    steps[run] = sim.stats().steps;
  }
  CAPTURE(steps[1]);
  CHECK((end_m[0] - end_m[1]).norm() < 0.01);  // 3.5 mm measured
  CHECK(steps[0] < 12000);                     // 11585 measured
}
