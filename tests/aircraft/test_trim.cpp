#include <doctest/doctest.h>

#include <cmath>

#include "aircraft/airframe.hpp"
#include "aircraft/atmosphere.hpp"
#include "aircraft/trim.hpp"
#include "common/units.hpp"

using namespace aw::aircraft;
namespace units = aw::units;

namespace {

Aircraft f16() {  // textbook CG, 0.35 c
  const aw::YamlMap root = aw::YamlMap::load_file(AW_SOURCE_DIR "/data/aircraft/f16.yaml");
  Aircraft a;
  a.params = read_aircraft_params(root);
  a.forces = read_force_model(root, a.params.mass.cg_ref_m);
  root.finish();
  return a;
}

struct PublishedTrim {
  double vt_fps, throttle, alpha_deg, elevator_deg;
};

// Stevens & Lewis, 3rd ed., Table 3.6-2: steady wings-level flight at sea level, xcg 0.35.
constexpr PublishedTrim table_3_6_2[] = {
    {130, 0.816, 45.6, 20.1},     {140, 0.736, 40.3, -1.36},   {150, 0.619, 34.6, 0.173},
    {170, 0.464, 27.2, 0.621},    {200, 0.287, 19.7, 0.723},   {260, 0.148, 11.6, -0.090},
    {300, 0.122, 8.49, -0.591},   {350, 0.107, 5.87, -0.539},  {400, 0.108, 4.16, -0.591},
    {440, 0.113, 3.19, -0.671},   {500, 0.137, 2.14, -0.756},  {540, 0.160, 1.63, -0.798},
    {600, 0.200, 1.04, -0.846},   {640, 0.230, 0.742, -0.871}, {700, 0.282, 0.382, -0.900},
    {800, 0.378, -0.045, -0.943},
};

}  // namespace

TEST_CASE("the F-16 reproduces the textbook's level-flight trims (Table 3.6-2)") {
  const Aircraft aircraft = f16();
  for (const PublishedTrim& p : table_3_6_2) {
    CAPTURE(p.vt_fps);
    TrimTarget target;
    target.airspeed_mps = p.vt_fps * units::ft;
    target.altitude_m = 0.0;
    const TrimResult r = trim(aircraft, target);
    REQUIRE_MESSAGE(r.converged, r.message);
    CHECK(std::abs(r.controls.throttle - p.throttle) <= 0.002);
    CHECK(std::abs(units::to_deg(r.alpha_rad) - p.alpha_deg) <= 0.05);
    CHECK(std::abs(units::to_deg(r.elevator_rad) - p.elevator_deg) <= 0.02);
    CHECK(std::abs(r.beta_rad) < 1e-9);
    CHECK(std::abs(r.cm_cg) < 1e-6);
  }
}

namespace {

// Flies a trim for 60 s with its controls held and returns the worst altitude and airspeed
// departures from the trim.
std::pair<double, double> fly_trim(const Aircraft& aircraft, const TrimTarget& target) {
  const TrimResult r = trim(aircraft, target);
  REQUIRE_MESSAGE(r.converged, r.message);
  Simulation sim(aircraft.params, aircraft.forces, r.initial, {}, r.controls);
  sim.set_state(0.0, r.state, r.model_x);
  double worst_alt = 0.0, worst_speed = 0.0;
  for (int frame = 1; frame <= 60 * 40; ++frame) {
    sim.advance_to(frame / 40.0, r.controls);
    const AircraftState s = sim.state();
    worst_alt = std::max(worst_alt, std::abs(s.position.alt_m - target.altitude_m));
    worst_speed = std::max(worst_speed, std::abs(s.airspeed_mps - target.airspeed_mps));
  }
  return {worst_alt, worst_speed};
}

}  // namespace

TEST_CASE("a trimmed C172P flown for 60 s holds its altitude and airspeed") {
  const Aircraft c172 = load_aircraft(AW_SOURCE_DIR "/data/aircraft/c172p.yaml");
  TrimTarget target;
  target.airspeed_mps = 100.0 * units::kt;
  target.altitude_m = 1000.0 * units::ft;
  target.lat_rad = 49.15 * units::deg;
  target.lon_rad = 16.69 * units::deg;
  const auto [alt, speed] = fly_trim(c172, target);
  CHECK(alt < 1.0);
  CHECK(speed < 0.1);
}

