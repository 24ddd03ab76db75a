#include <doctest/doctest.h>

#include <cmath>
#include <complex>

#include "cueing/digital_filter.hpp"

using aw::cueing::DigitalFilter;

TEST_CASE("a first-order recursive filter has the closed-form step response") {
  // y[n] = k y[n-1] + (1 - k) x[n]: the step response is 1 - k^(n+1).
  const double k = 0.9;
  DigitalFilter f({{1.0 - k}, {1.0, -k}});
  for (int n = 0; n < 50; ++n) {
    CHECK(f.next(1.0) == doctest::Approx(1.0 - std::pow(k, n + 1)).epsilon(1e-12));
  }
  CHECK(f.value() == doctest::Approx(1.0 - std::pow(k, 50)));
}

TEST_CASE("coefficients are normalised by a0 and FIR filters end after N+1 samples") {
  DigitalFilter fir({{2.0, 4.0, 2.0}, {2.0}});  // (1 + 2 z^-1 + z^-2)
  CHECK(fir.next(1.0) == 1.0);
  CHECK(fir.next(0.0) == 2.0);
  CHECK(fir.next(0.0) == 1.0);
  CHECK(fir.next(0.0) == 0.0);
}

TEST_CASE("reset(steady input) starts in the steady state") {
  DigitalFilter f({{0.2, 0.1}, {1.0, -0.7}});
  f.reset(3.0);
  const double steady = f.dc_gain() * 3.0;
  CHECK(f.dc_gain() == doctest::Approx(1.0));
  for (int n = 0; n < 5; ++n) CHECK(f.next(3.0) == doctest::Approx(steady).epsilon(1e-14));
}

TEST_CASE("bad coefficients are rejected") {
  CHECK_THROWS(DigitalFilter({{1.0}, {0.0, 1.0}}));
  CHECK_THROWS(DigitalFilter({{NAN}, {1.0}}));
  CHECK_THROWS(DigitalFilter({{1.0}, {}}));
}

TEST_CASE("the frequency response of a two-tap average is cos(wT/2) with phase -wT/2") {
  // H(z) = (1 + z^-1) / 2: |H| = |cos(wT/2)|, arg H = -wT/2 (a half-sample delay).
  const aw::cueing::FilterCoefficients c = aw::cueing::normalised({{0.5, 0.5}, {1.0}});
  const double t = 0.01;
  for (double w : {1.0, 30.0, 150.0}) {
    const std::complex<double> h = aw::cueing::frequency_response(c, w, t);
    CHECK(std::abs(h) == doctest::Approx(std::cos(w * t / 2)).epsilon(1e-12));
    CHECK(std::arg(h) == doctest::Approx(-w * t / 2).epsilon(1e-12));
  }
}

TEST_CASE("stability: poles inside the unit circle are stable, on or outside are not") {
  using aw::cueing::is_stable;
  using aw::cueing::normalised;
  CHECK(is_stable(normalised({{1.0}, {1.0, -0.99}})));
  CHECK_FALSE(is_stable(normalised({{1.0}, {1.0, -1.0}})));       // integrator, pole at 1
  CHECK_FALSE(is_stable(normalised({{1.0}, {1.0, 0.0, 1.01}})));  // |p|^2 = 1.01
  CHECK(is_stable(normalised({{1.0}, {1.0, -1.6, 0.64}})));       // double pole at 0.8
  // Third order (companion matrix): poles 0.5, 0.9, 1.1 multiplied out.
  CHECK_FALSE(is_stable(normalised({{1.0}, {1.0, -2.5, 1.99, -0.495}})));
  // Poles 0.5, 0.9, -0.95.
  CHECK(is_stable(normalised({{1.0}, {1.0, -0.45, -0.88, 0.4275}})));
}

TEST_CASE("zeros at DC are counted by deflation") {
  using aw::cueing::normalised;
  using aw::cueing::zeros_at_dc;
  CHECK(zeros_at_dc(normalised({{1.0, -1.0}, {1.0}})) == 1);
  CHECK(zeros_at_dc(normalised({{1.0, -2.0, 1.0}, {1.0}})) == 2);
  CHECK(zeros_at_dc(normalised({{1.0, -3.0, 3.0, -1.0}, {1.0}})) == 3);
  CHECK(zeros_at_dc(normalised({{1.0, 1.0}, {1.0}})) == 0);
}

TEST_CASE("steady-state reset of an integrator holds the requested output") {
  DigitalFilter f({{0.1}, {1.0, -1.0}});
  CHECK(std::isinf(f.dc_gain()));
  aw::cueing::FilterMemory m = aw::cueing::make_memory(f.coefficients());
  aw::cueing::set_steady_state(f.coefficients(), m, 5.0, 2.0);
  CHECK(m.y == 2.0);
  CHECK(aw::cueing::filter_step(f.coefficients(), m, 0.0) == doctest::Approx(2.0));
  CHECK(aw::cueing::filter_step(f.coefficients(), m, 1.0) == doctest::Approx(2.1));
}
