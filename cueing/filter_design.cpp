#include "cueing/filter_design.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace aw::cueing {

namespace {

constexpr double pi = std::numbers::pi;

void require_rate(double sample_rate_hz) {
  if (!(std::isfinite(sample_rate_hz) && sample_rate_hz > 0.0)) {
    throw std::invalid_argument("sample rate must be positive");
  }
}

double sinc(double x) {
  return x == 0.0 ? 1.0 : std::sin(pi * x) / (pi * x);
}

}  // namespace

FilterCoefficients bilinear(const AnalogSection& s, double sample_rate_hz, double prewarp_radps) {
  require_rate(sample_rate_hz);
  const double t = 1.0 / sample_rate_hz;
  double k = 2.0 / t;
  if (prewarp_radps > 0.0) {
    if (!(prewarp_radps * t / 2.0 < pi / 2.0)) {
      throw std::invalid_argument("pre-warp frequency " + std::to_string(prewarp_radps) +
                                  " rad/s is not below the Nyquist frequency");
    }
    k = prewarp_radps / std::tan(prewarp_radps * t / 2.0);
  }
  const auto map = [k](const std::array<double, 3>& p) {
    // p0 s^2 + p1 s + p2 with s = K (1 - q) / (1 + q), multiplied by (1 + q)^2.
    const double k2 = k * k;
    return std::vector<double>{p[0] * k2 + p[1] * k + p[2], 2.0 * (p[2] - p[0] * k2),
                               p[0] * k2 - p[1] * k + p[2]};
  };
  FilterCoefficients c{map(s.num), map(s.den)};
  if (s.num[0] == 0.0 && s.den[0] == 0.0) {
    // First order: multiply by (1 + q) only.
    const auto map1 = [k](const std::array<double, 3>& p) {
      return std::vector<double>{p[1] * k + p[2], p[2] - p[1] * k};
    };
    c = {map1(s.num), map1(s.den)};
  }
  return normalised(std::move(c));
}

FilterCascade washout_filter(FilterBand band, int order, double wn, double zeta, double wb,
                             double fs) {
  if (!(wn > 0.0 && std::isfinite(wn))) throw std::invalid_argument("omega_n must be positive");
  if (order >= 2 && !(zeta > 0.0 && std::isfinite(zeta))) {
    throw std::invalid_argument("zeta must be positive");
  }
  if (order == 3 && !(wb > 0.0 && std::isfinite(wb))) {
    throw std::invalid_argument("omega_b must be positive");
  }
  const bool hp = band == FilterBand::high_pass;
  const AnalogSection first{{0.0, hp ? 1.0 : 0.0, hp ? 0.0 : wn}, {0.0, 1.0, wn}};
  const AnalogSection second{{hp ? 1.0 : 0.0, 0.0, hp ? 0.0 : wn * wn},
                             {1.0, 2.0 * zeta * wn, wn * wn}};
  const AnalogSection extra{{0.0, hp ? 1.0 : 0.0, hp ? 0.0 : wb}, {0.0, 1.0, wb}};
  switch (order) {
    case 1: return FilterCascade{{bilinear(first, fs, wn)}};
    case 2: return FilterCascade{{bilinear(second, fs, wn)}};
    case 3: return FilterCascade{{bilinear(second, fs, wn), bilinear(extra, fs, wb)}};
    default: throw std::invalid_argument("washout filter order must be 1, 2 or 3");
  }
}

FilterCascade butterworth(FilterBand band, int order, double wc, double fs) {
  if (order < 1 || order > 12) throw std::invalid_argument("Butterworth order must be 1..12");
  if (!(wc > 0.0 && std::isfinite(wc))) throw std::invalid_argument("cut-off must be positive");
  const bool hp = band == FilterBand::high_pass;
  FilterCascade out;
  // Conjugate pole pairs at angles pi/2 + (2k+1) pi / (2n): s^2 + 2 sin(...) wc s + wc^2.
  for (int k = 0; k < order / 2; ++k) {
    const double zeta = std::sin((2.0 * k + 1.0) * pi / (2.0 * order));
    const AnalogSection s{{hp ? 1.0 : 0.0, 0.0, hp ? 0.0 : wc * wc},
                          {1.0, 2.0 * zeta * wc, wc * wc}};
    out.stages.push_back(bilinear(s, fs, wc));
  }
  if (order % 2 == 1) {
    const AnalogSection s{{0.0, hp ? 1.0 : 0.0, hp ? 0.0 : wc}, {0.0, 1.0, wc}};
    out.stages.push_back(bilinear(s, fs, wc));
  }
  return out;
}

FilterCoefficients fir_windowed_sinc(FilterBand band, int order, double cutoff_hz, double fs) {
  require_rate(fs);
  if (order < 1 || order > 512) throw std::invalid_argument("FIR order must be 1..512");
  if (!(cutoff_hz > 0.0 && cutoff_hz < fs / 2.0)) {
    throw std::invalid_argument("FIR cut-off must lie between 0 and half the sample rate");
  }
  const double fc = cutoff_hz / fs;
  const double centre = order / 2.0;
  const auto taps = static_cast<std::size_t>(order) + 1;
  std::vector<double> low(taps), all(taps);
  double sum_low = 0.0, sum_all = 0.0;
  for (std::size_t n = 0; n < taps; ++n) {
    const double x = static_cast<double>(n) - centre;
    const double w = 0.54 - 0.46 * std::cos(2.0 * pi * static_cast<double>(n) / order);
    low[n] = 2.0 * fc * sinc(2.0 * fc * x) * w;
    all[n] = sinc(x) * w;
    sum_low += low[n];
    sum_all += all[n];
  }
  std::vector<double> h(taps);
  for (std::size_t n = 0; n < taps; ++n) {
    h[n] = band == FilterBand::low_pass ? low[n] / sum_low : all[n] / sum_all - low[n] / sum_low;
  }
  return normalised({h, {1.0}});
}

}  // namespace aw::cueing
