// The linear model that keeps a force model's own dynamics: the reduction to the slow
// invariant subspace against systems whose eigenvalues are known by construction, and the
// SportStar's modes (an alpha-dot filter, Cm_alpha_dot = -3.6) against the eigenvalues of
// the integrator's own state equation and against the textbook short-period approximation.
#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <vector>

#include "aircraft/airframe.hpp"
#include "aircraft/equations_of_motion.hpp"
#include "aircraft/modes.hpp"
#include "aircraft/trim.hpp"
#include "common/units.hpp"

using namespace aw::aircraft;
namespace units = aw::units;

namespace {

using Complex = std::complex<double>;

Aircraft load(const char* name) {
  return load_aircraft(std::string(AW_SOURCE_DIR "/data/aircraft/") + name);
}

std::vector<Complex> eigenvalues(const Eigen::MatrixXd& a) {
  const Eigen::EigenSolver<Eigen::MatrixXd> s(a, false);
  return {s.eigenvalues().begin(), s.eigenvalues().end()};
}

// Distance from lambda to the nearest of the given eigenvalues.
double distance_to_nearest(Complex lambda, const std::vector<Complex>& set) {
  double d = std::numeric_limits<double>::infinity();
  for (Complex l : set) d = std::min(d, std::abs(l - lambda));
  return d;
}

const Mode& named(const LinearModel& lm, const std::string& name) {
  const auto it =
      std::find_if(lm.modes.begin(), lm.modes.end(), [&](const Mode& m) { return m.name == name; });
  REQUIRE(it != lm.modes.end());
  return *it;
}

}  // namespace

TEST_CASE("the reduced system carries exactly the slow eigenvalues of the full one") {
  // Slow pair -0.5 +- 2i, fast real roots -30 and -45, mixed by a dense change of basis so
  // that every slow state is coupled to every fast one.
  Eigen::Matrix4d d = Eigen::Matrix4d::Zero();
  d.block<2, 2>(0, 0) << -0.5, 2.0, -2.0, -0.5;
  d(2, 2) = -30.0;
  d(3, 3) = -45.0;
  Eigen::Matrix4d t;
  t << 1.0, 0.3, -0.2, 0.5, 0.1, 1.2, 0.4, -0.3, -0.5, 0.2, 0.9, 0.1, 0.2, -0.4, 0.3, 1.1;
  const Eigen::MatrixXd a = t * d * t.inverse();
  Eigen::MatrixXd b(4, 1);
  b << 0.3, -1.0, 2.0, 0.5;
  const ReducedModel r = reduce_to_slow_subspace(a, b, 2);
  REQUIRE(r.converged);
  const auto slow = eigenvalues(r.a);
  REQUIRE(slow.size() == 2);
  for (Complex l : slow) CHECK(distance_to_nearest(l, {{-0.5, 2.0}, {-0.5, -2.0}}) < 1e-9);
  REQUIRE(r.eliminated_modes.size() == 2);
  CHECK(r.slowest_eliminated_radps == doctest::Approx(30.0));
  // For a constant input the full system settles on the invariant subspace: the kept
  // states' steady response -A^-1 B is the reduced system's -A_red^-1 B_red.
  const Eigen::VectorXd full_steady = -a.fullPivLu().solve(b);
  const Eigen::VectorXd reduced_steady = -r.a.fullPivLu().solve(r.b);
  CHECK((full_steady.head(2) - reduced_steady).norm() < 1e-9 * full_steady.norm());
}

TEST_CASE("states that drive nothing kept (an odometer) do not stop the reduction") {
  // x' = -x + z, z' = x - 10 z (fast), s' = x (integrates, read by nobody; A22 singular).
  Eigen::MatrixXd a(3, 3);
  a << -1.0, 1.0, 0.0, 1.0, -10.0, 0.0, 1.0, 0.0, 0.0;
  const ReducedModel r = reduce_to_slow_subspace(a, Eigen::MatrixXd::Zero(3, 1), 1);
  REQUIRE(r.converged);
  // The [x, z] block has eigenvalues (-11 +- sqrt(81 + 4)) / 2; the slow one is kept.
  CHECK(r.a(0, 0) == doctest::Approx((-11.0 + std::sqrt(85.0)) / 2.0).epsilon(1e-10));
}

