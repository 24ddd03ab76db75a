// Landing gear: spring-damper normal force, friction directions and magnitudes, brakes,
// steering signs, contact events and roughness, against hand computations on the C172P's
// contact points.
#include "aircraft/landing_gear.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <utility>

#include "common/units.hpp"

using namespace aw::aircraft;
namespace units = aw::units;

namespace {

GearParams c172_gear() {
  const auto root =
      aw::YamlMap::load_file(std::string(AW_SOURCE_DIR) + "/data/aircraft/c172p.yaml");
  return read_gear_params(root.map("gear"));
}

// A level aircraft whose CG is `h` above the runway.
FlightCondition level_at(double h) {
  FlightCondition fc;
  fc.altitude_m = h;
  fc.height_agl_m = h;
  return fc;
}

}  // namespace

// Expected force and moment of a level aircraft at rest with its CG (at the origin) h
// above the runway: each point i below the runway is pressed in z_i - h.
struct Expected {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  int count = 0;
};
Expected by_hand(const GearParams& g, double h, double sink_mps = 0.0) {
  Expected e;
  for (const ContactPoint& c : g.points) {
    const double depth = c.position_m.z() - h;
    if (depth <= 0.0) continue;
    const double n = std::max(0.0, c.spring_npm * depth + c.damping_nspm * sink_mps);
    if (n == 0.0) continue;
    ++e.count;
    e.force.z() -= n;
    // r x (0, 0, -n) = (-y n, x n, 0)
    e.moment += Eigen::Vector3d(-c.position_m.y() * n, c.position_m.x() * n, 0.0);
  }
  return e;
}

TEST_CASE("the normal force of each point is k times its penetration when at rest") {
  const GearParams g = c172_gear();
  const double h = g.points.at(1).position_m.z() - 0.01;  // mains 1 cm in, nose deeper
  const Expected e = by_hand(g, h);
  REQUIRE(e.count == 3);
  const GearOutput out = gear_wrench(g, level_at(h), ControlInputs{}, Eigen::Vector3d::Zero(), 0.0);
  CHECK(out.points_in_contact == 3);
  CHECK(out.force_b_n.z() == doctest::Approx(e.force.z()));
  CHECK(out.force_b_n.x() == doctest::Approx(0.0).scale(1.0));
  CHECK(out.moment_b_nm.y() == doctest::Approx(e.moment.y()));
  CHECK(out.moment_b_nm.x() == doctest::Approx(e.moment.x()).scale(1.0));
}

TEST_CASE("a point above the runway feels nothing and its root changes sign at touchdown") {
  const GearParams g = c172_gear();
  const double touch = g.points[1].position_m.z();  // CG height at which the left main touches
  CHECK(contact_height_m(g, g.points[1], level_at(touch + 0.1), Eigen::Vector3d::Zero(), 0.0) ==
        doctest::Approx(0.1));
  CHECK(contact_height_m(g, g.points[1], level_at(touch - 0.1), Eigen::Vector3d::Zero(), 0.0) ==
        doctest::Approx(-0.1));
  CHECK(gear_wrench(g, level_at(10.0), ControlInputs{}, Eigen::Vector3d::Zero(), 0.0)
            .points_in_contact == 0);
}

TEST_CASE("the damper adds c times the sink rate and never pulls") {
  const GearParams g = c172_gear();
  const double h = g.points.at(1).position_m.z() - 0.01;
  FlightCondition fc = level_at(h);
  fc.v_ned_mps = Eigen::Vector3d(0.0, 0.0, 0.5);  // sinking at 0.5 m/s
  GearOutput out = gear_wrench(g, fc, ControlInputs{}, Eigen::Vector3d::Zero(), 0.0);
  CHECK(out.force_b_n.z() == doctest::Approx(by_hand(g, h, 0.5).force.z()));
  fc.v_ned_mps = Eigen::Vector3d(0.0, 0.0, -5.0);  // leaving fast: the damper would pull
  out = gear_wrench(g, fc, ControlInputs{}, Eigen::Vector3d::Zero(), 0.0);
  CHECK(out.force_b_n.z() == doctest::Approx(0.0));
}

TEST_CASE("rolling friction opposes the motion and a left brake yaws the aircraft left") {
  const GearParams g = c172_gear();
  const double h = g.points.at(1).position_m.z() - 0.01;
  FlightCondition fc = level_at(h);
  fc.v_ned_mps = Eigen::Vector3d(20.0, 0.0, 0.0);  // well above the slip speed
  const double x = 20.0 / g.slip_speed_mps;
  const double s = x / std::sqrt(1.0 + x * x);
  const double total_normal = -by_hand(g, h).force.z();
  const double left_normal = g.points[1].spring_npm * 0.01;
  GearOutput rolling = gear_wrench(g, fc, ControlInputs{}, Eigen::Vector3d::Zero(), 0.0);
  CHECK(rolling.force_b_n.x() == doctest::Approx(-0.02 * total_normal * s));
  CHECK(rolling.moment_b_nm.z() == doctest::Approx(0.0).scale(1.0));
  ControlInputs u;
  u.brake_left = 1.0;
  GearOutput braked = gear_wrench(g, fc, u, Eigen::Vector3d::Zero(), 0.0);
  CHECK(braked.force_b_n.x() ==
        doctest::Approx(-(0.02 * total_normal + (0.8 - 0.02) * left_normal) * s));
  CHECK(braked.moment_b_nm.z() < 0.0);  // left wheel held back: nose swings left
  // A sideways slide is opposed with the side friction of every wheel.
  fc.v_ned_mps = Eigen::Vector3d(0.0, 3.0, 0.0);
  GearOutput sliding = gear_wrench(g, fc, ControlInputs{}, Eigen::Vector3d::Zero(), 0.0);
  CHECK(sliding.force_b_n.y() == doctest::Approx(-0.8 * total_normal).epsilon(1e-3));
}

