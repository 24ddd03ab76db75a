#include "aircraft/turbulence.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "common/units.hpp"

namespace aw::aircraft {

namespace {

double wind_at_20ft_mps(TurbulenceIntensity intensity) {
  switch (intensity) {
    case TurbulenceIntensity::light: return 15.0 * units::kt;
    case TurbulenceIntensity::moderate: return 30.0 * units::kt;
    case TurbulenceIntensity::severe: return 45.0 * units::kt;
    case TurbulenceIntensity::none: break;
  }
  return 0.0;
}

// MIL-F-8785C figure 7: turbulence intensity (ft/s) against altitude (ft) for the
// probability of exceedance of light (1e-2), moderate (1e-3) and severe (1e-5) turbulence.
constexpr std::array<double, 12> poe_altitude_ft{500.0,   1750.0,  3750.0,  7500.0,
                                                 15000.0, 25000.0, 35000.0, 45000.0,
                                                 55000.0, 65000.0, 75000.0, 80000.0};
constexpr std::array<double, 12> poe_light_ftps{6.6, 6.9, 7.4, 6.7, 4.6, 2.7,
                                                0.4, 0.0, 0.0, 0.0, 0.0, 0.0};
constexpr std::array<double, 12> poe_moderate_ftps{8.6, 9.6, 10.6, 10.1, 8.0, 6.6,
                                                   5.0, 4.2, 2.7,  0.0,  0.0, 0.0};
constexpr std::array<double, 12> poe_severe_ftps{15.6, 17.6, 23.0, 23.6, 22.1, 20.0,
                                                 16.0, 15.1, 12.1, 7.9,  6.2,  5.1};

// Linear in altitude, held beyond the table's ends.
double high_altitude_sigma_mps(TurbulenceIntensity intensity, double h_ft) {
  const std::array<double, 12>* column = nullptr;
  switch (intensity) {
    case TurbulenceIntensity::light: column = &poe_light_ftps; break;
    case TurbulenceIntensity::moderate: column = &poe_moderate_ftps; break;
    case TurbulenceIntensity::severe: column = &poe_severe_ftps; break;
    case TurbulenceIntensity::none: return 0.0;
  }
  const auto& sigma = *column;
  if (h_ft <= poe_altitude_ft.front()) return sigma.front() * units::ft;
  for (std::size_t i = 1; i < poe_altitude_ft.size(); ++i) {
    if (h_ft <= poe_altitude_ft[i]) {
      const double f =
          (h_ft - poe_altitude_ft[i - 1]) / (poe_altitude_ft[i] - poe_altitude_ft[i - 1]);
      return ((1.0 - f) * sigma[i - 1] + f * sigma[i]) * units::ft;
    }
  }
  return sigma.back() * units::ft;
}

DrydenScales low_altitude(double sigma_w, double h_ft) {
  const double k = 0.177 + 0.000823 * h_ft;
  DrydenScales s;
  const double l_uv_ft = h_ft / std::pow(k, 1.2);
  s.length_m = Eigen::Vector3d(l_uv_ft, l_uv_ft, h_ft) * units::ft;
  const double sigma_uv = sigma_w / std::pow(k, 0.4);
  s.sigma_mps = {sigma_uv, sigma_uv, sigma_w};
  return s;
}

// One exact step of the v/w forming filter in normalised states (see the header):
//   z1' = (-z1 + sqrt(2T) eta) / T,  z2' = (z1 - z2) / T.
// With S = dt/T and a = exp(-S): Phi = a [[1, 0], [S, 1]] and the step's noise covariance
// Q = 2 int_0^S exp(-2s) [[1, s], [s, s^2]] ds.
Eigen::Vector2d second_order_step(const Eigen::Vector2d& z, double s_ratio, double n1, double n2) {
  const double a = std::exp(-s_ratio);
  const double e2 = a * a;
  const double q11 = 1.0 - e2;
  const double q12 = 0.5 * (1.0 - e2 * (1.0 + 2.0 * s_ratio));
  const double q22 = 0.5 * (1.0 - e2 * (1.0 + 2.0 * s_ratio + 2.0 * s_ratio * s_ratio));
  const double l11 = std::sqrt(q11);
  const double l21 = l11 > 0.0 ? q12 / l11 : 0.0;
  const double l22 = std::sqrt(std::max(0.0, q22 - l21 * l21));
  return {a * z[0] + l11 * n1, a * (s_ratio * z[0] + z[1]) + l21 * n1 + l22 * n2};
}

double second_order_output(const Eigen::Vector2d& z, double sigma) {
  // y = sigma sqrt(T) (1 + sqrt(3) T s) eta / (1 + T s)^2 written with the normalised
  // states (T z2' = z1 - z2): y = (sigma / sqrt 2) (z2 + sqrt(3) (z1 - z2)), variance sigma^2.
  return sigma / std::numbers::sqrt2 * (z[1] + std::numbers::sqrt3 * (z[0] - z[1]));
}

// One step of x' = (y - x) / T for an input y moving linearly from y0 to y1 over dt.
double lag_step(double x, double y0, double y1, double dt, double t) {
  const double s = dt / t;
  const double a = std::exp(-s);
  // The ramp's part, (1 - (1 - a) / s), written to stay accurate as s -> 0.
  const double ramp = s > 1e-4 ? 1.0 - (1.0 - a) / s : 0.5 * s;
  return a * x + (1.0 - a) * y0 + ramp * (y1 - y0);
}

}  // namespace

double dryden_roll_sigma_radps(const DrydenScales& scales, double span_m) {
  if (!(span_m > 0.0) || !std::isfinite(span_m)) return 0.0;
  const double l_w = scales.length_m[2];
  const double pi = std::numbers::pi;
  const double variance = scales.sigma_mps[2] * scales.sigma_mps[2] * 0.8 *
                          std::cbrt(pi * l_w / (4.0 * span_m)) * pi * pi / (8.0 * span_m * l_w);
  return std::sqrt(variance);
}

DrydenScales dryden_scales(TurbulenceIntensity intensity, double height_agl_m) {
  const double sigma_w = 0.1 * wind_at_20ft_mps(intensity);
  // Below 10 ft the low-altitude scale lengths vanish; MIL-HDBK-1797 starts at 10 ft.
  const double h_ft = std::isfinite(height_agl_m) ? std::max(height_agl_m / units::ft, 10.0) : 10.0;
  if (h_ft <= 1000.0) return low_altitude(sigma_w, h_ft);
  DrydenScales high;
  high.length_m = Eigen::Vector3d::Constant(1750.0 * units::ft);
  high.sigma_mps = Eigen::Vector3d::Constant(high_altitude_sigma_mps(intensity, h_ft));
  if (h_ft >= 2000.0) return high;
  const DrydenScales low = low_altitude(sigma_w, 1000.0);
  const double f = (h_ft - 1000.0) / 1000.0;
  DrydenScales mid;
  mid.length_m = (1.0 - f) * low.length_m + f * high.length_m;
  mid.sigma_mps = (1.0 - f) * low.sigma_mps + f * high.sigma_mps;
  return mid;
}

DrydenTurbulence::DrydenTurbulence(const TurbulenceParams& params)
    : params_(params), rng_(params.seed) {}

double DrydenTurbulence::gaussian() {
  // Box-Muller on the fully specified mt19937_64, so a seed gives the same numbers with
  // every standard library (std::normal_distribution is implementation-defined).
  constexpr double two_pow_53 = 9007199254740992.0;
  const double u1 = (static_cast<double>(rng_() >> 11) + 1.0) / (two_pow_53 + 1.0);  // (0, 1]
  const double u2 = static_cast<double>(rng_() >> 11) / two_pow_53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

Eigen::Vector3d DrydenTurbulence::step(double dt_s, double airspeed_mps, double height_agl_m,
                                       double span_m) {
  if (params_.intensity == TurbulenceIntensity::none) return velocity_;
  const DrydenScales scales = dryden_scales(params_.intensity, height_agl_m);
  if (!started_) {
    // Start from the stationary distribution, so there is no switch-on transient.
    started_ = true;
    u_ = gaussian();
    for (Eigen::Vector2d* z : {&v_, &w_}) {
      const double z1 = gaussian();
      (*z) << z1, 0.5 * z1 + 0.5 * gaussian();
    }
  }
  const double v = std::isfinite(airspeed_mps) ? std::max(airspeed_mps, 1.0) : 1.0;
  const double dt = std::isfinite(dt_s) ? std::max(dt_s, 0.0) : 0.0;
  const Eigen::Vector3d s_ratio = dt * v * scales.length_m.cwiseInverse();
  const double a_u = std::exp(-s_ratio[0]);
  u_ = a_u * u_ + std::sqrt(1.0 - a_u * a_u) * gaussian();
  const double n1 = gaussian();
  const double n2 = gaussian();
  v_ = second_order_step(v_, s_ratio[1], n1, n2);
  const double n3 = gaussian();
  const double n4 = gaussian();
  w_ = second_order_step(w_, s_ratio[2], n3, n4);
  const Eigen::Vector3d previous = velocity_;
  velocity_ = {scales.sigma_mps[0] * u_, second_order_output(v_, scales.sigma_mps[1]),
               second_order_output(w_, scales.sigma_mps[2])};

  const double sigma_p = dryden_roll_sigma_radps(scales, span_m);
  if (sigma_p == 0.0) {
    rate_.setZero();
    return velocity_;
  }
  const double t_p = 4.0 * span_m / (std::numbers::pi * v);
  const double t_q = t_p;
  const double t_r = 3.0 * span_m / (std::numbers::pi * v);
  if (!rates_started_) {
    // p_g starts from its stationary distribution; the lags start at their inputs, so q_g
    // and r_g rise from zero within T_q and T_r.
    rates_started_ = true;
    p_ = gaussian();
    w_lag_mps_ = velocity_.z();
    v_lag_mps_ = velocity_.y();
  } else {
    const double a_p = std::exp(-dt / t_p);
    p_ = a_p * p_ + std::sqrt(1.0 - a_p * a_p) * gaussian();
    w_lag_mps_ = lag_step(w_lag_mps_, previous.z(), velocity_.z(), dt, t_q);
    v_lag_mps_ = lag_step(v_lag_mps_, previous.y(), velocity_.y(), dt, t_r);
  }
  // s / (1 + T s) y = (y - lag) / T.
  rate_ = {sigma_p * p_, -(velocity_.z() - w_lag_mps_) / (t_q * v),
           (velocity_.y() - v_lag_mps_) / (t_r * v)};
  return velocity_;
}

}  // namespace aw::aircraft
