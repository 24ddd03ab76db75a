// Tables: multilinear interpolation reproduces functions it can represent exactly, end
// intervals clamp or extrapolate as asked, and bad data is rejected with file:line: key.
#include "aircraft/tables.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <string>

using aw::aircraft::OutOfRange;
using aw::aircraft::Table;
using aw::aircraft::TableAxis;

namespace {

// Bilinear interpolation is exact for a + b x + c y + d x y, trilinear adds z terms; so a
// table sampled from such a function returns the function anywhere (with extrapolation).
double bilinear_function(double x, double y) {
  return 0.5 - 2.0 * x + 3.0 * y + 0.25 * x * y;
}
double trilinear_function(double x, double y, double z) {
  return 1.0 + x - 0.5 * y + 2.0 * z + 0.1 * x * y * z - 0.3 * y * z;
}

Table sampled_2d(OutOfRange oor) {
  const std::vector<double> xs{-2.0, 0.0, 1.0, 4.0};
  const std::vector<double> ys{0.0, 0.5, 3.0};
  std::vector<double> v;
  for (double x : xs) {
    for (double y : ys) v.push_back(bilinear_function(x, y));
  }
  return Table({TableAxis{xs, oor}, TableAxis{ys, oor}}, v);
}

}  // namespace

TEST_CASE("a 1-D table is exact at breakpoints and linear between them") {
  const Table t({TableAxis{{0.0, 1.0, 3.0}, OutOfRange::clamp}}, {2.0, 4.0, -2.0});
  CHECK(t(0.0) == doctest::Approx(2.0));
  CHECK(t(1.0) == doctest::Approx(4.0));
  CHECK(t(3.0) == doctest::Approx(-2.0));
  CHECK(t(0.25) == doctest::Approx(2.5));
  CHECK(t(2.0) == doctest::Approx(1.0));  // half-way from 4 to -2
}

TEST_CASE("clamped axes hold the end values, extrapolated axes extend the end intervals") {
  const Table c({TableAxis{{0.0, 1.0, 3.0}, OutOfRange::clamp}}, {2.0, 4.0, -2.0});
  CHECK(c(-5.0) == doctest::Approx(2.0));
  CHECK(c(10.0) == doctest::Approx(-2.0));
  const Table e({TableAxis{{0.0, 1.0, 3.0}, OutOfRange::extrapolate}}, {2.0, 4.0, -2.0});
  CHECK(e(-1.0) == doctest::Approx(0.0));  // slope 2 of the first interval
  CHECK(e(5.0) == doctest::Approx(-8.0));  // slope -3 of the last interval
}

TEST_CASE("a 2-D table reproduces a bilinear function inside and, extrapolated, outside") {
  const Table t = sampled_2d(OutOfRange::extrapolate);
  for (double x : {-3.0, -2.0, -1.3, 0.0, 0.7, 2.5, 4.0, 6.0}) {
    for (double y : {-1.0, 0.0, 0.2, 0.5, 1.7, 3.0, 4.5}) {
      CHECK(t(x, y) == doctest::Approx(bilinear_function(x, y)).epsilon(1e-12));
    }
  }
  const Table c = sampled_2d(OutOfRange::clamp);
  CHECK(c(-3.0, 4.5) == doctest::Approx(bilinear_function(-2.0, 3.0)));
}

TEST_CASE("a 3-D table reproduces a trilinear function") {
  const std::vector<double> xs{0.0, 1.0, 2.5};
  const std::vector<double> ys{-1.0, 1.0};
  const std::vector<double> zs{0.0, 0.3, 0.9, 2.0};
  std::vector<double> v;
  for (double x : xs) {
    for (double y : ys) {
      for (double z : zs) v.push_back(trilinear_function(x, y, z));
    }
  }
  const Table t({TableAxis{xs, OutOfRange::clamp}, TableAxis{ys, OutOfRange::clamp},
                 TableAxis{zs, OutOfRange::clamp}},
                v);
  for (double x : {0.0, 0.4, 1.9, 2.5}) {
    for (double y : {-1.0, 0.1, 1.0}) {
      for (double z : {0.0, 0.15, 1.3, 2.0}) {
        CHECK(t(x, y, z) == doctest::Approx(trilinear_function(x, y, z)).epsilon(1e-12));
      }
    }
  }
}

