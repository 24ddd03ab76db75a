// Digital integrators as filters over samples T seconds apart (units: output = input * s).
//   rectangular (thesis 4.1.3, the running sum of Fig. 4.3 scaled by T):
//       y[n] = y[n-1] + T x[n]                 b = {T},        a = {1, -1}
//   trapezoidal (the bilinear transform of 1/s, exact for piecewise-linear input):
//       y[n] = y[n-1] + T/2 (x[n] + x[n-1])    b = {T/2, T/2}, a = {1, -1}
#pragma once

#include "cueing/digital_filter.hpp"

namespace aw::cueing {

enum class IntegratorKind { rectangular, trapezoidal };

// Throws std::invalid_argument unless sample_period_s is positive and finite.
FilterCoefficients integrator(IntegratorKind kind, double sample_period_s);

}  // namespace aw::cueing
