#include "aircraft/newton_solver.hpp"

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <memory>
#include <stdexcept>

namespace aw::aircraft {
namespace {

// Owners of the SUNDIALS objects, freed in reverse order of creation.
struct KinsolSession {
  SUNContext ctx = nullptr;
  N_Vector u = nullptr, u_scale = nullptr, f_scale = nullptr;
  SUNMatrix jac = nullptr;
  SUNLinearSolver ls = nullptr;
  void* kin = nullptr;
  KinsolSession() = default;
  KinsolSession(const KinsolSession&) = delete;
  KinsolSession& operator=(const KinsolSession&) = delete;
  ~KinsolSession() {
    if (kin) KINFree(&kin);
    if (ls) SUNLinSolFree(ls);
    if (jac) SUNMatDestroy(jac);
    for (N_Vector v : {f_scale, u_scale, u}) {
      if (v) N_VDestroy(v);
    }
    if (ctx) SUNContext_Free(&ctx);
  }
};

struct CallbackData {
  const Residual* residual;
  Eigen::VectorXd x, f;
  std::string error;       // a failure inside the callback, reported to the caller
  std::string last_error;  // KINSOL's own message for a failing flag
};

void check(int rc, const char* call) {
  if (rc < 0)
    throw std::runtime_error(std::string(call) + " failed with code " + std::to_string(rc));
}
template <class T>
T* check_ptr(T* p, const char* call) {
  if (!p) throw std::runtime_error(std::string(call) + " returned null");
  return p;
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
  KinsolSession s;
  check(SUNContext_Create(nullptr, &s.ctx), "SUNContext_Create");
  s.u = check_ptr(N_VNew_Serial(n, s.ctx), "N_VNew_Serial");
  s.u_scale = check_ptr(N_VNew_Serial(n, s.ctx), "N_VNew_Serial");
  s.f_scale = check_ptr(N_VNew_Serial(n, s.ctx), "N_VNew_Serial");
  for (sunindextype i = 0; i < n; ++i) {
    NV_Ith_S(s.u, i) = x0[i];
    NV_Ith_S(s.u_scale, i) = 1.0 / x_scale[i];
    NV_Ith_S(s.f_scale, i) = 1.0 / f_scale[i];
  }
  s.kin = check_ptr(KINCreate(s.ctx), "KINCreate");
  check(KINSetErrHandlerFn(s.kin, kinsol_error, &data), "KINSetErrHandlerFn");
  check(KINInit(s.kin, kinsol_residual, s.u), "KINInit");
  check(KINSetUserData(s.kin, &data), "KINSetUserData");
  s.jac = check_ptr(SUNDenseMatrix(n, n, s.ctx), "SUNDenseMatrix");
  s.ls = check_ptr(SUNLinSol_Dense(s.u, s.jac, s.ctx), "SUNLinSol_Dense");
  check(KINSetLinearSolver(s.kin, s.ls, s.jac), "KINSetLinearSolver");
  check(KINSetFuncNormTol(s.kin, options.residual_tolerance), "KINSetFuncNormTol");
  check(KINSetScaledStepTol(s.kin, options.step_tolerance), "KINSetScaledStepTol");
  check(KINSetNumMaxIters(s.kin, options.max_iterations), "KINSetNumMaxIters");
  check(KINSetMaxSetupCalls(s.kin, 1), "KINSetMaxSetupCalls");  // a fresh Jacobian each step

  const int flag = KINSol(s.kin, s.u, KIN_LINESEARCH, s.u_scale, s.f_scale);

  NewtonResult r;
  r.x = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(s.u), x0.size());
  KINGetNumNonlinSolvIters(s.kin, &r.iterations);
  KINGetNumFuncEvals(s.kin, &r.residual_evaluations);
  KINGetFuncNorm(s.kin, &r.residual_norm);
  r.converged = flag == KIN_SUCCESS || flag == KIN_INITIAL_GUESS_OK;
  r.message = data.error.empty() ? describe(flag) : "the residual threw: " + data.error;
  // A stalled step is a success only when the residual is in fact small.
  if (flag == KIN_STEP_LT_STPTOL && r.residual_norm <= 100.0 * options.residual_tolerance) {
    r.converged = true;
    r.message = "converged: step below tolerance with a small residual";
  }
  return r;
}

}  // namespace aw::aircraft
