// A discrete linear filter with MATLAB `filter` semantics (thesis 8.5.1):
//     a0 y[n] = b0 x[n] + b1 x[n-1] + ... + bN x[n-N] - a1 y[n-1] - ... - aM y[n-M]
// realised in direct form II transposed. The coefficients are normalised by a0 when the
// filter is built. Filter memory (the state z) is separate from the coefficients.
#pragma once

#include <vector>

namespace aw::cueing {

struct FilterCoefficients {
  std::vector<double> b;  // numerator, b0 first
  std::vector<double> a;  // denominator, a0 first (a0 != 0)
};

class DigitalFilter {
 public:
  // Throws std::invalid_argument when a is empty, a0 is zero or a coefficient is not finite.
  explicit DigitalFilter(FilterCoefficients coefficients);

  // Feeds one input sample and returns the new output (MATLAB filter, one step).
  double next(double input);
  // The last output, without stepping.
  double value() const { return y_; }
  // Sets the memory so that a constant input `steady_input` gives a constant output from
  // now on (the DC-gain steady state). With steady_input = 0 it clears the memory.
  void reset(double steady_input = 0.0);
  // Gain at zero frequency, sum(b) / sum(a).
  double dc_gain() const;

  const FilterCoefficients& coefficients() const { return c_; }

 private:
  FilterCoefficients c_;   // normalised, b and a of equal length
  std::vector<double> z_;  // delay line, length order
  double y_ = 0.0;
};

}  // namespace aw::cueing
