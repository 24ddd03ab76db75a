// Frequency-domain check of the whole cueing chain, in the spirit of the Objective Motion
// Cueing Test (ICAO 9625 ed. 4, Vol. 1, Appendix 2 to Attachment B): each input channel is
// driven by a sine of small amplitude A at w = 10^(k/5) rad/s, k = -5..6 (0.1 to 15.8
// rad/s); once settled, the platform's cue c(t) (cab specific force or cab body rate on the
// same axis) is fitted by least squares with c0 + G A sin(w t + phi), giving the gain G and
// the phase phi of cue against aircraft. Sinacori and Schroeder's fidelity measure is the
// pair (G, phi) at 1 rad/s. Units: rad/s, degrees of phase; G is dimensionless.
#pragma once

#include <array>
#include <vector>

#include "cueing/washout_params.hpp"

namespace aw::cueing {

enum class CueAxis { surge, sway, heave, roll, pitch, yaw };  // f_x, f_y, f_z, p, q, r

struct GainPhase {
  double w_radps = 0.0;
  double gain = 0.0;
  double phase_deg = 0.0;
};

struct AxisResponse {
  CueAxis axis = CueAxis::surge;
  std::vector<GainPhase> points;
  GainPhase at_1_radps;
};

// 0.100, 0.158, 0.251, ..., 10.0, 15.85 rad/s.
std::vector<double> omct_frequencies_radps();

// Gain and phase of the cue on `axis` for inputs of amplitude `amplitude` (m/s^2 or rad/s)
// at each frequency, plus at 1 rad/s.
AxisResponse cue_frequency_response(const WashoutParams& params, CueAxis axis, double amplitude,
                                    const std::vector<double>& frequencies_radps);

// All six axes at the OMCT frequencies, with amplitudes of 0.1 m/s^2 and 1 deg/s, small
// enough that no limiter acts on the sets in data/washout/.
std::array<AxisResponse, 6> omct_check(const WashoutParams& params);

}  // namespace aw::cueing
