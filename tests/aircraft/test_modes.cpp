#include <doctest/doctest.h>

#include <Eigen/LU>
#include <cmath>
#include <complex>
#include <numbers>

#include "aircraft/modes.hpp"

using namespace aw::aircraft;

namespace {

// A 4x4 system with chosen eigenvalues: a real block-diagonal form [[s, w], [-w, s]] per
// pair, hidden behind a fixed, well-conditioned change of basis, so the test knows the
// answer exactly while the solver sees a dense matrix.
Eigen::Matrix4d with_eigenvalues(std::complex<double> p1, std::complex<double> p2) {
  Eigen::Matrix4d d = Eigen::Matrix4d::Zero();
  d.block<2, 2>(0, 0) << p1.real(), p1.imag(), -p1.imag(), p1.real();
  d.block<2, 2>(2, 2) << p2.real(), p2.imag(), -p2.imag(), p2.real();
  Eigen::Matrix4d t;
  t << 1.0, 0.3, -0.2, 0.5, 0.1, 1.2, 0.4, -0.3, -0.5, 0.2, 0.9, 0.1, 0.2, -0.4, 0.3, 1.1;
  return t * d * t.inverse();
}

}  // namespace

TEST_CASE("mode quantities of one eigenvalue") {
  const Mode m = mode_of({-0.6, 0.8}, "x");
  CHECK(m.wn_rad_s == doctest::Approx(1.0));
  CHECK(m.zeta == doctest::Approx(0.6));
  CHECK(m.period_s == doctest::Approx(2.0 * std::numbers::pi / 0.8));
  CHECK(m.time_to_half_s == doctest::Approx(std::log(2.0) / 0.6));
  const Mode unstable = mode_of({0.05, 0.0}, "spiral");
  CHECK(unstable.time_to_double_s == doctest::Approx(std::log(2.0) / 0.05));
  CHECK(unstable.zeta == doctest::Approx(-1.0));
}

TEST_CASE("a mode has only the quantities it can have") {
  // A real root does not oscillate: it has no period.
  const Mode decaying = mode_of({-0.5, 0.0}, "roll subsidence");
  CHECK(std::isnan(decaying.period_s));
  CHECK(decaying.time_constant_s == doctest::Approx(2.0));
  CHECK(std::isnan(decaying.time_to_double_s));
  // A divergent root never settles: it doubles, with no time constant or time to half.
  const Mode divergent = mode_of({0.1, 0.0}, "spiral");
  CHECK(std::isnan(divergent.period_s));
  CHECK(std::isnan(divergent.time_constant_s));
  CHECK(std::isnan(divergent.time_to_half_s));
  CHECK(divergent.time_to_double_s == doctest::Approx(std::log(2.0) / 0.1));
  // A divergent oscillation has a period and a time to double, and no time constant.
  const Mode growing = mode_of({0.2, 1.5}, "x");
  CHECK(growing.period_s == doctest::Approx(2.0 * std::numbers::pi / 1.5));
  CHECK(std::isnan(growing.time_constant_s));
  CHECK(growing.time_to_double_s == doctest::Approx(std::log(2.0) / 0.2));
  CHECK(growing.zeta < 0.0);
  // An undamped oscillation neither decays nor grows.
  const Mode neutral = mode_of({0.0, 2.0}, "x");
  CHECK(neutral.period_s == doctest::Approx(std::numbers::pi));
  CHECK(neutral.zeta == 0.0);
  CHECK(std::isnan(neutral.time_constant_s));
  CHECK(std::isnan(neutral.time_to_double_s));
  CHECK(std::isnan(neutral.time_to_half_s));
}

TEST_CASE("the faster longitudinal pair is the short period, the slower the phugoid") {
  const auto modes = longitudinal_modes(with_eigenvalues({-0.02, 0.15}, {-2.1, 3.4}));
  REQUIRE(modes.size() == 2);
  CHECK(modes[0].name == "short period");
  CHECK(modes[0].real == doctest::Approx(-2.1));
  CHECK(modes[0].imag == doctest::Approx(3.4));
  CHECK(modes[1].name == "phugoid");
  CHECK(modes[1].wn_rad_s == doctest::Approx(std::hypot(0.02, 0.15)));
}

