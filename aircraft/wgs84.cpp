#include "aircraft/wgs84.hpp"

#include <cmath>

namespace aw::aircraft::wgs84 {

double normal_gravity_somigliana(double lat_rad) {
  // k = (b gamma_p) / (a gamma_e) - 1 (TR8350.2 eq. 4-1).
  constexpr double k = (b * gamma_pole) / (a * gamma_equator) - 1.0;
  const double s2 = std::sin(lat_rad) * std::sin(lat_rad);
  return gamma_equator * (1.0 + k * s2) / std::sqrt(1.0 - e2 * s2);
}

}  // namespace aw::aircraft::wgs84
