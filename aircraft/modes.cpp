#include "aircraft/modes.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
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
  m.period_s = m.imag > 0.0 ? 2.0 * std::numbers::pi / m.imag : 0.0;
  m.time_constant_s = m.real != 0.0 ? 1.0 / std::abs(m.real) : 0.0;
  m.time_to_double_s = m.real > 0.0 ? std::numbers::ln2 / m.real : 0.0;
  m.time_to_half_s = m.real < 0.0 ? std::numbers::ln2 / -m.real : 0.0;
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
