#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include <Eigen/LU>

#include "aircraft/earth_frames.hpp"
#include "aircraft/geodetic.hpp"
#include "aircraft/wgs84.hpp"

using namespace aw::aircraft;
constexpr double pi = std::numbers::pi;

TEST_CASE(
    "NED at a point: orthonormal, down along the inward ellipsoid normal, north up the meridian") {
  const double lat = 0.7;
  const double lon = -1.9;
  const Eigen::Matrix3d r_en = ned_to_ecef(lat, lon);
  CHECK((r_en.transpose() * r_en - Eigen::Matrix3d::Identity()).norm() < 1e-15);
  CHECK(r_en.determinant() == doctest::Approx(1.0));
  // Down is the direction of decreasing height: finite difference of geodetic_to_ecef.
  const Eigen::Vector3d p0 = geodetic_to_ecef({lat, lon, 0.0});
  const Eigen::Vector3d down = (geodetic_to_ecef({lat, lon, -1.0}) - p0).normalized();
  CHECK((down - r_en.col(2)).norm() < 1e-9);
  // North is the direction of increasing latitude.
  const Eigen::Vector3d north = (geodetic_to_ecef({lat + 1e-7, lon, 0.0}) - p0).normalized();
  CHECK((north - r_en.col(0)).norm() < 1e-6);
  // East is the direction of increasing longitude.
  const Eigen::Vector3d east = (geodetic_to_ecef({lat, lon + 1e-7, 0.0}) - p0).normalized();
  CHECK((east - r_en.col(1)).norm() < 1e-6);
  // The same frame from the inverse's sines and cosines, at a point 3 km up.
  LocalVertical v;
  ecef_to_geodetic(geodetic_to_ecef({lat, lon, 3000.0}), v);
  CHECK((ned_to_ecef(v) - r_en).norm() < 1e-14);
}

TEST_CASE("ECI -> ECEF turns once per sidereal day and keeps the polar axis") {
  const double sidereal_day_s = 2 * pi / wgs84::omega_e;  // 86164.09 s
  CHECK(sidereal_day_s == doctest::Approx(86164.09).epsilon(1e-6));
  CHECK((eci_to_ecef(sidereal_day_s) - Eigen::Matrix3d::Identity()).norm() < 1e-12);
  const Eigen::Matrix3d quarter = eci_to_ecef(sidereal_day_s / 4);
  // After a quarter turn the ECI x axis (fixed in space) lies along ECEF -y.
  CHECK((quarter * Eigen::Vector3d::UnitX() - (-Eigen::Vector3d::UnitY())).norm() < 1e-12);
  CHECK((quarter * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm() < 1e-15);
  // The inverse is the transpose, and theta0 offsets the angle.
  CHECK((eci_to_ecef(10.0, 0.5) * eci_to_ecef(10.0, 0.5).transpose() - Eigen::Matrix3d::Identity())
            .norm() < 1e-15);
  CHECK((eci_to_ecef(0.0, pi / 2) - quarter).norm() < 1e-12);
}
