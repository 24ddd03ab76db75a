#include "platform/jacobian.hpp"

#include <Eigen/Geometry>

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

namespace {

struct Inverted {
  double determinant = 0.0;
  Matrix6d inverse = Matrix6d::Identity();  // of the transpose
};

// Gauss-Jordan elimination with partial pivoting, by column operations: det A and the
// inverse of A's transpose (whose Frobenius norm is A^-1's) in one pass. The columns of
// A^T are A's rows, so this pivots as row elimination on A would, and its columns are
// contiguous. At 6 x 6 it is several times cheaper than PartialPivLU::inverse(), which
// goes through Eigen's general blocked triangular solve. A zero pivot ends it with
// det A = 0; a NaN entry gives a NaN determinant.
Inverted invert_transpose(const Matrix6d& a) {
  Matrix6d b = a.transpose();
  Inverted r;
  double det = 1.0;
  for (Eigen::Index k = 0; k < 6; ++k) {
    Eigen::Index p = k;
    for (Eigen::Index j = k + 1; j < 6; ++j) {
      if (std::abs(b(k, j)) > std::abs(b(k, p))) p = j;
    }
    if (b(k, p) == 0.0) {
      r.determinant = 0.0;
      return r;
    }
    if (p != k) {
      b.col(p).swap(b.col(k));
      r.inverse.col(p).swap(r.inverse.col(k));
      det = -det;
    }
    const double pivot = b(k, k);
    det *= pivot;
    b.col(k) /= pivot;
    r.inverse.col(k) /= pivot;
    for (Eigen::Index j = 0; j < 6; ++j) {
      if (j == k) continue;
      const double f = b(k, j);
      b.col(j) -= f * b.col(k);
      r.inverse.col(j) -= f * r.inverse.col(k);
    }
  }
  r.determinant = det;
  return r;
}

}  // namespace

Conditioning conditioning(const Geometry& geometry, const Matrix6d& jacobian) {
  Matrix6d scaled = jacobian;
  scaled.rightCols<3>() /= geometry.characteristic_length_m;
  const Inverted inv = invert_transpose(scaled);
  Conditioning c;
  const double l3 = geometry.characteristic_length_m * geometry.characteristic_length_m *
                    geometry.characteristic_length_m;
  const double det_scaled = inv.determinant;
  c.determinant = det_scaled * l3;
  if (!std::isfinite(det_scaled) || det_scaled == 0.0) {
    c.condition_number = std::numeric_limits<double>::infinity();
    c.near_singular = true;
    return c;
  }
  c.condition_number = scaled.norm() * inv.inverse.norm();
  if (!std::isfinite(c.condition_number)) {
    c.condition_number = std::numeric_limits<double>::infinity();
  }
  c.near_singular = !(c.condition_number <= geometry.max_condition_number);
  return c;
}

}  // namespace aw::platform
