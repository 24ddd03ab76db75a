#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "aircraft/earth_frames.hpp"
#include "aircraft/gravity.hpp"
#include "aircraft/simulation.hpp"
#include "aircraft/wgs84.hpp"
#include "tests/aircraft/rigid_bodies.hpp"
#include "tests/reference/free_fall.hpp"
#include "tests/reference/torque_free_body.hpp"

using namespace aw::aircraft;
using namespace aw::aircraft::test;
namespace ref = aw::reference;
constexpr double pi = std::numbers::pi;
constexpr double frame_s = 1.0 / 40.0;

namespace {

// Holds the body as the ground would: a force against gravity (known in NED at the start
// point, turned into body axes) and, since the Earth's rotation axis is not a principal
// axis of the body, the moment omega x (J omega) that keeps it turning with the Earth.
class Support : public ForceModel {
 public:
  Support(const MassProperties& mass, const Eigen::Vector3d& g_ned)
      : mg_ned_(mass.mass_kg * g_ned), inertia_(mass.inertia_kgm2) {}
  Wrench evaluate(const FlightCondition& c, const ControlInputs&, std::span<const double>,
                  std::span<double>) const override {
    Wrench w;
    w.force_b_n = -(c.r_nb.transpose() * mg_ned_);
    w.moment_b_nm = c.omega_b_radps.cross(inertia_ * c.omega_b_radps);
    return w;
  }

 private:
  Eigen::Vector3d mg_ned_;
  Eigen::Matrix3d inertia_;
};

Eigen::Vector3d gravity_ned_at(const Geodetic& p) {
  return ned_to_ecef(p.lat_rad, p.lon_rad).transpose() * gravity_ecef(geodetic_to_ecef(p));
}

}  // namespace

TEST_CASE("flat Earth: a tumbling body falls along the closed-form parabola") {
  InitialCondition ic;
  ic.position = {0.5, 0.1, 2000.0};
  ic.attitude = {0.3, 0.2, 1.0};
  ic.velocity_mps = {50.0, -20.0, -10.0};
  ic.omega_b_radps = {0.5, -0.3, 0.8};
  for (const IntegrationMethod method : {IntegrationMethod::adams, IntegrationMethod::bdf}) {
    AircraftParams p = body(EarthModel::flat, asymmetric);
    p.integrator.method = method;
    Simulation sim(p, nullptr, ic);
    const ref::FreeFall fall{{0.0, 0.0, -2000.0}, ic.velocity_mps, {0.0, 0.0, 9.80665}};
    double worst_p = 0.0;
    double worst_v = 0.0;
    for (int k = 1; k <= 400; ++k) {
      const double t = k * frame_s;
      sim.advance_to(t, {});
      const AircraftState s = sim.state();
      worst_p = std::max(worst_p, (s.position_ned_m - fall.position(t)).norm());
      worst_v = std::max(worst_v, (s.v_ned_mps - fall.velocity(t)).norm());
    }
    CHECK(worst_p < 1e-5);
    CHECK(worst_v < 1e-6);
    // An accelerometer at the CG of a falling body reads nothing.
    CHECK(sim.state().f_cg_b_mps2.norm() < 1e-6);
    CHECK(sim.state().position.alt_m ==
          doctest::Approx(2000.0 - 10.0 * -10.0 - 0.5 * 9.80665 * 100.0));
  }
}

TEST_CASE("automatic method: BDF near the ground and Adams above it, on the same parabola") {
  // Thrown up from 5 m at 40 m/s and caught at 8 s, before it lands: out of the band where
  // the roots are watched (event_guard_m: about 22 m at this speed), up to 87 m and back.
  InitialCondition ic;
  ic.position = {0.5, 0.1, 5.0};
  ic.attitude = {0.3, 0.2, 1.0};
  ic.velocity_mps = {10.0, 0.0, -40.0};
  ic.omega_b_radps = {0.5, -0.3, 0.8};
  AircraftParams p = body(EarthModel::flat, asymmetric);
  p.integrator.method = IntegrationMethod::automatic;
  Simulation sim(p, nullptr, ic);
  const ref::FreeFall fall{{0.0, 0.0, -5.0}, ic.velocity_mps, {0.0, 0.0, 9.80665}};
  double worst_p = 0.0;
  double worst_v = 0.0;
  std::vector<double> switch_heights_m;
  std::vector<long> setups_before;  // Newton matrix factorisations before a switching frame
  std::vector<long> setups_after;   // and after it
  for (int k = 1; k <= 320; ++k) {
    const double height_m = sim.state().position.alt_m;
    const IntegratorStats before = sim.stats();
    const double t = k * frame_s;
    sim.advance_to(t, {});
    if (sim.stats().method_switches != before.method_switches) {
      switch_heights_m.push_back(height_m);
      setups_before.push_back(before.linear_solver_setups);
      setups_after.push_back(sim.stats().linear_solver_setups);
    }
    const AircraftState s = sim.state();
    worst_p = std::max(worst_p, (s.position_ned_m - fall.position(t)).norm());
    worst_v = std::max(worst_v, (s.v_ned_mps - fall.velocity(t)).norm());
  }
  CHECK_FALSE(sim.ground_impact());
  CHECK(worst_p < 1e-5);
  CHECK(worst_v < 1e-6);
  CHECK(sim.stats().method_switches == 2);
  // BDF from the start; Adams once 10 m clear of the band on the way up (21.7 m + 10 m at
  // 34.5 m/s); BDF again on entering it on the way down (21.9 m at 37 m/s). A frame moves
  // the body by less than 1 m.
  REQUIRE(switch_heights_m.size() == 2);
  CHECK(switch_heights_m[0] > 31.5);
  CHECK(switch_heights_m[0] < 33.0);
  CHECK(switch_heights_m[1] > 20.5);
  CHECK(switch_heights_m[1] < 22.0);
  // Adams' frames factor no Newton matrix; BDF's do.
  CHECK(setups_before[0] > 0);
  CHECK(setups_before[1] == setups_after[0]);
  CHECK(sim.stats().linear_solver_setups > setups_before[1]);
}

TEST_CASE("flat Earth: a body held up reads (0, 0, -g) and its head rides a spin exactly") {
  // Level, at rest, with the support force: the accelerometer reads -g in body z.
  AircraftParams p = body(EarthModel::flat, asymmetric);
  InitialCondition ic;
  ic.position.alt_m = 10.0;
  Simulation held(p, std::make_shared<Support>(p.mass, Eigen::Vector3d(0, 0, 9.80665)), ic);
  held.advance_to(5.0, {});
  CHECK((held.state().f_cg_b_mps2 - Eigen::Vector3d(0, 0, -9.80665)).norm() < 1e-9);
  CHECK(held.state().load_factor == doctest::Approx(1.0));
  CHECK(held.state().position.alt_m == doctest::Approx(10.0).epsilon(1e-12));

  // Steady spin about a principal axis in free fall: the head, r from the CG, feels only
  // the centripetal term omega x (omega x r) = -omega^2 (r_x, r_y, 0).
  Simulation spin(body(EarthModel::flat, Eigen::Vector3d(1000, 1500, 2000).asDiagonal()), nullptr,
                  at_height(5000.0, {0, 0, 2.0}));
  spin.advance_to(3.0, {});
  const Eigen::Vector3d r = spin.params().pilot_head_b_m();  // (1, 0.5, -0.4)
  CHECK((spin.state().f_head_b_mps2 - Eigen::Vector3d(-4.0 * r.x(), -4.0 * r.y(), 0.0)).norm() <
        1e-8);
  CHECK(spin.state().omega_dot_b_radps2.norm() < 1e-12);
}

