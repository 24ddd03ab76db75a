// A discrete linear filter with MATLAB `filter` semantics (thesis 8.5.1):
//     a0 y[n] = b0 x[n] + b1 x[n-1] + ... + bN x[n-N] - a1 y[n-1] - ... - aM y[n-M]
// realised in direct form II transposed. Coefficients (parameters, normalised by a0 once)
// and filter memory (the delay line z and the last output) are separate value types;
// filter_step() is the one pure update. DigitalFilter bundles both for single filters.
// Units: whatever the input carries; the coefficients are dimensionless except for the
// integrators of cueing/integrator.hpp, whose b carries seconds.
#pragma once

#include <complex>
#include <vector>

namespace aw::cueing {

struct FilterCoefficients {
  std::vector<double> b;  // numerator, b0 first
  std::vector<double> a;  // denominator, a0 first (a0 != 0)
};

// Divides b and a by a0 and pads them to equal length. Throws std::invalid_argument when a
// or b is empty, a0 is zero or a coefficient is not finite.
FilterCoefficients normalised(FilterCoefficients coefficients);

// The delay line of one filter: z has order = size(a) - 1 elements.
struct FilterMemory {
  std::vector<double> z;
  double y = 0.0;  // the last output
};

// Memory of the right length for normalised coefficients, cleared.
FilterMemory make_memory(const FilterCoefficients& normalised_coefficients);

// One step of direct form II transposed; `c` must come from normalised().
double filter_step(const FilterCoefficients& c, FilterMemory& memory, double input);

// Sets the memory to the steady state of a constant input x: y = dc_gain x and
// z_i = sum_{k>i} (b_k x - a_k y). An integrator (sum(a) = 0) has no steady state for x != 0:
// its memory is set so that it holds `output_if_integrating` while x stays zero.
void set_steady_state(const FilterCoefficients& c, FilterMemory& memory, double x,
                      double output_if_integrating = 0.0);

// Gain at zero frequency, sum(b) / sum(a) (infinite for an integrator).
double dc_gain(const FilterCoefficients& c);

// H(e^{j w T}) at angular frequency w_radps for sample period T (thesis 4.1, z = e^{jwT}).
std::complex<double> frequency_response(const FilterCoefficients& c, double w_radps,
                                        double sample_period_s);

// True when every pole lies strictly inside the unit circle (a marginal integrator pole on
// the circle is not stable).
bool is_stable(const FilterCoefficients& c);

// The number of zeros of B(z) at z = 1 (DC), found by repeated deflation; a high-pass in
// front of an integrator needs one, in front of a double integrator two.
int zeros_at_dc(const FilterCoefficients& c);

class DigitalFilter {
 public:
  // Throws std::invalid_argument when a is empty, a0 is zero or a coefficient is not finite.
  explicit DigitalFilter(FilterCoefficients coefficients);

  // Feeds one input sample and returns the new output (MATLAB filter, one step).
  double next(double input) { return filter_step(c_, m_, input); }
  // The last output, without stepping.
  double value() const { return m_.y; }
  // Sets the memory so that a constant input `steady_input` gives a constant output from
  // now on (the DC-gain steady state). With steady_input = 0 it clears the memory.
  void reset(double steady_input = 0.0) { set_steady_state(c_, m_, steady_input); }
  // Gain at zero frequency, sum(b) / sum(a).
  double dc_gain() const { return cueing::dc_gain(c_); }

  const FilterCoefficients& coefficients() const { return c_; }

 private:
  FilterCoefficients c_;  // normalised, b and a of equal length
  FilterMemory m_;
};

}  // namespace aw::cueing
