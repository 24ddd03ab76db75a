#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "aircraft/airframe.hpp"
#include "aircraft/turbulence.hpp"
#include "common/units.hpp"

using namespace aw::aircraft;
using aw::units::ft;
using aw::units::kt;

namespace {

// Runs the generator at constant airspeed and height; returns the three components.
std::vector<Eigen::Vector3d> run(TurbulenceParams params, double dt, int n, double v, double h) {
  DrydenTurbulence t(params);
  std::vector<Eigen::Vector3d> out;
  out.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) out.push_back(t.step(dt, v, h));
  return out;
}

double autocorrelation(const std::vector<Eigen::Vector3d>& x, int axis, int lag) {
  double sum = 0.0;
  double var = 0.0;
  const std::size_t n = x.size() - static_cast<std::size_t>(lag);
  for (std::size_t i = 0; i < n; ++i) {
    sum += x[i][axis] * x[i + static_cast<std::size_t>(lag)][axis];
    var += x[i][axis] * x[i][axis];
  }
  return sum / var;
}

}  // namespace

TEST_CASE("Dryden scales follow MIL-F-8785C at low altitude and 1750 ft above 2000 ft") {
  // At 1000 ft the low-altitude formulas give sigma_u = sigma_w = 0.1 W20 and L_u = 1000 ft.
  const DrydenScales at1000 = dryden_scales(TurbulenceIntensity::moderate, 1000.0 * ft);
  CHECK(at1000.sigma_mps[2] == doctest::Approx(3.0 * kt));
  CHECK(at1000.sigma_mps[0] == doctest::Approx(3.0 * kt));
  CHECK(at1000.length_m[0] == doctest::Approx(1000.0 * ft));
  CHECK(at1000.length_m[2] == doctest::Approx(1000.0 * ft));
  // At 100 ft: L_w = 100 ft, L_u = 100 / (0.177 + 0.0823)^1.2 = 505.6 ft,
  // sigma_u = sigma_w / 0.2593^0.4 = 1.716 sigma_w.
  const DrydenScales at100 = dryden_scales(TurbulenceIntensity::light, 100.0 * ft);
  CHECK(at100.length_m[2] == doctest::Approx(100.0 * ft));
  CHECK(at100.length_m[0] == doctest::Approx(505.6 * ft).epsilon(1e-3));
  CHECK(at100.sigma_mps[0] == doctest::Approx(1.716 * 1.5 * kt).epsilon(1e-3));
  // Above 2000 ft, MIL-F-8785C figure 7: severe (1e-5) is 23.6 ft/s at 7500 ft and
  // 22.1 ft/s at 15000 ft, so 23.1 ft/s at 10000 ft; light (1e-2) is 0.4 ft/s at 35000 ft.
  const DrydenScales high = dryden_scales(TurbulenceIntensity::severe, 10000.0 * ft);
  CHECK(high.length_m[1] == doctest::Approx(1750.0 * ft));
  CHECK(high.sigma_mps[1] == doctest::Approx(23.1 * ft));
  CHECK(dryden_scales(TurbulenceIntensity::light, 35000.0 * ft).sigma_mps[2] ==
        doctest::Approx(0.4 * ft));
  // Between 1000 and 2000 ft the scales move linearly: L = 1375 ft at 1500 ft.
  CHECK(dryden_scales(TurbulenceIntensity::moderate, 1500.0 * ft).length_m[0] ==
        doctest::Approx(1375.0 * ft));
  // Severe is three times light.
  CHECK(dryden_scales(TurbulenceIntensity::severe, 50.0).sigma_mps[0] ==
        doctest::Approx(3.0 * dryden_scales(TurbulenceIntensity::light, 50.0).sigma_mps[0]));
}

TEST_CASE("a seed gives the same turbulence every time, another seed different turbulence") {
  const auto a = run({TurbulenceIntensity::moderate, 42}, 0.025, 200, 60.0, 300.0);
  const auto b = run({TurbulenceIntensity::moderate, 42}, 0.025, 200, 60.0, 300.0);
  const auto c = run({TurbulenceIntensity::moderate, 43}, 0.025, 200, 60.0, 300.0);
  CHECK(a == b);
  CHECK(a != c);
  const auto none = run({TurbulenceIntensity::none, 42}, 0.025, 10, 60.0, 300.0);
  CHECK(none.back().norm() == 0.0);
}

