#include <doctest/doctest.h>

#include <cmath>
#include <vector>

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
  const DrydenScales high = dryden_scales(TurbulenceIntensity::severe, 10000.0);
  CHECK(high.length_m[1] == doctest::Approx(1750.0 * ft));
  CHECK(high.sigma_mps[1] == doctest::Approx(4.5 * kt));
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
  CHECK(autocorrelation(x, 0, lag_u) == doctest::Approx(std::exp(-1.0)).epsilon(0.05));
  CHECK(autocorrelation(x, 2, lag_w) == doctest::Approx(0.5 * std::exp(-1.0)).epsilon(0.1));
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
