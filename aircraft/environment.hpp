// What surrounds the aircraft during one frame: steady wind, the turbulence velocity held
// over the frame, the ground, and the flat-Earth origin.
//
// Air-relative velocity (Stevens & Lewis 2.3): v_air_b = v_b - R_bn wind_ned - gust_b.
// Units: SI; wind in local NED, turbulence in body axes.
#pragma once

#include <Eigen/Core>

#include "aircraft/geodetic.hpp"

namespace aw::aircraft {

struct Environment {
  Eigen::Vector3d wind_ned_mps = Eigen::Vector3d::Zero();  // air mass velocity, NED
  Eigen::Vector3d gust_b_mps = Eigen::Vector3d::Zero();    // turbulence, body axes
  // Rotational turbulence (p_g, q_g, r_g), body axes: the aerodynamics see the body
  // rate relative to the air mass, omega_b - gust_rate_b.
  Eigen::Vector3d gust_rate_b_radps = Eigen::Vector3d::Zero();
  double ground_elevation_m = 0.0;  // ground height above the ellipsoid (or flat datum)
  // Flat Earth only: the point the local NED frame is attached to; its height is the
  // datum of NED down (altitude = origin.alt_m - down).
  Geodetic flat_origin;
};

}  // namespace aw::aircraft
