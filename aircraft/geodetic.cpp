#include "aircraft/geodetic.hpp"

#include <cmath>

#include "aircraft/wgs84.hpp"

namespace aw::aircraft {

double prime_vertical_radius_m(double lat_rad) {
  const double s = std::sin(lat_rad);
  return wgs84::a / std::sqrt(1.0 - wgs84::e2 * s * s);
}

double meridian_radius_m(double lat_rad) {
  const double s = std::sin(lat_rad);
  const double w2 = 1.0 - wgs84::e2 * s * s;
  return wgs84::a * (1.0 - wgs84::e2) / (w2 * std::sqrt(w2));
}

Eigen::Vector3d geodetic_to_ecef(const Geodetic& position) {
  const double n = prime_vertical_radius_m(position.lat_rad);
  const double cos_lat = std::cos(position.lat_rad);
  const double sin_lat = std::sin(position.lat_rad);
  return {(n + position.alt_m) * cos_lat * std::cos(position.lon_rad),
          (n + position.alt_m) * cos_lat * std::sin(position.lon_rad),
          (n * (1.0 - wgs84::e2) + position.alt_m) * sin_lat};
}

Geodetic ecef_to_geodetic(const Eigen::Vector3d& p_ecef_m) {
  LocalVertical unused;
  return ecef_to_geodetic(p_ecef_m, unused);
}

namespace {

// Vermeille (2002), eqs. (1)-(10) in its notation, up to the angles: the height, and the
// local vertical's sines and cosines.
struct VermeilleSolution {
  double alt_m = 0.0;
  double d = 0.0;
  double dz = 0.0;
};

VermeilleSolution vermeille(const Eigen::Vector3d& p_ecef_m, LocalVertical& vertical) {
  constexpr double a2 = wgs84::a * wgs84::a;
  constexpr double e4 = wgs84::e2 * wgs84::e2;
  const double x = p_ecef_m.x();
  const double y = p_ecef_m.y();
  const double z = p_ecef_m.z();
  const double rho2 = x * x + y * y;
  const double rho = std::sqrt(rho2);

  const double p = rho2 / a2;
  const double q = (1.0 - wgs84::e2) * z * z / a2;
  const double r = (p + q - e4) / 6.0;
  const double s = e4 * p * q / (4.0 * r * r * r);
  const double t = std::cbrt(1.0 + s + std::sqrt(s * (2.0 + s)));
  const double u = r * (1.0 + t + 1.0 / t);
  const double v = std::sqrt(u * u + e4 * q);
  const double w = wgs84::e2 * (u + v - q) / (2.0 * v);
  const double k = std::sqrt(u + v + w * w) - w;
  VermeilleSolution out;
  out.d = k * rho / (k + wgs84::e2);
  out.dz = std::sqrt(out.d * out.d + z * z);  // no overflow for any point near the Earth
  out.alt_m = (k + wgs84::e2 - 1.0) / k * out.dz;
  vertical.sin_lat = z / out.dz;
  vertical.cos_lat = out.d / out.dz;
  vertical.sin_lon = rho > 0.0 ? y / rho : 0.0;
  vertical.cos_lon = rho > 0.0 ? x / rho : 1.0;
  return out;
}

}  // namespace

Geodetic ecef_to_geodetic(const Eigen::Vector3d& p_ecef_m, LocalVertical& vertical) {
  const VermeilleSolution v = vermeille(p_ecef_m, vertical);
  Geodetic out;
  // 2 atan2(z, d + sqrt(d^2 + z^2)) is the half-angle form: exact at the poles (d = 0).
  out.lat_rad = 2.0 * std::atan2(p_ecef_m.z(), v.d + v.dz);
  out.lon_rad = std::atan2(p_ecef_m.y(), p_ecef_m.x());
  out.alt_m = v.alt_m;
  return out;
}

double ecef_to_height_m(const Eigen::Vector3d& p_ecef_m, LocalVertical& vertical) {
  return vermeille(p_ecef_m, vertical).alt_m;
}

}  // namespace aw::aircraft
