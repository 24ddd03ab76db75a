// WGS-84 ellipsoid (NIMA TR8350.2, 3rd ed., table 3.1 and eq. 4-1).
// Units: metres, seconds, radians.
#pragma once

namespace aw::aircraft::wgs84 {

inline constexpr double a = 6378137.0;  // semi-major axis, m
inline constexpr double inverse_flattening = 298.257223563;
inline constexpr double f = 1.0 / inverse_flattening;  // flattening
inline constexpr double b = a * (1.0 - f);             // semi-minor axis, m
inline constexpr double e2 = f * (2.0 - f);            // first eccentricity squared
inline constexpr double gm = 3.986004418e14;           // Earth's gravitational constant, m^3/s^2
inline constexpr double omega_e = 7.292115e-5;         // Earth's rotation rate, rad/s
inline constexpr double j2 = 1.08262982e-3;            // second zonal harmonic (unnormalised)

inline constexpr double gamma_equator = 9.7803253359;  // normal gravity at the equator, m/s^2
inline constexpr double gamma_pole = 9.8321849378;     // normal gravity at the poles, m/s^2

// Normal gravity on the ellipsoid's surface at geodetic latitude lat_rad (Somigliana's
// closed formula, TR8350.2 eq. 4-1).
double normal_gravity_somigliana(double lat_rad);

}  // namespace aw::aircraft::wgs84
