#include <doctest/doctest.h>

#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <random>

#include "aircraft/dense_lu.hpp"

using namespace aw::aircraft;

namespace {

constexpr sunindextype n = 18;

Eigen::Map<Eigen::MatrixXd> as_eigen(SUNMatrix m) {
  return {SM_DATA_D(m), SM_ROWS_D(m), SM_COLUMNS_D(m)};
}

Eigen::Map<Eigen::VectorXd> as_eigen(N_Vector v) {
  return {N_VGetArrayPointer(v), N_VGetLength(v)};
}

// A general matrix of the kind BDF factors: I - gamma J with a J of mixed scales.
Eigen::MatrixXd newton_matrix(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd j(n, n);
  for (Eigen::Index c = 0; c < n; ++c) {
    for (Eigen::Index r = 0; r < n; ++r) j(r, c) = 100.0 * u(rng) * std::pow(10.0, 2.0 * u(rng));
  }
  return Eigen::MatrixXd::Identity(n, n) - 0.02 * j;
}

}  // namespace

TEST_CASE("dense LU: solves I - gamma J to rounding, as SUNDIALS' own dense solver does") {
  const SunContext context = make_context();
  const SunMatrix m = make_dense_matrix(n, context.get());
  const SunLinearSolver lu = make_dense_lu_solver(n, context.get());
  const SunVector x = make_serial_vector(n, context.get());
  const SunVector b = make_serial_vector(n, context.get());
  // SUNDIALS' dense matrix and LU, for the same systems.
  const SunMatrix m_ref(SUNDenseMatrix(n, n, context.get()));
  const SunVector x_ref = make_serial_vector(n, context.get());
  const SunLinearSolver ref(SUNLinSol_Dense(x_ref.get(), m_ref.get(), context.get()));
  REQUIRE(SUNLinSolInitialize(lu.get()) == SUNLS_SUCCESS);
  REQUIRE(SUNLinSolInitialize(ref.get()) == SUNLS_SUCCESS);
  CHECK(SUNLinSolGetType(lu.get()) == SUNLINEARSOLVER_DIRECT);
  for (unsigned seed = 1; seed <= 20; ++seed) {
    CAPTURE(seed);
    const Eigen::MatrixXd a = newton_matrix(seed);
    const Eigen::VectorXd x_true = Eigen::VectorXd::LinSpaced(n, -3.0, 5.0);
    as_eigen(m.get()) = a;
    as_eigen(m_ref.get()) = a;
    as_eigen(b.get()) = a * x_true;
    REQUIRE(SUNLinSolSetup(lu.get(), m.get()) == SUNLS_SUCCESS);
    REQUIRE(SUNLinSolSolve(lu.get(), m.get(), x.get(), b.get(), 0.0) == SUNLS_SUCCESS);
    REQUIRE(SUNLinSolSetup(ref.get(), m_ref.get()) == SUNLS_SUCCESS);
    REQUIRE(SUNLinSolSolve(ref.get(), m_ref.get(), x_ref.get(), b.get(), 0.0) == SUNLS_SUCCESS);
    // A backward-stable solve: the residual is rounding of |A| |x|.
    const double scale = (a.cwiseAbs() * x_true.cwiseAbs()).maxCoeff();
    CHECK((a * as_eigen(x.get()) - as_eigen(b.get())).lpNorm<Eigen::Infinity>() < 1e-13 * scale);
    const double cond = a.norm() * a.inverse().norm();
    CHECK((as_eigen(x.get()) - x_true).norm() < 1e-14 * cond * x_true.norm());
    CHECK((as_eigen(x.get()) - as_eigen(x_ref.get())).norm() < 1e-14 * cond * x_true.norm());
    // x and b may be one vector.
    as_eigen(x.get()) = a * x_true;
    REQUIRE(SUNLinSolSolve(lu.get(), m.get(), x.get(), x.get(), 0.0) == SUNLS_SUCCESS);
    CHECK((as_eigen(x.get()) - x_true).norm() < 1e-14 * cond * x_true.norm());
  }
}

TEST_CASE("dense LU: the matrix's copy, scale-add-identity and clone are SUNDIALS' dense ones") {
  const SunContext context = make_context();
  const SunMatrix a = make_dense_matrix(n, context.get());
  as_eigen(a.get()) = newton_matrix(7);
  CHECK(SUNMatGetID(a.get()) == SUNMATRIX_DENSE);
  // CVLS keeps its saved Jacobian in a clone and copies it back at every setup.
  const SunMatrix saved(SUNMatClone(a.get()));
  REQUIRE(saved.get() != nullptr);
  CHECK(SUNMatGetID(saved.get()) == SUNMATRIX_DENSE);
  REQUIRE(SUNMatCopy(a.get(), saved.get()) == SUNMAT_SUCCESS);
  CHECK(as_eigen(saved.get()) == as_eigen(a.get()));
  const Eigen::MatrixXd before = as_eigen(a.get());
  REQUIRE(SUNMatScaleAddI(-0.3, a.get()) == SUNMAT_SUCCESS);
  const Eigen::MatrixXd expected = -0.3 * before + Eigen::MatrixXd::Identity(n, n);
  CHECK(as_eigen(a.get()) == expected);
  // The same through SUNDIALS' own dense implementation.
  const SunMatrix b(SUNDenseMatrix(n, n, context.get()));
  as_eigen(b.get()) = before;
  REQUIRE(SUNMatScaleAddI(-0.3, b.get()) == SUNMAT_SUCCESS);
  CHECK(as_eigen(b.get()) == expected);
  // A matrix of another size is refused, not overrun.
  const SunMatrix small = make_dense_matrix(n - 1, context.get());
  CHECK(SUNMatCopy(a.get(), small.get()) != SUNMAT_SUCCESS);
}

TEST_CASE("dense LU: a singular or non-finite matrix is a recoverable failure, a wrong size not") {
  const SunContext context = make_context();
  const SunMatrix m = make_dense_matrix(n, context.get());
  const SunLinearSolver lu = make_dense_lu_solver(n, context.get());
  REQUIRE(SUNLinSolInitialize(lu.get()) == SUNLS_SUCCESS);
  // Two equal rows: CVODE shortens the step on a positive flag, as for SUNDIALS' own LU.
  Eigen::MatrixXd a = newton_matrix(3);
  a.row(5) = a.row(2);
  as_eigen(m.get()) = a;
  CHECK(SUNLinSolSetup(lu.get(), m.get()) == SUNLS_LUFACT_FAIL);
  CHECK(SUNLinSolLastFlag(lu.get()) == SUNLS_LUFACT_FAIL);
  a = newton_matrix(3);
  a(4, 9) = std::numeric_limits<double>::quiet_NaN();
  as_eigen(m.get()) = a;
  CHECK(SUNLinSolSetup(lu.get(), m.get()) == SUNLS_LUFACT_FAIL);
  // A matrix of another size is an input error (negative: not recoverable).
  const SunMatrix other = make_dense_matrix(n + 1, context.get());
  CHECK(SUNLinSolSetup(lu.get(), other.get()) < 0);
  // And a good matrix after all that factors again.
  as_eigen(m.get()) = newton_matrix(3);
  CHECK(SUNLinSolSetup(lu.get(), m.get()) == SUNLS_SUCCESS);
}
