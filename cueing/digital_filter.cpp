#include "cueing/digital_filter.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace aw::cueing {

FilterCoefficients normalised(FilterCoefficients c) {
  if (c.a.empty() || c.b.empty()) throw std::invalid_argument("filter needs a and b");
  const auto finite = [](double v) { return std::isfinite(v); };
  if (!std::all_of(c.a.begin(), c.a.end(), finite) ||
      !std::all_of(c.b.begin(), c.b.end(), finite)) {
    throw std::invalid_argument("filter coefficients must be finite");
  }
  if (c.a[0] == 0.0) throw std::invalid_argument("filter coefficient a0 must not be zero");
  const double a0 = c.a[0];
  for (double& v : c.a) v /= a0;
  for (double& v : c.b) v /= a0;
  const std::size_t n = std::max(c.a.size(), c.b.size());
  c.a.resize(n, 0.0);
  c.b.resize(n, 0.0);
  return c;
}

FilterMemory make_memory(const FilterCoefficients& c) {
  FilterMemory m;
  m.z.assign(c.a.size() - 1, 0.0);
  return m;
}

double filter_step(const FilterCoefficients& c, FilterMemory& m, double input) {
  // Direct form II transposed: y = b0 x + z0; z_i = b_{i+1} x + z_{i+1} - a_{i+1} y.
  const std::size_t order = m.z.size();
  double* z = m.z.data();
  const double* b = c.b.data();
  const double* a = c.a.data();
  // First- and second-order sections (integrators, biquads) are almost every stage in the
  // washout: unrolled, the same arithmetic as the loop below.
  if (order == 1) {
    const double y = b[0] * input + z[0];
    z[0] = b[1] * input - a[1] * y;
    m.y = y;
    return y;
  }
  if (order == 2) {
    const double y = b[0] * input + z[0];
    z[0] = b[1] * input + z[1] - a[1] * y;
    z[1] = b[2] * input - a[2] * y;
    m.y = y;
    return y;
  }
  const double y = c.b[0] * input + (order > 0 ? m.z[0] : 0.0);
  for (std::size_t i = 0; i < order; ++i) {
    const double next_z = (i + 1 < order) ? m.z[i + 1] : 0.0;
    m.z[i] = c.b[i + 1] * input + next_z - c.a[i + 1] * y;
  }
  m.y = y;
  return y;
}

double dc_gain(const FilterCoefficients& c) {
  const double sa = std::accumulate(c.a.begin(), c.a.end(), 0.0);
  const double sb = std::accumulate(c.b.begin(), c.b.end(), 0.0);
  return sb / sa;
}

void set_steady_state(const FilterCoefficients& c, FilterMemory& m, double x,
                      double output_if_integrating) {
  const std::size_t order = m.z.size();
  const double sa = std::accumulate(c.a.begin(), c.a.end(), 0.0);
  const bool integrating = std::abs(sa) < 1e-12;
  double y = 0.0;
  if (integrating) {
    x = 0.0;  // only a zero input keeps an integrator constant
    y = output_if_integrating;
  } else if (x != 0.0) {
    y = dc_gain(c) * x;
  }
  for (std::size_t i = 0; i < order; ++i) {
    double z = 0.0;
    for (std::size_t k = i + 1; k <= order; ++k) z += c.b[k] * x - c.a[k] * y;
    m.z[i] = z;
  }
  m.y = y;
}

std::complex<double> frequency_response(const FilterCoefficients& c, double w_radps,
                                        double sample_period_s) {
  // Horner in z^-1 = e^{-j w T}.
  const std::complex<double> zi = std::polar(1.0, -w_radps * sample_period_s);
  const auto poly = [&](const std::vector<double>& p) {
    std::complex<double> acc = 0.0;
    for (auto it = p.rbegin(); it != p.rend(); ++it) acc = acc * zi + *it;
    return acc;
  };
  return poly(c.b) / poly(c.a);
}

bool is_stable(const FilterCoefficients& c) {
  // Trim trailing zero coefficients of a, then find the roots of
  // z^N + a1 z^{N-1} + ... + aN as the eigenvalues of the companion matrix.
  std::size_t n = c.a.size();
  while (n > 1 && c.a[n - 1] == 0.0) --n;
  const std::size_t order = n - 1;
  if (order == 0) return true;
  if (order == 1) return std::abs(c.a[1] / c.a[0]) < 1.0;
  if (order == 2) {
    // Jury's conditions for z^2 + a1 z + a2.
    const double a1 = c.a[1] / c.a[0], a2 = c.a[2] / c.a[0];
    return std::abs(a2) < 1.0 && std::abs(a1) < 1.0 + a2;
  }
  const auto dim = static_cast<Eigen::Index>(order);
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(dim, dim);
  for (Eigen::Index j = 0; j < dim; ++j) {
    companion(0, j) = -c.a[static_cast<std::size_t>(j) + 1] / c.a[0];
  }
  for (Eigen::Index i = 1; i < dim; ++i) companion(i, i - 1) = 1.0;
  const Eigen::VectorXcd roots = companion.eigenvalues();
  for (Eigen::Index i = 0; i < dim; ++i) {
    if (std::abs(roots(i)) >= 1.0) return false;
  }
  return true;
}

int zeros_at_dc(const FilterCoefficients& c) {
  // Deflate B(z^-1) by (1 - z^-1) while B(1) vanishes relative to the size of B.
  std::vector<double> p = c.b;
  while (!p.empty() && p.back() == 0.0) p.pop_back();
  double scale = 0.0;
  for (double v : p) scale = std::max(scale, std::abs(v));
  if (scale == 0.0) return 0;
  int count = 0;
  while (p.size() > 1) {
    const double at_one = std::accumulate(p.begin(), p.end(), 0.0);
    if (std::abs(at_one) > 1e-9 * scale) break;
    // p(q) = (1 - q) r(q): r_0 = p_0, r_k = p_k + r_{k-1}.
    std::vector<double> r(p.size() - 1);
    double acc = 0.0;
    for (std::size_t k = 0; k < r.size(); ++k) {
      acc += p[k];
      r[k] = acc;
    }
    p = std::move(r);
    ++count;
  }
  return count;
}

DigitalFilter::DigitalFilter(FilterCoefficients coefficients)
    : c_(normalised(std::move(coefficients))), m_(make_memory(c_)) {}

}  // namespace aw::cueing
