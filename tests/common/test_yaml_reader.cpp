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

TEST_CASE("a bounded list names the number outside its bounds") {
  const YamlMap root = YamlMap::load_string("p: [1, -2, 3]\nq: [0, 1e9, 0]\n", "t.yaml");
  CHECK(root.array<3>("p", -3.0, 3.0) == std::array<double, 3>{1.0, -2.0, 3.0});
  CHECK(error_of([&] { (void)root.array<3>("p", -1.5, 3.0); }) ==
        "t.yaml:1: p: number 2 of 3 must lie in [-1.5, 3] (got -2)");
  CHECK(error_of([&] { (void)root.array<3>("q", -200.0, 200.0); }) ==
        "t.yaml:2: q: number 2 of 3 must lie in [-200, 200] (got 1e+09)");
}

TEST_CASE("expect_only names a key outside the known ones before any is read") {
  const YamlMap root = YamlMap::load_string("s:\n  \xe1\xba\x8b: 1\n  y: 2\n", "t.yaml");
  CHECK(error_of([&] {
          root.map("s").expect_only({"x", "y", "z"});
        }) == "t.yaml:2: s.\xe1\xba\x8b: unknown key (expected x, y, z)");
  CHECK(error_of([&] { root.map("s").expect_only({"\xe1\xba\x8b", "y"}); }) == "no error");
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

TEST_CASE("a key said twice in one mapping is refused at its second line") {
  CHECK(error_of([] { (void)YamlMap::load_string("a: 1\nb: 2\na: 3\n", "t.yaml"); }) ==
        "t.yaml:3: a: duplicate key (first given on line 1)");
  CHECK(error_of([] { (void)YamlMap::load_string("s:\n  l:\n    - {t: 1, t: 7}\n", "t.yaml"); }) ==
        "t.yaml:3: s.l[0].t: duplicate key (first given on line 3)");
  // The same key in two mappings is two keys.
  CHECK(error_of([] { (void)YamlMap::load_string("a: {t: 1}\nb: {t: 2}\n", "t.yaml"); }) ==
        "no error");
}

TEST_CASE("aliases of aliases are read as the nodes they name, not expanded") {
  // Nine levels of ten aliases each: a billion nodes expanded, 1.3 kB of text. Checked
  // once per node the text holds, it loads at once; the value is then no number.
  std::string text = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level <= 9; ++level) {
    const std::string name = std::to_string(level);
    const std::string prev = std::string("*l").append(std::to_string(level - 1));
    text.append("l").append(name).append(": &l").append(name).append(" [").append(prev);
    for (int i = 1; i < 10; ++i) text.append(", ").append(prev);
    text.append("]\n");
  }
  text += "mass_kg: *l9\n";
  const YamlMap m = YamlMap::load_string(text, "bomb.yaml");
  // (At the line of the node the alias names.)
  CHECK(error_of([&] { (void)m.get<double>("mass_kg"); }).starts_with("bomb.yaml:10: mass_kg: "));
  // An anchored mapping used twice is checked for duplicate keys once, at its own lines.
  CHECK(error_of([] { (void)YamlMap::load_string("a: &m {t: 1, t: 2}\nb: *m\n", "t.yaml"); }) ==
        "t.yaml:1: a.t: duplicate key (first given on line 1)");
  const YamlMap shared = YamlMap::load_string("a: &m {t: 1}\nb: *m\n", "t.yaml");
  CHECK(shared.map("b").get<double>("t") == 1.0);
}

TEST_CASE("a file holds one document") {
  const std::string e = error_of([] { (void)YamlMap::load_string("a: 1\n---\nb: 2\n", "t.yaml"); });
  CHECK(e.starts_with("t.yaml:3: "));
  CHECK(e.find("more than one YAML document") != std::string::npos);
}

TEST_CASE("an optional key given no value takes its default, and an unknown one is still named") {
  const YamlMap root = YamlMap::load_string("a: ~\nb:\nc: 2\n", "t.yaml");
  CHECK(root.get_or<double>("a", 5.0) == 5.0);
  CHECK_FALSE(root.get_optional<double>("b"));
  CHECK(error_of([&] { root.finish(); }) == "t.yaml:3: c: unknown key");
  const YamlMap typo = YamlMap::load_string("tirm: ~\n", "t.yaml");
  CHECK(error_of([&] { typo.finish(); }) == "t.yaml:1: tirm: unknown key, or one given no value");
}

TEST_CASE("only regular files are read: a device or a folder is refused, not read forever") {
  CHECK(error_of([] { (void)YamlMap::load_file("/dev/zero"); }) == "/dev/zero: not a regular file");
  CHECK(error_of([] { (void)YamlMap::load_file(AW_SOURCE_DIR "/data"); }) ==
        std::string(AW_SOURCE_DIR "/data") + ": not a regular file");
}

TEST_CASE("a number or a boolean written in quotes is a string, and refused as one") {
  const YamlMap root = YamlMap::load_string(
      "t_s: '5'\nrate_hz: \"40\"\nbare: 5\nflag: 'true'\nname: '5'\nlist: [1, '2']\n"
      "tagged: !!str 7\nfloat: !!float '8'\n",
      "s.yaml");
  CHECK(error_of([&] { (void)root.get<double>("t_s"); }) ==
        "s.yaml:1: t_s: '5' is a string (in quotes, or tagged as one), not a number");
  CHECK(error_of([&] { (void)root.get<double>("rate_hz"); }) ==
        "s.yaml:2: rate_hz: '40' is a string (in quotes, or tagged as one), not a number");
  CHECK(root.get<double>("bare") == 5.0);
  CHECK(error_of([&] { (void)root.get<bool>("flag"); }) ==
        "s.yaml:4: flag: 'true' is a string (in quotes, or tagged as one), not a true or false");
  CHECK(root.get<std::string>("name") == "5");  // a string where a string is asked
  CHECK(error_of([&] { (void)root.get<double>("tagged"); }) ==
        "s.yaml:7: tagged: '7' is a string (in quotes, or tagged as one), not a number");
  CHECK(root.get<double>("float") == 8.0);  // quoted, but tagged a number
  CHECK(error_of([&] { (void)root.list("list").number(1); }) ==
        "s.yaml:6: list[1]: '2' is a string (in quotes, or tagged as one), not a number");
}