TEST_CASE("the SportStar's modes are eigenvalues of the integrator's own state equation") {
  const Aircraft aircraft = load("sportstar.yaml");
  TrimTarget target;
  target.airspeed_mps = 50.0;
  target.altitude_m = 1000.0;
  const TrimResult trimmed = trim(aircraft, target);
  REQUIRE_MESSAGE(trimmed.converged, trimmed.message);
  const LinearModel lm = linearise(aircraft, target, trimmed);

  // The Jacobian of state_derivative on the integrator's vector (ECEF position,
  // quaternion, body velocity and rates, then the model's states): other coordinates than
  // linearise() uses, the same eigenvalues apart from the quaternion's norm direction.
  const std::size_t n = rigid_body_state_size + trimmed.model_x.size();
  std::vector<double> x0(n);
  pack_state(trimmed.state, x0);
  std::copy(trimmed.model_x.begin(), trimmed.model_x.end(),
            x0.begin() + static_cast<std::ptrdiff_t>(rigid_body_state_size));
  Environment env;
  const auto f = [&](const Eigen::VectorXd& x) {
    std::vector<double> xs(x.data(), x.data() + x.size()), xdot(n);
    state_derivative(aircraft.params, aircraft.forces.get(), env, 0.0, xs, trimmed.controls, xdot);
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(xdot.data(), xdot.size()));
  };
  Eigen::VectorXd x(static_cast<Eigen::Index>(n)), h(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    x[k] = x0[i];
    h[k] = i < 3 ? 0.05 : 1e-6 * std::max(1.0, std::abs(x0[i]));
  }
  const auto full = eigenvalues(central_difference_jacobian(f, x, h));

  for (const char* name : {"short period", "phugoid", "Dutch roll", "roll subsidence"}) {
    CAPTURE(name);
    const Mode& m = named(lm, name);
    // The 4x4 blocks leave out the weak coupling through height (density) and heading:
    // well under 1 % of the mode's size for the fast modes, a few % for the phugoid.
    const double tolerance = std::string(name) == "phugoid" ? 0.05 : 0.01;
    CHECK(distance_to_nearest({m.real, m.imag}, full) < tolerance * m.wn_rad_s);
  }
  // Among what the reduction eliminated is the alpha-dot filter, at -1/tau moved a little
  // (within 5 %) by its coupling with alpha, and it too is an eigenvalue of the full system.
  const auto* airframe = dynamic_cast<const Airframe*>(aircraft.forces.get());
  REQUIRE(airframe != nullptr);
  const double filter_pole = -1.0 / airframe->params().aero.alpha_dot_time_constant_s;
  bool filter_found = false;
  for (const Mode& m : lm.force_model_modes) {
    CHECK(distance_to_nearest({m.real, m.imag}, full) < 0.01 * m.wn_rad_s);
    filter_found = filter_found || std::abs(m.real - filter_pole) < 0.05 * -filter_pole;
  }
  CHECK(filter_found);
}

