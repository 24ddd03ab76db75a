#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>

#include "common/units.hpp"
#include "platform/forward_kinematics.hpp"
#include "platform/inverse_kinematics.hpp"
#include "reference_platforms.hpp"

using namespace aw::platform;

namespace {

struct RoundTrip {
  double worst_position_m = 0.0;
  double worst_angle_rad = 0.0;
  int worst_iterations = 0;
  int failures = 0;
};

// IK then FK for n seeded random feasible poses, FK starting from a "previous frame" pose
// one frame step away (up to 5 mm and 1 deg per axis: 0.2 m/s and 40 deg/s at 40 Hz).
RoundTrip round_trip(const Geometry& g, std::array<double, 6> range, int n, unsigned seed) {
  testing::RandomPoses poses(g, range, seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RoundTrip r;
  for (int k = 0; k < n; ++k) {
    const Pose truth = poses.next();
    Pose previous = truth;
    for (Eigen::Index a = 0; a < 3; ++a) previous.p_w_m[a] += 0.005 * u(poses.rng());
    previous.roll_rad += aw::units::deg * u(poses.rng());
    previous.pitch_rad += aw::units::deg * u(poses.rng());
    previous.yaw_rad += aw::units::deg * u(poses.rng());
    const PerLeg q = actuator_positions(g, inverse_kinematics(g, truth));
    const ForwardKinematics fk = forward_kinematics(g, q, previous);
    if (!fk.ok()) {
      ++r.failures;
      continue;
    }
    r.worst_iterations = std::max(r.worst_iterations, fk.iterations);
    r.worst_position_m =
        std::max(r.worst_position_m, (fk.pose.p_w_m - truth.p_w_m).cwiseAbs().maxCoeff());
    for (double d : {fk.pose.roll_rad - truth.roll_rad, fk.pose.pitch_rad - truth.pitch_rad,
                     testing::angle_difference(fk.pose.yaw_rad, truth.yaw_rad)}) {
      r.worst_angle_rad = std::max(r.worst_angle_rad, std::abs(d));
    }
  }
  return r;
}

}  // namespace

TEST_CASE("round trip: 50,000 random feasible poses of the full-size base, IK then FK") {
  const RoundTrip r = round_trip(testing::full_size(), testing::full_size_range(), 50000, 2026);
  CHECK(r.failures == 0);
  CHECK(r.worst_iterations <= 6);
  CHECK(r.worst_position_m < 1e-9);
  CHECK(r.worst_angle_rad < 1e-9);
  MESSAGE("worst: ", r.worst_position_m, " m, ", r.worst_angle_rad, " rad, ", r.worst_iterations,
          " iterations");
}

TEST_CASE("round trip: 50,000 random feasible poses of the servo model, through the horn tips") {
  const RoundTrip r = round_trip(testing::model(), testing::model_range(), 50000, 2012);
  CHECK(r.failures == 0);
  CHECK(r.worst_iterations <= 6);
  CHECK(r.worst_position_m < 1e-9);
  CHECK(r.worst_angle_rad < 1e-9);
  MESSAGE("worst: ", r.worst_position_m, " m, ", r.worst_angle_rad, " rad, ", r.worst_iterations,
          " iterations");
}

TEST_CASE("FK from neutral reaches poses far from the start when given more iterations") {
  const Geometry& g = testing::full_size();
  testing::RandomPoses poses(g, testing::full_size_range(), 99);
  for (int k = 0; k < 200; ++k) {
    const Pose truth = poses.next();
    const ForwardKinematics fk = forward_kinematics_from_legs(
        g, inverse_kinematics(g, truth).leg_lengths_m, neutral_pose(g), {20, 1e-12});
    REQUIRE(fk.ok());
    CHECK((fk.pose.p_w_m - truth.p_w_m).norm() < 1e-9);
  }
}

TEST_CASE("FK reports failure instead of returning a wrong pose") {
  const Geometry& g = testing::full_size();
  const Pose start = neutral_pose(g);
  PerLeg legs = inverse_kinematics(g, start).leg_lengths_m;

  SUBCASE("lengths no pose can have: one leg 10 m, the others unchanged") {
    legs[2] = 10.0;
    const ForwardKinematics fk = forward_kinematics_from_legs(g, legs, start);
    CHECK_FALSE(fk.ok());
    CHECK(fk.residual_m > 1e-9);
  }
  SUBCASE("NaN, zero and negative lengths") {
    for (double bad : {std::numeric_limits<double>::quiet_NaN(), 0.0, -1.0}) {
      legs[0] = bad;
      const ForwardKinematics fk = forward_kinematics_from_legs(g, legs, start);
      CHECK(fk.status == FkStatus::invalid_input);
    }
  }
  SUBCASE("a start pose with NaN") {
    Pose nan_start = start;
    nan_start.roll_rad = std::numeric_limits<double>::quiet_NaN();
    CHECK(forward_kinematics_from_legs(g, legs, nan_start).status == FkStatus::invalid_input);
  }
  SUBCASE("too few iterations to converge from far away") {
    Pose far = start;
    far.p_w_m.x() += 0.2;
    far.yaw_rad = 0.3;
    const PerLeg target = inverse_kinematics(g, far).leg_lengths_m;
    const ForwardKinematics fk = forward_kinematics_from_legs(g, target, start, {1, 1e-12});
    CHECK(fk.status == FkStatus::not_converged);
  }
}

TEST_CASE("Euler angles from a rotation invert rotation_wb") {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int k = 0; k < 1000; ++k) {
    const double roll = 2 * u(rng), pitch = u(rng), yaw = 2 * u(rng);
    double r = 0, p = 0, y = 0;
    euler_from_rotation(rotation_wb(roll, pitch, yaw), r, p, y);
    CHECK(r == doctest::Approx(roll).epsilon(1e-12));
    CHECK(p == doctest::Approx(pitch).epsilon(1e-12));
    CHECK(y == doctest::Approx(yaw).epsilon(1e-12));
  }
}
