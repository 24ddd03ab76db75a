#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "common/units.hpp"
#include "platform/inverse_kinematics.hpp"
#include "reference_platforms.hpp"

using namespace aw::platform;
using aw::platform::testing::induced_permutation;

namespace {

const Geometry* const kBoth[] = {&testing::model(), &testing::full_size()};

Eigen::Matrix3d rz(double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace

TEST_CASE("neutral pose: every leg has the same length and every servo the same angle") {
  for (const Geometry* g : kBoth) {
    const InverseKinematics ik = inverse_kinematics(*g, neutral_pose(*g));
    CHECK(ik.reachable);
    for (std::size_t i = 1; i < kLegs; ++i) {
      CHECK(ik.leg_lengths_m[i] == doctest::Approx(ik.leg_lengths_m[0]).epsilon(1e-14));
      CHECK(ik.servo_angles_rad[i] == doctest::Approx(ik.servo_angles_rad[0]));
    }
  }
}

TEST_CASE("pure yaw: leg lengths follow the law of cosines on the two joint circles") {
  const Geometry& g = testing::full_size();
  const double psi = 15.0 * aw::units::deg;
  Pose pose = neutral_pose(g);
  pose.yaw_rad = psi;
  const InverseKinematics ik = inverse_kinematics(g, pose);
  for (std::size_t i = 0; i < kLegs; ++i) {
    const double rb = g.base_w_m[i].norm(), rp = g.platform_b_m[i].norm();
    const double gap = std::atan2(g.platform_b_m[i].y(), g.platform_b_m[i].x()) + psi -
                       std::atan2(g.base_w_m[i].y(), g.base_w_m[i].x());
    const double horizontal2 = rb * rb + rp * rp - 2.0 * rb * rp * std::cos(gap);
    const double h = g.neutral_height_m;
    CHECK(ik.leg_lengths_m[i] == doctest::Approx(std::sqrt(horizontal2 + h * h)).epsilon(1e-13));
  }
}

TEST_CASE("the closed-form arm angle is the issue's asin - atan2 and closes the rod loop") {
  const Geometry& g = testing::model();
  const RotaryServos& sv = g.servos;
  testing::RandomPoses poses(g, testing::model_range(), 7);
  double worst_rod = 0.0, worst_formula = 0.0;
  for (int n = 0; n < 2000; ++n) {
    const Pose p = poses.next();
    const InverseKinematics ik = inverse_kinematics(g, p);
    REQUIRE(ik.reachable);
    for (std::size_t i = 0; i < kLegs; ++i) {
      const Eigen::Vector3d l = ik.platform_w_m[i] - g.base_w_m[i];
      const double a = sv.arm_length_m, s = sv.rod_length_m, beta = sv.arm_plane_angle_rad[i];
      const double big_l = l.squaredNorm() - (s * s - a * a);
      const double big_m = -2.0 * a * l.z();
      const double big_n = 2.0 * a * (std::cos(beta) * l.x() + std::sin(beta) * l.y());
      const double alpha =
          std::asin(big_l / std::sqrt(big_m * big_m + big_n * big_n)) - std::atan2(big_n, big_m);
      worst_formula = std::max(worst_formula, std::abs(alpha - ik.servo_angles_rad[i]));
      // The rod from the horn tip (written out here from the geometry) has its length.
      const double al = ik.servo_angles_rad[i];
      const Eigen::Vector3d tip =
          g.base_w_m[i] + a * Eigen::Vector3d(std::cos(al) * std::cos(beta),
                                              std::cos(al) * std::sin(beta), -std::sin(al));
      worst_rod = std::max(worst_rod, std::abs((ik.platform_w_m[i] - tip).norm() - s));
      CHECK(std::cos(al) > 0.0);  // the arm points along +beta
    }
  }
  CHECK(worst_formula < 1e-12);
  CHECK(worst_rod < 1e-14);
}

TEST_CASE("a pose no servo can reach is reported unreachable with NaN angles") {
  const Geometry& g = testing::model();
  Pose far = neutral_pose(g);
  far.p_w_m.z() -= 0.2;  // 20 cm higher: beyond arm plus rod
  const InverseKinematics ik = inverse_kinematics(g, far);
  CHECK_FALSE(ik.reachable);
  for (double a : ik.servo_angles_rad) CHECK(std::isnan(a));
}

TEST_CASE("mirror-symmetric poses give the mirror permutation of legs and servo angles") {
  const Eigen::Matrix3d mirror = Eigen::Vector3d(1.0, -1.0, 1.0).asDiagonal();
  for (const Geometry* g : kBoth) {
    const auto m = induced_permutation(
        g->base_w_m, [&](const Eigen::Vector3d& v) { return Eigen::Vector3d(mirror * v); });
    REQUIRE(m.has_value());
    const auto mp = induced_permutation(
        g->platform_b_m, [&](const Eigen::Vector3d& v) { return Eigen::Vector3d(mirror * v); });
    REQUIRE(mp == m);
    testing::RandomPoses poses(
        *g, g == &testing::model() ? testing::model_range() : testing::full_size_range(), 11);
    double worst = 0.0;
    for (int n = 0; n < 500; ++n) {
      const Pose p = poses.next();
      Pose q = p;
      q.p_w_m = mirror * p.p_w_m;
      q.roll_rad = -p.roll_rad;
      q.yaw_rad = -p.yaw_rad;
      // The mirrored Euler angles are the mirrored rotation M R M.
      CHECK((rotation_wb(q) - mirror * rotation_wb(p) * mirror).norm() < 1e-14);
      const InverseKinematics a = inverse_kinematics(*g, p), b = inverse_kinematics(*g, q);
      for (std::size_t i = 0; i < kLegs; ++i) {
        worst = std::max(worst, std::abs(a.leg_lengths_m[i] - b.leg_lengths_m[(*m)[i]]));
        worst = std::max(worst, std::abs(a.servo_angles_rad[i] - b.servo_angles_rad[(*m)[i]]));
      }
    }
    CHECK(worst < 1e-13);
  }
}

TEST_CASE("yaw of 120 deg maps the joint pattern of the 3-fold geometries onto itself") {
  const double third = 2.0 * std::numbers::pi / 3.0;
  for (const Geometry* g : kBoth) {
    const auto c = induced_permutation(
        g->base_w_m, [&](const Eigen::Vector3d& v) { return Eigen::Vector3d(rz(third) * v); });
    REQUIRE(c.has_value());
    REQUIRE(induced_permutation(g->platform_b_m, [&](const Eigen::Vector3d& v) {
              return Eigen::Vector3d(rz(third) * v);
            }) == c);
    // At the neutral centre, yawed 120 deg, the upper joints fall on the neutral joints.
    Pose yawed = neutral_pose(*g);
    yawed.yaw_rad = third;
    const InverseKinematics n = inverse_kinematics(*g, neutral_pose(*g));
    const InverseKinematics y = inverse_kinematics(*g, yawed);
    for (std::size_t i = 0; i < kLegs; ++i) {
      CHECK((y.platform_w_m[i] - n.platform_w_m[(*c)[i]]).norm() < 1e-12);
    }
    // Any pose turned with the whole machine by 120 deg: p' = Rz p, R' = Rz R Rz^T gives
    // leg c(i) the length (and servo c(i) the angle) that leg i had.
    testing::RandomPoses poses(
        *g, g == &testing::model() ? testing::model_range() : testing::full_size_range(), 13);
    double worst = 0.0;
    for (int k = 0; k < 500; ++k) {
      const Pose p = poses.next();
      const Eigen::Matrix3d r = rotation_wb(p);
      const InverseKinematics a = inverse_kinematics(*g, p.p_w_m, r);
      const InverseKinematics b =
          inverse_kinematics(*g, rz(third) * p.p_w_m, rz(third) * r * rz(third).transpose());
      for (std::size_t i = 0; i < kLegs; ++i) {
        worst = std::max(worst, std::abs(a.leg_lengths_m[i] - b.leg_lengths_m[(*c)[i]]));
        worst = std::max(worst, std::abs(a.servo_angles_rad[i] - b.servo_angles_rad[(*c)[i]]));
      }
    }
    CHECK(worst < 1e-12);
  }
}
