// Shared reference problems for the platform tests: the two shipped geometries, seeded
// random feasible poses, and the joint permutations that the geometries' symmetries
// induce (found from the joint coordinates alone, not from the code under test).
#pragma once

#include <Eigen/Geometry>

#include <array>
#include <optional>
#include <random>
#include <string>

#include "platform/feasibility.hpp"
#include "platform/geometry.hpp"
#include "platform/head_frame.hpp"

namespace aw::platform::testing {

inline const Geometry& model() {
  static const Geometry g = load_geometry(AW_SOURCE_DIR "/data/platform/aeroworks-model.yaml");
  return g;
}
inline const Geometry& full_size() {
  static const Geometry g = load_geometry(AW_SOURCE_DIR "/data/platform/full-size.yaml");
  return g;
}

// Random poses within +/- half_range of neutral (m, rad per axis), kept when feasible.
class RandomPoses {
 public:
  RandomPoses(const Geometry& g, std::array<double, 6> half_range, unsigned seed)
      : g_(g), half_range_(half_range), rng_(seed) {}
  Pose next() {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (;;) {
      const Pose p = pose_from_neutral(
          g_,
          Eigen::Vector3d(u(rng_) * half_range_[0], u(rng_) * half_range_[1],
                          u(rng_) * half_range_[2]),
          u(rng_) * half_range_[3], u(rng_) * half_range_[4], u(rng_) * half_range_[5]);
      if (is_feasible(g_, p)) return p;
    }
  }
  std::mt19937& rng() { return rng_; }

 private:
  const Geometry& g_;
  std::array<double, 6> half_range_;
  std::mt19937 rng_;
};

inline std::array<double, 6> model_range() {
  return {0.05, 0.05, 0.025, 0.4, 0.4, 0.7};
}
inline std::array<double, 6> full_size_range() {
  return {0.3, 0.3, 0.22, 0.4, 0.45, 0.45};
}

// The permutation m with T(point_i) == point_m(i) for a map T of the plane, if any.
template <class Map>
std::optional<std::array<std::size_t, kLegs>> induced_permutation(const Joints& points, Map t) {
  std::array<std::size_t, kLegs> m{};
  for (std::size_t i = 0; i < kLegs; ++i) {
    const Eigen::Vector3d image = t(points[i]);
    bool found = false;
    for (std::size_t k = 0; k < kLegs; ++k) {
      if ((points[k] - image).norm() < 1e-12) {
        m[i] = k;
        found = true;
      }
    }
    if (!found) return std::nullopt;
  }
  return m;
}

inline double angle_difference(double a, double b) {
  return std::remainder(a - b, 2.0 * 3.14159265358979323846);
}

}  // namespace aw::platform::testing
