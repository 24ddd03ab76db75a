#include <doctest/doctest.h>

#include <cmath>
#include <complex>

#include "cueing/filter_cascade.hpp"

using namespace aw::cueing;

TEST_CASE("a cascade equals its multiplied-out transfer function sample by sample") {
  const FilterCascade cascade =
      make_cascade({{{0.2, 0.3}, {1.0, -0.5}}, {{1.0, -2.0, 1.0}, {1.0, -1.2, 0.5}}});
  DigitalFilter direct(combined(cascade));
  CascadeMemory m = make_memory(cascade);
  for (int n = 0; n < 200; ++n) {
    const double x = std::sin(0.05 * n) + (n % 7 == 0 ? 1.0 : 0.0);
    CHECK(cascade_step(cascade, m, x) == doctest::Approx(direct.next(x)).epsilon(1e-10));
  }
  // Response, DC gain, zeros and stability compose as products and sums.
  const double t = 0.02;
  const std::complex<double> h = frequency_response(cascade, 3.0, t);
  const std::complex<double> h1 = frequency_response(direct.coefficients(), 3.0, t);
  CHECK(std::abs(h - h1) < 1e-12);
  CHECK(dc_gain(cascade) == doctest::Approx(0.0));
  CHECK(zeros_at_dc(cascade) == 2);
  CHECK(is_stable(cascade));
  CHECK_FALSE(is_stable(in_series(cascade, make_cascade({{{1.0}, {1.0, -1.0}}}))));
}

TEST_CASE("a cascade reset to a steady input stays there") {
  const FilterCascade cascade =
      make_cascade({{{0.1, 0.1}, {1.0, -0.8}}, {{0.05, 0.1, 0.05}, {1.0, -1.1, 0.3}}});
  CascadeMemory m = make_memory(cascade);
  set_steady_state(cascade, m, -4.0);
  const double steady = -4.0 * dc_gain(cascade);
  for (int n = 0; n < 20; ++n) {
    CHECK(cascade_step(cascade, m, -4.0) == doctest::Approx(steady).epsilon(1e-13));
  }
}
