#include "aircraft/cvode_handles.hpp"

#include <kinsol/kinsol.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cstdlib>

#include "aircraft/serial_vector.hpp"

namespace aw::aircraft {

int check(int rc, const char* call, FlagName flag_name) {
  if (rc < 0) {
    char* name = flag_name(rc);
    std::string text = std::string(call) + " failed (return code " + std::to_string(rc);
    if (name != nullptr) {
      text += ", ";
      text += name;
      std::free(name);  // the GetReturnFlagName functions allocate with malloc
    }
    throw SundialsError(text + ")");
  }
  return rc;
}

namespace detail {
void free_context(SUNContext c) {
  SUNContext_Free(&c);
}
void free_vector(N_Vector v) {
  N_VDestroy(v);
}
void free_cvode(void* mem) {
  CVodeFree(&mem);
}
void free_kinsol(void* mem) {
  KINFree(&mem);
}
void free_matrix(SUNMatrix m) {
  SUNMatDestroy(m);
}
void free_linear_solver(SUNLinearSolver s) {
  SUNLinSolFree(s);
}
void free_nonlinear_solver(SUNNonlinearSolver s) {
  SUNNonlinSolFree(s);
}
}  // namespace detail

SunContext make_context() {
  SUNContext c = nullptr;
  check(SUNContext_Create(nullptr, &c), "SUNContext_Create");
  return SunContext(c);
}

SunVector make_serial_vector(sunindextype length, SUNContext context) {
  return SunVector(
      use_compiled_kernels(check_ptr(N_VNew_Serial(length, context), "N_VNew_Serial")));
}

}  // namespace aw::aircraft
