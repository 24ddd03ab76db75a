#include "platform/geometry.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "common/units.hpp"
#include "common/yaml_reader.hpp"
#include "platform/feasibility.hpp"

namespace aw::platform {
namespace {

// Angles of the file (headings of joints and servo arms) lie within one turn either way:
// every direction is reachable so, and 1e300 deg is a typo whose cosine means nothing.
constexpr double max_heading_deg = 360.0;

// A ring of six joints, either
//     radius_m: 0.08   angles_deg: [6 numbers]   z_m: 0   (optional)
// or  joints: [{x_m: .., y_m: .., z_m: ..}, ... six]
Joints read_joints(const YamlMap& ring) {
  Joints joints{};
  if (ring.has("joints")) {
    const YamlList list = ring.list("joints");
    if (list.size() != kLegs) list.fail("expected 6 joints, got " + std::to_string(list.size()));
    for (std::size_t i = 0; i < kLegs; ++i) {
      const YamlMap j = list.map(i);
      joints[i] = Eigen::Vector3d(j.get<double>("x_m"), j.get<double>("y_m"), j.get_or("z_m", 0.0));
      j.finish();
    }
  } else {
    const double radius = ring.positive("radius_m");
    const std::array<double, kLegs> angles =
        ring.array<kLegs>("angles_deg", -max_heading_deg, max_heading_deg);
    const double z = ring.get_or("z_m", 0.0);
    for (std::size_t i = 0; i < kLegs; ++i) {
      const double theta = units::from_deg(angles[i]);
      joints[i] = Eigen::Vector3d(radius * std::cos(theta), radius * std::sin(theta), z);
    }
  }
  // Two joints in one place (two balls, or two servo shafts) cannot be built, and make
  // the mechanism singular everywhere. 5 mm is under any joint's own size; the shipped
  // platforms' closest pairs are 31 mm apart.
  constexpr double min_spacing_m = 0.005;
  for (std::size_t i = 0; i < kLegs; ++i) {
    for (std::size_t k = i + 1; k < kLegs; ++k) {
      const double d = (joints[i] - joints[k]).norm();
      if (!(d >= min_spacing_m)) {
        ring.fail(
            fmt::format("joints {} and {} are {:.4g} mm apart; two joints need at least {:g} mm", i,
                        k, d * 1e3, min_spacing_m * 1e3));
      }
    }
  }
  ring.finish();
  return joints;
}

LinearActuators read_linear(const YamlMap& act) {
  LinearActuators la;
  la.min_length_m = act.positive("min_length_m");
  la.max_length_m = act.positive("max_length_m");
  if (!(la.max_length_m > la.min_length_m)) {
    act.fail("max_length_m", "must exceed min_length_m");
  }
  la.neutral_length_m = act.has("neutral_length_m")
                            ? act.in_range("neutral_length_m", la.min_length_m, la.max_length_m)
                            : 0.5 * (la.min_length_m + la.max_length_m);
  la.max_speed_mps = act.positive("max_speed_mps");
  la.max_acceleration_mps2 = act.positive("max_acceleration_mps2");
  return la;
}

ServoChannel read_channel(const YamlMap& m) {
  ServoChannel c;
  c.channel = m.get<int>("channel");
  if (c.channel < 0 || c.channel > 23) m.fail("channel", "must be a Maestro channel 0..23");
  c.neutral_pulse_us = m.in_range("neutral_pulse_us", 500.0, 2500.0);
  c.us_per_deg = m.positive("us_per_deg");
  c.direction = m.get<int>("direction");
  if (c.direction != 1 && c.direction != -1) m.fail("direction", "must be 1 or -1");
  c.trim_us = m.get_or("trim_us", 0.0);
  if (std::abs(c.trim_us) > 200.0) m.fail("trim_us", "must lie in [-200, 200]");
  return c;
}

RotaryServos read_servos(const YamlMap& act) {
  RotaryServos sv;
  sv.arm_length_m = act.positive("arm_length_m");
  sv.rod_length_m = act.positive("rod_length_m");
  if (!(sv.rod_length_m > sv.arm_length_m)) act.fail("rod_length_m", "must exceed arm_length_m");
  sv.min_angle_rad = units::from_deg(act.in_range("min_angle_deg", -90.0, 90.0));
  sv.max_angle_rad = units::from_deg(act.in_range("max_angle_deg", -90.0, 90.0));
  if (!(sv.max_angle_rad > sv.min_angle_rad)) {
    act.fail("max_angle_deg", "must exceed min_angle_deg");
  }
  sv.neutral_angle_rad =
      act.has("neutral_angle_deg")
          ? units::from_deg(act.in_range("neutral_angle_deg", units::to_deg(sv.min_angle_rad),
                                         units::to_deg(sv.max_angle_rad)))
          : 0.5 * (sv.min_angle_rad + sv.max_angle_rad);
  sv.max_speed_radps = units::from_deg(act.positive("max_speed_dps"));
  sv.max_acceleration_radps2 = units::from_deg(act.positive("max_acceleration_dps2"));
  const YamlList list = act.list("servos");
  if (list.size() != kLegs) list.fail("expected 6 servos, got " + std::to_string(list.size()));
  for (std::size_t i = 0; i < kLegs; ++i) {
    const YamlMap m = list.map(i);
    sv.arm_plane_angle_rad[i] =
        units::from_deg(m.in_range("arm_plane_angle_deg", -max_heading_deg, max_heading_deg));
    sv.arm_plane_cos[i] = std::cos(sv.arm_plane_angle_rad[i]);
    sv.arm_plane_sin[i] = std::sin(sv.arm_plane_angle_rad[i]);
    sv.channels[i] = read_channel(m);
    // The pulse at either end of the travel must be one the Maestro can send (its targets
    // are 14-bit quarter-microseconds) and a servo accepts.
    for (double limit : {sv.min_angle_rad, sv.max_angle_rad}) {
      const ServoChannel& c = sv.channels[i];
      const double pulse =
          c.neutral_pulse_us + c.trim_us + c.direction * c.us_per_deg * units::to_deg(limit);
      if (!(pulse >= 500.0 && pulse <= 2500.0)) {
        m.fail("us_per_deg", "the angle limits map to a pulse of " + std::to_string(pulse) +
                                 " us, outside 500..2500 us");
      }
    }
    m.finish();
  }
  for (std::size_t i = 0; i < kLegs; ++i) {
    for (std::size_t k = i + 1; k < kLegs; ++k) {
      if (sv.channels[i].channel == sv.channels[k].channel) {
        list.fail("servos " + std::to_string(i) + " and " + std::to_string(k) +
                  " share Maestro channel " + std::to_string(sv.channels[i].channel));
      }
    }
  }
  return sv;
}

// The height at which every actuator sits at its neutral value (header comment).
double neutral_height(const Geometry& g, const YamlMap& root) {
  double sum = 0.0;
  for (std::size_t i = 0; i < kLegs; ++i) {
    Eigen::Vector3d rod_base = g.base_w_m[i];
    double rod = g.linear.neutral_length_m;
    if (g.type == ActuatorType::rotary_servo) {
      rod_base = horn_tip_w_m(g, i, g.servos.neutral_angle_rad);
      rod = g.servos.rod_length_m;
    }
    const Eigen::Vector3d d = g.platform_b_m[i] - rod_base;
    const double vertical2 = rod * rod - d.head<2>().squaredNorm();
    if (!(vertical2 > 0.0)) {
      root.fail("actuator", "leg " + std::to_string(i) +
                                " cannot reach its upper joint at the neutral actuator value");
    }
    // A_z = S_z - h lies above the rod base: S_z - h - H_z = -sqrt(vertical2).
    sum += d.z() + std::sqrt(vertical2);
  }
  return sum / static_cast<double>(kLegs);
}

}  // namespace

Eigen::Vector3d horn_tip_w_m(const Geometry& geometry, std::size_t leg, double alpha_rad) {
  const RotaryServos& sv = geometry.servos;
  const double a = sv.arm_length_m;
  const double ca = std::cos(alpha_rad);
  return geometry.base_w_m[leg] + a * Eigen::Vector3d(ca * sv.arm_plane_cos[leg],
                                                      ca * sv.arm_plane_sin[leg],
                                                      -std::sin(alpha_rad));
}

Pose neutral_pose(const Geometry& geometry) {
  Pose p;
  p.p_w_m = Eigen::Vector3d(0.0, 0.0, -geometry.neutral_height_m);
  return p;
}

ActuatorLimits actuator_limits(const Geometry& geometry) {
  ActuatorLimits l;
  const bool rotary = geometry.type == ActuatorType::rotary_servo;
  const RotaryServos& sv = geometry.servos;
  const LinearActuators& la = geometry.linear;
  l.min.fill(rotary ? sv.min_angle_rad : la.min_length_m);
  l.max.fill(rotary ? sv.max_angle_rad : la.max_length_m);
  l.max_speed.fill(rotary ? sv.max_speed_radps : la.max_speed_mps);
  l.max_acceleration.fill(rotary ? sv.max_acceleration_radps2 : la.max_acceleration_mps2);
  return l;
}

namespace {

Geometry read_geometry(const YamlMap& root) {
  Geometry g;
  g.name = root.get<std::string>("name");
  g.base_w_m = read_joints(root.map("base"));
  g.platform_b_m = read_joints(root.map("platform"));
  const std::array<double, 3> head = root.array<3>("head_offset_m");
  g.head_offset_b_m = Eigen::Vector3d(head[0], head[1], head[2]);
  // The pilot's head sits on the platform: a few metres from its centre at the most.
  if (!(g.head_offset_b_m.cwiseAbs().maxCoeff() <= 5.0)) {
    root.fail("head_offset_m", "each component must lie in [-5, 5] m");
  }
  g.max_condition_number = root.positive("max_condition_number");
  if (root.has("characteristic_length_m")) {
    g.characteristic_length_m = root.positive("characteristic_length_m");
  } else {
    // Mean upper-joint radius: the lever arm that turns a rotation into joint motion.
    double sum = 0.0;
    for (const Eigen::Vector3d& s : g.platform_b_m) sum += s.head<2>().norm();
    g.characteristic_length_m = sum / static_cast<double>(kLegs);
    if (!(g.characteristic_length_m > 0.0)) {
      root.fail("platform", "upper joints must not all sit on the centre");
    }
  }

  const YamlMap act = root.map("actuator");
  const std::string type = act.get<std::string>("type");
  if (type == "linear") {
    g.type = ActuatorType::linear;
    g.linear = read_linear(act);
  } else if (type == "rotary_servo") {
    g.type = ActuatorType::rotary_servo;
    g.servos = read_servos(act);
  } else {
    act.fail("type", "must be 'linear' or 'rotary_servo' (got '" + type + "')");
  }
  act.finish();
  g.neutral_height_m = neutral_height(g, root);
  if (!(g.neutral_height_m > 0.0)) {
    root.fail("actuator", "the neutral upper platform would not lie above the base");
  }
  root.finish();

  const Feasibility f = assess(g, neutral_pose(g));
  if (!f.feasible()) {
    root.fail("actuator",
              std::string("the neutral pose is not feasible (") +
                  (!f.reachable ? (g.type == ActuatorType::rotary_servo ? "a servo cannot reach it"
                                                                        : "a leg cannot reach it")
                   : !f.within_limits
                       ? "an actuator is outside its limits"
                       : "condition number " + std::to_string(f.conditioning.condition_number) +
                             " exceeds max_condition_number") +
                  ")");
  }
  return g;
}

}  // namespace

Geometry load_geometry(const std::filesystem::path& file) {
  return read_geometry(YamlMap::load_file(file));
}

Geometry parse_geometry(std::string_view yaml_text, std::string file_name) {
  return read_geometry(YamlMap::load_string(yaml_text, std::move(file_name)));
}

}  // namespace aw::platform
