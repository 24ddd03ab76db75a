#include <doctest/doctest.h>

#include <nvector/nvector_serial.h>

#include <cmath>
#include <random>
#include <vector>

#include "aircraft/cvode_handles.hpp"
#include "aircraft/serial_vector.hpp"

using namespace aw::aircraft;

namespace {

// Pairs of vectors of the same values: one with the compiled kernels (make_serial_vector),
// one with SUNDIALS' own serial operations (N_VNew_Serial), the reference.
struct Pair {
  SunVector fast;
  SunVector ref;
};

Pair random_pair(sunindextype n, SUNContext context, std::mt19937& rng, double low = -3.0,
                 double high = 3.0) {
  std::uniform_real_distribution<double> u(low, high);
  Pair p{make_serial_vector(n, context), SunVector(N_VNew_Serial(n, context))};
  for (sunindextype i = 0; i < n; ++i) {
    const double v = u(rng);
    NV_Ith_S(p.fast.get(), i) = v;
    NV_Ith_S(p.ref.get(), i) = v;
  }
  return p;
}

// Element by element to a few units of rounding: the kernels may group a sum or a product
// differently from SUNDIALS' special cases (e.g. c (x + y) for a = b = c).
void check_same(N_Vector fast, N_Vector ref) {
  REQUIRE(N_VGetLength(fast) == N_VGetLength(ref));
  for (sunindextype i = 0; i < N_VGetLength(fast); ++i) {
    CAPTURE(i);
    CHECK(NV_Ith_S(fast, i) == doctest::Approx(NV_Ith_S(ref, i)).epsilon(1e-14));
  }
}

}  // namespace

TEST_CASE("serial vector kernels: each operation agrees with SUNDIALS' own") {
  const SunContext context = make_context();
  std::mt19937 rng(7);
  for (const sunindextype n : {1, 5, 18, 64}) {
    CAPTURE(n);
    Pair x = random_pair(n, context.get(), rng);
    Pair y = random_pair(n, context.get(), rng);
    Pair w = random_pair(n, context.get(), rng, 0.5, 2.0);  // positive, as weights are
    Pair z = random_pair(n, context.get(), rng);

    // The compiled kernels are in place, and clones inherit them.
    const bool installed = x.fast.get()->ops->nvlinearsum != x.ref.get()->ops->nvlinearsum;
    REQUIRE(installed);
    const SunVector clone(N_VClone(x.fast.get()));
    const bool inherited = clone.get()->ops->nvlinearsum == x.fast.get()->ops->nvlinearsum &&
                           clone.get()->ops->nvwrmsnorm == x.fast.get()->ops->nvwrmsnorm;
    CHECK(inherited);

    for (const double a : {1.0, -1.0, 0.3}) {
      for (const double b : {1.0, -1.0, -0.3, 0.3}) {
        CAPTURE(a);
        CAPTURE(b);
        N_VLinearSum(a, x.fast.get(), b, y.fast.get(), z.fast.get());
        N_VLinearSum(a, x.ref.get(), b, y.ref.get(), z.ref.get());
        check_same(z.fast.get(), z.ref.get());
      }
    }
    N_VConst(2.5, z.fast.get());
    N_VConst(2.5, z.ref.get());
    check_same(z.fast.get(), z.ref.get());
    N_VProd(x.fast.get(), y.fast.get(), z.fast.get());
    N_VProd(x.ref.get(), y.ref.get(), z.ref.get());
    check_same(z.fast.get(), z.ref.get());
    N_VDiv(x.fast.get(), w.fast.get(), z.fast.get());
    N_VDiv(x.ref.get(), w.ref.get(), z.ref.get());
    check_same(z.fast.get(), z.ref.get());
    N_VScale(-1.7, x.fast.get(), z.fast.get());
    N_VScale(-1.7, x.ref.get(), z.ref.get());
    check_same(z.fast.get(), z.ref.get());
    N_VAbs(x.fast.get(), z.fast.get());
    N_VAbs(x.ref.get(), z.ref.get());
    check_same(z.fast.get(), z.ref.get());
    N_VInv(w.fast.get(), z.fast.get());
    N_VInv(w.ref.get(), z.ref.get());
    check_same(z.fast.get(), z.ref.get());
    N_VAddConst(x.fast.get(), 0.25, z.fast.get());
    N_VAddConst(x.ref.get(), 0.25, z.ref.get());
    check_same(z.fast.get(), z.ref.get());

    const auto same = [](double fast, double ref) {
      CHECK(fast == doctest::Approx(ref).epsilon(1e-14));
    };
    same(N_VDotProd(x.fast.get(), y.fast.get()), N_VDotProd(x.ref.get(), y.ref.get()));
    same(N_VMaxNorm(x.fast.get()), N_VMaxNorm(x.ref.get()));
    same(N_VWrmsNorm(x.fast.get(), w.fast.get()), N_VWrmsNorm(x.ref.get(), w.ref.get()));
    same(N_VWL2Norm(x.fast.get(), w.fast.get()), N_VWL2Norm(x.ref.get(), w.ref.get()));
    same(N_VWSqrSumLocal(x.fast.get(), w.fast.get()), N_VWSqrSumLocal(x.ref.get(), w.ref.get()));
    same(N_VMin(x.fast.get()), N_VMin(x.ref.get()));
    same(N_VL1Norm(x.fast.get()), N_VL1Norm(x.ref.get()));
    same(N_VDotProdLocal(x.fast.get(), y.fast.get()), N_VDotProdLocal(x.ref.get(), y.ref.get()));
    same(N_VMaxNormLocal(x.fast.get()), N_VMaxNormLocal(x.ref.get()));
    same(N_VMinLocal(x.fast.get()), N_VMinLocal(x.ref.get()));
    same(N_VL1NormLocal(x.fast.get()), N_VL1NormLocal(x.ref.get()));

    // The fused operations, against SUNDIALS' serial versions of them.
    double c[3] = {0.5, -2.0, 1.25};
    N_Vector xs_fast[3] = {x.fast.get(), y.fast.get(), w.fast.get()};
    N_Vector xs_ref[3] = {x.ref.get(), y.ref.get(), w.ref.get()};
    for (const int nvec : {1, 2, 3}) {
      CAPTURE(nvec);
      CHECK(N_VLinearCombination(nvec, c, xs_fast, z.fast.get()) == 0);
      CHECK(N_VLinearCombination_Serial(nvec, c, xs_ref, z.ref.get()) == 0);
      check_same(z.fast.get(), z.ref.get());
    }
    Pair y2 = random_pair(n, context.get(), rng);
    Pair z2 = random_pair(n, context.get(), rng);
    N_Vector ys_fast[2] = {y.fast.get(), y2.fast.get()};
    N_Vector ys_ref[2] = {y.ref.get(), y2.ref.get()};
    N_Vector zs_fast[2] = {z.fast.get(), z2.fast.get()};
    N_Vector zs_ref[2] = {z.ref.get(), z2.ref.get()};
    CHECK(N_VScaleAddMulti(2, c, x.fast.get(), ys_fast, zs_fast) == 0);
    CHECK(N_VScaleAddMulti_Serial(2, c, x.ref.get(), ys_ref, zs_ref) == 0);
    check_same(z.fast.get(), z.ref.get());
    check_same(z2.fast.get(), z2.ref.get());
  }
}

