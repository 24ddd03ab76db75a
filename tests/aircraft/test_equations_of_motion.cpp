#include <doctest/doctest.h>

#include <cmath>

#include "aircraft/equations_of_motion.hpp"
#include "tests/aircraft/rigid_bodies.hpp"

using namespace aw::aircraft;
using namespace aw::aircraft::test;

TEST_CASE("the derivative is Euler's equations in principal axes, whatever the tensor's axes") {
  // J = R D R^T: in principal axes Euler's equations give D w' = -(w x D w); rotate back.
  const Eigen::Matrix3d rot = rotation_from_euler({0.4, -0.3, 1.1});
  const Eigen::Vector3d d(3.0, 5.0, 6.0);
  AircraftParams p = body(EarthModel::flat, rot * d.asDiagonal() * rot.transpose());
  RigidBodyState s;
  s.omega_b_radps = {0.7, -1.3, 0.4};
  const Eigen::Vector3d wp = rot.transpose() * s.omega_b_radps;  // principal components
  const Eigen::Vector3d wdot_p((d[1] - d[2]) * wp[1] * wp[2] / d[0],
                               (d[2] - d[0]) * wp[2] * wp[0] / d[1],
                               (d[0] - d[1]) * wp[0] * wp[1] / d[2]);
  const MotionEvaluation e = evaluate_motion(p, nullptr, {}, 0.0, s, {}, {}, {});
  CHECK((e.rates.omega_dot_b_radps2 - rot * wdot_p).norm() < 1e-12);
  // At rest, level, flat: dv/dt = (0, 0, g), the head reads nothing in free fall.
  CHECK((evaluate_motion(p, nullptr, {}, 0.0, RigidBodyState{}, {}, {}, {}).rates.v_b_dot_mps2 -
         Eigen::Vector3d(0, 0, 9.80665))
            .norm() < 1e-15);
}

TEST_CASE("rotor angular momentum precesses the body: gyroscopic term of eq. 6.16") {
  // A constant rotor momentum h along x and a body pitch rate q: the moment of eq. 6.16
  // is -omega x h = -(0, q, 0) x (h, 0, 0) = (0, 0, q h), a yaw acceleration q h / Izz.
  class Rotor : public ForceModel {
   public:
    Wrench evaluate(const FlightCondition&, const ControlInputs&, std::span<const double>,
                    std::span<double>) const override {
      Wrench w;
      w.rotor_momentum_b_kgm2ps = {160.0, 0.0, 0.0};
      return w;
    }
  };
  const AircraftParams p = body(EarthModel::flat, Eigen::Vector3d(100, 200, 400).asDiagonal());
  RigidBodyState s;
  s.omega_b_radps = {0.0, 0.5, 0.0};
  const Rotor rotor;
  const MotionEvaluation e = evaluate_motion(p, &rotor, {}, 0.0, s, {}, {}, {});
  CHECK(e.rates.omega_dot_b_radps2.z() == doctest::Approx(0.5 * 160.0 / 400.0));
  CHECK(std::abs(e.rates.omega_dot_b_radps2.x()) < 1e-15);
}

TEST_CASE("wind and turbulence enter the air-relative velocity only") {
  AircraftParams p = body(EarthModel::flat, asymmetric);
  RigidBodyState s;
  s.v_b_mps = {50.0, 0.0, 0.0};
  Environment env;
  env.wind_ned_mps = {-10.0, 5.0, 0.0};  // a head wind from the north, from the west
  env.gust_b_mps = {0.0, 0.0, 1.5};
  const FlightCondition c = flight_condition(p, env, 0.0, s);
  CHECK((c.v_air_b_mps - Eigen::Vector3d(60.0, -5.0, -1.5)).norm() < 1e-12);
  CHECK((c.v_ned_mps - Eigen::Vector3d(50.0, 0.0, 0.0)).norm() < 1e-12);
}

TEST_CASE("specific force at a point: rigid-body kinematics of an accelerometer") {
  // Free fall (no force) while spinning up: the CG reads nothing; a point r from it reads
  // omega_dot x r + omega x (omega x r), here with omega = (0, 0, 2) and a body whose
  // products of inertia make omega_dot non-zero.
  const AircraftParams p = body(EarthModel::flat, asymmetric);
  RigidBodyState s;
  s.omega_b_radps = {0.0, 0.0, 2.0};
  const MotionEvaluation e = evaluate_motion(p, nullptr, {}, 0.0, s, {}, {}, {});
  CHECK(specific_force_at(e, s, Eigen::Vector3d::Zero()).norm() < 1e-12);
  const Eigen::Vector3d r(1.0, 0.5, -0.4);
  const Eigen::Vector3d wdot = e.rates.omega_dot_b_radps2;
  const Eigen::Vector3d expected(-4.0 * r.x() + (wdot.y() * r.z() - wdot.z() * r.y()),
                                 -4.0 * r.y() + (wdot.z() * r.x() - wdot.x() * r.z()),
                                 wdot.x() * r.y() - wdot.y() * r.x());
  CHECK((specific_force_at(e, s, r) - expected).norm() < 1e-12);
  CHECK(wdot.norm() > 1e-3);
}
