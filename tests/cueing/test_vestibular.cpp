#include <doctest/doctest.h>

#include <cmath>
#include <complex>

#include "cueing/vestibular.hpp"

using namespace aw::cueing;

TEST_CASE("the canal model's step response is (l e^-lt - a e^-at) / (l - a)") {
  // H = (ta s / (ta s + 1)) (tl s / (tl s + 1)); a constant rate step w0 gives
  // w0 (l e^{-l t} - a e^{-a t}) / (l - a) with a = 1/ta, l = 1/tl: the sensation of a
  // sustained rotation fades with the 5.7 s time constant and overshoots (adaptation).
  const PerceptionParams p;
  const double fs = 100.0;
  const VestibularModel m = make_vestibular_model(p, fs);
  VestibularMemory mem = make_vestibular_memory(m, Eigen::Vector3d(0, 0, -9.81));
  const double a = 1.0 / p.canal_adaptation_time_constant_s, l = 1.0 / p.canal_long_time_constant_s;
  const double w0 = 0.2;
  double min_seen = 0.0;
  for (int n = 1; n <= 60 * 100; ++n) {
    const Perceived out = perceive(m, mem, Eigen::Vector3d(0, 0, -9.81), Eigen::Vector3d(w0, 0, 0));
    const double t = (n - 0.5) / fs;  // the trapezoid sees the step at the half sample
    min_seen = std::min(min_seen, out.omega_radps.x());
    if (n % 500 == 0) {
      const double expected = w0 * (l * std::exp(-l * t) - a * std::exp(-a * t)) / (l - a);
      CAPTURE(t);
      CHECK(out.omega_radps.x() == doctest::Approx(expected).epsilon(0.002).scale(w0));
    }
  }
  CHECK(min_seen < 0.0);  // the after-sensation of the opposite sign
}

TEST_CASE("the otolith model has the Young-Meiry gains: 0.4 at DC, about 1 mid-band") {
  const PerceptionParams p;
  const VestibularModel m = make_vestibular_model(p, 200.0);
  CHECK(dc_gain(m.otolith) == doctest::Approx(0.4).epsilon(1e-9));
  // Young & Meiry: 1.5 (s + 0.076) / ((s + 0.19)(s + 1.5)), evaluated at 0.8 rad/s.
  const std::complex<double> s(0.0, 0.8);
  const std::complex<double> ym = 1.5 * (s + 1.0 / 13.2) / ((s + 1.0 / 5.33) * (s + 1.0 / 0.66));
  const std::complex<double> h = frequency_response(m.otolith, 0.8, 1.0 / 200.0);
  CHECK(std::abs(h) == doctest::Approx(std::abs(ym)).epsilon(2e-3).scale(0));
  CHECK(std::arg(h) == doctest::Approx(std::arg(ym)).epsilon(2e-3).scale(0));
}

TEST_CASE("a head at rest perceives no rotation and a constant specific force") {
  const VestibularModel m = make_vestibular_model(PerceptionParams{}, 40.0);
  const Eigen::Vector3d f(0.0, 0.0, -9.80665);
  VestibularMemory mem = make_vestibular_memory(m, f);
  for (int n = 0; n < 100; ++n) {
    const Perceived out = perceive(m, mem, f, Eigen::Vector3d::Zero());
    CHECK(out.omega_radps.norm() == 0.0);
    CHECK(out.f_mps2.z() == doctest::Approx(0.4 * f.z()).epsilon(1e-12));
  }
}
