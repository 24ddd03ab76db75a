// Geodetic (latitude, longitude, height above the WGS-84 ellipsoid) <-> Earth-centred,
// Earth-fixed (ECEF) Cartesian coordinates.
//
// Forward: x = (N + h) cos(lat) cos(lon), y = (N + h) cos(lat) sin(lon),
//          z = (N (1 - e^2) + h) sin(lat), with N = a / sqrt(1 - e^2 sin^2 lat)
//          (NIMA TR8350.2 eq. 4-14).
// Inverse: Vermeille's closed form (H. Vermeille, "Direct transformation from geocentric
// coordinates to geodetic coordinates", J. Geodesy 76 (2002) 451-454), exact (no
// iteration) for every point farther than about 43 km from the Earth's centre, the poles
// included.
// Units: radians, metres.
#pragma once

#include <Eigen/Core>

namespace aw::aircraft {

struct Geodetic {
  double lat_rad = 0.0;  // geodetic latitude, positive north
  double lon_rad = 0.0;  // longitude, positive east
  double alt_m = 0.0;    // height above the ellipsoid
};

// The local NED frame's orientation at a point, as the sines and cosines of its geodetic
// latitude and longitude.
struct LocalVertical {
  double sin_lat = 0.0;
  double cos_lat = 1.0;
  double sin_lon = 0.0;
  double cos_lon = 1.0;
};

Eigen::Vector3d geodetic_to_ecef(const Geodetic& position);
Geodetic ecef_to_geodetic(const Eigen::Vector3d& p_ecef_m);
// The same, with the sines and cosines of the latitude and longitude, which the inverse
// gives without trigonometry (lat = atan2(z, d), lon = atan2(y, x) in Vermeille's terms;
// on the polar axis, lon = 0).
Geodetic ecef_to_geodetic(const Eigen::Vector3d& p_ecef_m, LocalVertical& vertical);
// Its height and local vertical alone, without the two arc tangents the angles cost
// (what the equations of motion need at every right-hand side).
double ecef_to_height_m(const Eigen::Vector3d& p_ecef_m, LocalVertical& vertical);

// Radii of curvature of the ellipsoid at a latitude: meridian (north-south) and prime
// vertical (east-west), m (TR8350.2 eqs. 4-15, 4-16).
double meridian_radius_m(double lat_rad);
double prime_vertical_radius_m(double lat_rad);

}  // namespace aw::aircraft