TEST_CASE("rotating Earth: a body at rest relative to the Earth stays put and reads -g_local") {
  const Geodetic where{45.0 * pi / 180.0, 10.0 * pi / 180.0, 500.0};
  const Eigen::Vector3d g_ned = gravity_ned_at(where);
  const AircraftParams p = body(EarthModel::wgs84, asymmetric);
  InitialCondition ic;
  ic.position = where;
  ic.attitude = {0.0, 0.0, 0.7};
  Simulation sim(p, std::make_shared<Support>(p.mass, g_ned), ic);
  const Eigen::Vector3d start = sim.state().position_ecef_m;
  for (int k = 1; k <= 4000; ++k) sim.advance_to(k * frame_s, {});
  const AircraftState s = sim.state();
  CHECK(s.t_s == doctest::Approx(100.0));
  CHECK((s.position_ecef_m - start).norm() < 1e-3);
  CHECK(s.v_ned_mps.norm() < 1e-5);
  // The attitude relative to the local level frame does not change either.
  CHECK(s.euler.yaw_rad == doctest::Approx(0.7).epsilon(1e-9));
  CHECK(std::abs(s.euler.pitch_rad) < 1e-9);
  // Specific force = -g_local in body axes; in a level frame nearly (0, 0, -g): the
  // plumb line of the J2 field tilts from the ellipsoid normal by < 1e-5 rad.
  const Eigen::Matrix3d r_bn = s.q_nb.toRotationMatrix().transpose();
  CHECK((s.f_cg_b_mps2 + r_bn * g_ned).norm() < 1e-8);
  CHECK(std::abs(s.f_cg_b_mps2.z() + g_ned.norm()) < 1e-9);
  CHECK(std::hypot(s.f_cg_b_mps2.x(), s.f_cg_b_mps2.y()) < 1e-4);
  // |g| matches Somigliana's surface value less the free-air gradient (3.086e-6 /s^2 per m).
  CHECK(g_ned.norm() ==
        doctest::Approx(wgs84::normal_gravity_somigliana(where.lat_rad) - 3.086e-6 * 500.0)
            .epsilon(2e-5));
  // The gyro reads the Earth's rotation.
  CHECK(s.omega_b_radps.norm() == doctest::Approx(wgs84::omega_e).epsilon(1e-9).scale(0));
}

TEST_CASE("rotating Earth: a body dropped from a tower lands east by the Coriolis amount") {
  const double lat = 45.0 * pi / 180.0;
  const double h = 300.0;
  InitialCondition ic;
  ic.position = {lat, 0.3, h};
  EnvironmentSettings env;
  env.ground_elevation_m = 0.0;
  Simulation sim(body(EarthModel::wgs84, asymmetric), nullptr, ic, env);
  const Eigen::Vector3d foot = geodetic_to_ecef({lat, 0.3, 0.0});
  int frames = 0;
  while (!sim.ground_impact() && frames < 1000) sim.advance_to(++frames * frame_s, {});
  REQUIRE(sim.ground_impact());
  const AircraftState s = sim.state();
  CHECK(s.ground_impact);
  CHECK(std::abs(s.height_agl_m) < 1e-6);
  const double g = gravity_ned_at({lat, 0.3, h / 2}).norm();
  CHECK(s.t_s == doctest::Approx(ref::drop_time_s(h, g)).epsilon(1e-4));
  const Eigen::Vector3d offset_ned = ned_to_ecef(lat, 0.3).transpose() * (s.position_ecef_m - foot);
  const double expected = ref::coriolis_east_deflection_m(s.t_s, g, wgs84::omega_e, lat);
  MESSAGE("east deflection " << offset_ned.y() << " m, analytic " << expected << " m");
  CHECK(expected == doctest::Approx(0.0805).epsilon(0.01).scale(0));
  CHECK(offset_ned.y() == doctest::Approx(expected).epsilon(0.01).scale(0));
  // The simulation stays stopped at the impact.
  sim.advance_to(s.t_s + 1.0, {});
  CHECK(sim.state().t_s == s.t_s);
}

TEST_CASE("torque-free asymmetric body conserves energy and inertial angular momentum") {
  const Eigen::Vector3d w0(0.4, 1.1, -0.7);
  for (const EarthModel earth : {EarthModel::flat, EarthModel::wgs84}) {
    const AircraftParams p = body(earth, asymmetric, 1e-12);
    InitialCondition ic;
    ic.position = {0.3, -1.2, 8000.0};
    ic.attitude = {0.2, -0.5, 2.0};
    Simulation sim(p, nullptr, ic, no_ground());
    // Give the body its rate w.r.t. inertial space directly.
    RigidBodyState s0 = sim.rigid_body_state();
    s0.omega_b_radps = w0;
    sim.set_state(0.0, s0);
    // Inertial axes: NED for the flat Earth; ECI = ECEF at t = 0 for the WGS-84 Earth.
    auto inertial_momentum = [&](double t) {
      const RigidBodyState& s = sim.rigid_body_state();
      const Eigen::Matrix3d r_xb = rotation_from_wxyz(s.q_wxyz);
      const Eigen::Vector3d h_b = ref::angular_momentum_b(p.mass.inertia_kgm2, s.omega_b_radps);
      return earth == EarthModel::flat ? Eigen::Vector3d(r_xb * h_b)
                                       : Eigen::Vector3d(eci_to_ecef(t).transpose() * r_xb * h_b);
    };
    const double e0 = ref::rotational_energy_j(p.mass.inertia_kgm2, w0);
    const Eigen::Vector3d h0 = inertial_momentum(0.0);
    double worst_e = 0.0;
    double worst_h = 0.0;
    double worst_hmag = 0.0;
    for (int k = 1; k <= 4000; ++k) {
      const double t = k * frame_s;
      sim.advance_to(t, {});
      const Eigen::Vector3d w = sim.rigid_body_state().omega_b_radps;
      worst_e =
          std::max(worst_e, std::abs(ref::rotational_energy_j(p.mass.inertia_kgm2, w) / e0 - 1));
      worst_hmag = std::max(worst_hmag, std::abs((p.mass.inertia_kgm2 * w).norm() / h0.norm() - 1));
      worst_h = std::max(worst_h, (inertial_momentum(t) - h0).norm() / h0.norm());
    }
    MESSAGE("energy " << worst_e << ", |h| " << worst_hmag << ", h_i " << worst_h);
    CHECK(worst_e < 1e-9);
    CHECK(worst_hmag < 1e-9);
    CHECK(worst_h < 1e-8);
  }
}

