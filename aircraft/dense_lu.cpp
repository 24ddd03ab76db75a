#include "aircraft/dense_lu.hpp"

#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/LU>

#include <algorithm>
#include <memory>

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

struct LuContent {
  explicit LuContent(sunindextype size) : n(size), lu(size), rhs(size) {}
  Eigen::Index n;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  Eigen::VectorXd rhs;  // for a solve whose x and b are one vector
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

int lu_setup(SUNLinearSolver s, SUNMatrix a) {
  LuContent& c = content(s);
  if (a == nullptr || SUNMatGetID(a) != SUNMATRIX_DENSE || SM_ROWS_D(a) != c.n ||
      SM_COLUMNS_D(a) != c.n) {
    return c.last_flag = SUNLS_ILL_INPUT;
  }
  const Eigen::Map<const Eigen::MatrixXd> m(SM_DATA_D(a), c.n, c.n);
  if (!m.allFinite()) return c.last_flag = SUNLS_LUFACT_FAIL;
  c.lu.compute(m);
  const auto pivots = c.lu.matrixLU().diagonal();
  for (Eigen::Index k = 0; k < c.n; ++k) {
    if (pivots[k] == 0.0) return c.last_flag = SUNLS_LUFACT_FAIL;
  }
  return c.last_flag = SUNLS_SUCCESS;
}

int lu_solve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
  LuContent& c = content(s);
  if (N_VGetLength(x) != c.n || N_VGetLength(b) != c.n) return c.last_flag = SUNLS_ILL_INPUT;
  Eigen::Map<Eigen::VectorXd> xm(N_VGetArrayPointer(x), c.n);
  const Eigen::Map<const Eigen::VectorXd> bm(N_VGetArrayPointer(b), c.n);
  if (xm.data() == bm.data()) {
    c.rhs = bm;
    xm = c.lu.solve(c.rhs);
  } else {
    xm = c.lu.solve(bm);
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