TEST_CASE("a trimmed F-16 with its CG forward (statically stable) holds for 60 s") {
  const Aircraft f16_forward =
      load_aircraft(AW_SOURCE_DIR "/data/aircraft/f16.yaml", /*xcg_mac=*/0.30);
  TrimTarget target;
  target.airspeed_mps = 502.0 * units::ft;
  target.altitude_m = 0.0;
  const auto [alt, speed] = fly_trim(f16_forward, target);
  CHECK(alt < 1.0);
  CHECK(speed < 0.1);
}

TEST_CASE("a coordinated turn banks to the angle the turn rate needs and pulls 1/cos(phi) g") {
  const Aircraft c172 = load_aircraft(AW_SOURCE_DIR "/data/aircraft/c172p.yaml");
  TrimTarget target;
  target.kind = TrimKind::turn;
  target.airspeed_mps = 50.0;
  target.altitude_m = 1000.0;
  target.turn_rate_radps = 6.0 * units::deg;  // a rate-two turn
  const TrimResult r = trim(c172, target);
  REQUIRE_MESSAGE(r.converged, r.message);
  // Level coordinated turn: tan(phi) = V psi_dot / g (Stevens & Lewis 3.6, small alpha
  // and gamma = 0), lift = W / cos(phi).
  const double g = 9.80665;
  CHECK(std::abs(r.phi_rad - std::atan(target.airspeed_mps * target.turn_rate_radps / g)) <
        0.5 * units::deg);
  CHECK(std::abs(r.beta_rad) < 1e-12);
  const double weight = c172.params.mass.mass_kg * g;
  CHECK(r.lift_n + r.thrust_n * std::sin(r.alpha_rad) ==
        doctest::Approx(weight / std::cos(r.phi_rad)).epsilon(0.01));
}

TEST_CASE("with the throttle fixed the trim finds the climb angle the excess power gives") {
  const Aircraft c172 = load_aircraft(AW_SOURCE_DIR "/data/aircraft/c172p.yaml");
  TrimTarget target;
  target.airspeed_mps = 40.0;
  target.altitude_m = 500.0;
  target.throttle = 1.0;
  const TrimResult r = trim(c172, target);
  REQUIRE_MESSAGE(r.converged, r.message);
  // Along the flight path: T cos(alpha) - D = W sin(gamma) (thesis eq. 6.18, alpha_T = 0).
  const double weight = c172.params.mass.mass_kg * 9.80665;
  CHECK(r.gamma_rad > 0.0);
  CHECK(std::sin(r.gamma_rad) ==
        doctest::Approx((r.thrust_n * std::cos(r.alpha_rad) - r.drag_n) / weight)
            .epsilon(0.03)
            .scale(0));
}

TEST_CASE("resting on the gear, the wheels carry the weight and the aircraft does not move") {
  const Aircraft c172 = load_aircraft(AW_SOURCE_DIR "/data/aircraft/c172p.yaml");
  TrimTarget target;
  target.kind = TrimKind::ground;
  target.ground_elevation_m = 237.0;
  const TrimResult r = trim(c172, target);
  REQUIRE_MESSAGE(r.converged, r.message);
  Simulation sim(c172.params, c172.forces, r.initial, {{0, 0, 0}, {}, 237.0}, r.controls);
  sim.set_state(0.0, r.state, r.model_x);
  const double h0 = sim.state().position.alt_m;
  sim.advance_to(5.0, r.controls);
  CHECK(std::abs(sim.state().position.alt_m - h0) < 1e-3);  // no settling: it was at rest
  CHECK(sim.state().position.alt_m - 237.0 < 2.0);          // on the ground, not above it
}

