#include "aircraft/aircraft_params.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

#include "aircraft/airframe.hpp"
#include "aircraft/reference_point.hpp"
#include "common/units.hpp"

namespace aw::aircraft {

Eigen::Matrix3d inertia_tensor(double ixx, double iyy, double izz, double ixy, double ixz,
                               double iyz) {
  Eigen::Matrix3d j;
  j << ixx, -ixy, -ixz,  //
      -ixy, iyy, -iyz,   //
      -ixz, -iyz, izz;
  return j;
}

namespace {

// The lightest aircraft worth flying here: a 1 g indoor free-flight model. Below it the
// mass is a unit slip (grams or tonnes typed as kg) or zero in all but name, and the
// accelerations of any force in the file would be absurd.
constexpr double min_mass_kg = 1e-3;

// The pilot's head is in the cockpit: the An-225's, the farthest from its CG of any
// aircraft flown, is about 35 m ahead of it. Farther than this and the head's specific
// force (omega x omega x r, alpha x r) is an artefact of a typo, not of the flight.
constexpr double max_head_from_cg_m = 50.0;

void check_head_near_cg(const YamlMap& root, const AircraftParams& params, const char* cg_from) {
  const double d = params.pilot_head_b_m().norm();
  if (!(d <= max_head_from_cg_m)) {
    root.fail("pilot_head_m", "is " + format_number(d) + " m from the CG (" + cg_from +
                                  "); the pilot's head must be within " +
                                  format_number(max_head_from_cg_m) + " m of it");
  }
}

EarthParams read_earth(const YamlMap& root) {
  EarthParams earth;
  const auto section = root.optional_map("earth");
  if (!section) return earth;
  const auto model = section->get<std::string>("model");
  if (model == "wgs84") {
    earth.model = EarthModel::wgs84;
  } else if (model == "flat") {
    earth.model = EarthModel::flat;
    earth.gravity_mps2 =
        section->has("gravity_mps2") ? section->positive("gravity_mps2", 100.0) : 9.80665;
  } else {
    section->fail("model", "must be 'wgs84' or 'flat' (got '" + model + "')");
  }
  section->finish();
  return earth;
}

AtmosphereParams read_atmosphere(const YamlMap& root) {
  AtmosphereParams atmosphere;
  const auto section = root.optional_map("atmosphere");
  if (!section) return atmosphere;
  const auto model = section->get<std::string>("model");
  if (model == "isa") {
    atmosphere.model = AtmosphereModel::isa1976;
    atmosphere.temperature_offset_k = section->has("temperature_offset_k")
                                          ? section->in_range("temperature_offset_k", -100.0, 100.0)
                                          : 0.0;
  } else if (model == "stevens-lewis") {
    atmosphere.model = AtmosphereModel::stevens_lewis;
  } else {
    section->fail("model", "must be 'isa' or 'stevens-lewis' (got '" + model + "')");
  }
  section->finish();
  return atmosphere;
}

MassProperties read_mass(const YamlMap& root) {
  const YamlMap section = root.map("mass");
  MassProperties mass;
  // Bounds far past any aircraft (an An-225 is 640 t, an A380's yaw inertia 1e8 kg m^2).
  mass.mass_kg = section.positive("mass_kg", 1e6);
  if (mass.mass_kg < min_mass_kg) {
    section.fail("mass_kg", "must be at least " + format_number(min_mass_kg) + " kg (got " +
                                format_number(mass.mass_kg) + ")");
  }
  mass.cg_ref_m = reference_point(section, "cg_m");
  const YamlMap in = section.map("inertia");
  mass.inertia_kgm2 =
      inertia_tensor(in.positive("ixx_kgm2", 1e10), in.positive("iyy_kgm2", 1e10),
                     in.positive("izz_kgm2", 1e10), in.get_or<double>("ixy_kgm2", 0.0),
                     in.get_or<double>("ixz_kgm2", 0.0), in.get_or<double>("iyz_kgm2", 0.0));
  in.finish();
  // A real mass distribution has a positive definite tensor whose principal moments obey
  // the triangle inequality (each at most the sum of the other two).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(mass.inertia_kgm2);
  const Eigen::Vector3d principal = eig.eigenvalues();
  if (!(principal.minCoeff() > 0.0)) {
    std::ostringstream why;
    why << "inertia tensor is not positive definite (principal moments " << principal.transpose()
        << " kg m^2)";
    section.fail("inertia", why.str());
  }
  if (principal[2] > (principal[0] + principal[1]) * (1.0 + 1e-12)) {
    std::ostringstream why;
    why << "principal moments " << principal.transpose()
        << " kg m^2 violate the triangle inequality: no mass distribution has them";
    section.fail("inertia", why.str());
  }
  section.finish();
  return mass;
}

IntegratorParams read_integrator(const YamlMap& root) {
  IntegratorParams integrator;
  const auto section = root.optional_map("integrator");
  if (!section) return integrator;
  const auto method = section->get_or<std::string>("method", "adams");
  if (method == "adams") {
    integrator.method = IntegrationMethod::adams;
  } else if (method == "bdf") {
    integrator.method = IntegrationMethod::bdf;
  } else if (method == "auto") {
    integrator.method = IntegrationMethod::automatic;
  } else {
    section->fail("method", "must be 'adams', 'bdf' or 'auto' (got '" + method + "')");
  }
  if (section->has("rtol")) integrator.rtol = section->in_range("rtol", 1e-14, 1e-2);
  if (section->has("atol")) integrator.atol = section->in_range("atol", 1e-16, 1.0);
  section->finish();
  return integrator;
}

}  // namespace

AircraftParams read_aircraft_params(const YamlMap& root) {
  AircraftParams params;
  params.name = root.get<std::string>("name");
  if (params.name.find_first_not_of(" \t") == std::string::npos) {
    root.fail("name", "must not be empty");
  }
  params.earth = read_earth(root);
  params.atmosphere = read_atmosphere(root);
  params.mass = read_mass(root);
  params.pilot_head_ref_m = reference_point(root, "pilot_head_m");
  check_head_near_cg(root, params, "mass.cg_m");
  params.integrator = read_integrator(root);
  return params;
}

Aircraft load_aircraft(const std::filesystem::path& file, std::optional<double> xcg_mac) {
  const YamlMap root = YamlMap::load_file(file);
  Aircraft aircraft;
  aircraft.params = read_aircraft_params(root);
  if (xcg_mac) {
    // x of the CG at a fraction of the mean aerodynamic chord behind its leading edge
    // (x forward, so aft is negative); y and z of the CG stay as the file gives them.
    const YamlMap reference = root.map("reference");
    if (!reference.has("mac_leading_edge_m")) {
      reference.fail("a CG given as a fraction of the MAC needs reference.mac_leading_edge_m");
    }
    const double le_x = reference.array<3>("mac_leading_edge_m")[0];
    const double cg_x = le_x - *xcg_mac * reference.positive("chord_m");
    if (!(std::abs(cg_x) <= max_reference_offset_m)) {
      reference.fail("mac_leading_edge_m", "puts the CG at x = " + format_number(cg_x) +
                                               " m; it must lie within " +
                                               format_number(max_reference_offset_m) + " m");
    }
    aircraft.params.mass.cg_ref_m.x() = cg_x;
    check_head_near_cg(root, aircraft.params, "moved along x by the MAC fraction");
  }
  // A file with aerodynamics describes a whole aircraft; without, a bare rigid body.
  if (root.has("aerodynamics")) {
    aircraft.forces = read_force_model(root, aircraft.params.mass.cg_ref_m);
  }
  root.finish();
  return aircraft;
}

std::string flap_setting_problem(const Aircraft& aircraft, double flaps_deg) {
  double lo = 0.0, hi = 0.0;
  if (const auto* a = dynamic_cast<const Airframe*>(aircraft.forces.get())) {
    const SurfaceParams& flaps = a->params().controls[Surface::flaps];
    lo = units::to_deg(flaps.min_rad);
    hi = units::to_deg(flaps.max_rad);
  }
  if (flaps_deg >= lo - 1e-9 && flaps_deg <= hi + 1e-9) return {};
  return format_number(flaps_deg) + " deg is outside the flap range of " + aircraft.params.name +
         ", [" + format_number(lo) + ", " + format_number(hi) + "] deg" +
         (lo == hi ? " (it has no flaps)" : "");
}

}  // namespace aw::aircraft
