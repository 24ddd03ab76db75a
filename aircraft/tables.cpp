#include "aircraft/tables.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace aw::aircraft {

std::string breakpoint_problem(const std::vector<double>& breakpoints) {
  if (breakpoints.size() < 2) return "needs at least two breakpoints";
  for (std::size_t i = 0; i < breakpoints.size(); ++i) {
    if (!std::isfinite(breakpoints[i])) return "breakpoint " + std::to_string(i) + " is not finite";
    if (i > 0 && !(breakpoints[i] > breakpoints[i - 1])) {
      std::ostringstream s;
      s << "breakpoints must be strictly increasing (item " << i << ": " << breakpoints[i]
        << " after " << breakpoints[i - 1] << ")";
      return s.str();
    }
  }
  return {};
}

Table::Table(std::vector<TableAxis> axes, std::vector<double> values)
    : axes_(std::move(axes)), values_(std::move(values)) {
  if (axes_.empty() || axes_.size() > max_dimensions) {
    throw std::invalid_argument("a table has one to three axes");
  }
  std::size_t count = 1;
  for (std::size_t k = axes_.size(); k-- > 0;) {
    const std::string problem = breakpoint_problem(axes_[k].breakpoints);
    if (!problem.empty()) {
      throw std::invalid_argument("axis " + std::to_string(k) + ": " + problem);
    }
    stride_[k] = count;
    count *= axes_[k].breakpoints.size();
  }
  if (values_.size() != count) {
    throw std::invalid_argument("table has " + std::to_string(values_.size()) +
                                " values, its axes need " + std::to_string(count));
  }
  for (double v : values_) {
    if (!std::isfinite(v)) throw std::invalid_argument("table value is not finite");
  }
}

namespace {

// The cell of x on an axis: the index of its last breakpoint <= x, kept inside
// [0, size - 2] so the end intervals serve for extrapolation, and x's fraction along it.
struct Cell {
  std::size_t lower = 0;
  double t = 0.0;
};

Cell locate(const TableAxis& axis, double x) {
  const std::vector<double>& b = axis.breakpoints;
  const auto it = std::upper_bound(b.begin() + 1, b.end() - 1, x);
  Cell c;
  c.lower = static_cast<std::size_t>(it - b.begin()) - 1;
  c.t = (x - b[c.lower]) / (b[c.lower + 1] - b[c.lower]);
  if (axis.out_of_range == OutOfRange::clamp) c.t = std::clamp(c.t, 0.0, 1.0);
  if (std::isnan(x)) c.t = 0.0;  // a NaN input reads the cell's lower corner, never UB
  return c;
}

}  // namespace

double Table::lookup(const double* x) const {
  const std::size_t n = axes_.size();
  // One and two axes (nearly every table) in straight lines, with the general sum's
  // weights and order.
  if (n == 1) {
    const Cell c = locate(axes_[0], x[0]);
    const double* v = values_.data() + c.lower;
    return (1.0 - c.t) * v[0] + c.t * v[1];
  }
  if (n == 2) {
    const Cell c0 = locate(axes_[0], x[0]);
    const Cell c1 = locate(axes_[1], x[1]);
    const double* v = values_.data() + c0.lower * stride_[0] + c1.lower;
    const double* w = v + stride_[0];
    return (1.0 - c0.t) * (1.0 - c1.t) * v[0] + c0.t * (1.0 - c1.t) * w[0] +
           (1.0 - c0.t) * c1.t * v[1] + c0.t * c1.t * w[1];
  }
  std::array<Cell, max_dimensions> cells{};
  for (std::size_t k = 0; k < n; ++k) cells[k] = locate(axes_[k], x[k]);
  double sum = 0.0;
  const std::size_t corners = std::size_t{1} << n;
  for (std::size_t c = 0; c < corners; ++c) {
    double weight = 1.0;
    std::size_t index = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const bool upper = ((c >> k) & 1U) != 0U;
      weight *= upper ? cells[k].t : 1.0 - cells[k].t;
      index += (cells[k].lower + (upper ? 1 : 0)) * stride_[k];
    }
    sum += weight * values_[index];
  }
  return sum;
}

OutOfRange read_out_of_range(const YamlMap& map, OutOfRange fallback) {
  if (!map.has("out_of_range")) {
    (void)map.get_optional<std::string>("out_of_range");  // marks the key as read
    return fallback;
  }
  const auto text = map.get<std::string>("out_of_range");
  if (text == "clamp") return OutOfRange::clamp;
  if (text == "extrapolate") return OutOfRange::extrapolate;
  map.fail("out_of_range", "must be 'clamp' or 'extrapolate' (got '" + text + "')");
}

Table read_curve(const YamlMap& map, const std::string& x_key, const std::string& y_key,
                 double x_scale, double y_scale) {
  std::vector<double> x = map.numbers(x_key);
  std::vector<double> y = map.numbers(y_key);
  const std::string problem = breakpoint_problem(x);
  if (!problem.empty()) map.fail(x_key, problem);
  if (y.size() != x.size()) {
    map.fail(y_key, "has " + std::to_string(y.size()) + " values for " + std::to_string(x.size()) +
                        " breakpoints of " + x_key);
  }
  for (double& v : x) v *= x_scale;
  for (double& v : y) v *= y_scale;
  const OutOfRange oor = read_out_of_range(map, OutOfRange::clamp);
  return Table({TableAxis{std::move(x), oor}}, std::move(y));
}

namespace {

// Appends the numbers of node (nested to depth sizes.size() - level) to out, checking the
// shape at every level.
void flatten(const YAML::Node& node, const std::string& file, const std::string& path,
             const std::vector<std::size_t>& sizes, std::size_t level, double scale,
             std::vector<double>& out) {
  if (!node.IsSequence()) {
    detail::throw_at(file, detail::line_of(node), path, "expected a list");
  }
  if (node.size() != sizes[level]) {
    detail::throw_at(file, detail::line_of(node), path,
                     "wrong table shape: expected " + std::to_string(sizes[level]) +
                         " items here, got " + std::to_string(node.size()));
  }
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    const std::string item_path = path + "[" + std::to_string(i) + "]";
    if (level + 1 < sizes.size()) {
      flatten(item, file, item_path, sizes, level + 1, scale, out);
      continue;
    }
    double v = 0.0;
    bool ok = item.IsScalar() && !detail::quoted(item);
    if (ok) {
      try {
        v = item.as<double>();
      } catch (const YAML::Exception&) {
        ok = false;
      }
    }
    if (!ok || !std::isfinite(v)) {
      detail::throw_at(file, detail::line_of(item), item_path, "expected a finite number");
    }
    out.push_back(v * scale);
  }
}

}  // namespace

std::vector<double> read_table_values(const YamlMap& map, const std::string& key,
                                      const std::vector<std::size_t>& sizes, double scale) {
  if (!map.has(key)) map.fail(key, "required key is missing");
  (void)map.list(key);  // marks the key as read and checks it is a list
  std::vector<double> out;
  flatten(map.node()[key], map.file(), map.path().empty() ? key : map.path() + "." + key, sizes, 0,
          scale, out);
  return out;
}

}  // namespace aw::aircraft
