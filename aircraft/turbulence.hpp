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
//   h >= 2000 ft: L_u = L_v = L_w = 1750 ft; sigma_u = sigma_v = sigma_w from the
//                 probability-of-exceedance curves of MIL-F-8785C figure 7 (light 1e-2,
//                 moderate 1e-3, severe 1e-5), linear in altitude
//   in between:   linear in h from the 1000 ft values to the 2000 ft values.
// h is the height above the ground for every band. The gust velocities are applied along
// the body axes.
//
// Rotational turbulence (MIL-F-8785C sec. 3.7.2.2; MIL-HDBK-1797 app. A), for wing span b:
//   Phi_p(Omega) = (sigma_w^2 / L_w) 0.8 (pi L_w / 4b)^(1/3) / (1 + (4b Omega / pi)^2)
//   H_p(s) = sigma_p sqrt(2 T_p) / (1 + T_p s),  T_p = 4b / (pi V),
//   sigma_p^2 = sigma_w^2 0.8 (pi L_w / 4b)^(1/3) pi^2 / (8 b L_w)
//   q_g = -(s / V) w_g / (1 + T_q s),  T_q = 4b / (pi V)
//   r_g =  (s / V) v_g / (1 + T_r s),  T_r = 3b / (pi V)
// with the signs of the air-relative rates (Etkin & Reid 13.3): the aerodynamic rate
// terms see omega_b - omega_g, and p_g = dw_g/dy, q_g = -dw_g/dx, r_g = dv_g/dx along a
// frozen field flown through at V (d/dx = (1/V) d/dt). p_g is discretised exactly like
// u_g; the lags of q_g and r_g follow w_g and v_g linearly between frames (first-order
// hold), which is exact for their inputs' samples and close for their spectra at frame
// periods well below T_q and T_r: with dt = T / 13 the rms of p_g, q_g and r_g of a long
// seeded run agree with the spectra's integrals to 0.1, 0.1 and 0.4 % (test_turbulence).
// Without a wing span (b = 0) there are no rotational gusts. Units: SI, rad/s.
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

// Standard deviation of the roll gust p_g for the scales and a wing span, rad/s.
double dryden_roll_sigma_radps(const DrydenScales& scales, double span_m);

class DrydenTurbulence {
 public:
  explicit DrydenTurbulence(const TurbulenceParams& params);

  // Advances the forming filters by dt_s at true airspeed and height, and returns the
  // turbulence velocity (u, v, w) in body axes, m/s; with a wing span, also the
  // rotational gusts (rate_b_radps). Airspeed is floored at 1 m/s and dt at 0 so the
  // filters stay finite whatever comes in; a span that is not positive and finite gives
  // no rotational gusts.
  Eigen::Vector3d step(double dt_s, double airspeed_mps, double height_agl_m, double span_m = 0.0);
  Eigen::Vector3d velocity_b_mps() const { return velocity_; }
  // (p_g, q_g, r_g) in body axes, rad/s.
  Eigen::Vector3d rate_b_radps() const { return rate_; }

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
  // Rotational gusts: p_g's normalised state (unit variance) and the lags of w_g and v_g
  // whose rates of change give q_g and r_g.
  double p_ = 0.0;
  bool rates_started_ = false;
  double w_lag_mps_ = 0.0;
  double v_lag_mps_ = 0.0;
  Eigen::Vector3d rate_ = Eigen::Vector3d::Zero();
};

}  // namespace aw::aircraft
