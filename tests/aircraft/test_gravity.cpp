#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "aircraft/earth_frames.hpp"
#include "aircraft/geodetic.hpp"
#include "aircraft/gravity.hpp"
#include "aircraft/wgs84.hpp"

using namespace aw::aircraft;
constexpr double pi = std::numbers::pi;

TEST_CASE("J2 gravity at the ellipsoid agrees with Somigliana's normal gravity") {
  // Somigliana's formula is the exact normal gravity of the level ellipsoid, whose field
  // has the zonal harmonics J2, J4 = -2.37091e-6, J6 = 6.08e-9, ...; the J2 model drops J4
  // and beyond. The J4 term's radial gravity, 5 (GM/r^2) |J4| (a/r)^4 P4(sin lat), is
  // largest at the poles (P4 = 1): 1.18e-4 m/s^2. So |g| must agree within 1.3e-4 m/s^2
  // (1.3e-5 relative) and the direction within the J4 tilt, 1e-5 rad (2 arc-seconds).
  double worst = 0.0;
  for (int i = -90; i <= 90; i += 5) {
    const double lat = i * pi / 180.0;
    const Eigen::Vector3d p = geodetic_to_ecef({lat, 0.4, 0.0});
    const Eigen::Vector3d g = gravity_ecef(p);
    const double diff = std::abs(g.norm() - wgs84::normal_gravity_somigliana(lat));
    worst = std::max(worst, diff);
    CHECK(diff < 1.3e-4);
    // Normal gravity is normal to the ellipsoid: along NED down.
    const Eigen::Vector3d down = ned_to_ecef(lat, 0.4).col(2);
    CHECK(std::acos(std::min(1.0, g.normalized().dot(down))) < 1e-5);
  }
  MESSAGE("worst |g| - Somigliana difference: " << worst << " m/s^2");
}

TEST_CASE("gravitation far away is a point mass and J2 flattens it near the Earth") {
  // At 1e9 m the J2 term is (a/r)^2 J2 ~ 4e-8 relative.
  const Eigen::Vector3d far(1e9, 0.0, 0.0);
  CHECK(gravitation_j2_ecef(far).x() == doctest::Approx(-wgs84::gm / 1e18).epsilon(1e-7).scale(0));
  // Gravitation at equal radius is stronger over the equator than over the pole
  // (1 + 1.5 J2 vs 1 - 3 J2 along the radius, Stevens & Lewis eq. 1.4-3).
  const double r = 7e6;
  const double equator = gravitation_j2_ecef({r, 0.0, 0.0}).norm();
  const double pole = gravitation_j2_ecef({0.0, 0.0, r}).norm();
  const double mu_r2 = wgs84::gm / (r * r);
  const double k = wgs84::j2 * (wgs84::a / r) * (wgs84::a / r);
  CHECK(equator == doctest::Approx(mu_r2 * (1 + 1.5 * k)).epsilon(1e-14));
  CHECK(pole == doctest::Approx(mu_r2 * (1 - 3.0 * k)).epsilon(1e-14));
}

TEST_CASE("gravity is gravitation minus the centrifugal term, which vanishes at the poles") {
  const Eigen::Vector3d p = geodetic_to_ecef({0.0, 0.0, 0.0});
  const double centrifugal = wgs84::omega_e * wgs84::omega_e * wgs84::a;  // 0.0339 m/s^2
  CHECK(gravity_ecef(p).x() ==
        doctest::Approx(gravitation_j2_ecef(p).x() + centrifugal).epsilon(1e-14));
  const Eigen::Vector3d pole = geodetic_to_ecef({pi / 2, 0.0, 0.0});
  CHECK((gravity_ecef(pole) - gravitation_j2_ecef(pole)).norm() < 1e-12);
}