TEST_CASE("serial vector kernels: an output that is also an input") {
  // CVODE writes results over their inputs (y = a y + b z, z = sum c_j X_j with z = X_0,
  // Z_j = a_j x + Z_j): each element must be read before it is written.
  const SunContext context = make_context();
  std::mt19937 rng(11);
  constexpr sunindextype n = 18;
  Pair x = random_pair(n, context.get(), rng);
  Pair y = random_pair(n, context.get(), rng);
  N_VLinearSum(0.5, x.fast.get(), -2.0, y.fast.get(), x.fast.get());
  N_VLinearSum(0.5, x.ref.get(), -2.0, y.ref.get(), x.ref.get());
  check_same(x.fast.get(), x.ref.get());
  N_VLinearSum(1.5, x.fast.get(), 1.0, y.fast.get(), y.fast.get());
  N_VLinearSum(1.5, x.ref.get(), 1.0, y.ref.get(), y.ref.get());
  check_same(y.fast.get(), y.ref.get());
  N_VScale(3.0, x.fast.get(), x.fast.get());
  N_VScale(3.0, x.ref.get(), x.ref.get());
  check_same(x.fast.get(), x.ref.get());

  double c[2] = {2.0, -0.75};
  N_Vector xs_fast[2] = {x.fast.get(), y.fast.get()};
  N_Vector xs_ref[2] = {x.ref.get(), y.ref.get()};
  CHECK(N_VLinearCombination(2, c, xs_fast, x.fast.get()) == 0);
  CHECK(N_VLinearCombination_Serial(2, c, xs_ref, x.ref.get()) == 0);
  check_same(x.fast.get(), x.ref.get());

  N_Vector ys_fast[1] = {y.fast.get()};
  N_Vector ys_ref[1] = {y.ref.get()};
  CHECK(N_VScaleAddMulti(1, c, x.fast.get(), ys_fast, ys_fast) == 0);
  CHECK(N_VScaleAddMulti_Serial(1, c, x.ref.get(), ys_ref, ys_ref) == 0);
  check_same(y.fast.get(), y.ref.get());
}

TEST_CASE("serial vector kernels: a NaN reaches the norms CVODE's error test reads") {
  // A non-finite state must fail the error test, not vanish in a norm.
  const SunContext context = make_context();
  const SunVector x = make_serial_vector(4, context.get());
  const SunVector w = make_serial_vector(4, context.get());
  N_VConst(1.0, x.get());
  N_VConst(1.0, w.get());
  NV_Ith_S(x.get(), 2) = std::nan("");
  CHECK(std::isnan(N_VWrmsNorm(x.get(), w.get())));
  CHECK(std::isnan(N_VWL2Norm(x.get(), w.get())));
  CHECK(std::isnan(N_VDotProd(x.get(), w.get())));
}