TEST_CASE("a climb whose throttle lies far from the first guess still trims") {
  // Newton from the first guess's half throttle first steps past full throttle, where the
  // clamped engine stops responding; the line search must keep it inside the travel.
  const Aircraft c172 = load_aircraft(AW_SOURCE_DIR "/data/aircraft/c172p.yaml");
  TrimTarget target;
  target.airspeed_mps = 100.0 * units::kt;
  target.altitude_m = 1000.0 * units::ft;
  target.gamma_rad = 3.0 * units::deg;
  const TrimResult r = trim(c172, target);
  REQUIRE_MESSAGE(r.converged, r.message);
  CHECK(r.controls.throttle > 0.5);
  CHECK(r.controls.throttle < 1.0);
  CHECK(r.gamma_rad == doctest::Approx(target.gamma_rad).epsilon(1e-6).scale(0));
  // The same throttle, fixed, climbs at the same angle: the two formulations agree.
  TrimTarget fixed = target;
  fixed.throttle = r.controls.throttle;
  const TrimResult same = trim(c172, fixed);
  REQUIRE_MESSAGE(same.converged, same.message);
  CHECK(same.gamma_rad == doctest::Approx(target.gamma_rad).epsilon(1e-4).scale(0));
}

TEST_CASE("a climb steeper than full power gives fails and names the throttle") {
  const Aircraft c172 = load_aircraft(AW_SOURCE_DIR "/data/aircraft/c172p.yaml");
  TrimTarget target;
  target.airspeed_mps = 100.0 * units::kt;
  target.altitude_m = 1000.0 * units::ft;
  target.gamma_rad = 15.0 * units::deg;
  const TrimResult r = trim(c172, target);
  CHECK_FALSE(r.converged);
  CHECK_MESSAGE(r.message.find("throttle saturates at 1.0") != std::string::npos, r.message);
  TrimTarget full = target;
  full.throttle = 1.0;
  const TrimResult at_full = trim(c172, full);
  REQUIRE_MESSAGE(at_full.converged, at_full.message);
  CHECK(at_full.gamma_rad < target.gamma_rad);
}

TEST_CASE("a flight trim with the wheels in the runway fails and says so") {
  const Aircraft c172 = load_aircraft(AW_SOURCE_DIR "/data/aircraft/c172p.yaml");
  TrimTarget target;
  target.kind = TrimKind::turn;
  target.airspeed_mps = 45.0;
  target.turn_rate_radps = 3.0 * units::deg;
  target.altitude_m = 0.0;  // the CG at the runway's height: the gear is below it
  target.ground_elevation_m = 0.0;
  const TrimResult r = trim(c172, target);
  CHECK_FALSE(r.converged);
  CHECK_MESSAGE(r.message.find("the gear touches the ground") != std::string::npos, r.message);
  CHECK_FALSE(r.residual_norm < 1.0);  // no small residual for a point never evaluated
}

TEST_CASE("at power against set brakes the ground trim is where the aircraft stays") {
  // Thrust against the brakes pitches the aircraft onto its nose wheel; the trim must
  // include the brakes' force (held at a creep speed by the regularised friction), or
  // the run starts by rocking forward.
  const Aircraft sportstar = load_aircraft(AW_SOURCE_DIR "/data/aircraft/sportstar.yaml");
  TrimTarget target;
  target.kind = TrimKind::ground;
  target.ground_elevation_m = 237.0;
  target.throttle = 0.8;
  const TrimResult r = trim(sportstar, target);
  REQUIRE_MESSAGE(r.converged, r.message);
  CHECK(r.controls.brake_left == 1.0);
  Simulation sim(sportstar.params, sportstar.forces, r.initial, {{0, 0, 0}, {}, 237.0}, r.controls);
  sim.set_state(0.0, r.state, r.model_x);
  const AircraftState s0 = sim.state();
  sim.advance_to(5.0, r.controls);
  const AircraftState s1 = sim.state();
  CHECK(std::abs(s1.euler.pitch_rad - s0.euler.pitch_rad) < 0.005 * units::deg);
  CHECK(std::abs(s1.position.alt_m - s0.position.alt_m) < 1e-4);
  CHECK(s1.v_ned_mps.norm() < 0.01);  // a creep of millimetres per second at most
  // Less power, less nose-down pitch: the thrust line above the wheels pitches it down.
  target.throttle = 0.0;
  const TrimResult idle = trim(sportstar, target);
  REQUIRE_MESSAGE(idle.converged, idle.message);
  CHECK(idle.theta_rad > r.theta_rad);
}

