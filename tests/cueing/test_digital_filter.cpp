#include <doctest/doctest.h>

#include <cmath>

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
