#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <numbers>

#include "platform/pose.hpp"

using aw::platform::rotation_wb;

TEST_CASE("R(yaw, pitch, roll) is the 3-2-1 product Rz Ry Rx and is a rotation") {
  const double roll = 0.3, pitch = -0.2, yaw = 1.1;
  const Eigen::Matrix3d r = rotation_wb(roll, pitch, yaw);
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  CHECK((r - expected).norm() < 1e-15);
  CHECK((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-15);
  CHECK(r.determinant() == doctest::Approx(1.0));
}

TEST_CASE("positive pitch raises the nose: the forward axis points up (negative z in W)") {
  const Eigen::Vector3d nose =
      rotation_wb(0.0, 10.0 * std::numbers::pi / 180, 0.0) * Eigen::Vector3d::UnitX();
  CHECK(nose.z() < 0.0);
}
