#include "cueing/digital_filter.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace aw::cueing {

DigitalFilter::DigitalFilter(FilterCoefficients coefficients) : c_(std::move(coefficients)) {
  if (c_.a.empty() || c_.b.empty()) throw std::invalid_argument("filter needs a and b");
  const auto finite = [](double v) { return std::isfinite(v); };
  if (!std::all_of(c_.a.begin(), c_.a.end(), finite) ||
      !std::all_of(c_.b.begin(), c_.b.end(), finite)) {
    throw std::invalid_argument("filter coefficients must be finite");
  }
  if (c_.a[0] == 0.0) throw std::invalid_argument("filter coefficient a0 must not be zero");
  const double a0 = c_.a[0];
  for (double& v : c_.a) v /= a0;
  for (double& v : c_.b) v /= a0;
  const std::size_t n = std::max(c_.a.size(), c_.b.size());
  c_.a.resize(n, 0.0);
  c_.b.resize(n, 0.0);
  z_.assign(n - 1, 0.0);
}

double DigitalFilter::next(double input) {
  // Direct form II transposed (MATLAB filter): y = b0 x + z0; z_i = b_{i+1} x + z_{i+1} - a_{i+1}
  // y.
  const std::size_t order = z_.size();
  const double y = c_.b[0] * input + (order > 0 ? z_[0] : 0.0);
  for (std::size_t i = 0; i < order; ++i) {
    const double next_z = (i + 1 < order) ? z_[i + 1] : 0.0;
    z_[i] = c_.b[i + 1] * input + next_z - c_.a[i + 1] * y;
  }
  y_ = y;
  return y;
}

double DigitalFilter::dc_gain() const {
  const double sa = std::accumulate(c_.a.begin(), c_.a.end(), 0.0);
  const double sb = std::accumulate(c_.b.begin(), c_.b.end(), 0.0);
  return sb / sa;
}

void DigitalFilter::reset(double steady_input) {
  // In steady state x and y are constant: y = g x with g the DC gain, and the transposed
  // state satisfies z_i = sum_{k>i} (b_k x - a_k y).
  const std::size_t order = z_.size();
  const double x = steady_input;
  const double y = (x == 0.0) ? 0.0 : dc_gain() * x;
  for (std::size_t i = 0; i < order; ++i) {
    double z = 0.0;
    for (std::size_t k = i + 1; k <= order; ++k) z += c_.b[k] * x - c_.a[k] * y;
    z_[i] = z;
  }
  y_ = y;
}

}  // namespace aw::cueing