TEST_CASE("a NaN input gives a finite value, never a read outside the table") {
  const Table t = sampled_2d(OutOfRange::extrapolate);
  CHECK(std::isfinite(t(std::nan(""), 1.0)));
  CHECK(std::isfinite(t(1.0, std::nan(""))));
  // One and three axes take other paths through lookup.
  const Table one({TableAxis{{0.0, 1.0, 3.0}, OutOfRange::extrapolate}}, {2.0, 4.0, -2.0});
  const double v = one(std::nan(""));  // a cell's lower corner: one of the table's values
  CHECK((v == 2.0 || v == 4.0 || v == -2.0));
  const Table three(
      {TableAxis{{0.0, 1.0}, OutOfRange::clamp}, TableAxis{{0.0, 1.0}, OutOfRange::clamp},
       TableAxis{{0.0, 1.0}, OutOfRange::clamp}},
      {1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0});
  CHECK(std::isfinite(three(0.5, std::nan(""), 0.5)));
}

TEST_CASE("bad breakpoints and shapes are rejected") {
  CHECK_THROWS_AS(Table({TableAxis{{0.0, 0.0, 1.0}, OutOfRange::clamp}}, {1, 2, 3}),
                  std::invalid_argument);
  CHECK_THROWS_AS(Table({TableAxis{{0.0}, OutOfRange::clamp}}, {1}), std::invalid_argument);
  CHECK_THROWS_AS(Table({TableAxis{{0.0, 1.0}, OutOfRange::clamp}}, {1, 2, 3}),
                  std::invalid_argument);
  CHECK(aw::aircraft::breakpoint_problem({0.0, 2.0, 1.0}).find("strictly increasing") !=
        std::string::npos);
}

TEST_CASE("curves read from YAML name file, line and key when wrong") {
  const auto good = aw::YamlMap::load_string(
      "j: [0, 1, 2]\nct: [0.1, 0.05, -0.02]\nout_of_range: extrapolate\n", "prop.yaml");
  const Table t = aw::aircraft::read_curve(good, "j", "ct");
  CHECK(t(0.5) == doctest::Approx(0.075));
  CHECK(t(3.0) == doctest::Approx(-0.09));

  const auto bad_order = aw::YamlMap::load_string("j: [0, 2, 1]\nct: [1, 2, 3]\n", "prop.yaml");
  CHECK_THROWS_WITH_AS(aw::aircraft::read_curve(bad_order, "j", "ct"),
                       doctest::Contains("prop.yaml:1: j: breakpoints must be strictly increasing"),
                       aw::YamlError);
  const auto bad_size = aw::YamlMap::load_string("j: [0, 1, 2]\nct: [1, 2]\n", "prop.yaml");
  CHECK_THROWS_WITH_AS(aw::aircraft::read_curve(bad_size, "j", "ct"),
                       doctest::Contains("prop.yaml:2: ct: has 2 values for 3 breakpoints"),
                       aw::YamlError);
  const auto bad_mode =
      aw::YamlMap::load_string("j: [0, 1]\nct: [1, 2]\nout_of_range: wrap\n", "prop.yaml");
  CHECK_THROWS_WITH_AS(aw::aircraft::read_curve(bad_mode, "j", "ct"),
                       doctest::Contains("prop.yaml:3: out_of_range:"), aw::YamlError);
}

TEST_CASE("a table block of the wrong shape names the row and its line") {
  const auto m = aw::YamlMap::load_string("values:\n  - [1, 2, 3]\n  - [4, 5]\n", "t.yaml");
  CHECK_THROWS_WITH_AS(aw::aircraft::read_table_values(m, "values", {2, 3}),
                       doctest::Contains("t.yaml:3: values[1]: wrong table shape"), aw::YamlError);
  const auto nan = aw::YamlMap::load_string("values: [1, .nan]\n", "t.yaml");
  CHECK_THROWS_WITH_AS(aw::aircraft::read_table_values(nan, "values", {2}),
                       doctest::Contains("values[1]: expected a finite number"), aw::YamlError);
}
