#include "aircraft/dense_lu.hpp"

#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

namespace aw::aircraft {

namespace {

bool same_shape(SUNMatrix a, SUNMatrix b) {
  return SUNMatGetID(b) == SUNMATRIX_DENSE && SM_ROWS_D(a) == SM_ROWS_D(b) &&
         SM_COLUMNS_D(a) == SM_COLUMNS_D(b);
}

// B = A.
int copy_contiguous(SUNMatrix a, SUNMatrix b) {
  if (!same_shape(a, b)) return SUNMAT_ILL_INPUT;
  std::copy_n(SM_DATA_D(a), SM_LDATA_D(a), SM_DATA_D(b));
  return SUNMAT_SUCCESS;
}

// A = c A + I.
int scale_add_identity(sunrealtype c, SUNMatrix a) {
  sunrealtype* data = SM_DATA_D(a);
  const sunindextype rows = SM_ROWS_D(a);
  const sunindextype diagonal = std::min(rows, SM_COLUMNS_D(a));
  for (sunindextype k = 0; k < SM_LDATA_D(a); ++k) data[k] *= c;
  for (sunindextype j = 0; j < diagonal; ++j) data[j * rows + j] += 1.0;
  return SUNMAT_SUCCESS;
}

void use_contiguous_ops(SUNMatrix m);

SUNMatrix clone_contiguous(SUNMatrix a) {
  SUNMatrix b = SUNDenseMatrix(SM_ROWS_D(a), SM_COLUMNS_D(a), a->sunctx);
  if (b != nullptr) use_contiguous_ops(b);
  return b;
}

void use_contiguous_ops(SUNMatrix m) {
  m->ops->copy = copy_contiguous;
  m->ops->scaleaddi = scale_add_identity;
  m->ops->clone = clone_contiguous;
}

// The factors of P M = L U in one column-major array, L's unit diagonal implied, and the
// row swapped with each row k in turn.
struct LuContent {
  explicit LuContent(sunindextype size)
      : n(size), lu(static_cast<std::size_t>(size * size)), swap(static_cast<std::size_t>(size)) {}
  sunindextype n;
  std::vector<double> lu;
  std::vector<sunindextype> swap;
  int last_flag = SUNLS_SUCCESS;
};

LuContent& content(SUNLinearSolver s) {
  return *static_cast<LuContent*>(s->content);
}

SUNLinearSolver_Type lu_type(SUNLinearSolver) {
  return SUNLINEARSOLVER_DIRECT;
}

SUNLinearSolver_ID lu_id(SUNLinearSolver) {
  return SUNLINEARSOLVER_CUSTOM;
}

int lu_initialize(SUNLinearSolver s) {
  content(s).last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

// Gaussian elimination with partial pivoting (Golub & Van Loan, Algorithm 3.4.1), the
// outer-product form: each column's multipliers, then a rank-one update of the trailing
// block, its inner loop down a contiguous column. For the few tens of states here a
// blocked LU (Eigen's, LAPACK's) spends more on its blocking than on the arithmetic.
bool factor(LuContent& c) {
  const sunindextype n = c.n;
  double* a = c.lu.data();
  for (sunindextype k = 0; k < n; ++k) {
    double* col_k = a + k * n;
    sunindextype p = k;
    for (sunindextype i = k + 1; i < n; ++i) {
      if (std::abs(col_k[i]) > std::abs(col_k[p])) p = i;
    }
    c.swap[static_cast<std::size_t>(k)] = p;
    if (col_k[p] == 0.0) return false;
    if (p != k) {
      for (sunindextype j = 0; j < n; ++j) std::swap(a[j * n + k], a[j * n + p]);
    }
    const double inverse_pivot = 1.0 / col_k[k];
    for (sunindextype i = k + 1; i < n; ++i) col_k[i] *= inverse_pivot;
    for (sunindextype j = k + 1; j < n; ++j) {
      double* col_j = a + j * n;
      const double u_kj = col_j[k];
      if (u_kj == 0.0) continue;
      for (sunindextype i = k + 1; i < n; ++i) col_j[i] -= col_k[i] * u_kj;
    }
  }
  return true;
}

int lu_setup(SUNLinearSolver s, SUNMatrix a) {
  LuContent& c = content(s);
  if (a == nullptr || SUNMatGetID(a) != SUNMATRIX_DENSE || SM_ROWS_D(a) != c.n ||
      SM_COLUMNS_D(a) != c.n) {
    return c.last_flag = SUNLS_ILL_INPUT;
  }
  const double* m = SM_DATA_D(a);
  const std::size_t size = c.lu.size();
  for (std::size_t k = 0; k < size; ++k) {
    if (!std::isfinite(m[k])) return c.last_flag = SUNLS_LUFACT_FAIL;
  }
  std::copy_n(m, size, c.lu.data());
  return c.last_flag = factor(c) ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;
}

// x = U^-1 L^-1 P b: the row swaps, then forward and back substitution by columns.
int lu_solve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
  LuContent& c = content(s);
  if (N_VGetLength(x) != c.n || N_VGetLength(b) != c.n) return c.last_flag = SUNLS_ILL_INPUT;
  const sunindextype n = c.n;
  const double* a = c.lu.data();
  double* y = N_VGetArrayPointer(x);
  const double* rhs = N_VGetArrayPointer(b);
  if (y != rhs) std::copy_n(rhs, n, y);
  for (sunindextype k = 0; k < n; ++k) {
    const sunindextype p = c.swap[static_cast<std::size_t>(k)];
    if (p != k) std::swap(y[k], y[p]);
  }
  for (sunindextype k = 0; k < n; ++k) {
    const double* col_k = a + k * n;
    const double y_k = y[k];
    for (sunindextype i = k + 1; i < n; ++i) y[i] -= col_k[i] * y_k;
  }
  for (sunindextype k = n; k-- > 0;) {
    const double* col_k = a + k * n;
    y[k] /= col_k[k];
    const double y_k = y[k];
    for (sunindextype i = 0; i < k; ++i) y[i] -= col_k[i] * y_k;
  }
  return c.last_flag = SUNLS_SUCCESS;
}

sunindextype lu_last_flag(SUNLinearSolver s) {
  return content(s).last_flag;
}

int lu_free(SUNLinearSolver s) {
  if (s == nullptr) return SUNLS_SUCCESS;
  delete static_cast<LuContent*>(s->content);
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return SUNLS_SUCCESS;
}

}  // namespace

SunMatrix make_dense_matrix(sunindextype n, SUNContext context) {
  SUNMatrix m = check_ptr(SUNDenseMatrix(n, n, context), "SUNDenseMatrix");
  use_contiguous_ops(m);
  return SunMatrix(m);
}

SunLinearSolver make_dense_lu_solver(sunindextype n, SUNContext context) {
  auto lu = std::make_unique<LuContent>(n);
  SUNLinearSolver s = check_ptr(SUNLinSolNewEmpty(context), "SUNLinSolNewEmpty");
  s->content = lu.release();
  s->ops->gettype = lu_type;
  s->ops->getid = lu_id;
  s->ops->initialize = lu_initialize;
  s->ops->setup = lu_setup;
  s->ops->solve = lu_solve;
  s->ops->lastflag = lu_last_flag;
  s->ops->free = lu_free;
  return SunLinearSolver(s);
}

}  // namespace aw::aircraft
