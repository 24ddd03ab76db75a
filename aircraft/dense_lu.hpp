// The matrix and the direct linear solver of BDF's Newton iteration, for the small dense
// systems of one aircraft (13 rigid-body states plus a few of the force model's).
//
// CVODE's linear solver interface (CVLS) forms M = I - gamma J at every Newton setup: it
// copies the saved Jacobian into M (SUNMatCopy), adds the identity (SUNMatScaleAddI), and
// has the linear solver factor it; each Newton iteration then solves with the factors.
// SUNDIALS' dense matrix and solver do this through column-pointer loops with checks per
// call: for 18 states the copy, the scale-add, the LU and one solve take 6.0-6.7 us,
// against 1.7-2.0 us with single loops over the contiguous array and an unblocked
// partial-pivoting LU (bench_aircraft_core, BM_NewtonSetupDense/0 and /1; Eigen's blocked
// PartialPivLU took 2.6-3.2 us in the same runs). BDF factors again whenever its step size
// changes by more than 30 %, several times in a frame at an onset.
//
// make_dense_matrix() is a SUNDIALS dense matrix (SUNMATRIX_DENSE, the same content and
// column-major layout, so CVLS's difference-quotient Jacobian fills it as before) whose
// copy and scale-add-identity run as single loops over the array, and whose clones (CVLS
// keeps the saved Jacobian in one) do the same. make_dense_lu_solver() is a direct
// SUNLinearSolver: setup factors M by Gaussian elimination with partial pivoting, solve
// substitutes forward and back.
// A zero pivot (or a NaN in M) makes setup return SUNLS_LUFACT_FAIL, a recoverable
// failure on which CVODE shortens the step, as SUNDIALS' own dense solver does.
#pragma once

#include "aircraft/cvode_handles.hpp"

namespace aw::aircraft {

// An n x n dense SUNMatrix with contiguous copy and scale-add-identity.
SunMatrix make_dense_matrix(sunindextype n, SUNContext context);
// A direct linear solver for n x n dense SUNMatrix systems: partial-pivoting LU.
SunLinearSolver make_dense_lu_solver(sunindextype n, SUNContext context);

}  // namespace aw::aircraft
