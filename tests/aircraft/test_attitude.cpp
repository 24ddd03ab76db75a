#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "aircraft/attitude.hpp"

using namespace aw::aircraft;
constexpr double pi = std::numbers::pi;

TEST_CASE("Euler 3-2-1 matrix matches Stevens & Lewis eq. 1.3-20 element by element") {
  const EulerAngles e{0.3, -0.4, 2.1};
  const double cf = std::cos(e.roll_rad), sf = std::sin(e.roll_rad);
  const double ct = std::cos(e.pitch_rad), st = std::sin(e.pitch_rad);
  const double cp = std::cos(e.yaw_rad), sp = std::sin(e.yaw_rad);
  Eigen::Matrix3d r_bn;           // reference -> body, as printed in the textbook
  r_bn << ct * cp, ct * sp, -st,  //
      sf * st * cp - cf * sp, sf * st * sp + cf * cp, sf * ct,  //
      cf * st * cp + sf * sp, cf * st * sp - sf * cp, cf * ct;
  CHECK((rotation_from_euler(e) - r_bn.transpose()).norm() < 1e-15);
}

TEST_CASE("Euler angles round trip, and gimbal lock keeps the rotation") {
  for (double roll : {-3.0, -1.0, 0.0, 0.5, 3.1}) {
    for (double pitch : {-1.5, -0.2, 0.0, 1.0, 1.56}) {
      for (double yaw : {-3.1, -2.0, 0.0, 1.0, 3.0}) {
        const EulerAngles out = euler_from_rotation(rotation_from_euler({roll, pitch, yaw}));
        CHECK(out.roll_rad == doctest::Approx(roll).epsilon(1e-9));
        CHECK(out.pitch_rad == doctest::Approx(pitch).epsilon(1e-9));
        CHECK(out.yaw_rad == doctest::Approx(yaw).epsilon(1e-9));
      }
    }
  }
  const Eigen::Matrix3d locked = rotation_from_euler({0.4, pi / 2, 1.0});
  const EulerAngles e = euler_from_rotation(locked);
  CHECK((rotation_from_euler(e) - locked).norm() < 1e-9);
}

TEST_CASE("quaternion kinematics: constant rate about x for one second turns by the rate") {
  // Integrate q_dot with RK4; the exact answer is a rotation of w t about the axis.
  Eigen::Vector4d q(1, 0, 0, 0);
  const Eigen::Vector3d w(0.0, 0.0, 0.9);
  const double h = 1e-3;
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector4d k1 = quaternion_derivative(q, w, 0.0);
    const Eigen::Vector4d k2 = quaternion_derivative(q + 0.5 * h * k1, w, 0.0);
    const Eigen::Vector4d k3 = quaternion_derivative(q + 0.5 * h * k2, w, 0.0);
    const Eigen::Vector4d k4 = quaternion_derivative(q + h * k3, w, 0.0);
    q += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  CHECK((rotation_from_wxyz(q) - rotation_from_euler({0.0, 0.0, 0.9})).norm() < 1e-12);
}

TEST_CASE("norm control pulls a quaternion of the wrong length back towards unit length") {
  const Eigen::Vector4d q = Eigen::Vector4d(1, 0.2, -0.1, 0.3).normalized() * 1.01;
  const Eigen::Vector4d qdot = quaternion_derivative(q, Eigen::Vector3d(0.5, 1, -2), 2.0);
  // d|q|^2/dt = 2 q.qdot = 2 k (1 - |q|^2) |q|^2 < 0 when |q| > 1; the rate part is
  // orthogonal to q.
  CHECK(2 * q.dot(qdot) == doctest::Approx(2 * 2.0 * (1 - q.squaredNorm()) * q.squaredNorm()));
}
