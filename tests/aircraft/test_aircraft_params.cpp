#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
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

TEST_CASE("an aircraft file with an empty name, a CG or head far off, or a tiny mass is refused") {
  CHECK(error_of(replaced("name: box", "name: \"\"")) == "plane.yaml:1: name: must not be empty");
  CHECK(error_of(replaced("name: box", "name: \"  \"")) == "plane.yaml:1: name: must not be empty");
  CHECK(error_of(replaced("mass_kg: 10", "mass_kg: 1e-4")) ==
        "plane.yaml:5: mass.mass_kg: must be at least 0.001 kg (got 0.0001)");
  CHECK(error_of(replaced("mass_kg: 10", "mass_kg: 1e-3")) == "no error");
  CHECK(error_of(replaced("cg_m: [1, 0, 0.5]", "cg_m: [1, 0, 1e9]")) ==
        "plane.yaml:6: mass.cg_m: number 3 of 3 must lie in [-200, 200] (got 1e+09)");
  CHECK(error_of(replaced("cg_m: [1, 0, 0.5]", "cg_m: [-201, 0, 0]")) ==
        "plane.yaml:6: mass.cg_m: number 1 of 3 must lie in [-200, 200] (got -201)");
  CHECK(error_of(replaced("pilot_head_m: [2, 0, 0]", "pilot_head_m: [0, 0, -1e9]")) ==
        "plane.yaml:12: pilot_head_m: number 3 of 3 must lie in [-200, 200] (got -1e+09)");
  // Inside the frame's bounds but 60 m from the CG at (1, 0, 0.5): no cockpit is that far.
  CHECK(error_of(replaced("pilot_head_m: [2, 0, 0]", "pilot_head_m: [1, 60, 0.5]")) ==
        "plane.yaml:12: pilot_head_m: is 60 m from the CG (mass.cg_m); the pilot's head must "
        "be within 50 m of it");
  CHECK(error_of(replaced("pilot_head_m: [2, 0, 0]", "pilot_head_m: [1, 50, 0.5]")) == "no error");
}

TEST_CASE("positions elsewhere in an aircraft file are bounded too") {
  const std::string file = AW_SOURCE_DIR "/data/aircraft/c172p.yaml";
  std::string text;
  {
    std::ifstream in(file);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto error_with = [&](const std::string& from, const std::string& to) {
    std::string s = text;
    const auto at = s.find(from);
    REQUIRE(at != std::string::npos);
    s.replace(at, from.size(), to);
    const auto path = std::filesystem::temp_directory_path() / "aw-bounded-positions.yaml";
    std::ofstream(path) << s;
    try {
      (void)load_aircraft(path);
    } catch (const YamlError& e) {
      return std::string(e.what()).substr(path.string().size());
    }
    return std::string("no error");
  };
  CHECK(error_with("aero_reference_m: [-1.09728", "aero_reference_m: [-1e9") ==
        ":40: reference.aero_reference_m: number 1 of 3 must lie in [-200, 200] (got -1e+09)");
  CHECK(
      error_with("position_m: [0.95758", "position_m: [1e9")
          .ends_with("thrust_line.position_m: number 1 of 3 must lie in [-200, 200] (got 1e+09)"));
  CHECK(error_with("position_m: [0.17272, 0.00000, 0.49530]", "position_m: [0.17272, 0, 250]")
            .ends_with("position_m: number 3 of 3 must lie in [-200, 200] (got 250)"));
  CHECK(error_with("position_m: [0.17272, 0.00000, 0.49530]", "position_m: [0.17272, 0, 250]")
            .starts_with(":307: gear.contacts[0]."));
  CHECK(error_with("", "") == "no error");
}

TEST_CASE("a CG moved along the MAC keeps the pilot's head within 50 m of it") {
  std::string text;
  {
    std::ifstream in(AW_SOURCE_DIR "/data/aircraft/f16.yaml");
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  // A 100 m chord (the largest accepted): 0.6 of it puts the CG 60 m behind the leading
  // edge, 64.6 m from the head at x = 4.572 m.
  const std::string from = "chord_m: 3.450336";
  REQUIRE(text.find(from) != std::string::npos);
  text.replace(text.find(from), from.size(), "chord_m: 100");
  const auto path = std::filesystem::temp_directory_path() / "aw-long-chord.yaml";
  std::ofstream(path) << text;
  CHECK(load_aircraft(path, 0.4).params.mass.cg_ref_m.x() == doctest::Approx(-40.0));
  CHECK_THROWS_WITH_AS(load_aircraft(path, 0.6), doctest::Contains(":26: pilot_head_m: is 64.57"),
                       YamlError);
}

TEST_CASE("load_aircraft names a missing file") {
  CHECK_THROWS_WITH_AS(load_aircraft("/nonexistent/plane.yaml"),
                       "/nonexistent/plane.yaml: cannot open file", YamlError);
}
