#include <doctest/doctest.h>

#include <string>

#include "aircraft/aircraft_params.hpp"

using namespace aw::aircraft;
using aw::YamlError;
using aw::YamlMap;

namespace {

std::string error_of(const std::string& text) {
  try {
    const YamlMap root = YamlMap::load_string(text, "plane.yaml");
    (void)read_aircraft_params(root);
    root.finish();
  } catch (const YamlError& e) {
    return e.what();
  }
  return "no error";
}

// A valid file; each test breaks one line of it.
const std::string good =
    "name: box\n"                                                // 1
    "earth: {model: flat, gravity_mps2: 9.81}\n"                 // 2
    "atmosphere: {model: isa, temperature_offset_k: 5}\n"        // 3
    "mass:\n"                                                    // 4
    "  mass_kg: 10\n"                                            // 5
    "  cg_m: [1, 0, 0.5]\n"                                      // 6
    "  inertia:\n"                                               // 7
    "    ixx_kgm2: 1\n"                                          // 8
    "    iyy_kgm2: 2\n"                                          // 9
    "    izz_kgm2: 2.5\n"                                        // 10
    "    ixz_kgm2: 0.1\n"                                        // 11
    "pilot_head_m: [2, 0, 0]\n"                                  // 12
    "integrator: {method: bdf, rtol: 1.0e-9, atol: 1.0e-10}\n";  // 13

std::string replaced(const std::string& from, const std::string& to) {
  std::string s = good;
  s.replace(s.find(from), from.size(), to);
  return s;
}

}  // namespace

TEST_CASE("a rigid-body aircraft file is read with its units and the product-of-inertia sign") {
  const AircraftParams p = read_aircraft_params(YamlMap::load_string(good, "plane.yaml"));
  CHECK(p.name == "box");
  CHECK(p.earth.model == EarthModel::flat);
  CHECK(p.earth.gravity_mps2 == 9.81);
  CHECK(p.atmosphere.temperature_offset_k == 5.0);
  CHECK(p.mass.mass_kg == 10.0);
  // Thesis eq. 6.14: the tensor's xz element is minus the product integral.
  CHECK(p.mass.inertia_kgm2(0, 2) == -0.1);
  CHECK(p.mass.inertia_kgm2(2, 0) == -0.1);
  CHECK(p.mass.inertia_kgm2(1, 1) == 2.0);
  // Head relative to the CG: (2, 0, 0) - (1, 0, 0.5).
  CHECK(p.pilot_head_b_m().isApprox(Eigen::Vector3d(1.0, 0.0, -0.5)));
  CHECK(p.integrator.method == IntegrationMethod::bdf);
  CHECK(p.integrator.rtol == 1e-9);
}

TEST_CASE("the bundled rigid-body files load") {
  const Aircraft round = load_aircraft(AW_SOURCE_DIR "/data/aircraft/rigid-body.yaml");
  CHECK(round.params.earth.model == EarthModel::wgs84);
  CHECK(round.forces == nullptr);
  const Aircraft flat = load_aircraft(AW_SOURCE_DIR "/data/aircraft/rigid-body-flat.yaml");
  CHECK(flat.params.earth.model == EarthModel::flat);
  CHECK(flat.params.atmosphere.model == AtmosphereModel::stevens_lewis);
}

TEST_CASE("defaults: WGS-84 Earth, ISA, Adams at 1e-8") {
  const AircraftParams p = read_aircraft_params(YamlMap::load_string(
      "name: b\nmass: {mass_kg: 1, cg_m: [0, 0, 0], inertia: {ixx_kgm2: 1, iyy_kgm2: 1, "
      "izz_kgm2: 1}}\npilot_head_m: [0, 0, 0]\n",
      "d.yaml"));
  CHECK(p.earth.model == EarthModel::wgs84);
  CHECK(p.atmosphere.model == AtmosphereModel::isa1976);
  CHECK(p.integrator.method == IntegrationMethod::adams);
  CHECK(p.integrator.rtol == 1e-8);
}

TEST_CASE("bad aircraft data fails naming the file, the line and the key") {
  CHECK(error_of(replaced("  mass_kg: 10\n", "")) ==
        "plane.yaml:5: mass.mass_kg: required key is missing");
  CHECK(error_of(replaced("mass_kg: 10", "mass_kg: -10")) ==
        "plane.yaml:5: mass.mass_kg: must be positive (got -10)");
  CHECK(
      error_of(replaced("mass_kg: 10", "mass_kgs: 10")).starts_with("plane.yaml:5: mass.mass_kg:"));
  CHECK(error_of(replaced("mass_kg: 10", "mass_kg: .nan")) ==
        "plane.yaml:5: mass.mass_kg: must be a finite number");
  CHECK(error_of(replaced("mass_kg: 10", "mass_kg: 1e308")) ==
        "plane.yaml:5: mass.mass_kg: must be at most 1e+06 (got 1e+308)");
  // A product of inertia larger than the moments: not positive definite.
  CHECK(error_of(replaced("ixz_kgm2: 0.1", "ixz_kgm2: 3"))
            .starts_with("plane.yaml:7: mass.inertia: inertia tensor is not positive definite"));
  // Positive definite but impossible: Izz > Ixx + Iyy.
  CHECK(error_of(replaced("izz_kgm2: 2.5", "izz_kgm2: 3.5"))
            .find("plane.yaml:7: mass.inertia: principal moments") == 0);
  CHECK(error_of(good + "aerodynamics: {}\n") == "plane.yaml:14: aerodynamics: unknown key");
  CHECK(error_of(replaced("  cg_m:", "  cg_ref_m:")) ==
        "plane.yaml:5: mass.cg_m: required key is missing");
  CHECK(error_of(replaced("    ixx_kgm2: 1\n", "    ixx_kgm2: 1\n    ixx_kg: 1\n")) ==
        "plane.yaml:9: mass.inertia.ixx_kg: unknown key");
  CHECK(error_of(replaced("model: flat", "model: round")) ==
        "plane.yaml:2: earth.model: must be 'wgs84' or 'flat' (got 'round')");
  CHECK(error_of(replaced("{model: isa, temperature_offset_k: 5}",
                          "{model: stevens-lewis, "
                          "temperature_offset_k: 5}")) ==
        "plane.yaml:3: atmosphere.temperature_offset_k: unknown key");
  CHECK(error_of(replaced("method: bdf", "method: rk4")) ==
        "plane.yaml:13: integrator.method: must be 'adams', 'bdf' or 'auto' (got 'rk4')");
  CHECK(error_of(replaced("rtol: 1.0e-9", "rtol: 0.5"))
            .starts_with("plane.yaml:13: integrator.rtol: must lie in"));
  CHECK(error_of(replaced("pilot_head_m: [2, 0, 0]", "pilot_head_m: [2, 0]")) ==
        "plane.yaml:12: pilot_head_m: expected a list of 3 numbers, got 2");
}

TEST_CASE("load_aircraft names a missing file") {
  CHECK_THROWS_WITH_AS(load_aircraft("/nonexistent/plane.yaml"),
                       "/nonexistent/plane.yaml: cannot open file", YamlError);
}