TEST_CASE("without brakes full power cannot be held on the ground and the trim says so") {
  const Aircraft sportstar = load_aircraft(AW_SOURCE_DIR "/data/aircraft/sportstar.yaml");
  TrimTarget target;
  target.kind = TrimKind::ground;
  target.throttle = 1.0;
  TrimResult r = trim(sportstar, target);
  REQUIRE(r.converged);  // the brakes are set by default
  // Rolling friction alone (0.02-0.05 of the weight) is far below the static thrust.
  target.brake_left = target.brake_right = 0.0;
  r = trim(sportstar, target);
  CHECK_FALSE(r.converged);
  CHECK_MESSAGE(r.message.find("friction cannot hold the thrust") != std::string::npos, r.message);
}

namespace {

// The airframe's maximum lift coefficient at a flap setting, from its own lift curve
// (alpha swept at neutral elevator, no rates), and the 1 g stall speed it gives.
double stall_speed_mps(const Aircraft& aircraft, double flaps_deg, double altitude_m) {
  const auto* airframe = dynamic_cast<const Airframe*>(aircraft.forces.get());
  REQUIRE(airframe != nullptr);
  const double s = airframe->params().aero.reference.wing_area_m2;
  FlightCondition fc;
  fc.air = air_state(aircraft.params.atmosphere, altitude_m);
  const double v = 30.0, qs = 0.5 * fc.air.density_kgpm3 * v * v * s;
  ControlInputs u;
  u.flaps_deg = flaps_deg;
  double cl_max = 0.0;
  for (double a_deg = 0.0; a_deg <= 25.0; a_deg += 0.05) {
    const double a = a_deg * units::deg;
    fc.v_air_b_mps = v * Eigen::Vector3d(std::cos(a), 0.0, std::sin(a));
    std::vector<double> x(airframe->state_size()), xdot(x.size());
    airframe->initial_state_at(fc, u, x);
    const AirframeOutputs out = airframe->outputs(fc, u, x, xdot);
    const double lift = -out.aero.force_b_n.dot(Eigen::Vector3d(-std::sin(a), 0.0, std::cos(a)));
    cl_max = std::max(cl_max, lift / qs);
  }
  const double weight = aircraft.params.mass.mass_kg * 9.80665;
  return std::sqrt(2.0 * weight / (fc.air.density_kgpm3 * s * cl_max));
}

}  // namespace

TEST_CASE("the SportStar with flaps trims at 1.2 times its flap stall speed") {
  // A first guess from CL / 5 ignores camber and flaps and starts past the stall there.
  const Aircraft sportstar = load_aircraft(AW_SOURCE_DIR "/data/aircraft/sportstar.yaml");
  const double weight = sportstar.params.mass.mass_kg * 9.80665;
  double previous_vs = 1e9;
  for (double flaps : {0.0, 15.0, 30.0}) {
    CAPTURE(flaps);
    const double vs = stall_speed_mps(sportstar, flaps, 500.0);
    CHECK(vs < previous_vs);  // more flap, lower stall speed
    previous_vs = vs;
    TrimTarget target;
    target.airspeed_mps = 1.2 * vs;
    target.altitude_m = 500.0;
    target.flaps_deg = flaps;
    const TrimResult r = trim(sportstar, target);
    REQUIRE_MESSAGE(r.converged, r.message);
    // Level flight: lift and the thrust's share normal to the path carry the weight
    // (thrust along the body x axis, alpha from it to the path).
    CHECK((r.lift_n + r.thrust_n * std::sin(r.alpha_rad)) == doctest::Approx(weight).epsilon(0.01));
    CHECK(std::abs(r.cm_cg) < 1e-6);
    // Banked 20 deg at 1.3 V_S (the stall speed rises by sqrt(1/cos(phi)), 3 %): the
    // coordinated turn's rate is g tan(phi) / V and the lift carries W / cos(phi).
    const double phi = 20.0 * units::deg;
    TrimTarget turn = target;
    turn.kind = TrimKind::turn;
    turn.airspeed_mps = 1.3 * vs;
    turn.turn_rate_radps = 9.80665 * std::tan(phi) / turn.airspeed_mps;
    const TrimResult banked = trim(sportstar, turn);
    REQUIRE_MESSAGE(banked.converged, banked.message);
    // The turn's bank of the wind axes is phi; the body's bank is steeper, as the body x
    // axis points alpha above the path: level and without sideslip, tan(phi_body) =
    // tan(phi) / cos(alpha) (Stevens & Lewis's coordinated-turn constraint, gamma = beta = 0),
    // if nothing but lift turns the aircraft. At zero sideslip the rudder and the
    // propeller's slipstream leave a small side force, 0.3 to 0.4 % of the bank here.
    CHECK(std::abs(banked.beta_rad) < 0.01 * units::deg);
    CHECK(std::tan(banked.phi_rad) ==
          doctest::Approx(std::tan(phi) / std::cos(banked.alpha_rad)).epsilon(0.005).scale(0));
    CHECK((banked.lift_n + banked.thrust_n * std::sin(banked.alpha_rad)) ==
          doctest::Approx(weight / std::cos(phi)).epsilon(0.015));
  }
}

