// Rotations between the Earth frames (thesis ch. 5; Stevens & Lewis 1.6).
//
// ECI -> ECEF: a rotation about the common z axis by the Earth rotation angle
//   theta(t) = theta0 + omega_e t  (Stevens & Lewis eq. 1.6-6, omega_e from WGS-84).
// ECEF -> NED at geodetic (lat, lon): the columns of R_en are the north, east and down
//   unit vectors in ECEF (Stevens & Lewis eq. 1.6-14):
//     north = (-sin lat cos lon, -sin lat sin lon,  cos lat)
//     east  = (-sin lon,          cos lon,          0      )
//     down  = (-cos lat cos lon, -cos lat sin lon, -sin lat)
// Naming: R_ab maps components in frame b to components in frame a (v_a = R_ab v_b).
// Units: radians, seconds.
#pragma once

#include <Eigen/Core>

#include "aircraft/geodetic.hpp"

namespace aw::aircraft {

// R_en: NED -> ECEF at a geodetic latitude and longitude.
Eigen::Matrix3d ned_to_ecef(double lat_rad, double lon_rad);
// The same from the latitude's and longitude's sines and cosines (ecef_to_geodetic).
Eigen::Matrix3d ned_to_ecef(const LocalVertical& vertical);

// R_ei: ECI -> ECEF at time t_s, with the ECI and ECEF x axes aligned at t = 0 plus
// theta0_rad (the Greenwich angle at t = 0).
Eigen::Matrix3d eci_to_ecef(double t_s, double theta0_rad = 0.0);

// Earth's angular velocity w.r.t. inertial space, in ECEF (and ECI) components, rad/s.
Eigen::Vector3d earth_rate_ecef_radps();

}  // namespace aw::aircraft
