#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "common/units.hpp"
#include "cueing/frequency_check.hpp"
#include "washout_fixtures.hpp"

using namespace aw::cueing;
using aw::cueing::test::washout_params;
using aw::cueing::test::washout_yaml;
using cplx = std::complex<double>;
constexpr double pi = std::numbers::pi;

TEST_CASE("OMCT frequencies run from 0.1 to 15.8 rad/s in fifths of a decade") {
  const std::vector<double> w = omct_frequencies_radps();
  REQUIRE(w.size() == 12);
  CHECK(w.front() == doctest::Approx(0.1));
  CHECK(w[5] == doctest::Approx(1.0));
  CHECK(w.back() == doctest::Approx(15.849).epsilon(1e-4));
}

TEST_CASE("the roll cue follows the analytic high-pass: gain 1/2 and +90 deg at 1 rad/s") {
  // Rotational channel HP2 (wn = 1, zeta = 1), unit scale. The cab's rate is the change of
  // the trapezoid-integrated angle per frame: (1 + z^-1) / 2 = cos(wT/2) e^{-j wT/2}.
  const double fs = 40.0, t = 1.0 / fs;
  const WashoutParams p = washout_params(washout_yaml(3), fs);
  const AxisResponse r =
      cue_frequency_response(p, CueAxis::roll, 1.0 * aw::units::deg, omct_frequencies_radps());
  for (const GainPhase& g : r.points) {
    const cplx s(0.0, g.w_radps);
    const cplx expected = s * s / (s * s + 2.0 * s + 1.0) * std::cos(g.w_radps * t / 2) *
                          std::polar(1.0, -g.w_radps * t / 2);
    CAPTURE(g.w_radps);
    CHECK(std::abs(20 * std::log10(g.gain / std::abs(expected))) < 0.1);
    CHECK(std::abs(g.phase_deg - std::arg(expected) * 180 / pi) < 0.5);
  }
  CHECK(r.at_1_radps.gain == doctest::Approx(0.5 * std::cos(t / 2)).epsilon(1e-3));
  CHECK(r.at_1_radps.phase_deg == doctest::Approx(90.0 - t / 2 * 180 / pi).epsilon(1e-3));
}

TEST_CASE("at low frequency the surge cue is the tilt coordination's: gain 1, small lag") {
  const WashoutParams p = washout_params(washout_yaml(3));
  const AxisResponse r = cue_frequency_response(p, CueAxis::surge, 0.1, {0.1, 10.0});
  // 0.1 rad/s: LP2 (wn 5) gives 1 and -2.3 deg; the high-pass adds nearly nothing.
  CHECK(r.points[0].gain == doctest::Approx(1.0).epsilon(0.01));
  CHECK(std::abs(r.points[0].phase_deg - (-2.3)) < 0.5);
  // 10 rad/s: the translational high-pass carries the cue (HP3 near unit gain).
  CHECK(r.points[1].gain > 0.7);
}
