// Rigid bodies and start conditions shared by the aircraft tests.
#pragma once

#include "aircraft/aircraft_params.hpp"
#include "aircraft/simulation.hpp"

namespace aw::aircraft::test {

inline AircraftParams body(EarthModel earth, const Eigen::Matrix3d& inertia, double tol = 1e-10) {
  AircraftParams p;
  p.name = "test body";
  p.earth.model = earth;
  p.mass.mass_kg = 500.0;
  p.mass.cg_ref_m = {1.0, 0.0, 0.0};
  p.mass.inertia_kgm2 = inertia;
  p.pilot_head_ref_m = {2.0, 0.5, -0.4};
  p.integrator.rtol = tol;
  p.integrator.atol = tol;
  return p;
}

// An asymmetric tensor with products of inertia (principal moments about 1190, 1820, 2600).
inline const Eigen::Matrix3d asymmetric =
    inertia_tensor(1200.0, 1800.0, 2600.0, 30.0, 120.0, -20.0);

// Start conditions. (Aggregate initialisation with {} would leave Eigen vectors
// uninitialised, so the tests build them here.)
inline InitialCondition at_height(double alt_m,
                                  const Eigen::Vector3d& omega_b = Eigen::Vector3d::Zero()) {
  InitialCondition ic;
  ic.position.alt_m = alt_m;
  ic.omega_b_radps = omega_b;
  return ic;
}

// Far below: bodies in these tests fall for as long as they like.
inline EnvironmentSettings no_ground() {
  EnvironmentSettings env;
  env.ground_elevation_m = -1e7;
  return env;
}

}  // namespace aw::aircraft::test
