#include "aircraft/attitude.hpp"

#include <algorithm>
#include <cmath>

namespace aw::aircraft {

Eigen::Quaterniond quaternion_from_euler(const EulerAngles& euler) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(euler.yaw_rad, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(euler.pitch_rad, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(euler.roll_rad, Eigen::Vector3d::UnitX()));
}

Eigen::Matrix3d rotation_from_euler(const EulerAngles& euler) {
  return quaternion_from_euler(euler).toRotationMatrix();
}

EulerAngles euler_from_rotation(const Eigen::Matrix3d& r_nb) {
  EulerAngles out;
  // r_nb(2,0) = -sin(theta); clamp so rounding cannot make asin return NaN.
  const double sin_pitch = std::clamp(-r_nb(2, 0), -1.0, 1.0);
  out.pitch_rad = std::asin(sin_pitch);
  if (std::abs(sin_pitch) > 1.0 - 1e-12) {
    out.roll_rad = 0.0;
    out.yaw_rad = std::atan2(-r_nb(0, 1), r_nb(1, 1));
  } else {
    out.roll_rad = std::atan2(r_nb(2, 1), r_nb(2, 2));
    out.yaw_rad = std::atan2(r_nb(1, 0), r_nb(0, 0));
  }
  return out;
}

Eigen::Vector4d quaternion_derivative(const Eigen::Vector4d& q_wxyz,
                                      const Eigen::Vector3d& omega_b_radps, double k_per_s) {
  const double w = q_wxyz[0];
  const double x = q_wxyz[1];
  const double y = q_wxyz[2];
  const double z = q_wxyz[3];
  const double p = omega_b_radps.x();
  const double q = omega_b_radps.y();
  const double r = omega_b_radps.z();
  const double lambda = k_per_s * (1.0 - q_wxyz.squaredNorm());
  return {0.5 * (-x * p - y * q - z * r) + lambda * w, 0.5 * (w * p + y * r - z * q) + lambda * x,
          0.5 * (w * q + z * p - x * r) + lambda * y, 0.5 * (w * r + x * q - y * p) + lambda * z};
}

Eigen::Matrix3d rotation_from_wxyz(const Eigen::Vector4d& q_wxyz) {
  return Eigen::Quaterniond(q_wxyz[0], q_wxyz[1], q_wxyz[2], q_wxyz[3])
      .normalized()
      .toRotationMatrix();
}

}  // namespace aw::aircraft
