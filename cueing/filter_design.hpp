// Filter design for the washout and the perception model.
//
// IIR: continuous-time prototypes H(s) discretised by the bilinear transform with
// pre-warping (Oppenheim & Schafer 7.1.2):
//     s = K (1 - z^-1) / (1 + z^-1),   K = w_p / tan(w_p T / 2)
// so that the digital response at the pre-warp frequency w_p equals the analogue one there.
// The prototypes of the classical washout (Reid & Nahon 1985, thesis Fig. 4.5):
//     high-pass 1st  s / (s + wn)                 low-pass 1st  wn / (s + wn)
//     high-pass 2nd  s^2 / (s^2 + 2 zeta wn s + wn^2)
//     low-pass 2nd   wn^2 / (s^2 + 2 zeta wn s + wn^2)
//     high-pass 3rd  s^2 / (s^2 + 2 zeta wn s + wn^2) * s / (s + wb)
// and Butterworth filters of any order (poles equally spaced on the circle of radius wc,
// |H(j wc)|^2 = 1/2, i.e. -3.01 dB). Each is returned as a cascade of first- and
// second-order sections. Frequencies in rad/s, sample rates in Hz.
//
// FIR (thesis 4.3): windowed-sinc of order M (M + 1 taps, Hamming window, as MATLAB fir1):
//     low-pass   h[n] = 2 fc sinc(2 fc (n - M/2)) w[n]               scaled to DC gain 1
//     high-pass  h[n] = sinc(n - M/2) w[n] / sum - low-pass[n]       DC gain exactly 0
// with fc the cut-off in cycles per sample. For odd M the symmetric high-pass has a second
// zero at DC and one at the Nyquist frequency (a linear-phase type II filter).
#pragma once

#include <array>

#include "cueing/filter_cascade.hpp"

namespace aw::cueing {

enum class FilterBand { low_pass, high_pass };

// A continuous-time section (num[0] s^2 + num[1] s + num[2]) / (den[0] s^2 + den[1] s + den[2]).
// A first-order section has num[0] = den[0] = 0.
struct AnalogSection {
  std::array<double, 3> num{};
  std::array<double, 3> den{};
};

// Bilinear transform of one section. prewarp_radps = 0 uses K = 2 / T (no pre-warping).
// Throws std::invalid_argument when the pre-warp frequency is not below Nyquist.
FilterCoefficients bilinear(const AnalogSection& section, double sample_rate_hz,
                            double prewarp_radps);

// The washout prototypes above, order 1, 2 or 3 (omega_b_radps only for order 3, zeta only
// for orders 2 and 3). Throws std::invalid_argument for a bad order or a non-positive
// frequency or damping.
FilterCascade washout_filter(FilterBand band, int order, double omega_n_radps, double zeta,
                             double omega_b_radps, double sample_rate_hz);

// A Butterworth low- or high-pass of the given order and cut-off.
FilterCascade butterworth(FilterBand band, int order, double cutoff_radps, double sample_rate_hz);

// The windowed-sinc FIR above. Throws std::invalid_argument unless 0 < cutoff < fs/2.
FilterCoefficients fir_windowed_sinc(FilterBand band, int order, double cutoff_hz,
                                     double sample_rate_hz);

}  // namespace aw::cueing
