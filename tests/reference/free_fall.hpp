// Closed-form references for bodies falling under gravity alone.
//
// Free fall in a uniform field (flat Earth): p(t) = p0 + v0 t + g t^2 / 2, v(t) = v0 + g t.
// Drop from rest on the rotating Earth: to first order in omega_e the body lands east of
// the foot of the tower by d = (1/3) omega_e g t^3 cos(lat), with t = sqrt(2 h / g)
// (Landau & Lifshitz, Mechanics, sec. 39, problem 1).
// Units: SI.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace aw::reference {

struct FreeFall {
  Eigen::Vector3d p0_m;
  Eigen::Vector3d v0_mps;
  Eigen::Vector3d g_mps2;

  Eigen::Vector3d position(double t_s) const {
    return p0_m + v0_mps * t_s + 0.5 * g_mps2 * t_s * t_s;
  }
  Eigen::Vector3d velocity(double t_s) const { return v0_mps + g_mps2 * t_s; }
};

inline double drop_time_s(double height_m, double g_mps2) {
  return std::sqrt(2.0 * height_m / g_mps2);
}

inline double coriolis_east_deflection_m(double fall_time_s, double g_mps2, double omega_radps,
                                         double lat_rad) {
  return omega_radps * g_mps2 * fall_time_s * fall_time_s * fall_time_s * std::cos(lat_rad) / 3.0;
}

}  // namespace aw::reference
