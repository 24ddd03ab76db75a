// Jacobian of the Stewart platform (thesis eqs. 3.11-3.14), analytic form:
//     d|A_i - C_i|/dt = u_i . v + ((R S_i) x u_i) . omega,   u_i = (A_i - C_i) / |A_i - C_i|
// so row i of J is [u_i^T, ((R S_i) x u_i)^T], mapping the platform twist (v in m/s,
// omega in rad/s, both in W) to the rate of the distance from a fixed point C_i to A_i:
// the leg length for C_i = B_i, the rod length for C_i = H_i (horn tip, rotary servos).
// For servos the arm rates follow from the rod constraint u_i . (dA_i - dH_i) = 0:
//     dalpha_i/dt = (J_rod x)_i / (u_i . dH_i/dalpha).
//
// Conditioning (thesis 3.4.2): the rotational columns are divided by a characteristic
// length Lc (metres) so that J is dimensionless; its Frobenius-norm condition number
//     kappa = ||J_s||_F ||J_s^-1||_F
// is at least 6 for a 6x6 matrix, bounds the 2-norm condition number c2 by
// c2 <= kappa <= 6 c2, costs one LU factorisation, and grows without bound as det J -> 0.
#pragma once

#include <Eigen/Core>

#include "platform/geometry.hpp"
#include "platform/inverse_kinematics.hpp"

namespace aw::platform {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

// Rows [u_i^T, ((A_i - p) x u_i)^T] with u_i from C_i to A_i.
Matrix6d distance_jacobian(const Joints& platform_w_m, const Joints& fixed_w_m,
                           const Eigen::Vector3d& p_w_m);

// Leg-length Jacobian (B_i to A_i) at an IK solution.
Matrix6d leg_jacobian(const Geometry& geometry, const InverseKinematics& ik,
                      const Eigen::Vector3d& p_w_m);
// The Jacobian that governs the mechanism: legs for linear actuators, rods (H_i to A_i)
// for rotary servos.
Matrix6d kinematic_jacobian(const Geometry& geometry, const InverseKinematics& ik,
                            const Eigen::Vector3d& p_w_m);
// Servo arm angle rates per platform twist (rotary servos only).
Matrix6d servo_angle_jacobian(const Geometry& geometry, const InverseKinematics& ik,
                              const Eigen::Vector3d& p_w_m);

struct Conditioning {
  double determinant = 0.0;       // det J, m^3 (three rotational columns carry metres)
  double condition_number = 0.0;  // kappa of the scaled J; +inf when singular
  bool near_singular = true;      // kappa above the geometry's bound, or not finite
};

Conditioning conditioning(const Geometry& geometry, const Matrix6d& jacobian);

}  // namespace aw::platform
