#include "aircraft/newton_solver.hpp"

#include "aircraft/cvode_handles.hpp"

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace aw::aircraft {
namespace {

struct CallbackData {
  const Residual* residual;
  Eigen::VectorXd x, f;
  std::string error;       // a failure inside the callback, reported to the caller
  std::string last_error;  // KINSOL's own message for a failing flag
};

int check_kinsol(int rc, const char* call) {
  return check(rc, call, KINGetReturnFlagName);
}

extern "C" int kinsol_residual(N_Vector u, N_Vector fval, void* user_data) {
  auto* data = static_cast<CallbackData*>(user_data);
  const auto n = static_cast<Eigen::Index>(N_VGetLength(u));
  try {
    data->x = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(u), n);
    data->f.setZero(n);
    if (!(*data->residual)(data->x, data->f) || !data->f.allFinite()) return 1;  // recoverable
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(fval), n) = data->f;
    return 0;
  } catch (const std::exception& e) {
    data->error = e.what();
  } catch (...) {
    data->error = "unknown exception in the residual";
  }
  return -1;
}

extern "C" void kinsol_error(int /*code*/, const char* /*module*/, const char* /*function*/,
                             char* msg, void* user_data) {
  static_cast<CallbackData*>(user_data)->last_error = msg;
}

std::string describe(int flag) {
  switch (flag) {
    case KIN_SUCCESS: return "converged: residual below tolerance";
    case KIN_INITIAL_GUESS_OK: return "converged: the initial guess satisfies the equations";
    case KIN_STEP_LT_STPTOL: return "stalled: the step fell below the step tolerance";
    case KIN_LINESEARCH_NONCONV: return "line search could not reduce the residual";
    case KIN_MAXITER_REACHED: return "maximum number of iterations reached";
    case KIN_MXNEWT_5X_EXCEEDED: return "five steps in a row at the maximum step length: diverging";
    case KIN_LSETUP_FAIL: return "the Jacobian could not be factored (singular)";
    case KIN_SYSFUNC_FAIL: return "the residual failed";
    case KIN_FIRST_SYSFUNC_ERR: return "the residual cannot be evaluated at the initial guess";
    case KIN_REPTD_SYSFUNC_ERR: return "the residual failed repeatedly";
    default: return KINGetReturnFlagName(flag);
  }
}

}  // namespace

NewtonResult solve_newton(const Residual& residual, const Eigen::VectorXd& x0,
                          const Eigen::VectorXd& x_scale, const Eigen::VectorXd& f_scale,
                          const NewtonOptions& options) {
  const auto n = static_cast<sunindextype>(x0.size());
  if (x_scale.size() != x0.size() || f_scale.size() != x0.size()) {
    throw std::invalid_argument("solve_newton: scales must match the number of unknowns");
  }
  CallbackData data{&residual, x0, Eigen::VectorXd::Zero(x0.size()), {}, {}};
  // Created in dependency order; the members free in reverse (KINSOL memory first).
  const SunContext ctx = make_context();
  const SunVector u = make_serial_vector(n, ctx.get());
  const SunVector u_scale = make_serial_vector(n, ctx.get());
  const SunVector f_scale_v = make_serial_vector(n, ctx.get());
  for (sunindextype i = 0; i < n; ++i) {
    NV_Ith_S(u.get(), i) = x0[i];
    NV_Ith_S(u_scale.get(), i) = 1.0 / x_scale[i];
    NV_Ith_S(f_scale_v.get(), i) = 1.0 / f_scale[i];
  }
  const SunMatrix jac(check_ptr(SUNDenseMatrix(n, n, ctx.get()), "SUNDenseMatrix"));
  const SunLinearSolver ls(
      check_ptr(SUNLinSol_Dense(u.get(), jac.get(), ctx.get()), "SUNLinSol_Dense"));
  const KinsolMemory kin(check_ptr(KINCreate(ctx.get()), "KINCreate"));
  void* k = kin.get();
  check_kinsol(KINSetErrHandlerFn(k, kinsol_error, &data), "KINSetErrHandlerFn");
  check_kinsol(KINInit(k, kinsol_residual, u.get()), "KINInit");
  check_kinsol(KINSetUserData(k, &data), "KINSetUserData");
  check_kinsol(KINSetLinearSolver(k, ls.get(), jac.get()), "KINSetLinearSolver");
  check_kinsol(KINSetFuncNormTol(k, options.residual_tolerance), "KINSetFuncNormTol");
  check_kinsol(KINSetScaledStepTol(k, options.step_tolerance), "KINSetScaledStepTol");
  check_kinsol(KINSetNumMaxIters(k, options.max_iterations), "KINSetNumMaxIters");
  check_kinsol(KINSetMaxSetupCalls(k, 1), "KINSetMaxSetupCalls");  // a fresh Jacobian each step

  const int flag = KINSol(k, u.get(), KIN_LINESEARCH, u_scale.get(), f_scale_v.get());

  NewtonResult r;
  r.x = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(u.get()), x0.size());
  KINGetNumNonlinSolvIters(k, &r.iterations);
  KINGetNumFuncEvals(k, &r.residual_evaluations);
  KINGetFuncNorm(k, &r.residual_norm);
  // KINSOL has no norm when the very first evaluation failed: the solve ended where the
  // residual cannot be evaluated, which is as far from a root as can be.
  if (flag == KIN_FIRST_SYSFUNC_ERR) r.residual_norm = std::numeric_limits<double>::infinity();
  r.converged = flag == KIN_SUCCESS || flag == KIN_INITIAL_GUESS_OK;
  r.evaluation_failed =
      flag == KIN_FIRST_SYSFUNC_ERR || flag == KIN_REPTD_SYSFUNC_ERR || flag == KIN_SYSFUNC_FAIL;
  r.message = data.error.empty() ? describe(flag) : "the residual threw: " + data.error;
  // A stalled step is a success only when the residual is in fact small.
  if (flag == KIN_STEP_LT_STPTOL && r.residual_norm <= 100.0 * options.residual_tolerance) {
    r.converged = true;
    r.message = "converged: step below tolerance with a small residual";
  }
  return r;
}

}  // namespace aw::aircraft