TEST_CASE("axisymmetric body: the transverse rate turns at (I3 - I) w3 / I") {
  const Eigen::Vector3d w0(0.3, -0.2, 1.5);
  const AircraftParams p = body(EarthModel::flat, Eigen::Vector3d(2.0, 2.0, 3.0).asDiagonal());
  Simulation sim(p, nullptr, at_height(1000.0, w0), no_ground());
  double worst = 0.0;
  for (int k = 1; k <= 2000; ++k) {
    sim.advance_to(k * frame_s, {});
    worst = std::max(worst, (sim.rigid_body_state().omega_b_radps -
                             ref::axisymmetric_rate(2.0, 3.0, w0, k * frame_s))
                                .norm());
  }
  CHECK(worst < 1e-7);
}

TEST_CASE("Dzhanibekov: spin about the intermediate axis tumbles, about the major axis not") {
  const Eigen::Matrix3d j = Eigen::Vector3d(1.0, 2.0, 3.0).asDiagonal();
  auto run = [&](const Eigen::Vector3d& w0, int axis) {
    Simulation sim(body(EarthModel::flat, j), nullptr, at_height(1000.0, w0), no_ground());
    double lowest = w0[axis];
    for (int k = 1; k <= 4000; ++k) {
      sim.advance_to(k * frame_s, {});
      lowest = std::min(lowest, sim.rigid_body_state().omega_b_radps[axis]);
    }
    return lowest / w0[axis];
  };
  // About y (intermediate), a 1e-3 disturbance grows until the spin reverses.
  CHECK(run({1e-3, 2.0, 1e-3}, 1) < -0.99);
  // About z (major) the same disturbance stays a wobble.
  CHECK(run({1e-3, 1e-3, 2.0}, 2) > 0.9999);
  // About x (minor) too.
  CHECK(run({2.0, 1e-3, 1e-3}, 0) > 0.9999);
}

TEST_CASE("the integrator restarts only when the controls change, and reports its work") {
  Simulation sim(body(EarthModel::flat, asymmetric), nullptr, at_height(1000.0, {0.1, 0.2, 0.3}));
  const long initial = sim.stats().reinits;
  for (int k = 1; k <= 40; ++k) sim.advance_to(k * frame_s, {});
  CHECK(sim.stats().reinits == initial);
  ControlInputs c;
  c.elevator = 0.1;
  sim.advance_to(41 * frame_s, c);
  sim.advance_to(42 * frame_s, c);
  CHECK(sim.stats().reinits == initial + 1);
  CHECK(sim.stats().steps > 0);
  CHECK(sim.stats().rhs_evaluations >= sim.stats().steps);
}

namespace {

// A thrust along the body x axis proportional to the throttle: 5 m/s^2 at full throttle.
class Thruster : public ForceModel {
 public:
  explicit Thruster(double mass_kg) : mass_kg_(mass_kg) {}
  Wrench evaluate(const FlightCondition&, const ControlInputs& u, std::span<const double>,
                  std::span<double>) const override {
    Wrench w;
    w.force_b_n.x() = mass_kg_ * 5.0 * u.throttle;
    return w;
  }

 private:
  double mass_kg_;
};

// The Thruster on a body at 1000 m (tolerances 1e-9) through 200 frames of a throttle at 0
// for 1 s, then ramping to full over 2 s, sampled once a frame and given with `hold`; next
// to it the exact solution. Over frame k the acceleration goes from a0 to a1 (a0 = a1 =
// 5 u_k under a step hold; 5 u_(k-1) to 5 u_k under a linear one), so the velocity gains
// (a0 + a1) dt / 2 and the position v dt + (a0 / 3 + a1 / 6) dt^2.
struct RampFlight {
  RigidBodyState end;
  double v_exact_mps = 0.0;
  double x_exact_m = 0.0;
  long restarts = 0;
  double throttle_mid_frame_60 = 0.0;  // what the right-hand side saw half way through it
  double throttle_end_frame_60 = 0.0;
};

RampFlight fly_ramp(IntegrationMethod method, ControlHold hold) {
  AircraftParams p = body(EarthModel::flat, asymmetric, 1e-9);
  p.integrator.method = method;
  Simulation sim(p, std::make_shared<Thruster>(p.mass.mass_kg), at_height(1000.0), no_ground());
  const long restarts_before = sim.stats().reinits;
  RampFlight f;
  ControlInputs u;
  for (int k = 1; k <= 200; ++k) {
    const double before = u.throttle;
    u.throttle = k <= 40 ? 0.0 : std::min(1.0, (k - 40) / 80.0);
    const double a0 = 5.0 * (hold == ControlHold::linear ? before : u.throttle);
    const double a1 = 5.0 * u.throttle;
    f.x_exact_m += f.v_exact_mps * frame_s + (a0 / 3.0 + a1 / 6.0) * frame_s * frame_s;
    f.v_exact_mps += 0.5 * (a0 + a1) * frame_s;
    sim.advance_to(k * frame_s, u, hold);
    if (k == 60) {
      f.throttle_mid_frame_60 = sim.controls_at((k - 0.5) * frame_s).throttle;
      f.throttle_end_frame_60 = sim.controls_at(k * frame_s).throttle;
    }
  }
  f.end = sim.rigid_body_state();
  f.restarts = sim.stats().reinits - restarts_before;
  MESSAGE("v err ", f.end.v_b_mps.x() - f.v_exact_mps, " x err ",
          f.end.position_m.x() - f.x_exact_m);
  return f;
}

}  // namespace

TEST_CASE("a control ramp held per frame follows the exact solution") {
  // Held per frame, the ramp is a staircase whose acceleration is constant over each
  // frame. Adams, restarted at every change, integrates it to the rounding. BDF's history
  // spans the jumps between frames (six error-test failures a frame), and the steps its
  // error test accepts after them keep an error of a few times the tolerance (1e-9) in
  // CVODE's weighted RMS norm: 3.4e-9 relative in velocity, measured.
  for (const IntegrationMethod method : {IntegrationMethod::adams, IntegrationMethod::bdf}) {
    CAPTURE(static_cast<int>(method));
    const RampFlight f = fly_ramp(method, ControlHold::step);
    const double v_tolerance = method == IntegrationMethod::adams ? 1e-12 : 1e-8;
    CHECK(f.end.v_b_mps.x() == doctest::Approx(f.v_exact_mps).epsilon(v_tolerance));
    CHECK(f.end.position_m.x() == doctest::Approx(f.x_exact_m).epsilon(1e-8));
    CHECK(f.throttle_mid_frame_60 == doctest::Approx(20.0 / 80.0));
    // Adams restarts at each of the ramp's 80 changes; BDF only at the first, after a
    // frame that overshot; neither while the throttle is held.
    CHECK(f.restarts == (method == IntegrationMethod::adams ? 80 : 1));
  }
}

