#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "common/units.hpp"
#include "common/yaml_reader.hpp"
#include "platform/geometry.hpp"
#include "platform/inverse_kinematics.hpp"
#include "reference_platforms.hpp"

using namespace aw::platform;

namespace {

const std::string kLinear = R"(name: test rig
head_offset_m: [0.0, 0.0, -1.0]
base:
  radius_m: 1.0
  angles_deg: [-10, 10, 110, 130, 230, 250]
platform:
  radius_m: 0.5
  angles_deg: [-50, 50, 70, 170, 190, 290]
max_condition_number: 60
actuator:
  type: linear
  min_length_m: 1.2
  max_length_m: 1.6
  max_speed_mps: 0.5
  max_acceleration_mps2: 5
)";

// A desktop servo rig like the thesis's model.
const std::string kServo = R"(name: servo rig
head_offset_m: [0, 0, -0.08]
base: {radius_m: 0.08, angles_deg: [-20, 20, 100, 140, 220, 260]}
platform: {radius_m: 0.06, angles_deg: [-45, 45, 75, 165, 195, 285]}
max_condition_number: 60
actuator:
  type: rotary_servo
  arm_length_m: 0.025
  rod_length_m: 0.11
  min_angle_deg: -60
  max_angle_deg: 60
  max_speed_dps: 428.6
  max_acceleration_dps2: 4000
  servos:
    - {arm_plane_angle_deg: -110, channel: 0, neutral_pulse_us: 1500, us_per_deg: 10, direction: 1}
    - {arm_plane_angle_deg: 110, channel: 1, neutral_pulse_us: 1500, us_per_deg: 10, direction: -1}
    - {arm_plane_angle_deg: 10, channel: 2, neutral_pulse_us: 1500, us_per_deg: 10, direction: 1}
    - {arm_plane_angle_deg: 230, channel: 3, neutral_pulse_us: 1500, us_per_deg: 10, direction: -1}
    - {arm_plane_angle_deg: 130, channel: 4, neutral_pulse_us: 1500, us_per_deg: 10, direction: 1}
    - {arm_plane_angle_deg: 350, channel: 5, neutral_pulse_us: 1500, us_per_deg: 10, direction: -1}
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// The error message of parsing text as "rig.yaml", or "" when it parses.
std::string error_of(const std::string& text) {
  try {
    parse_geometry(text, "rig.yaml");
  } catch (const aw::YamlError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a linear geometry: the neutral centre sits where every leg is at mid-stroke") {
  const Geometry g = parse_geometry(kLinear, "rig.yaml");
  // Base joint on the unit circle at -10 deg, upper joint at -50 deg on r = 0.5: horizontal
  // distance by the law of cosines, then the height from Pythagoras with l = 1.4.
  const double d2 = 1.0 + 0.25 - 2.0 * 0.5 * std::cos(40.0 * aw::units::deg);
  CHECK(g.neutral_height_m == doctest::Approx(std::sqrt(1.4 * 1.4 - d2)).epsilon(1e-12));
  CHECK(g.characteristic_length_m == doctest::Approx(0.5));
  CHECK(g.head_offset_b_m.z() == -1.0);
  const InverseKinematics ik = inverse_kinematics(g, neutral_pose(g));
  for (double l : ik.leg_lengths_m) CHECK(l == doctest::Approx(1.4).epsilon(1e-12));
}

TEST_CASE("explicit joint coordinates give the same geometry as radius and angle") {
  std::string explicit_base = "base:\n  joints:\n";
  for (double a : {-10.0, 10.0, 110.0, 130.0, 230.0, 250.0}) {
    explicit_base += "    - {x_m: " + std::to_string(std::cos(a * aw::units::deg)) +
                     ", y_m: " + std::to_string(std::sin(a * aw::units::deg)) + "}\n";
  }
  const std::string text =
      replaced(kLinear, "base:\n  radius_m: 1.0\n  angles_deg: [-10, 10, 110, 130, 230, 250]\n",
               explicit_base);
  const Geometry a = parse_geometry(kLinear, "a.yaml");
  const Geometry b = parse_geometry(text, "b.yaml");
  for (std::size_t i = 0; i < kLegs; ++i) {
    CHECK((a.base_w_m[i] - b.base_w_m[i]).norm() < 1e-6);  // std::to_string keeps 6 decimals
  }
  CHECK(b.neutral_height_m == doctest::Approx(a.neutral_height_m).epsilon(1e-5));
}

TEST_CASE("the desktop model: servo arms level at neutral, rods reach the plate, pulses centred") {
  const Geometry& g = testing::model();
  REQUIRE(g.type == ActuatorType::rotary_servo);
  const InverseKinematics ik = inverse_kinematics(g, neutral_pose(g));
  for (std::size_t i = 0; i < kLegs; ++i) {
    CHECK(std::abs(ik.servo_angles_rad[i]) < 1e-12);  // mid-range of -60..60 deg
    // The rod from the level horn tip to the upper joint has the rod length.
    const Eigen::Vector3d tip = horn_tip_w_m(g, i, 0.0);
    CHECK((ik.platform_w_m[i] - tip).norm() == doctest::Approx(g.servos.rod_length_m));
    CHECK(g.servos.channels[i].channel == static_cast<int>(i));  // thesis 8.6: s0-s5 on 0-5
  }
  // Savox SC-0352: 60 deg in 0.14 s (thesis 8.2.2).
  CHECK(g.servos.max_speed_radps == doctest::Approx(60.0 * aw::units::deg / 0.14).epsilon(1e-4));
}

TEST_CASE("bad platform files are rejected with file, line and key") {
  CHECK(error_of(kLinear).empty());
  struct Case {
    std::string text;
    std::string expected;
  };
  const Case cases[] = {
      {replaced(kLinear, "max_speed_mps", "max_sped_mps"),
       "rig.yaml:11: actuator.max_speed_mps: required key is missing"},
      {replaced(kLinear, "  max_speed_mps", "  colour: red\n  max_speed_mps"),
       "rig.yaml:14: actuator.colour: unknown key"},
      {replaced(kLinear, "  min_length_m: 1.2\n", ""),
       "actuator.min_length_m: required key is missing"},
      {replaced(kLinear, "radius_m: 0.5", "radius_m: -0.5"),
       "rig.yaml:7: platform.radius_m: must be positive"},
      {replaced(kLinear, "[-50, 50, 70, 170, 190, 290]", "[-50, 50, 70, 170, 190]"),
       "rig.yaml:8: platform.angles_deg: expected a list of 6 numbers, got 5"},
      {replaced(kLinear, "type: linear", "type: hydraulic"),
       "rig.yaml:11: actuator.type: must be 'linear' or 'rotary_servo'"},
      {replaced(kLinear, "max_length_m: 1.6", "max_length_m: 1.1"),
       "rig.yaml:13: actuator.max_length_m: must exceed min_length_m"},
      {replaced(kLinear, "max_length_m: 1.6", "max_length_m: .nan"),
       "actuator.max_length_m: must be a finite number"},
      {replaced(kLinear, "[0.0, 0.0, -1.0]", "[0.0, zero, -1.0]"),
       "rig.yaml:2: head_offset_m[1]: expected a number"},
      {replaced(kLinear, "[0.0, 0.0, -1.0]", "[1e308, 0.0, -1.0]"),
       "rig.yaml:2: head_offset_m: each component must lie in [-5, 5] m"},
      // Legs too short to reach the upper joints from the base ring.
      {replaced(replaced(kLinear, "min_length_m: 1.2", "min_length_m: 0.2"), "max_length_m: 1.6",
                "max_length_m: 0.3"),
       "rig.yaml:10: actuator: leg 0 cannot reach its upper joint"},
      // Two upper joints in one place (110 deg twice), or two base joints 1 mm apart
      // (2 sin(0.0287 deg) m on the 1 m ring).
      {replaced(kLinear, "[-50, 50, 70, 170, 190, 290]", "[-50, 50, 110, 110, 190, 290]"),
       "rig.yaml:7: platform: joints 2 and 3 are 0 mm apart; two joints need at least 5 mm"},
      {replaced(kLinear, "[-10, 10, 110, 130, 230, 250]", "[-10, 10, 110, 110.0573, 230, 250]"),
       "rig.yaml:4: base: joints 2 and 3 are 1 mm apart"},
      // Every leg vertical: the platform can slide and turn freely, the Jacobian is singular.
      {replaced(kLinear, "[-50, 50, 70, 170, 190, 290]", "[-10, 10, 110, 130, 230, 250]"),
       "the neutral pose is not feasible"},
  };
  for (const Case& c : cases) {
    const std::string message = error_of(c.text);
    INFO("message: ", message);
    CHECK(message.find(c.expected) != std::string::npos);
  }
}

TEST_CASE("bad servo sections name the servo and the key") {
  std::string servo = kServo;
  CHECK(error_of(servo).empty());
  CHECK(error_of(replaced(servo, "direction: -1}\n    - {arm_plane_angle_deg: 10",
                          "direction: 2}\n    - {arm_plane_angle_deg: 10"))
            .find("rig.yaml:16: actuator.servos[1].direction: must be 1 or -1") !=
        std::string::npos);
  CHECK(error_of(replaced(servo, "channel: 3", "channel: 2")).find("share Maestro channel 2") !=
        std::string::npos);
  // 30 us per degree sends 60 deg to 3300 us, beyond what a servo (or the Maestro) takes.
  CHECK(error_of(replaced(servo, "channel: 4, neutral_pulse_us: 1500, us_per_deg: 10",
                          "channel: 4, neutral_pulse_us: 1500, us_per_deg: 30"))
            .find("rig.yaml:19: actuator.servos[4].us_per_deg: the angle limits map to a pulse") !=
        std::string::npos);
  CHECK(error_of(replaced(servo, "rod_length_m: 0.11", "rod_length_m: 0.02"))
            .find("actuator.rod_length_m: must exceed arm_length_m") != std::string::npos);
  CHECK(error_of(replaced(servo, "min_angle_deg: -60", "min_angle_deg: -100"))
            .find("rig.yaml:10: actuator.min_angle_deg: must lie in [-90, 90]") !=
        std::string::npos);
}

TEST_CASE("angles of a platform file lie within one turn either way") {
  CHECK(error_of(replaced(kLinear, "[-10, 10, 110, 130, 230, 250]",
                          "[1e300, 10, 110, 130, 230, 250]")) ==
        "rig.yaml:5: base.angles_deg: number 1 of 6 must lie in [-360, 360] (got 1e+300)");
  CHECK(error_of(
            replaced(kLinear, "[-50, 50, 70, 170, 190, 290]", "[-50, 50, 70, 170, 190, 360.5]")) ==
        "rig.yaml:8: platform.angles_deg: number 6 of 6 must lie in [-360, 360] (got 360.5)");
  // -350 deg is +10 deg: the same ring, accepted.
  CHECK(error_of(replaced(kLinear, "[-10, 10, 110, 130, 230, 250]",
                          "[-10, -350, 110, 130, 230, 250]")) == "");
  const Geometry a = parse_geometry(kLinear, "rig.yaml");
  const Geometry b = parse_geometry(
      replaced(kLinear, "[-10, 10, 110, 130, 230, 250]", "[-10, -350, 110, 130, 230, 250]"),
      "rig.yaml");
  CHECK((a.base_w_m[1] - b.base_w_m[1]).norm() < 1e-12);
  const std::string servo = kServo;
  CHECK(error_of(servo).empty());
  CHECK(error_of(replaced(servo, "arm_plane_angle_deg: 350", "arm_plane_angle_deg: -1e300")) ==
        "rig.yaml:20: actuator.servos[5].arm_plane_angle_deg: must lie in [-360, 360] (got "
        "-1e+300)");
}

TEST_CASE("a missing file is an error naming the file") {
  try {
    load_geometry("data/platform/no-such-platform.yaml");
    FAIL("no error");
  } catch (const aw::YamlError& e) {
    CHECK(std::string(e.what()).find("no-such-platform.yaml") != std::string::npos);
  }
}
