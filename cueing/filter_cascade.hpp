// A cascade of filters in series, H(z) = H_1(z) H_2(z) ... H_K(z): second-order sections
// (biquads) for IIR designs, so that no high-order polynomial has to carry closely spaced
// poles, or a single FIR stage. Parameters (the normalised stages) and memory are separate;
// cascade_step() is the one pure update. Units as in cueing/digital_filter.hpp.
#pragma once

#include <complex>
#include <vector>

#include "cueing/digital_filter.hpp"

namespace aw::cueing {

struct FilterCascade {
  std::vector<FilterCoefficients> stages;  // each normalised (see normalised())
};

struct CascadeMemory {
  std::vector<FilterMemory> stages;
};

// Normalises every stage; throws std::invalid_argument as normalised() does.
FilterCascade make_cascade(std::vector<FilterCoefficients> stages);
// A series connection: first `a`, then `b`.
FilterCascade in_series(const FilterCascade& a, const FilterCascade& b);

CascadeMemory make_memory(const FilterCascade& cascade);
double cascade_step(const FilterCascade& cascade, CascadeMemory& memory, double input);
// Steady state of a constant input (see set_steady_state()).
void set_steady_state(const FilterCascade& cascade, CascadeMemory& memory, double x);

double dc_gain(const FilterCascade& cascade);
std::complex<double> frequency_response(const FilterCascade& cascade, double w_radps,
                                        double sample_period_s);
bool is_stable(const FilterCascade& cascade);
int zeros_at_dc(const FilterCascade& cascade);

// The cascade multiplied out into one transfer function (for MATLAB-style b, a output).
FilterCoefficients combined(const FilterCascade& cascade);

}  // namespace aw::cueing