TEST_CASE("under a linear hold a ramp sampled per frame is the ramp itself") {
  // Each frame's throttle is reached at the frame's end, from the last frame's at its
  // start: the ramp sampled per frame is then exactly the ramp, which a step hold only
  // approximates by a staircase.
  for (const IntegrationMethod method : {IntegrationMethod::adams, IntegrationMethod::bdf}) {
    CAPTURE(static_cast<int>(method));
    const RampFlight f = fly_ramp(method, ControlHold::linear);
    // Mid-frame the right-hand side sees the mean of the two frames' throttles.
    CHECK(f.throttle_mid_frame_60 == doctest::Approx(19.5 / 80.0).epsilon(1e-12));
    CHECK(f.throttle_end_frame_60 == doctest::Approx(20.0 / 80.0));
    // Within the integrator's tolerance (1e-9): the acceleration is no longer constant
    // over a step, so, unlike the staircase, it is not integrated exactly.
    CHECK(f.end.v_b_mps.x() == doctest::Approx(f.v_exact_mps).epsilon(1e-8));
    CHECK(f.end.position_m.x() == doctest::Approx(f.x_exact_m).epsilon(1e-8));
    // The throttle at k dt is u_k: the ramp runs from 40 dt to 120 dt at 2.5 m/s^2 mean,
    // then full thrust to 200 dt.
    CHECK(f.end.v_b_mps.x() ==
          doctest::Approx(5.0 * 0.5 * 80 * frame_s + 5.0 * 80 * frame_s).epsilon(1e-8));
    // Continuous inputs, every frame ending on a step: neither method restarts.
    CHECK(f.restarts == 0);
  }
}

TEST_CASE("a step under a linear hold becomes a one-frame ramp, under a step hold it stays") {
  Simulation sim(body(EarthModel::flat, asymmetric), nullptr, at_height(1000.0));
  ControlInputs c;
  c.elevator = 0.4;
  sim.advance_to(frame_s, c, ControlHold::linear);
  CHECK(sim.controls_at(0.0).elevator == 0.0);
  CHECK(sim.controls_at(0.25 * frame_s).elevator == doctest::Approx(0.1));
  CHECK(sim.controls_at(frame_s).elevator == doctest::Approx(0.4));
  c.elevator = -0.2;
  sim.advance_to(2 * frame_s, c, ControlHold::step);
  CHECK(sim.controls_at(1.25 * frame_s).elevator == -0.2);
}

namespace {

// A force model with no force and one root: the height 900 m, as a wheel touching would be.
class MarkerAt900m : public ForceModel {
 public:
  Wrench evaluate(const FlightCondition&, const ControlInputs&, std::span<const double>,
                  std::span<double>) const override {
    return {};
  }
  std::size_t root_count() const override { return 1; }
  void roots(const FlightCondition& c, std::span<const double>,
             std::span<double> g) const override {
    g[0] = c.altitude_m - 900.0;
  }
};

}  // namespace

TEST_CASE("an event far from the ground, inside one long interval, is still found") {
  // The marker root lies 100 m below a body at 1000 m: outside the band where roots are
  // watched, so the interval is integrated again once its sign change shows.
  Simulation sim(body(EarthModel::flat, asymmetric), std::make_shared<MarkerAt900m>(),
                 at_height(1000.0), no_ground());
  for (int k = 1; k <= 240; ++k) sim.advance_to(k * frame_s, {});
  CHECK(sim.stats().root_returns == 1);
  CHECK(sim.stats().frames_repeated == 1);
  CHECK(sim.state().position.alt_m == doctest::Approx(1000.0 - 0.5 * 9.80665 * 36.0));
  CHECK(event_guard_m(50.0, 0.025) == doctest::Approx(22.5));
  CHECK(event_guard_m(NAN, NAN) == 20.0);
}

TEST_CASE("a force model's root lands a step on its event and failures become errors") {
  // An event at 900 m height (as a wheel touching would be): one root return on the way
  // down, and the fall itself is unchanged.
  AircraftParams p = body(EarthModel::flat, asymmetric);
  Simulation sim(p, std::make_shared<MarkerAt900m>(), at_height(1000.0), no_ground());
  sim.advance_to(20.0, {});
  CHECK(sim.stats().root_returns == 1);
  CHECK(sim.state().position.alt_m == doctest::Approx(1000.0 - 0.5 * 9.80665 * 400.0));

  class Broken : public ForceModel {
   public:
    Wrench evaluate(const FlightCondition& c, const ControlInputs&, std::span<const double>,
                    std::span<double>) const override {
      if (c.t_s > 1.0) throw std::runtime_error("table lookup out of range");
      return {};
    }
  };
  Simulation broken(p, std::make_shared<Broken>(), at_height(1000.0));
  CHECK_THROWS_WITH_AS(broken.advance_to(2.0, {}), doctest::Contains("table lookup out of range"),
                       SundialsError);

  class NotANumber : public ForceModel {
   public:
    Wrench evaluate(const FlightCondition&, const ControlInputs&, std::span<const double>,
                    std::span<double>) const override {
      Wrench w;
      w.force_b_n.x() = NAN;
      return w;
    }
  };
  Simulation nan(p, std::make_shared<NotANumber>(), at_height(1000.0));
  CHECK_THROWS_WITH_AS(nan.advance_to(1.0, {}), doctest::Contains("CVode"), SundialsError);

  // BDF's Jacobian asks the model which contacts are loaded: whatever that throws, even
  // what is not an exception, comes back as an error, not through CVODE's C code.
  class Unsure : public ForceModel {
   public:
    explicit Unsure(bool standard) : standard_(standard) {}
    Wrench evaluate(const FlightCondition&, const ControlInputs&, std::span<const double>,
                    std::span<double>) const override {
      return {};
    }
    std::optional<std::uint64_t> loaded_contacts(const FlightCondition&,
                                                 std::span<const double>) const override {
      if (standard_) throw std::runtime_error("contact data out of range");
      throw 42;
    }

   private:
    bool standard_;
  };
  AircraftParams stiff = p;
  stiff.integrator.method = IntegrationMethod::bdf;
  Simulation unsure(stiff, std::make_shared<Unsure>(true), at_height(1000.0));
  CHECK_THROWS_WITH_AS(unsure.advance_to(1.0, {}), doctest::Contains("contact data out of range"),
                       SundialsError);
  Simulation odd(stiff, std::make_shared<Unsure>(false), at_height(1000.0));
  CHECK_THROWS_WITH_AS(odd.advance_to(1.0, {}), doctest::Contains("unknown exception"),
                       SundialsError);
}

TEST_CASE("a force model's own states are integrated with the body") {
  // One state x with dx/dt = -x / tau: a first-order lag like an engine's power.
  class Lag : public ForceModel {
   public:
    std::size_t state_size() const override { return 1; }
    void initial_state(const ControlInputs&, std::span<double> x) const override { x[0] = 1.0; }
    Wrench evaluate(const FlightCondition&, const ControlInputs&, std::span<const double> x,
                    std::span<double> xdot) const override {
      xdot[0] = -x[0] / 2.0;
      return {};
    }
  };
  Simulation sim(body(EarthModel::flat, asymmetric), std::make_shared<Lag>(), at_height(1000.0));
  sim.advance_to(3.0, {});
  CHECK(sim.model_state()[0] == doctest::Approx(std::exp(-1.5)).epsilon(1e-8));
}

