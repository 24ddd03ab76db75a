// Flight controls: pilot commands to surface deflections, with limits and actuator lags.
//
//   delta_cmd = clamp(u * (u >= 0 ? max : |min|) + trim * trim_max, min, max)   [rad]
//   (the pitch trim adds to the elevator before the limit; JSBSim's aerosurface_scale
//   maps the unit command onto asymmetric limits the same way)
//   d(delta)/dt = (delta_cmd - delta) / tau   when the data gives tau > 0, else delta = delta_cmd
// Positive deflections give negative moments (DESIGN.md): elevator trailing edge down,
// right aileron down, rudder trailing edge left. Flaps are commanded in degrees.
#pragma once

#include <array>
#include <cstddef>

#include "aircraft/force_model.hpp"
#include "common/yaml_reader.hpp"

namespace aw::aircraft {

struct SurfaceParams {
  double min_rad = 0.0;  // <= 0
  double max_rad = 0.0;  // >= 0
  double time_constant_s = 0.0;
};

enum class Surface : std::size_t { elevator, aileron, rudder, flaps, count };
inline constexpr std::size_t surface_count = static_cast<std::size_t>(Surface::count);

struct ControlsParams {
  std::array<SurfaceParams, surface_count> surfaces{};
  double pitch_trim_max_rad = 0.0;
  const SurfaceParams& operator[](Surface s) const { return surfaces[static_cast<std::size_t>(s)]; }
};

struct SurfaceDeflections {
  std::array<double, surface_count> rad{};
  double operator[](Surface s) const { return rad[static_cast<std::size_t>(s)]; }
  double& operator[](Surface s) { return rad[static_cast<std::size_t>(s)]; }
};

// Commanded deflections within the limits; NaN commands read as neutral.
SurfaceDeflections commanded_deflections(const ControlsParams& p, const ControlInputs& u);

// Clamps a (lagged) deflection into its limits.
double limit_deflection(const SurfaceParams& s, double rad);

// Reads `controls: {elevator: {max_deg, [min_deg], time_constant_s}, aileron, rudder,
// [flaps: {max_deg, time_constant_s}], [pitch_trim: {max_deg}]}`. min_deg defaults to -max_deg
// (flaps: 0).
ControlsParams read_controls_params(const YamlMap& controls);

}  // namespace aw::aircraft
