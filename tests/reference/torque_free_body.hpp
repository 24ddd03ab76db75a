// Closed-form references for a rigid body with no applied moment.
//
// Invariants (any inertia tensor J, body rate omega):
//   rotational kinetic energy  T = omega^T J omega / 2
//   angular momentum           h_b = J omega (its magnitude, and h in inertial axes, fixed)
// Axisymmetric body (J = diag(I, I, I3)): omega_3 is constant and the transverse rate
// turns at lambda = (I3 - I) omega_3 / I (Euler's equations, Goldstein sec. 5.6):
//   omega_1 = a cos(lambda t) - b sin(lambda t),  omega_2 = a sin(lambda t) + b cos(lambda t)
// with (a, b) the initial transverse rates. Units: SI.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace aw::reference {

inline double rotational_energy_j(const Eigen::Matrix3d& j, const Eigen::Vector3d& omega) {
  return 0.5 * omega.dot(j * omega);
}

inline Eigen::Vector3d angular_momentum_b(const Eigen::Matrix3d& j, const Eigen::Vector3d& omega) {
  return j * omega;
}

inline Eigen::Vector3d axisymmetric_rate(double i_transverse, double i_axial,
                                         const Eigen::Vector3d& omega0, double t_s) {
  const double lambda = (i_axial - i_transverse) * omega0.z() / i_transverse;
  const double c = std::cos(lambda * t_s);
  const double s = std::sin(lambda * t_s);
  return {omega0.x() * c - omega0.y() * s, omega0.x() * s + omega0.y() * c, omega0.z()};
}

}  // namespace aw::reference
