#include "aircraft/serial_vector.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace aw::aircraft {
namespace {

std::size_t length(N_Vector v) {
  return static_cast<std::size_t>(NV_LENGTH_S(v));
}
sunrealtype* data(N_Vector v) {
  return NV_DATA_S(v);
}

// Each kernel reads element i of every input before it writes element i of the output,
// so an output that is also an input is handled as SUNDIALS requires.

void linear_sum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
  const sunrealtype* xd = data(x);
  const sunrealtype* yd = data(y);
  sunrealtype* zd = data(z);
  const std::size_t n = length(z);
  for (std::size_t i = 0; i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
}

void constant(sunrealtype c, N_Vector z) {
  std::fill_n(data(z), length(z), c);
}

void product(N_Vector x, N_Vector y, N_Vector z) {
  const sunrealtype* xd = data(x);
  const sunrealtype* yd = data(y);
  sunrealtype* zd = data(z);
  const std::size_t n = length(z);
  for (std::size_t i = 0; i < n; ++i) zd[i] = xd[i] * yd[i];
}

void quotient(N_Vector x, N_Vector y, N_Vector z) {
  const sunrealtype* xd = data(x);
  const sunrealtype* yd = data(y);
  sunrealtype* zd = data(z);
  const std::size_t n = length(z);
  for (std::size_t i = 0; i < n; ++i) zd[i] = xd[i] / yd[i];
}

void scale(sunrealtype c, N_Vector x, N_Vector z) {
  const sunrealtype* xd = data(x);
  sunrealtype* zd = data(z);
  const std::size_t n = length(z);
  for (std::size_t i = 0; i < n; ++i) zd[i] = c * xd[i];
}

void absolute(N_Vector x, N_Vector z) {
  const sunrealtype* xd = data(x);
  sunrealtype* zd = data(z);
  const std::size_t n = length(z);
  for (std::size_t i = 0; i < n; ++i) zd[i] = std::abs(xd[i]);
}

void inverse(N_Vector x, N_Vector z) {
  const sunrealtype* xd = data(x);
  sunrealtype* zd = data(z);
  const std::size_t n = length(z);
  for (std::size_t i = 0; i < n; ++i) zd[i] = 1.0 / xd[i];
}

void add_constant(N_Vector x, sunrealtype b, N_Vector z) {
  const sunrealtype* xd = data(x);
  sunrealtype* zd = data(z);
  const std::size_t n = length(z);
  for (std::size_t i = 0; i < n; ++i) zd[i] = xd[i] + b;
}

sunrealtype dot_product(N_Vector x, N_Vector y) {
  const sunrealtype* xd = data(x);
  const sunrealtype* yd = data(y);
  const std::size_t n = length(x);
  sunrealtype s = 0.0;
  for (std::size_t i = 0; i < n; ++i) s += xd[i] * yd[i];
  return s;
}

sunrealtype max_norm(N_Vector x) {
  const sunrealtype* xd = data(x);
  const std::size_t n = length(x);
  sunrealtype m = 0.0;
  for (std::size_t i = 0; i < n; ++i) m = std::max(m, std::abs(xd[i]));
  return m;
}

sunrealtype weighted_square_sum(N_Vector x, N_Vector w) {
  const sunrealtype* xd = data(x);
  const sunrealtype* wd = data(w);
  const std::size_t n = length(x);
  sunrealtype s = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const sunrealtype p = xd[i] * wd[i];
    s += p * p;
  }
  return s;
}

sunrealtype weighted_rms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(weighted_square_sum(x, w) / static_cast<sunrealtype>(length(x)));
}

sunrealtype weighted_l2_norm(N_Vector x, N_Vector w) {
  return std::sqrt(weighted_square_sum(x, w));
}

// From the first element, as SUNDIALS' own: a NaN there is the result.
sunrealtype minimum(N_Vector x) {
  const sunrealtype* xd = data(x);
  const std::size_t n = length(x);
  if (n == 0) return std::numeric_limits<sunrealtype>::max();  // SUNDIALS' BIG_REAL
  sunrealtype m = xd[0];
  for (std::size_t i = 1; i < n; ++i) {
    if (xd[i] < m) m = xd[i];
  }
  return m;
}

sunrealtype l1_norm(N_Vector x) {
  const sunrealtype* xd = data(x);
  const std::size_t n = length(x);
  sunrealtype s = 0.0;
  for (std::size_t i = 0; i < n; ++i) s += std::abs(xd[i]);
  return s;
}

// z = sum_j c_j X_j; z may be any of the X_j.
int linear_combination(int nvec, sunrealtype* c, N_Vector* X, N_Vector z) {
  if (nvec < 1) return -1;
  sunrealtype* zd = data(z);
  const std::size_t n = length(z);
  for (std::size_t i = 0; i < n; ++i) {
    sunrealtype s = c[0] * data(X[0])[i];
    for (int j = 1; j < nvec; ++j) s += c[j] * data(X[j])[i];
    zd[i] = s;
  }
  return 0;
}

// Z_j = a_j x + Y_j; Z_j may be Y_j, or x.
int scale_add_multi(int nvec, sunrealtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  if (nvec < 1) return -1;
  const sunrealtype* xd = data(x);
  const std::size_t n = length(x);
  for (std::size_t i = 0; i < n; ++i) {
    const sunrealtype xi = xd[i];
    for (int j = 0; j < nvec; ++j) data(Z[j])[i] = a[j] * xi + data(Y[j])[i];
  }
  return 0;
}

}  // namespace

N_Vector use_compiled_kernels(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = linear_sum;
  ops->nvconst = constant;
  ops->nvprod = product;
  ops->nvdiv = quotient;
  ops->nvscale = scale;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = add_constant;
  ops->nvdotprod = dot_product;
  ops->nvdotprodlocal = dot_product;
  ops->nvmaxnorm = max_norm;
  ops->nvmaxnormlocal = max_norm;
  ops->nvwrmsnorm = weighted_rms_norm;
  ops->nvwsqrsumlocal = weighted_square_sum;
  ops->nvwl2norm = weighted_l2_norm;
  ops->nvmin = minimum;
  ops->nvminlocal = minimum;
  ops->nvl1norm = l1_norm;
  ops->nvl1normlocal = l1_norm;
  ops->nvlinearcombination = linear_combination;
  ops->nvscaleaddmulti = scale_add_multi;
  return v;
}

}  // namespace aw::aircraft