TEST_CASE("a non-finite state is refused before it reaches the integrator") {
  Simulation sim(body(EarthModel::flat, asymmetric), nullptr, at_height(100.0));
  RigidBodyState s = sim.rigid_body_state();
  s.v_b_mps.x() = NAN;
  CHECK_THROWS_AS(sim.set_state(1.0, s), std::invalid_argument);
  s = sim.rigid_body_state();
  s.q_wxyz.setZero();
  CHECK_THROWS_AS(sim.set_state(1.0, s), std::invalid_argument);
  // The simulation is unchanged and still runs.
  sim.advance_to(1.0, {});
  CHECK(sim.state().position.alt_m == doctest::Approx(100.0 - 0.5 * 9.80665));
}

TEST_CASE("turbulence in a flight: air-relative velocity only, reproducible from the seed") {
  auto fly = [](std::uint64_t seed) {
    InitialCondition ic = at_height(300.0);
    ic.velocity_mps = {60.0, 0.0, 0.0};
    EnvironmentSettings env;  // ground at 0: 300 m above it, low-altitude turbulence
    env.turbulence = {TurbulenceIntensity::moderate, seed};
    env.wind_ned_mps = {0.0, 5.0, 0.0};
    Simulation sim(body(EarthModel::flat, asymmetric), nullptr, ic, env);
    for (int k = 1; k <= 40; ++k) sim.advance_to(k * frame_s, {});
    return sim.state();
  };
  const AircraftState a = fly(11);
  const AircraftState b = fly(11);
  const AircraftState c = fly(12);
  CHECK(a.v_air_b_mps == b.v_air_b_mps);
  CHECK(a.v_air_b_mps != c.v_air_b_mps);
  // A bare body feels no air: its motion is the same whatever the gusts.
  CHECK((a.v_ned_mps - c.v_ned_mps).norm() < 1e-9);
  const Eigen::Vector3d gust =
      a.v_b_mps - a.v_air_b_mps - a.q_nb.toRotationMatrix().transpose() * Eigen::Vector3d(0, 5, 0);
  CHECK(gust.norm() > 0.0);
  CHECK(gust.norm() < 10.0);
}

TEST_CASE("an aircraft in turbulence gets rotational gusts and BDF flies it without restarts") {
  // The SportStar (BDF) at 300 m in moderate turbulence: the gusts change every frame
  // from the start, so every frame ends on a step and none restarts; the aerodynamics
  // receive (p_g, q_g, r_g) over its
  // wing. A wingless body in the same air gets none.
  Aircraft sportstar = load_aircraft(std::string(AW_SOURCE_DIR) + "/data/aircraft/sportstar.yaml");
  sportstar.params.integrator.method = IntegrationMethod::bdf;
  InitialCondition ic = at_height(300.0);
  ic.velocity_mps = {50.0, 0.0, 0.0};
  EnvironmentSettings env;
  env.turbulence = {TurbulenceIntensity::moderate, 3};
  ControlInputs u;
  u.throttle = 0.6;
  Simulation sim(sportstar.params, sportstar.forces, ic, env, u);
  const long restarts_before = sim.stats().reinits;
  double largest_rate = 0.0;
  for (int k = 1; k <= 80; ++k) {
    sim.advance_to(k * frame_s, u);
    CHECK(sim.environment().gust_rate_b_radps.allFinite());
    largest_rate = std::max(largest_rate, sim.environment().gust_rate_b_radps.norm());
  }
  CHECK(largest_rate > 1e-3);
  CHECK(largest_rate < 1.0);
  CHECK(sim.stats().reinits - restarts_before == 0);

  Simulation bare(body(EarthModel::wgs84, asymmetric, 1e-8), nullptr, ic, env);
  for (int k = 1; k <= 10; ++k) bare.advance_to(k * frame_s, {});
  CHECK(bare.environment().gust_b_mps.norm() > 0.0);
  CHECK(bare.environment().gust_rate_b_radps.isZero(0.0));
}

namespace {

// A level body on a stiff spring-damper, F_down = k (h - h0) - c v_down:
// m y'' + c y' + k y = 0 for y = h - h_eq, h_eq = h0 - m g / k, at 100 rad/s and damping
// ratio 0.2, released from y0 at rest; its closed form is a damped oscillation.
struct DampedSpring {
  static constexpr double k = 5e6;
  static constexpr double m = 500.0;
  static constexpr double h0 = 100.0;
  static constexpr double zeta = 0.2;
  static constexpr double y0 = 0.05;
  const double omega = std::sqrt(k / m);
  const double omega_d = omega * std::sqrt(1.0 - zeta * zeta);
  const double h_eq = h0 - m * 9.80665 / k;

  class Force : public ForceModel {
   public:
    explicit Force(double damping) : c_(damping) {}
    Wrench evaluate(const FlightCondition& f, const ControlInputs&, std::span<const double>,
                    std::span<double>) const override {
      const double down = k * (f.height_agl_m - h0) - c_ * f.v_ned_mps.z();
      Wrench w;
      w.force_b_n = f.r_nb.transpose() * Eigen::Vector3d(0.0, 0.0, down);
      return w;
    }

   private:
    double c_;
  };

  // rtol 0: the body's own tolerances; else rtol and an atol ten times larger (the
  // SportStar's 1e-5 and 1e-4).
  Simulation simulation(IntegrationMethod method, double rtol = 0.0) const {
    AircraftParams p = body(EarthModel::flat, asymmetric);
    p.mass.mass_kg = m;
    p.integrator.method = method;
    if (rtol > 0.0) {
      p.integrator.rtol = rtol;
      p.integrator.atol = 10.0 * rtol;
    }
    return Simulation(p, std::make_shared<Force>(2.0 * zeta * omega * m), at_height(h_eq + y0));
  }
  // The closed form's error in the simulation's height at its time t_s.
  double error_m(const Simulation& sim, double t_s) const {
    const double y = y0 * std::exp(-zeta * omega * t_s) *
                     (std::cos(omega_d * t_s) + zeta * omega / omega_d * std::sin(omega_d * t_s));
    return std::abs(sim.state().height_agl_m - h_eq - y);
  }
};

}  // namespace

TEST_CASE("a stiff spring-damper force: Adams and BDF both follow the damped oscillator") {
  const DampedSpring spring;
  for (const IntegrationMethod method : {IntegrationMethod::adams, IntegrationMethod::bdf}) {
    CAPTURE(static_cast<int>(method));
    Simulation sim = spring.simulation(method);
    double worst = 0.0;
    for (int i = 1; i <= 20; ++i) {
      sim.advance_to(i * frame_s, {});
      worst = std::max(worst, spring.error_m(sim, i * frame_s));
    }
    CHECK(worst < 1e-7);
  }
}

