// Move-only owners of the SUNDIALS 6.4 handles the integrator (CVODE) and the trim solver
// (KINSOL) use, and the one check() that turns a failed call into an exception naming it.
//
// SUNDIALS return codes: negative is a failure; zero and positive are success or
// information (e.g. CV_ROOT_RETURN), so check() throws only on negative codes.
#pragma once

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nonlinearsolver.h>

#include <stdexcept>
#include <string>
#include <utility>

namespace aw::aircraft {

class SundialsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws SundialsError("CVodeInit failed (return code -22, CV_ILL_INPUT)") for rc < 0;
// the flag's name comes from the solver's own GetReturnFlagName (CVODE's by default,
// KINGetReturnFlagName for KINSOL calls).
using FlagName = char* (*)(long int);
int check(int rc, const char* call, FlagName flag_name = CVodeGetReturnFlagName);
// For constructors that return a pointer: throws when it is null.
template <class T>
T* check_ptr(T* p, const char* call) {
  if (p == nullptr) throw SundialsError(std::string(call) + " failed (out of memory)");
  return p;
}

// One owner template: a handle and the function that frees it.
template <class Handle, void (*Free)(Handle)>
class UniqueHandle {
 public:
  UniqueHandle() = default;
  explicit UniqueHandle(Handle h) : h_(h) {}
  UniqueHandle(const UniqueHandle&) = delete;
  UniqueHandle& operator=(const UniqueHandle&) = delete;
  UniqueHandle(UniqueHandle&& o) noexcept : h_(std::exchange(o.h_, nullptr)) {}
  UniqueHandle& operator=(UniqueHandle&& o) noexcept {
    if (this != &o) {
      reset();
      h_ = std::exchange(o.h_, nullptr);
    }
    return *this;
  }
  ~UniqueHandle() { reset(); }
  Handle get() const { return h_; }
  void reset() {
    if (h_ != nullptr) Free(h_);
    h_ = nullptr;
  }

 private:
  Handle h_ = nullptr;
};

namespace detail {
void free_context(SUNContext c);
void free_vector(N_Vector v);
void free_cvode(void* mem);
void free_kinsol(void* mem);
void free_matrix(SUNMatrix m);
void free_linear_solver(SUNLinearSolver s);
void free_nonlinear_solver(SUNNonlinearSolver s);
}  // namespace detail

using SunContext = UniqueHandle<SUNContext, detail::free_context>;
using SunVector = UniqueHandle<N_Vector, detail::free_vector>;
using CvodeMemory = UniqueHandle<void*, detail::free_cvode>;
using KinsolMemory = UniqueHandle<void*, detail::free_kinsol>;
using SunMatrix = UniqueHandle<SUNMatrix, detail::free_matrix>;
using SunLinearSolver = UniqueHandle<SUNLinearSolver, detail::free_linear_solver>;
using SunNonlinearSolver = UniqueHandle<SUNNonlinearSolver, detail::free_nonlinear_solver>;

SunContext make_context();
SunVector make_serial_vector(sunindextype length, SUNContext context);

}  // namespace aw::aircraft
