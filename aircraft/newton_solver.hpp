// Solving F(x) = 0 with SUNDIALS KINSOL: Newton's method with a line search (KIN_LINESEARCH),
// a dense finite-difference Jacobian rebuilt every iteration (full Newton), and scaling of
// unknowns and residuals so that mixed units (radians, throttle fraction, m/s^2) weigh
// alike. This is the engine of the trim solver; it knows nothing about aircraft.
//
// The residual callback returns false when F cannot be evaluated at x (outside a table,
// a non-finite value): KINSOL then treats the point as a recoverable failure and shortens
// the step. An exception thrown by the callback ends the solve; its message is reported.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>

namespace aw::aircraft {

struct NewtonOptions {
  double residual_tolerance = 1e-10;  // on the scaled max-norm of F
  double step_tolerance = 1e-13;      // on the scaled step
  long max_iterations = 200;
};

struct NewtonResult {
  Eigen::VectorXd x;
  bool converged = false;
  long iterations = 0;
  long residual_evaluations = 0;
  double residual_norm = 0.0;      // scaled max-norm of F at x
  std::string message;             // why it stopped, in words
  bool evaluation_failed = false;  // it stopped because the residual could not be evaluated
};

using Residual = std::function<bool(const Eigen::VectorXd& x, Eigen::VectorXd& f)>;

// x_scale and f_scale are typical magnitudes of the unknowns and residuals (KINSOL's
// uscale and fscale are their reciprocals).
NewtonResult solve_newton(const Residual& residual, const Eigen::VectorXd& x0,
                          const Eigen::VectorXd& x_scale, const Eigen::VectorXd& f_scale,
                          const NewtonOptions& options = {});

}  // namespace aw::aircraft
