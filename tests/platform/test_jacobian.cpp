#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <functional>

#include "platform/jacobian.hpp"
#include "reference_platforms.hpp"

using namespace aw::platform;

namespace {

using Quantity = std::function<PerLeg(const Eigen::Vector3d&, const Eigen::Matrix3d&)>;

// Central differences of q(p, R) along each twist direction: translation along W's axis
// k < 3, rotation R -> exp(h [e_(k-3)]x) R about W's axis k - 3.
Matrix6d finite_difference(const Quantity& q, const Eigen::Vector3d& p, const Eigen::Matrix3d& r,
                           double h) {
  Matrix6d j;
  for (Eigen::Index k = 0; k < 6; ++k) {
    Eigen::Vector3d pp = p, pm = p;
    Eigen::Matrix3d rp = r, rm = r;
    if (k < 3) {
      pp[k] += h;
      pm[k] -= h;
    } else {
      const Eigen::Vector3d axis = Eigen::Vector3d::Unit(k - 3);
      rp = Eigen::AngleAxisd(h, axis).toRotationMatrix() * r;
      rm = Eigen::AngleAxisd(-h, axis).toRotationMatrix() * r;
    }
    const PerLeg a = q(pp, rp), b = q(pm, rm);
    for (std::size_t i = 0; i < kLegs; ++i) {
      j(static_cast<Eigen::Index>(i), k) = (a[i] - b[i]) / (2.0 * h);
    }
  }
  return j;
}

// Largest difference, relative to the largest entry where that exceeds 1.
double worst_jacobian_error(const Geometry& g, std::array<double, 6> range, bool servo_angles) {
  testing::RandomPoses poses(g, range, 21);
  double worst = 0.0;
  for (int n = 0; n < 300; ++n) {
    const Pose pose = poses.next();
    const Eigen::Matrix3d r = rotation_wb(pose);
    const InverseKinematics ik = inverse_kinematics(g, pose);
    const Quantity q = [&](const Eigen::Vector3d& p, const Eigen::Matrix3d& rr) {
      const InverseKinematics k = inverse_kinematics(g, p, rr);
      return servo_angles ? k.servo_angles_rad : k.leg_lengths_m;
    };
    // h = 1e-7: near the ends of the servo travel the arm angle curves sharply, and the
    // central difference's h^2 error at 1e-6 reaches 1e-4 of the largest entry.
    const Matrix6d analytic =
        servo_angles ? servo_angle_jacobian(g, ik, pose.p_w_m) : leg_jacobian(g, ik, pose.p_w_m);
    const double scale = std::max(1.0, analytic.cwiseAbs().maxCoeff());
    worst = std::max(
        worst,
        (analytic - finite_difference(q, pose.p_w_m, r, 1e-7)).cwiseAbs().maxCoeff() / scale);
  }
  return worst;
}

}  // namespace

TEST_CASE("leg-length Jacobian matches finite differences of the IK within 1e-6") {
  CHECK(worst_jacobian_error(testing::full_size(), testing::full_size_range(), false) < 1e-6);
  CHECK(worst_jacobian_error(testing::model(), testing::model_range(), false) < 1e-6);
}

TEST_CASE("servo-angle Jacobian matches finite differences of the closed-form arm angles") {
  // Units rad per m and rad per rad: the desktop model's 25 mm arms make entries of tens
  // of rad/m, so the comparison is relative to the largest entry.
  const Geometry& g = testing::model();
  const double worst = worst_jacobian_error(g, testing::model_range(), true);
  CHECK(worst < 1e-6);
}

TEST_CASE("rod Jacobian: rates of |A_i - H_i| with the horn tips held fixed") {
  const Geometry& g = testing::model();
  testing::RandomPoses poses(g, testing::model_range(), 5);
  double worst = 0.0;
  for (int n = 0; n < 300; ++n) {
    const Pose pose = poses.next();
    const InverseKinematics ik = inverse_kinematics(g, pose);
    const Quantity rods = [&](const Eigen::Vector3d& p, const Eigen::Matrix3d& r) {
      PerLeg d{};
      for (std::size_t i = 0; i < kLegs; ++i) {
        d[i] = (p + r * g.platform_b_m[i] - ik.rod_base_w_m[i]).norm();
      }
      return d;
    };
    const Matrix6d fd = finite_difference(rods, pose.p_w_m, rotation_wb(pose), 1e-6);
    worst = std::max(worst, (kinematic_jacobian(g, ik, pose.p_w_m) - fd).cwiseAbs().maxCoeff());
  }
  CHECK(worst < 1e-6);
}

TEST_CASE("condition number: Frobenius kappa of the scaled Jacobian, bounded by the 2-norm one") {
  const Geometry& g = testing::full_size();
  testing::RandomPoses poses(g, testing::full_size_range(), 3);
  for (int n = 0; n < 200; ++n) {
    const Pose pose = poses.next();
    const InverseKinematics ik = inverse_kinematics(g, pose);
    const Matrix6d j = leg_jacobian(g, ik, pose.p_w_m);
    const Conditioning c = conditioning(g, j);
    Matrix6d scaled = j;
    scaled.rightCols<3>() /= g.characteristic_length_m;
    const Vector6d sigma = Eigen::JacobiSVD<Matrix6d>(scaled).singularValues();
    const double kappa_f = std::sqrt(sigma.squaredNorm() * sigma.cwiseInverse().squaredNorm());
    const double kappa_2 = sigma[0] / sigma[5];
    CHECK(c.condition_number == doctest::Approx(kappa_f).epsilon(1e-9));
    CHECK(kappa_2 <= c.condition_number * (1 + 1e-12));
    CHECK(c.condition_number <= 6.0 * kappa_2);
    CHECK(c.determinant == doctest::Approx(j.determinant()).epsilon(1e-9));
    CHECK_FALSE(c.near_singular);
  }
}

TEST_CASE("near-singular poses are detected: vertical legs cannot resist sideways motion") {
  // Upper joints straight above the base joints: every row is [0, 0, -1, ...], so x, y
  // and yaw are lost (thesis 3.4.2) and det J = 0.
  Geometry g = testing::full_size();
  g.platform_b_m = g.base_w_m;
  Pose up;
  up.p_w_m = Eigen::Vector3d(0.0, 0.0, -1.4);
  const InverseKinematics ik = inverse_kinematics(g, up);
  const Conditioning c = conditioning(g, leg_jacobian(g, ik, up.p_w_m));
  CHECK(c.near_singular);
  CHECK(std::abs(c.determinant) < 1e-12);
  // Approaching that layout, kappa grows without bound while det J shrinks.
  double last_kappa = 0.0;
  for (double blend : {0.0, 0.5, 0.9, 0.99, 0.999}) {
    Geometry h = testing::full_size();
    for (std::size_t i = 0; i < kLegs; ++i) {
      h.platform_b_m[i] =
          (1 - blend) * testing::full_size().platform_b_m[i] + blend * h.base_w_m[i];
    }
    const InverseKinematics k = inverse_kinematics(h, up);
    const double kappa = conditioning(h, leg_jacobian(h, k, up.p_w_m)).condition_number;
    CHECK(kappa > last_kappa);
    last_kappa = kappa;
  }
  CHECK(last_kappa > testing::full_size().max_condition_number);
}
