#include "aircraft/earth_frames.hpp"

#include <cmath>

#include "aircraft/wgs84.hpp"

namespace aw::aircraft {

Eigen::Matrix3d ned_to_ecef(double lat_rad, double lon_rad) {
  return ned_to_ecef(
      LocalVertical{std::sin(lat_rad), std::cos(lat_rad), std::sin(lon_rad), std::cos(lon_rad)});
}

Eigen::Matrix3d ned_to_ecef(const LocalVertical& vertical) {
  const double sl = vertical.sin_lat;
  const double cl = vertical.cos_lat;
  const double so = vertical.sin_lon;
  const double co = vertical.cos_lon;
  Eigen::Matrix3d r;
  r << -sl * co, -so, -cl * co,  //
      -sl * so, co, -cl * so,    //
      cl, 0.0, -sl;
  return r;
}

Eigen::Matrix3d eci_to_ecef(double t_s, double theta0_rad) {
  const double theta = theta0_rad + wgs84::omega_e * t_s;
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  Eigen::Matrix3d r;
  r << c, s, 0.0,  //
      -s, c, 0.0,  //
      0.0, 0.0, 1.0;
  return r;
}

Eigen::Vector3d earth_rate_ecef_radps() {
  return {0.0, 0.0, wgs84::omega_e};
}

}  // namespace aw::aircraft