TEST_CASE("turbulence has the Dryden variance and autocorrelations") {
  // Low altitude (50 ft) and fast (200 m/s) so the correlation times are short and a long
  // run averages over many of them: T_u = L_u / V = 0.28 s, T_w = L_w / V = 0.076 s.
  const double h = 50.0 * ft;
  const double v = 200.0;
  const double dt = 0.005;
  const int n = 1'000'000;
  const auto x = run({TurbulenceIntensity::severe, 7}, dt, n, v, h);
  const DrydenScales s = dryden_scales(TurbulenceIntensity::severe, h);
  for (int axis = 0; axis < 3; ++axis) {
    CAPTURE(axis);
    double var = 0.0;
    for (const auto& g : x) var += g[axis] * g[axis];
    CHECK(std::sqrt(var / n) == doctest::Approx(s.sigma_mps[axis]).epsilon(0.03));
  }
  // R_u(T)/sigma^2 = exp(-1); R_w(T)/sigma^2 = exp(-1)/2; R_w(2T) = 0.
  const int lag_u = static_cast<int>(std::lround(s.length_m[0] / v / dt));
  const int lag_w = static_cast<int>(std::lround(s.length_m[2] / v / dt));
  CHECK(autocorrelation(x, 0, lag_u) == doctest::Approx(std::exp(-1.0)).epsilon(0.05).scale(0));
  CHECK(autocorrelation(x, 2, lag_w) ==
        doctest::Approx(0.5 * std::exp(-1.0)).epsilon(0.1).scale(0));
  CHECK(std::abs(autocorrelation(x, 2, 2 * lag_w)) < 0.03);
}