TEST_CASE("a descent steeper than the idle glide fails at idle with its controls in travel") {
  const Aircraft a = f16();
  TrimTarget target;
  target.airspeed_mps = 150.0;
  target.altitude_m = 0.0;
  target.gamma_rad = -8.0 * units::deg;
  // At idle the F-16 glides shallower than -8 deg at 150 m/s: the limit is idle power.
  TrimTarget idle = target;
  idle.throttle = 0.0;
  const TrimResult at_idle = trim(a, idle);
  REQUIRE_MESSAGE(at_idle.converged, at_idle.message);
  REQUIRE(at_idle.gamma_rad > target.gamma_rad);
  const TrimResult r = trim(a, target);
  CHECK_FALSE(r.converged);
  CHECK_MESSAGE(r.message.find("throttle saturates at 0.0") != std::string::npos, r.message);
  CHECK_MESSAGE(r.message.find("idle: ") != std::string::npos, r.message);
  CHECK(r.controls.throttle >= 0.0);
  CHECK(r.controls.throttle <= 1.0);
  CHECK(std::abs(r.controls.elevator) <= 1.0);
}

TEST_CASE("a pull-up needing more lift than the wing gives names the load factor") {
  const Aircraft a = f16();
  TrimTarget target;
  target.kind = TrimKind::pull_up;
  target.airspeed_mps = 150.0;
  target.altitude_m = 1000.0;
  target.pull_up_radps = 30.0 * units::deg;  // n = 1 + V q / g = 9.01 g
  const TrimResult r = trim(a, target);
  CHECK_FALSE(r.converged);
  CHECK_MESSAGE(r.message.find("load factor of 9.01 g") != std::string::npos, r.message);
  CHECK_MESSAGE(r.message.find("throttle saturates") == std::string::npos, r.message);
}

TEST_CASE("a trim without forces, or on the ground without gear, says what is missing") {
  const Aircraft body = load_aircraft(AW_SOURCE_DIR "/data/aircraft/rigid-body.yaml");
  REQUIRE(body.forces == nullptr);
  TrimTarget target;
  const TrimResult r = trim(body, target);
  CHECK_FALSE(r.converged);
  CHECK_MESSAGE(r.message.find("no force model") != std::string::npos, r.message);
  const Aircraft a = f16();
  target.kind = TrimKind::ground;
  const TrimResult ground = trim(a, target);
  CHECK_FALSE(ground.converged);
  CHECK_MESSAGE(ground.message.find("no landing gear") != std::string::npos, ground.message);
}

TEST_CASE("at rest on the gear the trim reports no aerodynamic coefficients") {
  const Aircraft c172 = load_aircraft(AW_SOURCE_DIR "/data/aircraft/c172p.yaml");
  TrimTarget target;
  target.kind = TrimKind::ground;
  const TrimResult r = trim(c172, target);
  REQUIRE_MESSAGE(r.converged, r.message);
  CHECK(r.qbar_pa < kMinCoefficientQbarPa);
  CHECK(std::isnan(r.cl));
  CHECK(std::isnan(r.cd));
  CHECK(std::isnan(r.cm_cg));
}