TEST_CASE("the SportStar's short period follows the textbook approximation with M_alpha_dot") {
  // Stevens & Lewis 4.4 (Etkin & Reid 6.4): with alpha-dot in the pitching moment,
  //   wn^2 = Z_alpha M_q / V - M_alpha,   2 zeta wn = -(Z_alpha / V + M_q + M_alpha_dot),
  // the dimensional derivatives taken here from the force model at the trim condition:
  // Z_alpha and M_alpha with the filter following alpha (no alpha-dot), M_q from the
  // pitch rate, M_alpha_dot from the filter state, alpha_dot = (alpha - x_f) / tau.
  const Aircraft aircraft = load("sportstar.yaml");
  const auto* airframe = dynamic_cast<const Airframe*>(aircraft.forces.get());
  REQUIRE(airframe != nullptr);
  TrimTarget target;
  target.airspeed_mps = 50.0;
  target.altitude_m = 1000.0;
  const TrimResult trimmed = trim(aircraft, target);
  REQUIRE_MESSAGE(trimmed.converged, trimmed.message);
  const Mode sp = named(linearise(aircraft, target, trimmed), "short period");

  Environment env;
  const FlightCondition fc0 = flight_condition(aircraft.params, env, 0.0, trimmed.state, true);
  const double v = fc0.v_air_b_mps.norm(), m = aircraft.params.mass.mass_kg;
  const double iyy = aircraft.params.mass.inertia_kgm2(1, 1);
  // The filter state is the one that sits at alpha in the trim.
  std::size_t filter = trimmed.model_x.size();
  for (std::size_t i = 0; i < trimmed.model_x.size(); ++i) {
    if (std::abs(trimmed.model_x[i] - trimmed.alpha_rad) < 1e-12) filter = i;
  }
  REQUIRE(filter < trimmed.model_x.size());
  // The other model states (engine) stay at their trim values.
  const auto wrench = [&](double d_alpha, double d_q, double d_filter) {
    FlightCondition fc = fc0;
    const double a = trimmed.alpha_rad + d_alpha;
    fc.v_air_b_mps = v * Eigen::Vector3d(std::cos(a), 0.0, std::sin(a));
    fc.omega_b_radps.y() += d_q;
    std::vector<double> xm = trimmed.model_x, xdot(xm.size());
    xm[filter] = a + d_filter;
    return airframe->evaluate(fc, trimmed.controls, xm, xdot);
  };
  const double da = 1e-4, dq = 1e-4, tau = airframe->params().aero.alpha_dot_time_constant_s;
  REQUIRE(tau > 0.0);
  const auto lift = [&](const Wrench& w, double a) {
    return -w.force_b_n.dot(Eigen::Vector3d(-std::sin(a), 0.0, std::cos(a)));
  };
  const double a0 = trimmed.alpha_rad;
  const double z_alpha =
      -(lift(wrench(da, 0, 0), a0 + da) - lift(wrench(-da, 0, 0), a0 - da)) / (2 * da * m);
  const double m_alpha =
      (wrench(da, 0, 0).moment_b_nm.y() - wrench(-da, 0, 0).moment_b_nm.y()) / (2 * da * iyy);
  const double m_q =
      (wrench(0, dq, 0).moment_b_nm.y() - wrench(0, -dq, 0).moment_b_nm.y()) / (2 * dq * iyy);
  // dM/dx_f = -dM/dalpha_dot / tau.
  const double m_alpha_dot =
      -tau * (wrench(0, 0, da).moment_b_nm.y() - wrench(0, 0, -da).moment_b_nm.y()) /
      (2 * da * iyy);
  REQUIRE(m_alpha_dot < 0.0);  // Cm_alpha_dot = -3.6 damps
  const double wn = std::sqrt(z_alpha * m_q / v - m_alpha);
  const double zeta = -(z_alpha / v + m_q + m_alpha_dot) / (2.0 * wn);
  MESSAGE("SportStar short period ", sp.wn_rad_s, " rad/s, zeta ", sp.zeta,
          "; approximation with M_alpha_dot ", wn, " rad/s, zeta ", zeta);
  CAPTURE(wn);
  CAPTURE(zeta);
  // The two-state approximation neglects the speed and flight-path changes: a few % in wn
  // and zeta for a short period 20 times faster than the phugoid. (Holding the filter at
  // its trim value instead turns Cm_alpha_dot into a stiffness -Cm_alpha_dot/tau, and
  // nearly doubles wn.)
  CHECK(sp.wn_rad_s == doctest::Approx(wn).epsilon(0.02).scale(0));
  CHECK(sp.zeta == doctest::Approx(zeta).epsilon(0.05).scale(0));
}

TEST_CASE("the F-16's engine lag follows its throttle alone: its linear model is unchanged") {
  // The power lag of Stevens & Lewis's F-16 is driven by the throttle only, and the
  // actuators by their commands: nothing in the rigid body moves them, so the slow subspace
  // is z = 0 and the reduced matrix is the rigid-body block of the full one.
  const Aircraft aircraft =
      load_aircraft(AW_SOURCE_DIR "/data/aircraft/f16.yaml", /*xcg_mac=*/0.30);  // stable
  TrimTarget target;
  target.airspeed_mps = 502.0 * units::ft;
  target.altitude_m = 0.0;
  const TrimResult trimmed = trim(aircraft, target);
  REQUIRE_MESSAGE(trimmed.converged, trimmed.message);
  const LinearModel lm = linearise(aircraft, target, trimmed);
  REQUIRE(lm.reduction_converged);
  REQUIRE(lm.a_full.rows() > 12);
  CHECK((lm.a - lm.a_full.topLeftCorner(12, 12)).norm() <= 1e-12 * lm.a.norm());
  const auto full = eigenvalues(lm.a_full);
  for (const char* name : {"short period", "phugoid", "Dutch roll", "roll subsidence"}) {
    CAPTURE(name);
    const Mode& m = named(lm, name);
    const double tolerance = std::string(name) == "phugoid" ? 0.05 : 0.01;
    CHECK(distance_to_nearest({m.real, m.imag}, full) < tolerance * m.wn_rad_s);
  }
}