TEST_CASE("Dutch roll, roll subsidence and an unstable spiral are told apart") {
  Eigen::Matrix4d d = Eigen::Matrix4d::Zero();
  d.block<2, 2>(0, 0) << -0.3, 2.0, -2.0, -0.3;  // Dutch roll
  d(2, 2) = -4.5;                                // roll subsidence
  d(3, 3) = 0.01;                                // divergent spiral
  Eigen::Matrix4d t;
  t << 1.0, 0.3, -0.2, 0.5, 0.1, 1.2, 0.4, -0.3, -0.5, 0.2, 0.9, 0.1, 0.2, -0.4, 0.3, 1.1;
  const auto modes = lateral_modes(t * d * t.inverse());
  REQUIRE(modes.size() == 3);
  CHECK(modes[0].name == "Dutch roll");
  CHECK(modes[0].zeta == doctest::Approx(0.3 / std::hypot(0.3, 2.0)));
  CHECK(modes[1].name == "roll subsidence");
  CHECK(modes[1].time_constant_s == doctest::Approx(1.0 / 4.5));
  CHECK(modes[2].name == "spiral");
  CHECK(modes[2].time_to_double_s == doctest::Approx(std::log(2.0) / 0.01));
}

TEST_CASE("a linear-derivative aircraft has the closed-form short period and phugoid") {
  // Longitudinal stability derivatives in the textbook form (Etkin & Reid, Nelson ch. 4),
  // states [u, w, q, theta], with Xw = Zq = Mu = Mw_dot = 0. Expanding det(sI - A) by hand:
  //   s^4 + (b - Xu) s^3 + (c - Xu b) s^2 - Xu c s + g Zu Mw,
  //   b = -(Zw + Mq), c = Zw Mq - U0 Mw.
  // A well-separated quartic factors as (s^2 + a3 s + a2)(s^2 + B s + a0/a2) with
  // B = (a1 a2 - a0 a3) / a2^2: the short period and the phugoid (Etkin & Reid 6.3).
  const double g = 9.80665, u0 = 50.0;
  const double xu = -0.02, zu = -2.0 * g / u0, zw = -2.0, mw = -0.05, mq = -2.5;
  Eigen::Matrix4d a;
  a << xu, 0.0, 0.0, -g,  //
      zu, zw, u0, 0.0,    //
      0.0, mw, mq, 0.0,   //
      0.0, 0.0, 1.0, 0.0;
  const double b = -(zw + mq), c = zw * mq - u0 * mw;
  const double a3 = b - xu, a2 = c - xu * b, a1 = -xu * c, a0 = g * zu * mw;
  const auto modes = longitudinal_modes(a);
  REQUIRE(modes.size() == 2);
  CHECK(modes[0].name == "short period");
  CHECK(modes[0].wn_rad_s == doctest::Approx(std::sqrt(a2)).epsilon(0.01));
  CHECK(modes[0].zeta == doctest::Approx(a3 / (2.0 * std::sqrt(a2))).epsilon(0.01).scale(0));
  const double ph_wn = std::sqrt(a0 / a2);
  CHECK(modes[1].name == "phugoid");
  CHECK(modes[1].wn_rad_s == doctest::Approx(ph_wn).epsilon(0.01).scale(0));
  CHECK(modes[1].zeta ==
        doctest::Approx((a1 * a2 - a0 * a3) / (a2 * a2) / (2.0 * ph_wn)).epsilon(0.05).scale(0));
}

TEST_CASE("central differences are exact for quadratics") {
  const auto f = [](const Eigen::VectorXd& x) {
    Eigen::VectorXd y(2);
    y << x[0] * x[0] + 3.0 * x[1], x[0] * x[1];
    return y;
  };
  Eigen::VectorXd x(2), h(2);
  x << 1.5, -2.0;
  h << 1e-3, 1e-2;
  const Eigen::MatrixXd j = central_difference_jacobian(f, x, h);
  CHECK(j(0, 0) == doctest::Approx(3.0).epsilon(1e-12));
  CHECK(j(0, 1) == doctest::Approx(3.0).epsilon(1e-12));
  CHECK(j(1, 0) == doctest::Approx(-2.0).epsilon(1e-12));
  CHECK(j(1, 1) == doctest::Approx(1.5).epsilon(1e-12));
}
