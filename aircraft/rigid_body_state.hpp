// The integrated state of the rigid body and its layout in the integrator's vector.
//
// State (13 numbers), as in Stevens & Lewis 1.8 for the rotating Earth:
//   position_m      ECEF position of the CG (WGS-84 Earth), or NED position from the
//                   flat-Earth origin (flat Earth), m
//   v_b_mps         CG velocity relative to the Earth, body axes (thesis eq. 6.5), m/s
//   q_wxyz          attitude quaternion, body -> ECEF (WGS-84) or body -> NED (flat)
//   omega_b_radps   body angular velocity w.r.t. inertial space, body axes (eq. 6.17)
// A force model's own states follow these 13 in the integrator's vector.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <span>

namespace aw::aircraft {

inline constexpr std::size_t rigid_body_state_size = 13;

struct RigidBodyState {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_b_mps = Eigen::Vector3d::Zero();
  Eigen::Vector4d q_wxyz = Eigen::Vector4d(1.0, 0.0, 0.0, 0.0);
  Eigen::Vector3d omega_b_radps = Eigen::Vector3d::Zero();
};

// Time derivative of a RigidBodyState, field by field.
struct RigidBodyRates {
  Eigen::Vector3d position_dot_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_b_dot_mps2 = Eigen::Vector3d::Zero();  // d/dt in the body frame
  Eigen::Vector4d q_dot_wxyz = Eigen::Vector4d::Zero();
  Eigen::Vector3d omega_dot_b_radps2 = Eigen::Vector3d::Zero();
};

inline RigidBodyState unpack_state(std::span<const double> x) {
  RigidBodyState s;
  s.position_m = {x[0], x[1], x[2]};
  s.v_b_mps = {x[3], x[4], x[5]};
  s.q_wxyz = {x[6], x[7], x[8], x[9]};
  s.omega_b_radps = {x[10], x[11], x[12]};
  return s;
}

inline void pack_state(const RigidBodyState& s, std::span<double> x) {
  for (int i = 0; i < 3; ++i) {
    x[static_cast<std::size_t>(i)] = s.position_m[i];
    x[static_cast<std::size_t>(3 + i)] = s.v_b_mps[i];
    x[static_cast<std::size_t>(10 + i)] = s.omega_b_radps[i];
  }
  for (int i = 0; i < 4; ++i) x[static_cast<std::size_t>(6 + i)] = s.q_wxyz[i];
}

inline void pack_rates(const RigidBodyRates& r, std::span<double> xdot) {
  for (int i = 0; i < 3; ++i) {
    xdot[static_cast<std::size_t>(i)] = r.position_dot_mps[i];
    xdot[static_cast<std::size_t>(3 + i)] = r.v_b_dot_mps2[i];
    xdot[static_cast<std::size_t>(10 + i)] = r.omega_dot_b_radps2[i];
  }
  for (int i = 0; i < 4; ++i) xdot[static_cast<std::size_t>(6 + i)] = r.q_dot_wxyz[i];
}

}  // namespace aw::aircraft
