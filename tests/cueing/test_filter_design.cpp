#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <numbers>
#include <vector>

#include "cueing/filter_design.hpp"

using namespace aw::cueing;
using cplx = std::complex<double>;
constexpr double pi = std::numbers::pi;

namespace {

double db(double gain) {
  return 20.0 * std::log10(gain);
}

// The analogue prototypes, written out here from their textbook formulas.
cplx hp1(cplx s, double wn) {
  return s / (s + wn);
}
cplx lp1(cplx s, double wn) {
  return wn / (s + wn);
}
cplx hp2(cplx s, double wn, double z) {
  return s * s / (s * s + 2.0 * z * wn * s + wn * wn);
}
cplx lp2(cplx s, double wn, double z) {
  return wn * wn / (s * s + 2.0 * z * wn * s + wn * wn);
}
cplx hp3(cplx s, double wn, double z, double wb) {
  return hp2(s, wn, z) * s / (s + wb);
}

// Compares the digital cascade with the analogue response from 0.01 rad/s up to one tenth
// of the sample rate. Where the analogue gain is at least -3 dB (or, for a high-pass, at
// all frequencies) the gain must agree within 0.1 dB and the phase within 1 degree; in a
// low-pass stop band, the complex error relative to the unit pass-band gain must stay
// within 0.1 dB of it (the frequency warping of any discretisation shifts a steep stop-band
// slope by a few per cent near fs/10).
void check_matches(const FilterCascade& f, const std::function<cplx(cplx)>& analog, double fs,
                   bool stop_band_relative) {
  const double t = 1.0 / fs;
  const double w_max = 2.0 * pi * fs / 10.0;
  for (double w = 0.01; w <= w_max; w *= 1.05) {
    const cplx hd = frequency_response(f, w, t);
    const cplx ha = analog(cplx(0.0, w));
    CAPTURE(w);
    CAPTURE(fs);
    if (stop_band_relative && std::abs(ha) < std::sqrt(0.5)) {
      CHECK(std::abs(hd - ha) < std::pow(10.0, 0.1 / 20.0) - 1.0);
      continue;
    }
    if (std::abs(ha) < 1e-6) continue;  // gain too small for a meaningful dB figure
    CHECK(std::abs(db(std::abs(hd)) - db(std::abs(ha))) < 0.1);
    CHECK(std::abs(std::arg(hd / ha)) * 180.0 / pi < 1.0);
  }
}

}  // namespace

TEST_CASE("bilinear high-pass filters of order 1..3 match their analogue response below fs/10") {
  for (double fs : {40.0, 100.0, 500.0}) {
    // Table 4.1 break frequencies in rad/s: 2.5 (x), 4.0 (y, z), 1.0 (rotational).
    for (double wn : {1.0, 2.5, 4.0}) {
      check_matches(
          washout_filter(FilterBand::high_pass, 1, wn, 0, 0, fs),
          [&](cplx s) { return hp1(s, wn); }, fs, false);
      check_matches(
          washout_filter(FilterBand::high_pass, 2, wn, 1.0, 0, fs),
          [&](cplx s) { return hp2(s, wn, 1.0); }, fs, false);
      check_matches(
          washout_filter(FilterBand::high_pass, 2, wn, 0.7, 0, fs),
          [&](cplx s) { return hp2(s, wn, 0.7); }, fs, false);
      check_matches(
          washout_filter(FilterBand::high_pass, 3, wn, 1.0, 0.3, fs),
          [&](cplx s) { return hp3(s, wn, 1.0, 0.3); }, fs, false);
    }
  }
}

TEST_CASE("bilinear low-pass filters match their analogue response below fs/10") {
  for (double fs : {40.0, 100.0, 500.0}) {
    for (double wn : {5.0, 8.0}) {  // Table 4.1 tilt low-pass, rad/s
      check_matches(
          washout_filter(FilterBand::low_pass, 1, wn, 0, 0, fs), [&](cplx s) { return lp1(s, wn); },
          fs, true);
      check_matches(
          washout_filter(FilterBand::low_pass, 2, wn, 1.0, 0, fs),
          [&](cplx s) { return lp2(s, wn, 1.0); }, fs, true);
    }
  }
}

TEST_CASE("Butterworth filters match the analogue product over their poles below fs/10") {
  // H_LP(s) = prod wc / (s - p_k), H_HP(s) = prod s / (s - p_k), with the poles
  // p_k = wc exp(j pi (2k + n + 1) / (2n)), k = 0..n-1, on the left half of the circle.
  for (int n = 1; n <= 5; ++n) {
    for (double fs : {40.0, 100.0}) {
      const double wc = 2.0;
      const auto analog = [n, wc](cplx s, bool high) {
        cplx h = 1.0;
        for (int k = 0; k < n; ++k) {
          const cplx pole = std::polar(wc, pi * (2.0 * k + n + 1.0) / (2.0 * n));
          h *= (high ? s : cplx(wc)) / (s - pole);
        }
        return h;
      };
      CAPTURE(n);
      check_matches(
          butterworth(FilterBand::low_pass, n, wc, fs), [&](cplx s) { return analog(s, false); },
          fs, true);
      check_matches(
          butterworth(FilterBand::high_pass, n, wc, fs), [&](cplx s) { return analog(s, true); },
          fs, false);
    }
  }
}

