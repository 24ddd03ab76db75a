// Linear analysis about an equilibrium: the numerical Jacobian of a state equation and the
// naming of the eigenvalues of its longitudinal and lateral-directional parts as the
// classical aircraft modes (Stevens & Lewis 4.4; Etkin & Reid 6.2 and 6.6).
//
// A mode with eigenvalue lambda = sigma + i omega has natural frequency wn = |lambda|,
// damping ratio zeta = -sigma / wn (a real root: 1 stable, -1 divergent, as MATLAB's damp
// gives), period 2 pi / omega (oscillatory modes), time constant -1 / sigma and time to half
// ln 2 / -sigma when sigma < 0 (of the envelope, when oscillatory), and time to double
// ln 2 / sigma when sigma > 0. A quantity a mode does not have is NaN, not 0: a zero would
// read as an instant oscillation or an instant divergence.
//
// Reduction to the rigid body's slow subspace (singular perturbation, Kokotovic, Khalil &
// O'Reilly ch. 2; the exact form of the quasi-steady approximation): for
//   x' = A11 x + A12 z + B1 u,   z' = A21 x + A22 z + B2 u
// (x the rigid-body states, z a force model's fast states such as actuator lags or an
// alpha-dot filter), z = H x is an invariant subspace when
//   H (A11 + A12 H) = A21 + A22 H,
// solved by Newton's method from H0 = -A22^-1 A21. Then A_red = A11 + A12 H carries exactly
// the slow eigenvalues of the full system and F = A22 - H A12 the eliminated ones
// (the block triangular form of [I 0; -H I] A [I 0; H I]). For constant inputs
// z = H x + K u with K = F^-1 (H B1 - B2), so B_red = B1 + A12 K.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace aw::aircraft {

// What a mode lacks (a real mode's period, a stable mode's time to double).
inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

struct Mode {
  std::string name;  // short period, phugoid, Dutch roll, roll subsidence, spiral, ...
  double real = 0.0;
  double imag = 0.0;  // >= 0: one entry per complex pair
  double wn_rad_s = 0.0;
  double zeta = 0.0;
  double period_s = kNoValue;          // 2 pi / omega; NaN for real modes
  double time_constant_s = kNoValue;   // -1 / sigma for sigma < 0, else NaN
  double time_to_double_s = kNoValue;  // ln 2 / sigma for sigma > 0, else NaN
  double time_to_half_s = kNoValue;    // ln 2 / -sigma for sigma < 0, else NaN
};

// The mode quantities of one eigenvalue (named by the caller).
Mode mode_of(std::complex<double> lambda, std::string name);

// Names the eigenvalues of a longitudinal system (4 states: u, w or alpha, q, theta, in
// any order): the faster oscillatory pair is the short period, the slower the phugoid.
// When the short period is over-damped it appears as two real roots, named
// "short period (real)"; a real pair of slow roots is "phugoid (real)".
std::vector<Mode> longitudinal_modes(const Eigen::Matrix4d& a_long);

// Names the eigenvalues of a lateral-directional system (4 states: v or beta, p, r, phi):
// the oscillatory pair is the Dutch roll, the faster real root the roll subsidence, the
// slower the spiral. Without a complex pair the roots are named "lateral (real)".
std::vector<Mode> lateral_modes(const Eigen::Matrix4d& a_lat);

struct ReducedModel {
  Eigen::MatrixXd a, b;                // A_red, B_red
  std::vector<Mode> eliminated_modes;  // eigenvalues of F, named "force model"
  // Smallest |lambda| among the eliminated eigenvalues (infinity when none): when it is not
  // well above the rigid-body modes the split between "rigid body" and "force model" is a
  // choice, not a separation of time scales.
  double slowest_eliminated_radps = 0.0;
  bool converged = true;  // false: H was not found and the model states are held instead
};

// Reduces the system (a, b) whose first n_slow states are kept. Model states that nothing
// kept depends on (an odometer) are dropped first: they cannot change the kept dynamics.
ReducedModel reduce_to_slow_subspace(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                     Eigen::Index n_slow);

// Central-difference Jacobian of f at x: column j is (f(x + h_j e_j) - f(x - h_j e_j)) / 2 h_j.
Eigen::MatrixXd central_difference_jacobian(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f, const Eigen::VectorXd& x,
    const Eigen::VectorXd& steps);

}  // namespace aw::aircraft