TEST_CASE(
    "a frame's rest is split into equal steps no longer than the one offered, to within rounding") {
  // Worked by hand: 25 ms in steps of at most 10 ms is three of 8.33 ms.
  CHECK(even_stop_s(0.0, 0.025, 0.010) == doctest::Approx(0.025 / 3.0).epsilon(1e-15));
  CHECK(even_stop_s(1.0, 1.025, 0.0124) == doctest::Approx(1.0 + 0.025 / 3.0).epsilon(1e-15));
  CHECK(even_stop_s(1.0, 1.025, 0.0125) == doctest::Approx(1.0125).epsilon(1e-15));  // two
  // A step that reaches the end, or misses it by a rounding error only, ends there.
  CHECK(even_stop_s(0.0, 0.025, 0.025) == 0.025);
  CHECK(even_stop_s(0.0, 0.025, 0.030) == 0.025);
  CHECK(even_stop_s(30.025, 30.05, 0.025) == 30.05);  // 30.05 - 30.025 is 0.025 + 2e-15
  CHECK(even_stop_s(30.025, 30.05, 0.025 * (1.0 - 1e-6)) == doctest::Approx(30.0375));
  // A rest of two steps, give or take the rounding of the frame's end: two, not three.
  CHECK(even_stop_s(12.3, 12.3 + 0.025, 0.0125) == doctest::Approx(12.3125).epsilon(1e-15));
  // No step size (before CVODE's first) or a bad one: straight to the end.
  CHECK(even_stop_s(0.0, 0.025, 0.0) == 0.025);
  CHECK(even_stop_s(0.0, 0.025, std::numeric_limits<double>::quiet_NaN()) == 0.025);
  // A split fed back as the next step size, as CVODE keeps it: the same steps to the end.
  for (const double h : {0.025 / 3.0, 0.025 / 7.0, 0.0049, 0.011}) {
    CAPTURE(h);
    const double t0 = 7.3;
    const double end = t0 + 0.025;
    double t = t0;
    double step = h;
    int steps = 0;
    while (t < end && steps < 100) {
      const double stop = even_stop_s(t, end, step);
      step = stop - t;
      t = stop;
      ++steps;
    }
    CHECK(t == end);
    CHECK(steps == static_cast<int>(std::ceil(0.025 / h - 1e-9)));
  }
  // Over a sweep: never longer than offered, the rest a whole number of such steps, and no
  // step shorter than half the one offered.
  for (double h = 1e-4; h < 0.03; h *= 1.07) {
    const double t = 12.3;
    const double end = t + 0.025;
    const double stop = even_stop_s(t, end, h);
    const double step = stop - t;
    const double steps = (end - t) / step;
    CAPTURE(h);
    CHECK(step <= h * (1.0 + 1e-9) + (end == stop ? 1e-12 : 0.0));
    CHECK(std::abs(steps - std::round(steps)) < 1e-6);
    CHECK(step >= std::min(0.5 * h, end - t) * (1.0 - 1e-9));
  }
}

TEST_CASE("frames that end on a step, split evenly, keep the spring on its closed form") {
  // Under a linear hold every frame ends on a step, and Simulation::integrate_to reaches it
  // in equal steps (even_stop_s): at the tolerances of the body and at the SportStar's.
  const DampedSpring spring;
  for (const double tolerance : {0.0, 1e-5}) {
    CAPTURE(tolerance);
    Simulation sim = spring.simulation(IntegrationMethod::bdf, tolerance);
    double worst = 0.0;
    for (int i = 1; i <= 20; ++i) {
      sim.advance_to(i * frame_s, {}, ControlHold::linear);
      worst = std::max(worst, spring.error_m(sim, i * frame_s));
    }
    CHECK(worst < (tolerance == 0.0 ? 1e-7 : 1e-4));
  }
}

namespace {

// A body held level on the stiff spring-damper and pushed north by a constant force T
// against a tyre's regularised friction, F_north = T - mu(b) N s(v / v_s),
// s(x) = x / sqrt(1 + x^2), mu(b) = mu_roll + b (mu_brake - mu_roll), with the
// SportStar's coefficients and slip speed and about its weight on the wheels. Braked, the
// body creeps at about v_s / 2 and the friction's slope is mu N / v_s (1750 / s); released,
// the wheel soon rolls faster than v_s and the slope falls to nearly zero.
// m v' = T - mu(b) N s(v / v_s) is solved here, under either hold, by a fine RK4 of its own.
struct BrakedBody {
  static constexpr double thrust = 1000.0;
  static constexpr double normal = 3000.0;
  static constexpr double mu_roll = 0.03;
  static constexpr double mu_brake = 0.7;
  static constexpr double slip_mps = 0.002;
  const DampedSpring spring;

  static double friction(double brake, double v) {
    const double x = v / slip_mps;
    return (mu_roll + brake * (mu_brake - mu_roll)) * normal * x / std::sqrt(1.0 + x * x);
  }
  static double creep_mps() {  // T = mu_brake N s(v / v_s)
    const double s = thrust / (mu_brake * normal);
    return slip_mps * s / std::sqrt(1.0 - s * s);
  }

  class Force : public ForceModel {
   public:
    Wrench evaluate(const FlightCondition& f, const ControlInputs& u, std::span<const double>,
                    std::span<double>) const override {
      const double damping =
          2.0 * DampedSpring::zeta * std::sqrt(DampedSpring::k / DampedSpring::m) * DampedSpring::m;
      const Eigen::Vector3d force_n(
          thrust - friction(u.brake_left, f.v_ned_mps.x()), 0.0,
          DampedSpring::k * (f.height_agl_m - DampedSpring::h0) - damping * f.v_ned_mps.z());
      Wrench w;
      w.force_b_n = f.r_nb.transpose() * force_n;
      return w;
    }
  };

  Simulation simulation() const {
    AircraftParams p = body(EarthModel::flat, asymmetric);
    p.mass.mass_kg = DampedSpring::m;
    p.integrator.method = IntegrationMethod::bdf;
    p.integrator.rtol = 1e-5;  // the SportStar's tolerances
    p.integrator.atol = 1e-4;
    InitialCondition ic = at_height(spring.h_eq);
    ic.velocity_mps = {creep_mps(), 0.0, 0.0};  // creeping against the brake
    return Simulation(p, std::make_shared<Force>(), ic);
  }

  // v after the brake's release at t = 0 from the braked creep, at the end of frame
  // `frames`: under a linear hold the brake falls from 1 to 0 over the first frame.
  static double north_speed(int frames, ControlHold hold) {
    constexpr int sub = 20000;
    const double h = frame_s / sub;
    double v = creep_mps();
    for (int f = 0; f < frames; ++f) {
      for (int i = 0; i < sub; ++i) {
        const double t = (f * sub + i) * h;
        const auto brake = [&](double tau) {
          return hold == ControlHold::linear && tau < frame_s ? 1.0 - tau / frame_s : 0.0;
        };
        const auto dv = [&](double tau, double x) {
          return (thrust - friction(brake(tau), x)) / DampedSpring::m;
        };
        const double k1 = dv(t, v);
        const double k2 = dv(t + 0.5 * h, v + 0.5 * h * k1);
        const double k3 = dv(t + 0.5 * h, v + 0.5 * h * k2);
        const double k4 = dv(t + h, v + h * k3);
        v += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      }
    }
    return v;
  }
};

}  // namespace

