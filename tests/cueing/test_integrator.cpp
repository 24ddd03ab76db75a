#include <doctest/doctest.h>

#include <cmath>

#include "cueing/digital_filter.hpp"
#include "cueing/integrator.hpp"

using aw::cueing::DigitalFilter;
using aw::cueing::integrator;
using aw::cueing::IntegratorKind;

TEST_CASE("the rectangular integrator of thesis 4.1.3 is the running sum times T") {
  const double t = 0.025;
  DigitalFilter f(integrator(IntegratorKind::rectangular, t));
  double sum = 0.0;
  for (int n = 1; n <= 40; ++n) {
    const double x = std::sin(0.3 * n);
    sum += x;
    CHECK(f.next(x) == doctest::Approx(t * sum).epsilon(1e-12));
  }
}

TEST_CASE("the trapezoidal integrator is exact for a ramp: integral of t is t^2 / 2") {
  const double t = 0.01;
  DigitalFilter f(integrator(IntegratorKind::trapezoidal, t));
  f.next(0.0);  // x(0) = 0
  for (int n = 1; n <= 500; ++n) {
    const double time = n * t;
    CHECK(f.next(time) == doctest::Approx(time * time / 2).epsilon(1e-10));
  }
}

TEST_CASE("integrating a constant twice gives the parabola a t^2 / 2") {
  const double t = 1.0 / 60.0, a = 2.0;
  DigitalFilter v(integrator(IntegratorKind::trapezoidal, t));
  DigitalFilter p(integrator(IntegratorKind::trapezoidal, t));
  // The input steps to a at t = 0 and the velocity starts at 0: feed the mean of the step.
  p.next(v.next(0.0));
  double pos = 0.0;
  for (int n = 1; n <= 120; ++n) pos = p.next(v.next(a));
  const double time = 120 * t;
  // The trapezoid sees the step as a ramp over the first period (from 0 to a): closed form
  // p[n] = a t_n^2 / 2 - a T t_n / 2 + a T^2 / 4.
  CHECK(pos ==
        doctest::Approx(a * time * time / 2 - a * t * time / 2 + a * t * t / 4).epsilon(1e-10));
}

TEST_CASE("a bad sample period is rejected") {
  CHECK_THROWS(integrator(IntegratorKind::rectangular, 0.0));
  CHECK_THROWS(integrator(IntegratorKind::trapezoidal, NAN));
}
