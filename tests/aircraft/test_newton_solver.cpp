#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "aircraft/newton_solver.hpp"

using namespace aw::aircraft;

namespace {
Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double d : v) x[i++] = d;
  return x;
}
}  // namespace

TEST_CASE("a circle meets a line where geometry says") {
  const Residual f = [](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    r[0] = x[0] * x[0] + x[1] * x[1] - 4.0;
    r[1] = x[0] - x[1];
    return true;
  };
  const NewtonResult res = solve_newton(f, vec({1.0, 0.5}), vec({1, 1}), vec({1, 1}));
  CHECK(res.converged);
  CHECK(res.x[0] == doctest::Approx(std::sqrt(2.0)).epsilon(1e-10));
  CHECK(res.x[1] == doctest::Approx(std::sqrt(2.0)).epsilon(1e-10));
  CHECK(res.iterations < 10);  // quadratic convergence from a close guess
}

TEST_CASE("badly scaled unknowns converge when scaled") {
  // x in radians (~0.1), y in newtons (~1e4): the solution is x = 0.05, y = 2e4.
  const Residual f = [](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    r[0] = 2e4 * (std::sin(x[0]) - std::sin(0.05)) - 0.05 * (x[1] - 2e4);
    r[1] = x[1] / 1e4 - 2.0 + 10.0 * (x[0] - 0.05);
    return true;
  };
  const NewtonResult res = solve_newton(f, vec({0.2, 1e4}), vec({0.1, 1e4}), vec({1e3, 1}));
  REQUIRE(res.converged);
  CHECK(res.x[0] == doctest::Approx(0.05).epsilon(1e-8).scale(0));
  CHECK(res.x[1] == doctest::Approx(2e4).epsilon(1e-8));
}

TEST_CASE("an equation without a root is reported, not answered") {
  const Residual f = [](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    r[0] = x[0] * x[0] + 1.0;  // never zero
    return true;
  };
  const NewtonResult res = solve_newton(f, vec({3.0}), vec({1}), vec({1}));
  CHECK_FALSE(res.converged);
  CHECK(res.residual_norm >= 1.0);
  CHECK_FALSE(res.message.empty());
}

TEST_CASE("points the residual cannot evaluate shorten the step and exceptions end the solve") {
  // sqrt is defined only for x >= 0; a full Newton step from x = 4 on x^2 - 1 would go
  // below zero on a poor model; here the residual refuses negative x.
  const Residual guarded = [](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    if (x[0] < 0.0) return false;
    r[0] = std::sqrt(x[0]) - 0.5;
    return true;
  };
  const NewtonResult ok = solve_newton(guarded, vec({9.0}), vec({1}), vec({1}));
  CHECK(ok.converged);
  CHECK(ok.x[0] == doctest::Approx(0.25).epsilon(1e-9));

  const Residual throwing = [](const Eigen::VectorXd&, Eigen::VectorXd&) -> bool {
    throw std::runtime_error("table lookup outside alpha range");
  };
  const NewtonResult bad = solve_newton(throwing, vec({1.0}), vec({1}), vec({1}));
  CHECK_FALSE(bad.converged);
  CHECK(bad.message.find("table lookup outside alpha range") != std::string::npos);
}
