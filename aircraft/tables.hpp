// Lookup tables of one, two or three variables with multilinear interpolation.
//
//   f(x) = sum over the 2^n corners c of the cell holding x of  f_c * prod_k w_k(c),
//   w_k = t_k at the upper breakpoint and 1 - t_k at the lower, t_k = (x_k - b_i)/(b_{i+1} - b_i)
//
// Outside the first or last breakpoint an axis either clamps (t held in [0, 1]) or extends
// its end interval linearly (t < 0 or t > 1), as the data says: the Stevens & Lewis F-16
// tables are extrapolated (their code's behaviour), JSBSim's tables are clamped.
// Units are whatever the data gives; a table only maps numbers to numbers.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "common/yaml_reader.hpp"

namespace aw::aircraft {

enum class OutOfRange { clamp, extrapolate };

struct TableAxis {
  std::vector<double> breakpoints;  // strictly increasing, at least two
  OutOfRange out_of_range = OutOfRange::clamp;
};

class Table {
 public:
  static constexpr std::size_t max_dimensions = 3;

  // values are row-major: the last axis varies fastest. Throws std::invalid_argument when
  // the breakpoints are not strictly increasing, an axis has fewer than two breakpoints,
  // or values.size() is not the product of the axis sizes.
  Table(std::vector<TableAxis> axes, std::vector<double> values);

  std::size_t dimensions() const { return axes_.size(); }
  const std::vector<TableAxis>& axes() const { return axes_; }

  // x has dimensions() items (extra items are ignored).
  double lookup(const double* x) const;
  double operator()(double x0) const { return lookup(&x0); }
  double operator()(double x0, double x1) const {
    const std::array<double, 2> x{x0, x1};
    return lookup(x.data());
  }
  double operator()(double x0, double x1, double x2) const {
    const std::array<double, 3> x{x0, x1, x2};
    return lookup(x.data());
  }

 private:
  std::vector<TableAxis> axes_;
  std::vector<double> values_;
  std::array<std::size_t, max_dimensions> stride_{};
};

// The first-listed reason a breakpoint list is unusable, or empty when it is fine.
std::string breakpoint_problem(const std::vector<double>& breakpoints);

// Reads a 1-D table written as two lists of equal length: `<x_key>: [...]`, `<y_key>: [...]`
// (e.g. advance_ratio / thrust_coefficient), with optional `out_of_range: clamp|extrapolate`
// (default clamp). Errors name file, line and key.
Table read_curve(const YamlMap& map, const std::string& x_key, const std::string& y_key,
                 double x_scale = 1.0, double y_scale = 1.0);

// Reads an n-D value block: `values` is a number (0-D is not allowed), a list (1-D) or a
// list of lists (rows = first axis) or a list of lists of lists, whose shape must match
// `sizes`. Scale multiplies every value. Errors name file, line and key.
std::vector<double> read_table_values(const YamlMap& map, const std::string& key,
                                      const std::vector<std::size_t>& sizes, double scale = 1.0);

OutOfRange read_out_of_range(const YamlMap& map, OutOfRange fallback);

}  // namespace aw::aircraft
