#include "platform/jacobian.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>
#include <limits>

namespace aw::platform {

Matrix6d distance_jacobian(const Joints& platform_w_m, const Joints& fixed_w_m,
                           const Eigen::Vector3d& p_w_m) {
  Matrix6d j;
  for (std::size_t i = 0; i < kLegs; ++i) {
    const Eigen::Vector3d u = (platform_w_m[i] - fixed_w_m[i]).normalized();
    const Eigen::Vector3d rs = platform_w_m[i] - p_w_m;  // R S_i
    const auto row = static_cast<Eigen::Index>(i);
    j.block<1, 3>(row, 0) = u.transpose();
    j.block<1, 3>(row, 3) = rs.cross(u).transpose();
  }
  return j;
}

Matrix6d leg_jacobian(const Geometry& geometry, const InverseKinematics& ik,
                      const Eigen::Vector3d& p_w_m) {
  return distance_jacobian(ik.platform_w_m, geometry.base_w_m, p_w_m);
}

Matrix6d kinematic_jacobian(const Geometry& /*geometry*/, const InverseKinematics& ik,
                            const Eigen::Vector3d& p_w_m) {
  return distance_jacobian(ik.platform_w_m, ik.rod_base_w_m, p_w_m);
}

Matrix6d servo_angle_jacobian(const Geometry& geometry, const InverseKinematics& ik,
                              const Eigen::Vector3d& p_w_m) {
  Matrix6d j = distance_jacobian(ik.platform_w_m, ik.rod_base_w_m, p_w_m);
  const RotaryServos& sv = geometry.servos;
  for (std::size_t i = 0; i < kLegs; ++i) {
    const double alpha = ik.servo_angles_rad[i];
    const double beta = sv.arm_plane_angle_rad[i];
    // dH_i/dalpha from geometry.hpp's H_i(alpha).
    const Eigen::Vector3d dh(-std::sin(alpha) * std::cos(beta), -std::sin(alpha) * std::sin(beta),
                             -std::cos(alpha));
    const Eigen::Vector3d u = (ik.platform_w_m[i] - ik.rod_base_w_m[i]).normalized();
    j.row(static_cast<Eigen::Index>(i)) /= sv.arm_length_m * u.dot(dh);
  }
  return j;
}

Conditioning conditioning(const Geometry& geometry, const Matrix6d& jacobian) {
  Matrix6d scaled = jacobian;
  scaled.rightCols<3>() /= geometry.characteristic_length_m;
  const Eigen::PartialPivLU<Matrix6d> lu(scaled);
  Conditioning c;
  const double l3 = geometry.characteristic_length_m * geometry.characteristic_length_m *
                    geometry.characteristic_length_m;
  const double det_scaled = lu.determinant();
  c.determinant = det_scaled * l3;
  if (!std::isfinite(det_scaled) || det_scaled == 0.0) {
    c.condition_number = std::numeric_limits<double>::infinity();
    c.near_singular = true;
    return c;
  }
  const Matrix6d inverse = lu.inverse();
  c.condition_number = scaled.norm() * inverse.norm();
  if (!std::isfinite(c.condition_number)) {
    c.condition_number = std::numeric_limits<double>::infinity();
  }
  c.near_singular = !(c.condition_number <= geometry.max_condition_number);
  return c;
}

}  // namespace aw::platform
