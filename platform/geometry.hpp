// Stewart platform geometry: the constant parameters of one motion platform (thesis 3.2,
// 8.2), read from data/platform/*.yaml.
//
// Base joint B_i is fixed in W; upper joint S_i is fixed in the platform body frame b, and
// at pose (p, R) sits at A_i = p + R S_i (thesis eqs. 3.1-3.7). Leg i joins B_i to A_i.
// For a rotary servo, B_i is the servo shaft centre; the arm of length a turns in the
// vertical plane at heading beta_i and its tip sits at
//     H_i(alpha) = B_i + a (cos(alpha) cos(beta_i), cos(alpha) sin(beta_i), -sin(alpha))
// (alpha > 0 lifts the tip towards the platform; W is z down); a rod of length s joins
// H_i to A_i.
//
// The neutral pose is computed, not typed in: the centre sits on the z axis at the height
// where every linear actuator is at its neutral length (mid-stroke unless given), or every
// servo arm at its neutral angle (mid-range unless given); with an asymmetric layout the
// mean of the six heights is used. Units: metres, radians, seconds.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "platform/pose.hpp"

namespace aw::platform {

inline constexpr std::size_t kLegs = 6;
using Joints = std::array<Eigen::Vector3d, kLegs>;
using PerLeg = std::array<double, kLegs>;

enum class ActuatorType { linear, rotary_servo };

struct LinearActuators {
  double min_length_m = 0.0;
  double max_length_m = 0.0;
  double neutral_length_m = 0.0;
  double max_speed_mps = 0.0;
  double max_acceleration_mps2 = 0.0;
};

// One Maestro channel (thesis 8.2.1): pulse_us = neutral_pulse_us + trim_us
//     + direction * us_per_deg * (arm angle in degrees).
struct ServoChannel {
  int channel = 0;  // Maestro channel number, 0..23
  double neutral_pulse_us = 1500.0;
  double us_per_deg = 10.0;
  int direction = 1;  // +1 or -1: the sense in which the horn is mounted
  double trim_us = 0.0;
};

struct RotaryServos {
  double arm_length_m = 0.0;
  double rod_length_m = 0.0;
  double min_angle_rad = 0.0;
  double max_angle_rad = 0.0;
  double neutral_angle_rad = 0.0;
  double max_speed_radps = 0.0;
  double max_acceleration_radps2 = 0.0;
  PerLeg arm_plane_angle_rad{};  // beta_i, heading of arm i's plane in W
  PerLeg arm_plane_cos{};        // cos(beta_i), sin(beta_i): derived at load
  PerLeg arm_plane_sin{};
  std::array<ServoChannel, kLegs> channels{};
};

struct Geometry {
  std::string name;
  Joints base_w_m{};                                          // B_i in W
  Joints platform_b_m{};                                      // S_i in b
  Eigen::Vector3d head_offset_b_m = Eigen::Vector3d::Zero();  // pilot's head in b (5.2.3)
  ActuatorType type = ActuatorType::linear;
  LinearActuators linear;         // used when type == linear
  RotaryServos servos;            // used when type == rotary_servo
  double neutral_height_m = 0.0;  // computed; the neutral centre is (0, 0, -neutral_height_m)
  double characteristic_length_m = 0.0;  // scales the Jacobian's rotational columns
  double max_condition_number = 0.0;     // feasibility bound on the condition number
};

// Per-actuator limits on the commanded quantity: leg length (m) for linear actuators,
// servo arm angle (rad) for rotary servos.
struct ActuatorLimits {
  PerLeg min{};
  PerLeg max{};
  PerLeg max_speed{};         // per second
  PerLeg max_acceleration{};  // per second squared
};

// Reads a platform file; every error is a YamlError naming file, line and key. The neutral
// pose must be feasible, otherwise the geometry itself is rejected.
Geometry load_geometry(const std::filesystem::path& file);
Geometry parse_geometry(std::string_view yaml_text, std::string file_name);

ActuatorLimits actuator_limits(const Geometry& geometry);

// The neutral pose: centre at (0, 0, -neutral_height_m) in W, no rotation.
Pose neutral_pose(const Geometry& geometry);

// Horn tip H_i(alpha) of servo i (see the header comment).
Eigen::Vector3d horn_tip_w_m(const Geometry& geometry, std::size_t leg, double alpha_rad);

}  // namespace aw::platform
