// Workspace analysis: how far the platform can move from neutral while every pose stays
// feasible (feasibility.hpp: actuator limits and a well-conditioned Jacobian).
//
// - Single axis: for each of x, y, z (m) and roll, pitch, yaw (rad), the largest
//   excursion each way from neutral, found by marching in small steps until the first
//   infeasible pose and bisecting that step (so a workspace with holes is not jumped).
// - Combined: the largest fraction k such that the pose with every axis at k times its
//   own single-axis excursion is feasible for all 64 sign combinations.
// - Sweeps on a regular grid over the box of single-axis excursions: translations at zero
//   rotation (feasible volume in m^3) and rotations at the neutral centre (feasible volume
//   in rad^3), with the least and largest condition number over the feasible samples.
#pragma once

#include <array>
#include <cstddef>

#include "platform/geometry.hpp"

namespace aw::platform {

struct AxisExcursion {
  double negative = 0.0;  // <= 0
  double positive = 0.0;  // >= 0
};

struct Sweep {
  int samples = 0;
  int feasible_samples = 0;
  double box_volume = 0.0;
  double feasible_volume = 0.0;  // box_volume * feasible_samples / samples
  double min_condition_number = 0.0;
  double max_condition_number = 0.0;
};

struct WorkspaceReport {
  std::array<AxisExcursion, 6> single_axis{};  // x, y, z, roll, pitch, yaw
  double combined_fraction = 0.0;
  double neutral_condition_number = 0.0;
  Sweep translation;
  Sweep rotation;
};

inline constexpr std::array<const char*, 6> kAxisNames{"x", "y", "z", "roll", "pitch", "yaw"};

// The neutral pose moved by offsets (x, y, z in m, then roll, pitch, yaw in rad).
Pose offset_pose(const Geometry& geometry, const std::array<double, 6>& offsets);

AxisExcursion axis_excursion(const Geometry& geometry, std::size_t axis);
WorkspaceReport analyse_workspace(const Geometry& geometry, int grid_points_per_axis = 21);

}  // namespace aw::platform
