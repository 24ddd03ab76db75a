#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "cueing/cab_cue.hpp"

using namespace aw::cueing;
using aw::platform::Pose;

TEST_CASE("a level cab accelerating forward at a pushes the head back: f_x = a, f_z = -g") {
  const double a = 0.7, t = 0.02, g = 9.81;
  const auto pose_at = [&](int n) {
    Pose p;
    p.p_w_m.x() = 0.5 * a * (n * t) * (n * t);  // x = a t^2 / 2, exact for the difference
    return p;
  };
  const CabCue cue = cab_cue(pose_at(10), pose_at(9), pose_at(8), t, g);
  CHECK(cue.f_b_mps2.x() == doctest::Approx(a).epsilon(1e-9));
  CHECK(cue.f_b_mps2.z() == doctest::Approx(-g));
  CHECK(cue.omega_b_radps.norm() == 0.0);
}

TEST_CASE("a still cab pitched by theta feels g sin(theta) forward") {
  Pose p;
  p.pitch_rad = 0.1;
  const CabCue cue = cab_cue(p, p, p, 0.025, 9.81);
  CHECK(cue.f_b_mps2.x() == doctest::Approx(9.81 * std::sin(0.1)));
  CHECK(cue.f_b_mps2.z() == doctest::Approx(-9.81 * std::cos(0.1)));
}

TEST_CASE("a cab yawing at constant Euler rate while rolled has the body rate of E^-1") {
  // With roll phi and yaw rate psi_dot: body rates (0, sin(phi) psi_dot, cos(phi) psi_dot)
  // at zero pitch: the yaw axis of W seen in the rolled cab.
  const double t = 0.01, rate = 0.3, phi = 0.2;
  Pose a, b;
  a.roll_rad = b.roll_rad = phi;
  b.yaw_rad = rate * t;
  const CabCue cue = cab_cue(b, a, a, t, 9.81);
  const Eigen::Vector3d expected =
      Eigen::AngleAxisd(-phi, Eigen::Vector3d::UnitX()) * Eigen::Vector3d(0, 0, rate);
  CHECK((cue.omega_b_radps - expected).norm() < 1e-12);
}