TEST_CASE("BDF follows a brake's release: no Jacobian of the braked tyre outlives it") {
  // Braked for 2 s, BDF's steps grow long and its Jacobian holds the brake's friction
  // slope. A Newton iteration with that Jacobian damps the speed's correction many-fold
  // and can pass its convergence test with the body still held:
  // at 40 Hz the take-off's aircraft stayed on its brakes 50 ms too long and pitched at
  // 11 deg/s instead of 6.7. Released, the speed must follow the exact solution.
  const BrakedBody braked;
  for (const ControlHold hold : {ControlHold::linear, ControlHold::step}) {
    CAPTURE(static_cast<int>(hold));
    Simulation sim = braked.simulation();
    ControlInputs on;
    on.brake_left = 1.0;
    for (int i = 1; i <= 80; ++i) sim.advance_to(i * frame_s, on, hold);
    REQUIRE(sim.rigid_body_state().v_b_mps.x() ==
            doctest::Approx(BrakedBody::creep_mps()).epsilon(1e-3).scale(0));
    const double t0 = 80 * frame_s;
    for (int f = 1; f <= 8; ++f) {
      sim.advance_to(t0 + f * frame_s, {}, hold);
      const double v = sim.state().v_ned_mps.x();
      CAPTURE(f);
      CHECK(v == doctest::Approx(BrakedBody::north_speed(f, hold)).epsilon(0.01).scale(0));
    }
  }
}

namespace {

// A level body dropped onto a one-sided spring-damper, as a tyre is: the ground pushes
// with N = max(0, k d + c d') while the compression d = h0 - h is positive, and never
// pulls. It touches down (the force jumps to c d'), the damper takes the force to zero
// before the contact point leaves the ground, and it flies again: a few bounces, each
// lower. y'' = -g + N / m is solved by a fine RK4 of its own.
struct Bouncer {
  static constexpr double k = 1e5;
  static constexpr double c = 2000.0;
  static constexpr double m = 600.0;
  static constexpr double h0 = 1.0;    // the contact's height above the ground at first touch
  static constexpr double drop = 0.5;  // dropped from this high above it, at rest
  static constexpr double g = 9.80665;

  static double normal(double h, double v) {
    return h < h0 ? std::max(0.0, k * (h0 - h) - c * v) : 0.0;
  }

  class Force : public ForceModel {
   public:
    // says_smooth false: a model that does not vouch for its lift-offs (the default).
    explicit Force(bool says_smooth) : says_smooth_(says_smooth) {}
    Wrench evaluate(const FlightCondition& f, const ControlInputs&, std::span<const double>,
                    std::span<double>) const override {
      Wrench w;
      const double up = normal(f.height_agl_m, -f.v_ned_mps.z());
      w.force_b_n = f.r_nb.transpose() * Eigen::Vector3d(0.0, 0.0, -up);
      return w;
    }
    std::size_t root_count() const override { return 1; }
    void roots(const FlightCondition& f, std::span<const double>,
               std::span<double> g) const override {
      g[0] = f.height_agl_m - h0;
    }
    std::optional<std::uint64_t> loaded_contacts(const FlightCondition& f,
                                                 std::span<const double>) const override {
      return normal(f.height_agl_m, -f.v_ned_mps.z()) > 0.0 ? 1 : 0;
    }
    // Leaving the ground moving up, the damper has taken the force to zero already.
    bool continuous_at_rising_root(std::size_t, const FlightCondition& f,
                                   std::span<const double>) const override {
      return says_smooth_ && c * f.v_ned_mps.z() <= 0.0;
    }

   private:
    bool says_smooth_;
  };

  static Simulation simulation(bool says_smooth = true) {
    AircraftParams p = body(EarthModel::flat, asymmetric);
    p.mass.mass_kg = m;
    p.integrator.method = IntegrationMethod::bdf;
    p.integrator.rtol = 1e-5;  // the SportStar's tolerances
    p.integrator.atol = 1e-4;
    return Simulation(p, std::make_shared<Force>(says_smooth), at_height(h0 + drop));
  }

  // Heights at the ends of `frames` frames, and the lift-offs among them.
  struct Reference {
    std::vector<double> h;
    int liftoffs = 0;
    int touchdowns = 0;
  };
  static Reference reference(int frames) {
    constexpr int sub = 20000;
    const double dt = frame_s / sub;
    Reference r;
    double h = h0 + drop, v = 0.0;
    const auto a = [](double y, double u) { return -g + normal(y, u) / m; };
    for (int f = 0; f < frames; ++f) {
      for (int i = 0; i < sub; ++i) {
        const bool above = h >= h0;
        const double k1v = a(h, v), k1h = v;
        const double k2v = a(h + 0.5 * dt * k1h, v + 0.5 * dt * k1v), k2h = v + 0.5 * dt * k1v;
        const double k3v = a(h + 0.5 * dt * k2h, v + 0.5 * dt * k2v), k3h = v + 0.5 * dt * k2v;
        const double k4v = a(h + dt * k3h, v + dt * k3v), k4h = v + dt * k3v;
        h += dt / 6.0 * (k1h + 2.0 * k2h + 2.0 * k3h + k4h);
        v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        if (above && h < h0) ++r.touchdowns;
        if (!above && h >= h0) ++r.liftoffs;
      }
      r.h.push_back(h);
    }
    return r;
  }
};

}  // namespace