TEST_CASE("the statistics do not depend on the frame rate, and bad inputs stay finite") {
  const double h = 50.0 * ft;
  const auto slow = run({TurbulenceIntensity::light, 3}, 0.05, 200'000, 200.0, h);
  const DrydenScales s = dryden_scales(TurbulenceIntensity::light, h);
  double var = 0.0;
  for (const auto& g : slow) var += g[0] * g[0];
  CHECK(std::sqrt(var / 200'000) == doctest::Approx(s.sigma_mps[0]).epsilon(0.04));

  DrydenTurbulence t({TurbulenceIntensity::moderate, 1});
  const Eigen::Vector3d g = t.step(NAN, NAN, NAN);
  CHECK(g.allFinite());
  CHECK(t.step(-1.0, 0.0, -50.0).allFinite());
}

namespace {

struct GustSample {
  Eigen::Vector3d velocity_mps;
  Eigen::Vector3d rate_radps;
};

std::vector<GustSample> run_with_span(TurbulenceParams params, double dt, int n, double v, double h,
                                      double span_m) {
  DrydenTurbulence t(params);
  std::vector<GustSample> out;
  out.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d g = t.step(dt, v, h, span_m);
    out.push_back({g, t.rate_b_radps()});
  }
  return out;
}

// The variance of a one-sided spectrum over spatial frequency, integrate_0^inf phi dOmega,
// by the trapezoidal rule in log Omega.
template <class Phi>
double variance_of(Phi phi) {
  double sum = 0.0;
  const int n = 200'000;
  const double lo = std::log(1e-7);
  const double hi = std::log(1e4);
  const double d = (hi - lo) / n;
  for (int i = 0; i <= n; ++i) {
    const double omega = std::exp(lo + i * d);
    const double w = (i == 0 || i == n) ? 0.5 : 1.0;
    sum += w * phi(omega) * omega * d;  // dOmega = Omega d(log Omega)
  }
  return sum;
}

// MIL-F-8785C's second-order Dryden spectrum of v_g and w_g.
double dryden_second_order_phi(double sigma, double l, double omega) {
  const double x = l * omega;
  return sigma * sigma * l / std::numbers::pi * (1.0 + 3.0 * x * x) /
         ((1.0 + x * x) * (1.0 + x * x));
}

}  // namespace

TEST_CASE("rotational gusts have the MIL-F-8785C variances and the roll gust its correlation") {
  // 50 ft, 200 m/s, a 10 m span: T_p = 4b / (pi V) = 0.064 s, T_w = 0.076 s, frames of
  // 5 ms; a long seeded run against the spectra integrated independently.
  const double h = 50.0 * ft;
  const double v = 200.0;
  const double b = 10.0;
  const double dt = 0.005;
  const int n = 1'000'000;
  const auto x = run_with_span({TurbulenceIntensity::severe, 11}, dt, n, v, h, b);
  const DrydenScales s = dryden_scales(TurbulenceIntensity::severe, h);
  const double pi = std::numbers::pi;
  const double l_w = s.length_m[2];
  const double l_v = s.length_m[1];

  // Phi_p = (sigma_w^2 / L_w) 0.8 (pi L_w / 4b)^(1/3) / (1 + (4b Omega / pi)^2)
  const double var_p = variance_of([&](double om) {
    const double a = 4.0 * b * om / pi;
    return s.sigma_mps[2] * s.sigma_mps[2] / l_w * 0.8 * std::cbrt(pi * l_w / (4.0 * b)) /
           (1.0 + a * a);
  });
  // Phi_q = Omega^2 Phi_w / (1 + (4b Omega / pi)^2), Phi_r = Omega^2 Phi_v / (1 + (3b Omega /
  // pi)^2)
  const double var_q = variance_of([&](double om) {
    const double a = 4.0 * b * om / pi;
    return om * om * dryden_second_order_phi(s.sigma_mps[2], l_w, om) / (1.0 + a * a);
  });
  const double var_r = variance_of([&](double om) {
    const double a = 3.0 * b * om / pi;
    return om * om * dryden_second_order_phi(s.sigma_mps[1], l_v, om) / (1.0 + a * a);
  });
  CHECK(dryden_roll_sigma_radps(s, b) == doctest::Approx(std::sqrt(var_p)).epsilon(1e-4).scale(0));

  Eigen::Vector3d var = Eigen::Vector3d::Zero();
  for (const GustSample& g : x) var += g.rate_radps.cwiseProduct(g.rate_radps);
  var /= n;
  MESSAGE("rms p, q, r ", var.cwiseSqrt().transpose(), " analytic ", std::sqrt(var_p), " ",
          std::sqrt(var_q), " ", std::sqrt(var_r));
  CHECK(std::sqrt(var[0]) == doctest::Approx(std::sqrt(var_p)).epsilon(0.03).scale(0));
  CHECK(std::sqrt(var[1]) == doctest::Approx(std::sqrt(var_q)).epsilon(0.05).scale(0));
  CHECK(std::sqrt(var[2]) == doctest::Approx(std::sqrt(var_r)).epsilon(0.05).scale(0));

  // p_g is first-order: R_p(T_p) / sigma_p^2 = exp(-1).
  const int lag = static_cast<int>(std::lround(4.0 * b / (pi * v) / dt));
  double sum = 0.0;
  for (std::size_t i = 0; i + static_cast<std::size_t>(lag) < x.size(); ++i) {
    sum += x[i].rate_radps[0] * x[i + static_cast<std::size_t>(lag)].rate_radps[0];
  }
  CHECK(sum / (var[0] * n) == doctest::Approx(std::exp(-1.0)).epsilon(0.05).scale(0));

  // q_g follows -dw_g/dx = -(1/V) dw_g/dt, r_g follows +dv_g/dx: correlated with the
  // central differences of the gust velocities, with those signs (weakly: the raw
  // differences carry the high frequencies that the lags over the span remove; a
  // correlation of 0.1 is a hundred standard errors at this length).
  double qw = 0.0, ww = 0.0, rv = 0.0, vv = 0.0;
  for (std::size_t i = 1; i + 1 < x.size(); ++i) {
    const double dw = (x[i + 1].velocity_mps.z() - x[i - 1].velocity_mps.z()) / (2.0 * dt * v);
    const double dv = (x[i + 1].velocity_mps.y() - x[i - 1].velocity_mps.y()) / (2.0 * dt * v);
    qw += x[i].rate_radps[1] * dw;
    ww += dw * dw;
    rv += x[i].rate_radps[2] * dv;
    vv += dv * dv;
  }
  CHECK(qw / std::sqrt(ww * var[1] * n) < -0.1);
  CHECK(rv / std::sqrt(vv * var[2] * n) > 0.1);
}

TEST_CASE("rotational gusts are reproducible from the seed and vanish without a wing") {
  const auto a = run_with_span({TurbulenceIntensity::moderate, 5}, 0.025, 400, 60.0, 300.0, 8.6);
  const auto b = run_with_span({TurbulenceIntensity::moderate, 5}, 0.025, 400, 60.0, 300.0, 8.6);
  const auto c = run_with_span({TurbulenceIntensity::moderate, 6}, 0.025, 400, 60.0, 300.0, 8.6);
  const auto none = run_with_span({TurbulenceIntensity::moderate, 5}, 0.025, 400, 60.0, 300.0, 0.0);
  bool same = true, differ = false, zero = true;
  for (std::size_t i = 0; i < a.size(); ++i) {
    same = same && a[i].rate_radps == b[i].rate_radps;
    differ = differ || a[i].rate_radps != c[i].rate_radps;
    zero = zero && none[i].rate_radps.isZero(0.0);
    CHECK(a[i].rate_radps.allFinite());
  }
  CHECK(same);
  CHECK(differ);
  CHECK(zero);
  DrydenTurbulence t({TurbulenceIntensity::severe, 1});
  t.step(0.025, NAN, NAN, NAN);
  CHECK(t.rate_b_radps().allFinite());
  t.step(0.025, 50.0, 100.0, 10.0);
  t.step(0.025, 0.0, -5.0, 10.0);
  CHECK(t.rate_b_radps().allFinite());
}

TEST_CASE("the aerodynamics see rotational gusts as the opposite body rate") {
  // Air-relative motion is all the aerodynamics know: a roll gust p_g on a body that does
  // not turn gives the wrench of a body rolling at -p_g in still air (gear clear of the
  // ground, so only the airframe's aerodynamics and engine act).
  const auto root =
      aw::YamlMap::load_file(std::string(AW_SOURCE_DIR) + "/data/aircraft/sportstar.yaml");
  const auto cg = root.map("mass").array<3>("cg_m");
  const Airframe airframe(read_airframe_params(root, Eigen::Vector3d(cg[0], cg[1], cg[2])));
  FlightCondition fc;
  fc.altitude_m = fc.height_agl_m = 1000.0;
  fc.v_air_b_mps = {50.0, 1.0, 3.0};
  fc.v_ned_mps = {50.0, 0.0, 0.0};
  ControlInputs u;
  u.throttle = 0.6;
  std::vector<double> x(airframe.state_size()), xdot(airframe.state_size());
  airframe.initial_state_at(fc, u, x);
  const Eigen::Vector3d gust(0.2, -0.1, 0.05);

  FlightCondition in_gust = fc;
  in_gust.gust_rate_b_radps = gust;
  FlightCondition rolling = fc;
  rolling.omega_b_radps = -gust;
  const AirframeOutputs a = airframe.outputs(in_gust, u, x, xdot);
  const AirframeOutputs r = airframe.outputs(rolling, u, x, xdot);
  const AirframeOutputs still = airframe.outputs(fc, u, x, xdot);
  CHECK((a.aero.force_b_n - r.aero.force_b_n).norm() < 1e-9 * r.aero.force_b_n.norm());
  CHECK((a.aero.moment_ref_b_nm - r.aero.moment_ref_b_nm).norm() <
        1e-9 * r.aero.moment_ref_b_nm.norm());
  // And the gust matters: roll damping opposes the air-relative roll rate.
  CHECK((a.aero.moment_ref_b_nm - still.aero.moment_ref_b_nm).norm() > 1.0);
  CHECK(a.aero.moment_ref_b_nm.x() > still.aero.moment_ref_b_nm.x());
  CHECK(airframe.span_m() == doctest::Approx(8.6));
}