TEST_CASE("pre-warping makes the digital response exact at the natural frequency") {
  // HP2 at s = j wn: (j wn)^2 / (-wn^2 + 2 j zeta wn^2 + wn^2) = j / (2 zeta): gain 1/(2 zeta).
  const double wn = 4.0, zeta = 0.7, fs = 40.0;
  const cplx h =
      frequency_response(washout_filter(FilterBand::high_pass, 2, wn, zeta, 0, fs), wn, 1.0 / fs);
  CHECK(std::abs(h) == doctest::Approx(1.0 / (2.0 * zeta)).epsilon(1e-12));
  CHECK(std::arg(h) == doctest::Approx(pi / 2).epsilon(1e-12));
}

TEST_CASE("Butterworth filters are -3.01 dB at their cut-off and maximally flat") {
  for (int order = 1; order <= 6; ++order) {
    for (FilterBand band : {FilterBand::low_pass, FilterBand::high_pass}) {
      const double wc = 3.0, fs = 60.0;
      const FilterCascade f = butterworth(band, order, wc, fs);
      CAPTURE(order);
      CHECK(db(std::abs(frequency_response(f, wc, 1.0 / fs))) ==
            doctest::Approx(-3.0103).epsilon(1e-4));
      CHECK(is_stable(f));
      // |H|^2 = 1 / (1 + (w/wc)^(2n)) in the low-pass pass band (analogue formula), through
      // the bilinear map pre-warped at wc: the analogue frequency of w is
      // wc tan(w T/2) / tan(wc T/2).
      if (band == FilterBand::low_pass) {
        const double w = 0.5, t = 1.0 / fs;
        const double ratio = std::tan(w * t / 2.0) / std::tan(wc * t / 2.0);
        const double expected = 1.0 / std::sqrt(1.0 + std::pow(ratio, 2.0 * order));
        const double gain = std::abs(frequency_response(f, w, t));
        CHECK(gain == doctest::Approx(expected).epsilon(1e-12).scale(0));
        // What flatness is about: the droop 1 - |H|, from 1.4e-2 (order 1) to 2.3e-10 (6).
        CHECK(1.0 - gain == doctest::Approx(1.0 - expected).epsilon(1e-3).scale(0));
      } else {
        CHECK(zeros_at_dc(f) == order);
      }
    }
  }
}

TEST_CASE("high-pass filters block DC with as many zeros as their order") {
  for (int order = 1; order <= 3; ++order) {
    const FilterCascade f = washout_filter(FilterBand::high_pass, order, 2.5, 1.0, 0.5, 40.0);
    CHECK(zeros_at_dc(f) == order);
    CHECK(std::abs(dc_gain(f)) < 1e-12);
    const FilterCascade lp = washout_filter(FilterBand::low_pass, order, 2.5, 1.0, 0.5, 40.0);
    CHECK(dc_gain(lp) == doctest::Approx(1.0).epsilon(1e-12));
  }
}

TEST_CASE("the windowed-sinc FIR of thesis 4.3: 9th order at 40 Hz") {
  const double fs = 40.0;
  const FilterCoefficients lp = fir_windowed_sinc(FilterBand::low_pass, 9, 5.0, fs);
  const FilterCoefficients hp = fir_windowed_sinc(FilterBand::high_pass, 9, 2.5, fs);
  CHECK(lp.b.size() == 10);
  CHECK(lp.a.size() == 10);  // padded, all a_k = 0 for k > 0
  // FIR: impulse response lasts N + 1 = 10 samples (thesis 4.1.1) and is symmetric.
  for (std::size_t n = 0; n < 10; ++n) CHECK(lp.b[n] == doctest::Approx(lp.b[9 - n]));
  CHECK(dc_gain(lp) == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(std::abs(dc_gain(hp)) < 1e-12);
  // Symmetric with zero DC gain: a double zero at DC, so a double integrator after it
  // settles; odd order: a zero at Nyquist as well.
  CHECK(zeros_at_dc(hp) == 2);
  CHECK(std::abs(frequency_response(hp, pi * fs, 1.0 / fs)) < 1e-9);
  // Linear phase: the group delay is M/2 samples, phase = -w M T / 2 in the pass band.
  const double w = 2.0 * pi * 1.0;
  CHECK(std::arg(frequency_response(lp, w, 1.0 / fs)) ==
        doctest::Approx(-w * 4.5 / fs).epsilon(1e-9));
  // Even order: the classic spectral inversion, a unit pulse minus the low-pass.
  const FilterCoefficients hp8 = fir_windowed_sinc(FilterBand::high_pass, 8, 4.0, fs);
  const FilterCoefficients lp8 = fir_windowed_sinc(FilterBand::low_pass, 8, 4.0, fs);
  CHECK(hp8.b[4] == doctest::Approx(1.0 - lp8.b[4]));
  CHECK(hp8.b[0] == doctest::Approx(-lp8.b[0]));
}

TEST_CASE("designs outside their range are rejected") {
  CHECK_THROWS(washout_filter(FilterBand::high_pass, 4, 1.0, 1.0, 1.0, 40.0));
  CHECK_THROWS(washout_filter(FilterBand::high_pass, 2, -1.0, 1.0, 0, 40.0));
  CHECK_THROWS(washout_filter(FilterBand::high_pass, 2, 1.0, 0.0, 0, 40.0));
  CHECK_THROWS(washout_filter(FilterBand::high_pass, 2, 200.0, 1.0, 0, 40.0));  // > Nyquist
  CHECK_THROWS(fir_windowed_sinc(FilterBand::low_pass, 9, 25.0, 40.0));
  CHECK_THROWS(butterworth(FilterBand::low_pass, 0, 1.0, 40.0));
}
