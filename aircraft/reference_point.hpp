// A point of the airframe read from an aircraft file: a position [x, y, z] in the
// aircraft reference frame (m; x forward, y right, z down; origin a fixed structural
// point). Each component must lie within max_reference_offset_m of the origin.
#pragma once

#include <Eigen/Core>
#include <string_view>

#include "common/yaml_reader.hpp"

namespace aw::aircraft {

// Far past any airframe: the longest aircraft flown (An-225, 84 m) and the widest
// (Stratolaunch, 117 m span) reach at most about 60 m from a reference point inside them,
// even one at the nose or a wing tip would not exceed 120 m. A typo such as 1e9 is refused
// instead of producing forces and moment arms of a billion metres.
inline constexpr double max_reference_offset_m = 200.0;

inline Eigen::Vector3d reference_point(const YamlMap& map, std::string_view key) {
  const auto v = map.array<3>(key, -max_reference_offset_m, max_reference_offset_m);
  return {v[0], v[1], v[2]};
}

}  // namespace aw::aircraft