TEST_CASE(
    "BDF goes on through a lift-off, where nothing jumps, with a Jacobian of the contacts left") {
  // At a touchdown the force jumps and BDF restarts; at a lift-off the force is already
  // zero on both sides of the root and BDF keeps its history, but takes a fresh Jacobian
  // (or one taken off the spring before, if recent): the one it has still holds the
  // spring and damper. The heights keep to the exact ones within what the SportStar's
  // tolerances leave over three bounces (1.1 mm measured; 1.7 mm when each lift-off took a
  // fresh Jacobian, 1.8 mm with a restart at every lift-off). What the fresh Jacobian
  // is for shows on the rough runway's lateral tyre forces: test_manoeuvres, the take-offs
  // at their 40 Hz.
  constexpr int frames = 60;  // 1.5 s
  const Bouncer::Reference ref = Bouncer::reference(frames);
  REQUIRE(ref.touchdowns >= 3);
  REQUIRE(ref.liftoffs >= 2);
  Simulation sim = Bouncer::simulation();
  sim.advance_to(frame_s, {});  // falling still: the roots are watched from here
  const IntegratorStats start = sim.stats();
  double worst = std::abs(sim.state().height_agl_m - ref.h[0]);
  for (int i = 2; i <= frames; ++i) {
    sim.advance_to(i * frame_s, {});
    worst = std::max(worst,
                     std::abs(sim.state().height_agl_m - ref.h[static_cast<std::size_t>(i - 1)]));
  }
  CAPTURE(worst);
  CHECK(worst < 4e-3);
  const IntegratorStats end = sim.stats();
  CHECK(end.root_returns - start.root_returns == ref.touchdowns + ref.liftoffs);
  CHECK(end.reinits - start.reinits == ref.touchdowns);
  // Each event asks for one Jacobian: a touchdown's restart the one kept, a lift-off a
  // fresh one or, if recent, the last one taken with the spring unloaded (the second
  // lift-off takes the first's: loaded_contacts).
  const long refreshes = end.jacobian_refreshes - start.jacobian_refreshes;
  CHECK(refreshes + (end.jacobians_reused - start.jacobians_reused) ==
        ref.touchdowns + ref.liftoffs);
  CHECK(refreshes >= 1);
  CHECK(refreshes < ref.liftoffs);
  // Every touchdown's restart began with a kept one, and so did a lift-off; no more than
  // one computed an event in all: CVODE's frequencies went back each time.
  CHECK(end.jacobians_reused - start.jacobians_reused >= ref.touchdowns + 1);
  CHECK(end.jacobian_evaluations - start.jacobian_evaluations <= ref.touchdowns + ref.liftoffs);
  // Then at rest on the spring for a second: steps, and no Jacobian.
  for (int i = frames + 1; i <= frames + 40; ++i) sim.advance_to(i * frame_s, {});
  CHECK(sim.stats().steps > end.steps);
  CHECK(sim.stats().jacobian_evaluations == end.jacobian_evaluations);

  // A model that does not say its force is continuous there restarts at every root.
  Simulation cautious = Bouncer::simulation(false);
  cautious.advance_to(frame_s, {});
  const IntegratorStats before = cautious.stats();
  for (int i = 2; i <= frames; ++i) cautious.advance_to(i * frame_s, {});
  CHECK(cautious.stats().reinits - before.reinits == ref.touchdowns + ref.liftoffs);
  CHECK(cautious.stats().jacobian_refreshes == 0);
}

TEST_CASE("BDF starts each restart with the Jacobian it last computed, while that is recent") {
  // The stiff spring-damper under BDF, restarted every 4 frames. Its exact solution is
  // followed to the same 1e-7, and the Jacobian is computed once, at the start: a
  // Jacobian of the wrong difference quotients would fail Newton's convergence test and
  // bring fresh ones.
  const DampedSpring spring;
  Simulation sim = spring.simulation(IntegrationMethod::bdf);
  const IntegratorStats start = sim.stats();
  double worst = 0.0;
  for (int i = 1; i <= 33; ++i) {
    sim.advance_to(i * frame_s, {});
    worst = std::max(worst, spring.error_m(sim, i * frame_s));
    if (i % 4 == 0 && i <= 32) sim.set_environment({});  // restarts the integrator
  }
  CHECK(worst < 1e-7);
  const IntegratorStats restarted = sim.stats();
  CHECK(restarted.reinits - start.reinits == 8);
  CHECK(restarted.jacobians_reused - start.jacobians_reused == 8);
  CHECK(restarted.jacobian_evaluations - start.jacobian_evaluations == 1);
  // A Jacobian more than a second old is computed afresh after a restart...
  sim.advance_to(1.9, {});
  const IntegratorStats settled = sim.stats();
  sim.advance_to(3.0, {});
  const IntegratorStats later = sim.stats();
  REQUIRE(later.jacobian_evaluations == settled.jacobian_evaluations);  // none after 1.9 s
  sim.set_environment({});
  sim.advance_to(3.0 + frame_s, {});
  CHECK(sim.stats().jacobians_reused == later.jacobians_reused);
  CHECK(sim.stats().jacobian_evaluations == later.jacobian_evaluations + 1);
  // ...and so is one for a new state, however recent the last.
  const IntegratorStats fresh = sim.stats();
  sim.set_state(3.0 + frame_s, sim.rigid_body_state(), {});
  sim.advance_to(3.0 + 2.0 * frame_s, {});
  CHECK(sim.stats().jacobians_reused == fresh.jacobians_reused);
  CHECK(sim.stats().jacobian_evaluations == fresh.jacobian_evaluations + 1);
  // Restarts in a row count nothing twice (CVODE zeroes its Jacobian count only at the
  // next call).
  const IntegratorStats before_restarts = sim.stats();
  sim.set_environment({});
  sim.set_environment({});
  CHECK(sim.stats().jacobian_evaluations == before_restarts.jacobian_evaluations);
  CHECK(sim.stats().steps == before_restarts.steps);
}

TEST_CASE("the error weights hold the position to an absolute tolerance, the rest relative") {
  // An ECEF position (the Earth's radius), a velocity, a quaternion, a body rate, and a
  // model state: rtol 1e-5, atol 1e-4.
  std::vector<double> x(rigid_body_state_size + 1, 0.0);
  x[0] = wgs84::a;
  x[1] = -2.0e6;
  x[2] = 0.0;
  x[3] = 30.0;
  x[6] = 1.0;
  x[10] = 0.1;
  x[13] = 250.0;
  std::vector<double> w(x.size());
  REQUIRE(state_error_weights(x, 1e-5, 1e-4, w));
  CHECK(w[0] == doctest::Approx(1e4));  // 1e-4 m, not 1e-5 of 6378 km
  CHECK(w[1] == doctest::Approx(1e4));
  CHECK(w[2] == doctest::Approx(1e4));
  CHECK(w[3] == doctest::Approx(1.0 / (30e-5 + 1e-4)));
  CHECK(w[6] == doctest::Approx(1.0 / (1e-5 + 1e-4)));
  CHECK(w[13] == doctest::Approx(1.0 / (250e-5 + 1e-4)));
  // Below what a double resolves at the Earth's radius, the floor: 16 eps |x|.
  REQUIRE(state_error_weights(x, 1e-12, 1e-12, w));
  CHECK(w[0] == doctest::Approx(1.0 / (16.0 * std::numeric_limits<double>::epsilon() * wgs84::a)));
  CHECK(w[2] == doctest::Approx(1e12));  // a zero coordinate keeps atol
  // No weight that is not positive and finite, as CVODE's own rule: atol 0 at a zero
  // state, a NaN.
  CHECK_FALSE(state_error_weights(x, 1e-5, 0.0, w));
  x[4] = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(state_error_weights(x, 1e-5, 1e-4, w));
  x[4] = 0.0;
  x[1] = std::numeric_limits<double>::infinity();
  CHECK_FALSE(state_error_weights(x, 1e-5, 1e-4, w));
}

TEST_CASE("a simulation refuses tolerances CVODE cannot work to") {
  for (const auto& [rtol, atol] : {std::pair{-1e-6, 1e-6}, std::pair{1e-6, 0.0},
                                   std::pair{std::numeric_limits<double>::quiet_NaN(), 1e-6}}) {
    AircraftParams p = body(EarthModel::flat, asymmetric);
    p.integrator.rtol = rtol;
    p.integrator.atol = atol;
    CHECK_THROWS_AS(Simulation(p, nullptr, at_height(1000.0)), std::invalid_argument);
  }
}