TEST_CASE("positive rudder steers the nose wheel left, yawing the aircraft left") {
  const GearParams g = c172_gear();
  // Only the nose wheel (the lowest point) pressed in 1 cm, rolling forward.
  FlightCondition fc = level_at(g.points[0].position_m.z() - 0.01);
  REQUIRE(gear_wrench(g, fc, ControlInputs{}, Eigen::Vector3d::Zero(), 0.0).points_in_contact == 1);
  fc.v_ned_mps = Eigen::Vector3d(10.0, 0.0, 0.0);
  ControlInputs u;
  u.rudder = 1.0;
  const GearOutput out = gear_wrench(g, fc, u, Eigen::Vector3d::Zero(), 0.0);
  CHECK(out.force_b_n.y() < 0.0);  // the turned wheel pushes the nose left
  CHECK(out.moment_b_nm.z() < 0.0);
}

TEST_CASE("a rough runway lifts and lowers the contact along the rolled distance") {
  GearParams g = c172_gear();
  g.runway.roughness_amplitude_m = 0.01;
  g.runway.roughness_wavelength_m = 8.0;
  CHECK(runway_roughness_m(g.runway, 0.0) == doctest::Approx(0.0));
  // A quarter wavelength: sin = 1, and the second wave sin(pi/2/0.37).
  const double expected = 0.01 * (1.0 + 0.5 * std::sin(std::acos(-1.0) / 2.0 / 0.37)) / 1.5;
  CHECK(runway_roughness_m(g.runway, 2.0) == doctest::Approx(expected));
  double lo = 1.0, hi = -1.0;
  for (double s = 0.0; s < 200.0; s += 0.05) {
    lo = std::min(lo, runway_roughness_m(g.runway, s));
    hi = std::max(hi, runway_roughness_m(g.runway, s));
  }
  CHECK(hi <= 0.01 + 1e-12);
  CHECK(lo >= -0.01 - 1e-12);
  CHECK(hi - lo > 0.015);
}

TEST_CASE("on a rough runway the contact's root has its height's sign, and is the height near it") {
  GearParams g = c172_gear();
  g.runway.roughness_amplitude_m = 0.01;
  g.runway.roughness_wavelength_m = 8.0;
  const ContactPoint& main = g.points.at(1);
  const double touch = main.position_m.z();  // CG height at which it meets the flat runway
  int near = 0, far = 0;
  for (double dh = -0.05; dh <= 0.05; dh += 0.0011) {
    for (double s = 0.0; s < 16.0; s += 0.37) {
      const FlightCondition fc = level_at(touch + dh);
      const double h = contact_height_m(g, main, fc, Eigen::Vector3d::Zero(), s);
      const double root = contact_root_m(g, main, fc, Eigen::Vector3d::Zero(), s);
      CAPTURE(dh);
      CAPTURE(s);
      CHECK((root > 0.0) == (h > 0.0));
      if (dh < 0.02) {
        CHECK(root == h);  // within twice the amplitude: the height itself
        ++near;
      } else {
        ++far;
      }
    }
  }
  CHECK(near > 0);
  CHECK(far > 0);
}

TEST_CASE("bad gear data names file, line and key") {
  const std::string head = "slip_speed_mps: 0.05\ncontacts:\n";
  const std::string point =
      "  - {name: a, position_m: [0, 0, 1], spring_npm: 1000, damping_nspm: 10, "
      "rolling_friction: 0.02, braking_friction: 0.8, side_friction: 0.8, max_steer_deg: 0, "
      "brake: none}\n";
  CHECK_THROWS_WITH_AS(read_gear_params(aw::YamlMap::load_string(head + point + point, "g.yaml")),
                       doctest::Contains("g.yaml:2: contacts: needs at least three"),
                       aw::YamlError);
  std::string bad = point;
  bad.replace(bad.find("brake: none"), 11, "brake: both");
  CHECK_THROWS_WITH_AS(
      read_gear_params(aw::YamlMap::load_string(head + point + point + bad, "g.yaml")),
      doctest::Contains("g.yaml:5: contacts[2].brake: must be none, left or right"), aw::YamlError);
}

