// Dryden turbulence (MIL-F-8785C sec. 3.7; MIL-HDBK-1797 app. A), seeded and reproducible.
//
// Spectra as time-domain forming filters driven by unit white noise, T = L / V:
//   H_u(s) = sigma_u sqrt(2 T_u) / (1 + T_u s)
//   H_v(s) = sigma_v sqrt(T_v) (1 + sqrt(3) T_v s) / (1 + T_v s)^2   (H_w likewise)
// whose outputs have variance sigma^2 and autocorrelations
//   R_u(tau) = sigma^2 exp(-tau/T),  R_w(tau) = sigma^2 (1 - tau/(2T)) exp(-tau/T).
// The filters are discretised exactly (zero-order noise hold: the transition matrix
// and the noise covariance of one step are closed-form), so the statistics do not depend
// on the frame rate.
// Scales (h = height above ground in ft, W20 = wind at 20 ft: light 15 kt, moderate 30 kt,
// severe 45 kt):
//   h < 1000 ft:  L_w = h, L_u = L_v = h / (0.177 + 0.000823 h)^1.2,
//                 sigma_w = 0.1 W20, sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4
//   h >= 2000 ft: L_u = L_v = L_w = 1750 ft; sigma held at the 1000 ft value (0.1 W20)
//   in between:   linear in h.
// The gust velocities are applied along the body axes. Units: SI in and out.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>

namespace aw::aircraft {

enum class TurbulenceIntensity { none, light, moderate, severe };

struct TurbulenceParams {
  TurbulenceIntensity intensity = TurbulenceIntensity::none;
  std::uint64_t seed = 1;
};

struct DrydenScales {
  Eigen::Vector3d sigma_mps = Eigen::Vector3d::Zero();  // u, v, w
  Eigen::Vector3d length_m = Eigen::Vector3d::Ones();   // L_u, L_v, L_w
};

DrydenScales dryden_scales(TurbulenceIntensity intensity, double height_agl_m);

class DrydenTurbulence {
 public:
  explicit DrydenTurbulence(const TurbulenceParams& params);

  // Advances the forming filters by dt_s at true airspeed and height, and returns the
  // turbulence velocity (u, v, w) in body axes, m/s. Airspeed is floored at 1 m/s and
  // dt at 0 so the filters stay finite whatever comes in.
  Eigen::Vector3d step(double dt_s, double airspeed_mps, double height_agl_m);
  Eigen::Vector3d velocity_b_mps() const { return velocity_; }

 private:
  double gaussian();

  TurbulenceParams params_;
  std::mt19937_64 rng_;
  bool started_ = false;
  // Normalised filter states: u has unit variance; for v and w, z1 has unit variance and
  // z2 = z1 / (1 + T s) has variance 1/2.
  double u_ = 0.0;
  Eigen::Vector2d v_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d w_ = Eigen::Vector2d::Zero();
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
};

}  // namespace aw::aircraft
