#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "aircraft/geodetic.hpp"
#include "aircraft/wgs84.hpp"

using aw::aircraft::ecef_to_geodetic;
using aw::aircraft::ecef_to_height_m;
using aw::aircraft::Geodetic;
using aw::aircraft::geodetic_to_ecef;
using aw::aircraft::LocalVertical;
namespace wgs84 = aw::aircraft::wgs84;

constexpr double pi = std::numbers::pi;

TEST_CASE("geodetic to ECEF hits the ellipsoid's axes") {
  // On the equator at lon 0 the point is (a, 0, 0); at the north pole it is (0, 0, b).
  const Eigen::Vector3d eq = geodetic_to_ecef({0.0, 0.0, 0.0});
  CHECK(eq.x() == doctest::Approx(wgs84::a).epsilon(1e-15));
  CHECK(std::abs(eq.y()) < 1e-9);
  CHECK(std::abs(eq.z()) < 1e-9);
  const Eigen::Vector3d np = geodetic_to_ecef({pi / 2, 0.3, 1000.0});
  CHECK(std::abs(np.x()) < 1e-6);
  CHECK(np.z() == doctest::Approx(wgs84::b + 1000.0).epsilon(1e-15));
  // b = 6356752.3142 m (TR8350.2 table 3.2).
  CHECK(wgs84::b == doctest::Approx(6356752.3142).epsilon(1e-11));
}

TEST_CASE("geodetic -> ECEF -> geodetic round trip is below 1 mm everywhere") {
  // A grid over every latitude (poles included), longitudes and heights from a deep
  // ocean trench to a geostationary orbit.
  const double heights[] = {-11000.0, 0.0, 1.0, 11000.0, 100e3, 1000e3, 35786e3};
  double worst_m = 0.0;
  for (int i = -90; i <= 90; i += 5) {
    for (int j = -180; j < 180; j += 30) {
      for (const double h : heights) {
        const Geodetic in{i * pi / 180.0, j * pi / 180.0, h};
        const Eigen::Vector3d p = geodetic_to_ecef(in);
        const Geodetic out = ecef_to_geodetic(p);
        // Compare positions: the error in metres, whatever the coordinate.
        const double err = (geodetic_to_ecef(out) - p).norm();
        worst_m = std::max(worst_m, err);
        CHECK(std::abs(out.alt_m - h) < 1e-3);
        // Latitude error times the radius is a distance on the ground.
        CHECK(std::abs(out.lat_rad - in.lat_rad) * (wgs84::a + h) < 1e-3);
        if (std::abs(i) != 90) {
          const double dlon = std::remainder(out.lon_rad - in.lon_rad, 2 * pi);
          CHECK(std::abs(dlon) * (wgs84::a + h) * std::cos(in.lat_rad) < 1e-3);
        }
      }
    }
  }
  CHECK(worst_m < 1e-3);
}

TEST_CASE("the inverse's sines and cosines are those of the point's latitude and longitude") {
  // Both inverses: with the angles (ecef_to_geodetic) and without (ecef_to_height_m).
  const double heights[] = {-11000.0, 0.0, 2000.0, 1000e3};
  for (int i = -90; i <= 90; i += 5) {
    for (int j = -180; j < 180; j += 15) {
      for (const double h : heights) {
        const Geodetic in{i * pi / 180.0, j * pi / 180.0, h};
        LocalVertical v;
        const Geodetic out = ecef_to_geodetic(geodetic_to_ecef(in), v);
        CHECK(out.alt_m == doctest::Approx(ecef_to_geodetic(geodetic_to_ecef(in)).alt_m));
        // The height-only inverse the equations of motion use: the same height to 1 mm of
        // the input, the same vertical.
        LocalVertical w;
        CHECK(std::abs(ecef_to_height_m(geodetic_to_ecef(in), w) - h) < 1e-3);
        CHECK(w.sin_lat == v.sin_lat);
        CHECK(w.cos_lat == v.cos_lat);
        CHECK(w.sin_lon == v.sin_lon);
        CHECK(w.cos_lon == v.cos_lon);
        CHECK(v.sin_lat == doctest::Approx(std::sin(in.lat_rad)).epsilon(1e-12));
        CHECK(v.cos_lat == doctest::Approx(std::cos(in.lat_rad)).epsilon(1e-12));
        CHECK(std::hypot(v.sin_lat, v.cos_lat) == doctest::Approx(1.0).epsilon(1e-15));
        CHECK(std::hypot(v.sin_lon, v.cos_lon) == doctest::Approx(1.0).epsilon(1e-15));
        if (std::abs(i) != 90) {
          CHECK(v.sin_lon == doctest::Approx(std::sin(in.lon_rad)).epsilon(1e-12));
          CHECK(v.cos_lon == doctest::Approx(std::cos(in.lon_rad)).epsilon(1e-12));
        }
      }
    }
  }
  // On the polar axis the longitude is 0 by convention.
  LocalVertical pole;
  ecef_to_geodetic({0.0, 0.0, -wgs84::b - 20.0}, pole);
  CHECK(pole.sin_lat == doctest::Approx(-1.0).epsilon(1e-15));
  CHECK(pole.sin_lon == 0.0);
  CHECK(pole.cos_lon == 1.0);
}

TEST_CASE("an ECEF point on the polar axis is at the pole, with the right height") {
  const Geodetic north = ecef_to_geodetic({0.0, 0.0, wgs84::b + 500.0});
  CHECK(north.lat_rad == doctest::Approx(pi / 2).epsilon(1e-15));
  CHECK(north.alt_m == doctest::Approx(500.0).epsilon(1e-9));
  const Geodetic south = ecef_to_geodetic({0.0, 0.0, -wgs84::b - 20.0});
  CHECK(south.lat_rad == doctest::Approx(-pi / 2).epsilon(1e-15));
  CHECK(south.alt_m == doctest::Approx(20.0).epsilon(1e-9));
}

TEST_CASE("radii of curvature at the equator and pole") {
  // M(0) = a (1 - e^2), N(0) = a; at the pole both equal a^2 / b.
  using aw::aircraft::meridian_radius_m;
  using aw::aircraft::prime_vertical_radius_m;
  CHECK(meridian_radius_m(0.0) == doctest::Approx(wgs84::a * (1 - wgs84::e2)).epsilon(1e-15));
  CHECK(prime_vertical_radius_m(0.0) == doctest::Approx(wgs84::a).epsilon(1e-15));
  CHECK(meridian_radius_m(pi / 2) ==
        doctest::Approx(wgs84::a * wgs84::a / wgs84::b).epsilon(1e-12));
  CHECK(prime_vertical_radius_m(pi / 2) ==
        doctest::Approx(wgs84::a * wgs84::a / wgs84::b).epsilon(1e-12));
}