TEST_CASE("a rolling tyre's side force follows its slip angle with JSBSim's cornering stiffness") {
  // The C172P's first contact pressed 5 cm in, rolling at 20 m/s. With cornering_slip_deg
  // 5.95 the side force at a small slip angle a is mu_side N a / 5.95 deg: the slope of
  // JSBSim's default cornering curve, sin(2.8 atan(0.06 a)) ~ 0.168 a per degree.
  GearParams g = c172_gear();
  g.cornering_slip_rad = 5.95 * units::deg;
  g.points.resize(1);
  const ContactPoint& c = g.points[0];
  FlightCondition fc;
  fc.height_agl_m = c.position_m.z() - 0.05;
  auto side_force = [&](double slip_deg) {
    const double a = slip_deg * units::deg;
    fc.v_ned_mps = 20.0 * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    return gear_wrench(g, fc, ControlInputs{}, Eigen::Vector3d::Zero(), 0.0).force_b_n.y();
  };
  const double normal = c.spring_npm * 0.05;
  const double pacejka_slope = std::sin(2.8 * std::atan(0.06 * 0.1)) / 0.1;  // per degree
  CHECK(-side_force(0.1) / (c.side_friction * normal * 0.1) ==
        doctest::Approx(pacejka_slope).epsilon(0.01).scale(0));
  // At 5.95 deg it gives 71 % of the peak, s(1) = 1/sqrt(2), and it never exceeds it.
  CHECK(-side_force(5.95) / (c.side_friction * normal) ==
        doctest::Approx(std::sqrt(0.5)).epsilon(1e-3));
  CHECK(-side_force(60.0) < c.side_friction * normal);
  // Without a cornering slip the tyre is the old one: full side force at 20 m/s x 0.1 deg.
  g.cornering_slip_rad = 0.0;
  CHECK(-side_force(0.1) / (c.side_friction * normal) > 0.99);
}

TEST_CASE("a cornering slip angle outside [0, 30] deg names its key") {
  const std::string point =
      "  - {name: a, position_m: [0, 0, 1], spring_npm: 1000, damping_nspm: 10, "
      "rolling_friction: 0.02, braking_friction: 0.8, side_friction: 0.8, max_steer_deg: 0, "
      "brake: none}\n";
  const std::pair<const char*, const char*> cases[] = {
      {"45", "g.yaml:2: cornering_slip_deg: must lie in [0, 30]"},
      {"-1", "g.yaml:2: cornering_slip_deg: must lie in [0, 30]"},
      {".nan", "g.yaml:2: cornering_slip_deg: must be a finite number"}};
  for (const auto& [bad, message] : cases) {
    CAPTURE(bad);
    const std::string text = std::string("slip_speed_mps: 0.05\ncornering_slip_deg: ") + bad +
                             "\ncontacts:\n" + point + point + point;
    CHECK_THROWS_WITH_AS(read_gear_params(aw::YamlMap::load_string(text, "g.yaml")),
                         doctest::Contains(message), aw::YamlError);
  }
}

TEST_CASE("a contact leaves the ground smoothly exactly where its force is zero on both sides") {
  // The normal force just inside the runway (1 um of compression) and just clear of it,
  // against contact_leaves_smoothly: rising, the damper has taken the force to zero, and
  // nothing jumps; still moving down as the runway's profile falls away faster under it
  // (the root rises all the same), the force drops from c v_down to zero; with no damper
  // the spring's force goes to zero with the compression.
  GearParams g = c172_gear();
  const ContactPoint& nose = g.points[0];
  const double touch = nose.position_m.z();  // CG height at which the nose wheel touches
  struct Case {
    double v_down_mps, pitch_rate_radps, damping_nspm;
    bool smooth;
  };
  // Pitching nose-up at 2 rad/s lifts the nose point (0.17 m ahead of the CG) at 0.35 m/s.
  for (const Case k :
       {Case{-0.3, 0.0, nose.damping_nspm, true}, Case{0.2, 0.0, nose.damping_nspm, false},
        Case{0.2, 2.0, nose.damping_nspm, true}, Case{0.2, 0.0, 0.0, true}}) {
    CAPTURE(k.v_down_mps);
    CAPTURE(k.pitch_rate_radps);
    g.points[0].damping_nspm = k.damping_nspm;
    const auto force_at = [&](double h) {
      FlightCondition fc = level_at(h);
      fc.v_ned_mps = Eigen::Vector3d(0.0, 0.0, k.v_down_mps);
      fc.omega_b_radps = Eigen::Vector3d(0.0, k.pitch_rate_radps, 0.0);
      return -gear_wrench(g, fc, ControlInputs{}, Eigen::Vector3d::Zero(), 0.0).force_b_n.z();
    };
    const double jump = force_at(touch - 1e-6) - force_at(touch + 1e-6);
    CHECK((std::abs(jump) < 1.0) == k.smooth);
    FlightCondition fc = level_at(touch);
    fc.v_ned_mps = Eigen::Vector3d(0.0, 0.0, k.v_down_mps);
    fc.omega_b_radps = Eigen::Vector3d(0.0, k.pitch_rate_radps, 0.0);
    CHECK(contact_leaves_smoothly(g.points[0], fc, Eigen::Vector3d::Zero()) == k.smooth);
  }
}
