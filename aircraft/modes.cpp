#include "aircraft/modes.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

namespace aw::aircraft {
namespace {

using Complex = std::complex<double>;

// Eigenvalues split into complex pairs (one member, imag > 0) and real roots.
struct Roots {
  std::vector<Complex> pairs;
  std::vector<double> reals;
};

Roots roots_of(const Eigen::Matrix4d& a) {
  const Eigen::EigenSolver<Eigen::Matrix4d> solver(a, false);
  Roots r;
  for (const Complex& l : solver.eigenvalues()) {
    // A root counts as real when its imaginary part is negligible against its size.
    if (std::abs(l.imag()) <= 1e-9 * std::max(1.0, std::abs(l))) {
      r.reals.push_back(l.real());
    } else if (l.imag() > 0.0) {
      r.pairs.push_back(l);
    }
  }
  std::sort(r.pairs.begin(), r.pairs.end(),
            [](Complex x, Complex y) { return std::abs(x) > std::abs(y); });  // fastest first
  std::sort(r.reals.begin(), r.reals.end(),
            [](double x, double y) { return std::abs(x) > std::abs(y); });
  return r;
}

}  // namespace

Mode mode_of(Complex lambda, std::string name) {
  Mode m;
  m.name = std::move(name);
  m.real = lambda.real();
  m.imag = std::abs(lambda.imag());
  m.wn_rad_s = std::abs(lambda);
  m.zeta = m.wn_rad_s > 0.0 ? -m.real / m.wn_rad_s : 0.0;
  if (m.imag > 0.0) m.period_s = 2.0 * std::numbers::pi / m.imag;
  // A divergent mode has no time constant to settle with: it has a time to double.
  if (m.real < 0.0) {
    m.time_constant_s = -1.0 / m.real;
    m.time_to_half_s = std::numbers::ln2 / -m.real;
  }
  if (m.real > 0.0) m.time_to_double_s = std::numbers::ln2 / m.real;
  return m;
}

std::vector<Mode> longitudinal_modes(const Eigen::Matrix4d& a_long) {
  const Roots r = roots_of(a_long);
  std::vector<Mode> out;
  if (r.pairs.size() == 2) {
    out.push_back(mode_of(r.pairs[0], "short period"));
    out.push_back(mode_of(r.pairs[1], "phugoid"));
  } else if (r.pairs.size() == 1) {
    // One oscillation and two real roots: if the real roots are the fast ones the short
    // period is over-damped and the oscillation is the phugoid; otherwise the reverse.
    const double fastest_real = r.reals.empty() ? 0.0 : std::abs(r.reals.front());
    const bool pair_is_phugoid = fastest_real > std::abs(r.pairs[0]);
    out.push_back(mode_of(r.pairs[0], pair_is_phugoid ? "phugoid" : "short period"));
    for (double s : r.reals) {
      out.push_back(mode_of(s, pair_is_phugoid ? "short period (real)" : "phugoid (real)"));
    }
  } else {
    for (std::size_t i = 0; i < r.reals.size(); ++i) {
      out.push_back(mode_of(r.reals[i], i < 2 ? "short period (real)" : "phugoid (real)"));
    }
  }
  return out;
}

std::vector<Mode> lateral_modes(const Eigen::Matrix4d& a_lat) {
  const Roots r = roots_of(a_lat);
  std::vector<Mode> out;
  if (r.pairs.size() == 1 && r.reals.size() == 2) {
    out.push_back(mode_of(r.pairs[0], "Dutch roll"));
    out.push_back(mode_of(r.reals[0], "roll subsidence"));
    out.push_back(mode_of(r.reals[1], "spiral"));
  } else {
    // A coupled roll-spiral oscillation or four real roots: no classical naming applies.
    for (Complex p : r.pairs) out.push_back(mode_of(p, "lateral (oscillatory)"));
    for (double s : r.reals) out.push_back(mode_of(s, "lateral (real)"));
  }
  return out;
}

namespace {

// Indices of the fast states (those after n_slow) that the kept dynamics depend on, directly
// or through other such states.
std::vector<Eigen::Index> coupled_states(const Eigen::MatrixXd& a, Eigen::Index n_slow) {
  const Eigen::Index n = a.rows();
  std::vector<bool> needed(static_cast<std::size_t>(n), false);
  for (Eigen::Index i = 0; i < n_slow; ++i) needed[static_cast<std::size_t>(i)] = true;
  for (bool grew = true; grew;) {
    grew = false;
    for (Eigen::Index k = n_slow; k < n; ++k) {
      if (needed[static_cast<std::size_t>(k)]) continue;
      for (Eigen::Index i = 0; i < n; ++i) {
        if (i != k && needed[static_cast<std::size_t>(i)] && a(i, k) != 0.0) {
          needed[static_cast<std::size_t>(k)] = grew = true;
          break;
        }
      }
    }
  }
  std::vector<Eigen::Index> out;
  for (Eigen::Index k = n_slow; k < n; ++k) {
    if (needed[static_cast<std::size_t>(k)]) out.push_back(k);
  }
  return out;
}

}  // namespace

ReducedModel reduce_to_slow_subspace(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                     Eigen::Index n_slow) {
  using Eigen::MatrixXd;
  ReducedModel out;
  out.slowest_eliminated_radps = std::numeric_limits<double>::infinity();
  const std::vector<Eigen::Index> fast = coupled_states(a, n_slow);
  const auto m = static_cast<Eigen::Index>(fast.size());
  const MatrixXd a11 = a.topLeftCorner(n_slow, n_slow);
  const MatrixXd b1 = b.topRows(n_slow);
  out.a = a11;
  out.b = b1;
  if (m == 0) return out;
  MatrixXd a12(n_slow, m), a21(m, n_slow), a22(m, m), b2(m, b.cols());
  for (Eigen::Index k = 0; k < m; ++k) {
    const Eigen::Index ik = fast[static_cast<std::size_t>(k)];
    a12.col(k) = a.block(0, ik, n_slow, 1);
    a21.row(k) = a.block(ik, 0, 1, n_slow);
    b2.row(k) = b.row(ik);
    for (Eigen::Index l = 0; l < m; ++l) a22(k, l) = a(ik, fast[static_cast<std::size_t>(l)]);
  }
  const Eigen::FullPivLU<MatrixXd> a22_lu(a22);
  if (!a22_lu.isInvertible()) {
    out.converged = false;
    return out;
  }
  MatrixXd h = -a22_lu.solve(a21);
  const auto residual = [&](const MatrixXd& hh) {
    return MatrixXd(hh * (a11 + a12 * hh) - a21 - a22 * hh);
  };
  const double scale = a21.norm() + a22.norm() + a11.norm() + 1e-300;
  const MatrixXd eye_m = MatrixXd::Identity(m, m);
  MatrixXd r = residual(h);
  out.converged = false;
  for (int it = 0; it < 50; ++it) {
    if (r.norm() <= 1e-13 * scale) {
      out.converged = true;
      break;
    }
    // Newton: (H A12 - A22) dH + dH (A11 + A12 H) = -R, a Sylvester equation written with
    // vec(P X Q) = (Q^T kron P) vec(X) (column-major vec).
    const MatrixXd p = h * a12 - a22, q = a11 + a12 * h;
    MatrixXd kron = MatrixXd::Zero(m * n_slow, m * n_slow);
    for (Eigen::Index j = 0; j < n_slow; ++j) {
      kron.block(j * m, j * m, m, m) += p;
      for (Eigen::Index i = 0; i < n_slow; ++i) kron.block(j * m, i * m, m, m) += q(i, j) * eye_m;
    }
    const Eigen::VectorXd rhs = -Eigen::Map<const Eigen::VectorXd>(r.data(), r.size());
    const Eigen::VectorXd dh = kron.fullPivLu().solve(rhs);
    if (!dh.allFinite()) break;
    h += Eigen::Map<const MatrixXd>(dh.data(), m, n_slow);
    r = residual(h);
  }
  if (!out.converged) {
    out.a = a11;  // the model's states held at their trim values
    return out;
  }
  const MatrixXd f = a22 - h * a12;
  const MatrixXd k = f.fullPivLu().solve(h * b1 - b2);
  out.a = a11 + a12 * h;
  out.b = b1 + a12 * k;
  const Eigen::EigenSolver<MatrixXd> solver(f, false);
  for (const Complex& l : solver.eigenvalues()) {
    out.slowest_eliminated_radps = std::min(out.slowest_eliminated_radps, std::abs(l));
    if (l.imag() >= 0.0) out.eliminated_modes.push_back(mode_of(l, "force model"));
  }
  return out;
}

Eigen::MatrixXd central_difference_jacobian(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f, const Eigen::VectorXd& x,
    const Eigen::VectorXd& steps) {
  const Eigen::VectorXd f0 = f(x);
  Eigen::MatrixXd j(f0.size(), x.size());
  Eigen::VectorXd xp = x;
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    const double h = steps[k];
    xp[k] = x[k] + h;
    const Eigen::VectorXd fp = f(xp);
    xp[k] = x[k] - h;
    const Eigen::VectorXd fm = f(xp);
    xp[k] = x[k];
    j.col(k) = (fp - fm) / (2.0 * h);
  }
  return j;
}

}  // namespace aw::aircraft
