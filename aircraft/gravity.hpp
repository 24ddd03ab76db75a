// Gravitation and gravity of the WGS-84 Earth, truncated after the J2 zonal harmonic.
//
// Gravitation (Stevens & Lewis eq. 1.4-3, in ECEF, r = |p|):
//   G = -(GM / r^3) [ x (1 + 1.5 J2 (a/r)^2 (1 - 5 z^2/r^2)),
//                     y (1 + 1.5 J2 (a/r)^2 (1 - 5 z^2/r^2)),
//                     z (1 + 1.5 J2 (a/r)^2 (3 - 5 z^2/r^2)) ]
// Gravity, what a plumb line feels on the rotating Earth (thesis eq. 6.6):
//   g = G - omega_e x (omega_e x p)
// Units: metres, m/s^2.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace aw::aircraft {

Eigen::Vector3d gravitation_j2_ecef(const Eigen::Vector3d& p_ecef_m);
Eigen::Vector3d gravity_ecef(const Eigen::Vector3d& p_ecef_m);

}  // namespace aw::aircraft
