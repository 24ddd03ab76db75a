#include <doctest/doctest.h>

#include <string>

#include "common/yaml_reader.hpp"

using aw::YamlError;
using aw::YamlMap;

namespace {

std::string error_of(auto&& f) {
  try {
    f();
  } catch (const YamlError& e) {
    return e.what();
  }
  return "no error";
}

constexpr const char* body =
    "mass_kg: 1043\n"
    "inertia:\n"
    "  ixx_kgm2: 1285\n"
    "  iyy_kgm2: -3\n"
    "pilot_head_m: [1.2, -0.3, -0.6]\n"
    "legs:\n"
    "  - {length_m: 0.5}\n"
    "  - {length_m: .nan}\n";

}  // namespace

TEST_CASE("values are read with their types and ranges") {
  const YamlMap root = YamlMap::load_string(body, "plane.yaml");
  CHECK(root.positive("mass_kg") == 1043.0);
  CHECK(root.array<3>("pilot_head_m")[1] == -0.3);
  CHECK(root.get_or<double>("absent_kg", 7.0) == 7.0);
  CHECK(root.map("inertia").get<double>("ixx_kgm2") == 1285.0);
  CHECK(root.list("legs").size() == 2);
}

TEST_CASE("errors name the file, the line and the dotted key") {
  const YamlMap root = YamlMap::load_string(body, "plane.yaml");
  CHECK(error_of([&] { (void)root.map("inertia").positive("iyy_kgm2"); }) ==
        "plane.yaml:4: inertia.iyy_kgm2: must be positive (got -3)");
  CHECK(error_of([&] { (void)root.get<double>("wing_m2"); }) ==
        "plane.yaml:1: wing_m2: required key is missing");
  CHECK(error_of([&] { (void)root.array<2>("pilot_head_m"); }) ==
        "plane.yaml:5: pilot_head_m: expected a list of 2 numbers, got 3");
  CHECK(error_of([&] { (void)root.list("legs").map(1).get<double>("length_m"); }) ==
        "plane.yaml:8: legs[1].length_m: must be a finite number");
}

TEST_CASE("a key nobody read is an unknown key") {
  const YamlMap root = YamlMap::load_string("mass_kg: 3\nmass_kgs: 4\n", "t.yaml");
  (void)root.get<double>("mass_kg");
  CHECK(error_of([&] { root.finish(); }) == "t.yaml:2: mass_kgs: unknown key");
}

TEST_CASE("malformed YAML and missing files are named") {
  CHECK(error_of([] {
          (void)YamlMap::load_string("a: [1, 2\n", "bad.yaml");
        }).starts_with("bad.yaml:"));
  CHECK(error_of([] { (void)YamlMap::load_string("- 1\n- 2\n", "list.yaml"); }) ==
        "list.yaml:1: expected a mapping");
  CHECK(error_of([] { (void)YamlMap::load_file("/nonexistent/x.yaml"); }) ==
        "/nonexistent/x.yaml: cannot open file");
}
