// The constant description of an aircraft that the equations of motion need, read from
// the aircraft YAML file (sections name, earth, atmosphere, mass, pilot_head_m,
// integrator; the force model's sections are read elsewhere).
//
// Mass properties are given in the aircraft reference frame (a fixed structural point,
// axes x forward, y right, z down); the equations of motion put the body-frame origin at
// the CG, so a point p_ref of the airframe is at r_b = p_ref - cg_ref in body axes.
// Inertia tensor about the CG (thesis eq. 6.14): diagonal Jxx, Jyy, Jzz; off-diagonal
// elements are minus the product integrals (Jxy = int x y dm, ...). Units: SI.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "aircraft/atmosphere.hpp"
#include "aircraft/force_model.hpp"
#include "common/yaml_reader.hpp"

namespace aw::aircraft {

enum class EarthModel {
  wgs84,  // rotating WGS-84 ellipsoid, J2 gravity, position in ECEF
  flat,   // flat, non-rotating Earth with constant gravity, position in local NED
};

struct EarthParams {
  EarthModel model = EarthModel::wgs84;
  double gravity_mps2 = 9.80665;  // flat Earth only
};

struct MassProperties {
  double mass_kg = 1.0;
  Eigen::Vector3d cg_ref_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Identity();  // tensor about the CG
};

// adams: Adams-Moulton with fixed-point iteration; bdf: BDF with a dense Newton solver;
// automatic: Adams in the air and BDF while the landing gear may reach the ground, where
// the tyres and struts make the equations stiff (simulation.hpp).
enum class IntegrationMethod { adams, bdf, automatic };

struct IntegratorParams {
  IntegrationMethod method = IntegrationMethod::adams;
  double rtol = 1e-8;
  double atol = 1e-8;
};

struct AircraftParams {
  std::string name;
  EarthParams earth;
  AtmosphereParams atmosphere;
  MassProperties mass;
  Eigen::Vector3d pilot_head_ref_m = Eigen::Vector3d::Zero();
  IntegratorParams integrator;

  // The pilot's head relative to the CG, body axes.
  Eigen::Vector3d pilot_head_b_m() const { return pilot_head_ref_m - mass.cg_ref_m; }
};

// The inertia tensor from the moments and the product integrals (thesis eq. 6.14).
Eigen::Matrix3d inertia_tensor(double ixx, double iyy, double izz, double ixy, double ixz,
                               double iyz);

// Reads and validates this file's sections of an aircraft file; does not reject other
// top-level keys (the force model reads those). Throws YamlError naming file, key, line.
AircraftParams read_aircraft_params(const YamlMap& root);

// An aircraft: its parameters and what pushes on it (null: a bare rigid body).
struct Aircraft {
  AircraftParams params;
  std::shared_ptr<const ForceModel> forces;
};

// Loads an aircraft file; every key must be known. A file with an aerodynamics section
// gets its force model; one without is a bare rigid body. xcg_mac moves the CG along x
// to that fraction of the mean aerodynamic chord (reference.mac_leading_edge_m, chord_m).
Aircraft load_aircraft(const std::filesystem::path& file,
                       std::optional<double> xcg_mac = std::nullopt);

// Why the aircraft's flaps cannot be set to flaps_deg ("40 deg is outside the flap range of
// NAME, [0, 30] deg"), or empty when they can. An aircraft without flaps (or without an
// airframe force model) takes 0 only.
std::string flap_setting_problem(const Aircraft& aircraft, double flaps_deg);

}  // namespace aw::aircraft
