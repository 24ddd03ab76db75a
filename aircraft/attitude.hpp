// Attitude: unit quaternions, rotation matrices and Euler angles (3-2-1: yaw psi about z,
// then pitch theta about the new y, then roll phi about the new x).
//
// R_nb(phi, theta, psi) = Rz(psi) Ry(theta) Rx(phi) maps body components to the
// reference frame (Stevens & Lewis eq. 1.3-20, transposed).
// Quaternion kinematics with norm control (Stevens & Lewis eq. 1.8-15):
//   q_dot = 0.5 q (x) (0, omega) + k (1 - |q|^2) q
// where omega is the body rate relative to the reference frame in body axes; the second
// term pulls |q| back to 1 without changing the exact solution.
// Units: radians, rad/s.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace aw::aircraft {

struct EulerAngles {
  double roll_rad = 0.0;   // phi
  double pitch_rad = 0.0;  // theta
  double yaw_rad = 0.0;    // psi
};

Eigen::Quaterniond quaternion_from_euler(const EulerAngles& euler);
Eigen::Matrix3d rotation_from_euler(const EulerAngles& euler);
// Euler angles of a body -> reference rotation; pitch in [-pi/2, pi/2], roll and yaw in
// (-pi, pi]. At pitch = +-90 deg (gimbal lock) the roll is set to 0 and the yaw carries
// the whole rotation about the vertical.
EulerAngles euler_from_rotation(const Eigen::Matrix3d& r_nb);

// Derivative of the quaternion components (w, x, y, z) for body rate omega_b_radps,
// with the norm-control gain k_per_s.
Eigen::Vector4d quaternion_derivative(const Eigen::Vector4d& q_wxyz,
                                      const Eigen::Vector3d& omega_b_radps, double k_per_s);

// The rotation of a (not necessarily unit) quaternion stored (w, x, y, z); normalises.
Eigen::Matrix3d rotation_from_wxyz(const Eigen::Vector4d& q_wxyz);

}  // namespace aw::aircraft
