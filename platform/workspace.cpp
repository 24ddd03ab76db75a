#include "platform/workspace.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "platform/feasibility.hpp"
#include "platform/head_frame.hpp"

namespace aw::platform {

Pose offset_pose(const Geometry& geometry, const std::array<double, 6>& o) {
  return pose_from_neutral(geometry, Eigen::Vector3d(o[0], o[1], o[2]), o[3], o[4], o[5]);
}

namespace {

double excursion_one_way(const Geometry& geometry, std::size_t axis, double sign) {
  const bool angle = axis >= 3;
  const double bound = angle ? 0.5 * std::numbers::pi : reach_bound_m(geometry);
  const int steps = 2000;
  const double step = bound / steps;
  std::array<double, 6> o{};
  auto feasible_at = [&](double d) {
    o[axis] = sign * d;
    return is_feasible(geometry, offset_pose(geometry, o));
  };
  double lo = 0.0;
  for (int k = 1; k <= steps; ++k) {
    const double d = step * k;
    if (!feasible_at(d)) {
      double hi = d;
      for (int b = 0; b < 30; ++b) {
        const double mid = 0.5 * (lo + hi);
        (feasible_at(mid) ? lo : hi) = mid;
      }
      return sign * lo;
    }
    lo = d;
  }
  return sign * lo;
}

Sweep sweep(const Geometry& geometry, const std::array<AxisExcursion, 6>& ex, std::size_t first,
            int n) {
  Sweep s;
  s.min_condition_number = std::numeric_limits<double>::infinity();
  std::array<double, 3> lo{}, width{};
  s.box_volume = 1.0;
  for (std::size_t k = 0; k < 3; ++k) {
    lo[k] = ex[first + k].negative;
    width[k] = ex[first + k].positive - ex[first + k].negative;
    s.box_volume *= width[k];
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        // Cell centres, so the box volume is split into n^3 equal cells.
        const std::array<int, 3> idx{i, j, k};
        std::array<double, 6> o{};
        for (std::size_t a = 0; a < 3; ++a) {
          o[first + a] = lo[a] + width[a] * (idx[a] + 0.5) / n;
        }
        ++s.samples;
        const Feasibility f = assess(geometry, offset_pose(geometry, o));
        if (!f.feasible()) continue;
        ++s.feasible_samples;
        s.min_condition_number = std::min(s.min_condition_number, f.conditioning.condition_number);
        s.max_condition_number = std::max(s.max_condition_number, f.conditioning.condition_number);
      }
    }
  }
  s.feasible_volume = s.box_volume * s.feasible_samples / std::max(s.samples, 1);
  return s;
}

}  // namespace

AxisExcursion axis_excursion(const Geometry& geometry, std::size_t axis) {
  return {excursion_one_way(geometry, axis, -1.0), excursion_one_way(geometry, axis, 1.0)};
}

WorkspaceReport analyse_workspace(const Geometry& geometry, int grid_points_per_axis) {
  WorkspaceReport r;
  for (std::size_t axis = 0; axis < 6; ++axis) r.single_axis[axis] = axis_excursion(geometry, axis);
  r.neutral_condition_number =
      assess(geometry, neutral_pose(geometry)).conditioning.condition_number;

  auto all_corners_feasible = [&](double k) {
    for (unsigned signs = 0; signs < 64; ++signs) {
      std::array<double, 6> o{};
      for (std::size_t a = 0; a < 6; ++a) {
        const AxisExcursion& e = r.single_axis[a];
        o[a] = k * (((signs >> a) & 1U) ? e.positive : e.negative);
      }
      if (!is_feasible(geometry, offset_pose(geometry, o))) return false;
    }
    return true;
  };
  double lo = 0.0, hi = 1.0;
  if (all_corners_feasible(1.0)) {
    lo = 1.0;
  } else {
    for (int b = 0; b < 30; ++b) {
      const double mid = 0.5 * (lo + hi);
      (all_corners_feasible(mid) ? lo : hi) = mid;
    }
  }
  r.combined_fraction = lo;

  const int n = std::max(grid_points_per_axis, 1);
  r.translation = sweep(geometry, r.single_axis, 0, n);
  r.rotation = sweep(geometry, r.single_axis, 3, n);
  return r;
}

}  // namespace aw::platform
