#include "aircraft/gravity.hpp"

#include <cmath>

#include "aircraft/earth_frames.hpp"
#include "aircraft/wgs84.hpp"

namespace aw::aircraft {

Eigen::Vector3d gravitation_j2_ecef(const Eigen::Vector3d& p_ecef_m) {
  const double r2 = p_ecef_m.squaredNorm();
  const double r = std::sqrt(r2);
  const double mu_r3 = wgs84::gm / (r2 * r);
  const double j2_term = 1.5 * wgs84::j2 * (wgs84::a * wgs84::a) / r2;
  const double z2_r2 = p_ecef_m.z() * p_ecef_m.z() / r2;
  const double xy_factor = 1.0 + j2_term * (1.0 - 5.0 * z2_r2);
  const double z_factor = 1.0 + j2_term * (3.0 - 5.0 * z2_r2);
  return {-mu_r3 * p_ecef_m.x() * xy_factor, -mu_r3 * p_ecef_m.y() * xy_factor,
          -mu_r3 * p_ecef_m.z() * z_factor};
}

Eigen::Vector3d gravity_ecef(const Eigen::Vector3d& p_ecef_m) {
  const Eigen::Vector3d w = earth_rate_ecef_radps();
  return gravitation_j2_ecef(p_ecef_m) - w.cross(w.cross(p_ecef_m));
}

}  // namespace aw::aircraft
