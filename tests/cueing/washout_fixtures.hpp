// Shared washout parameter sets for the cueing tests, written inline so each test states
// the numbers its expectations are computed from.
#pragma once

#include <string>

#include "common/yaml_reader.hpp"
#include "cueing/washout_params.hpp"

namespace aw::cueing::test {

// A set with one translational order, wide limits, unit gains: the expectations of the
// analytic tests follow from it directly.
inline std::string washout_yaml(int translational_order, double tilt_scale = 1.0,
                                int rotational_order = 2) {
  const std::string hp = "{type: prototype, order: " + std::to_string(translational_order) +
                         ", omega_n_radps: 2.5, zeta: 1.0" +
                         (translational_order == 3 ? ", omega_b_radps: 0.5}" : "}");
  const std::string rot = "{type: prototype, order: " + std::to_string(rotational_order) +
                          ", omega_n_radps: 1.0, zeta: 1.0}";
  const std::string lp = "{type: prototype, order: 2, omega_n_radps: 5.0, zeta: 1.0}";
  const std::string ts = std::to_string(tilt_scale);
  return "translational:\n"
         "  x: {scale: 1, limit_mps2: 20, high_pass: " +
         hp +
         "}\n"
         "  y: {scale: 1, limit_mps2: 20, high_pass: " +
         hp +
         "}\n"
         "  z: {scale: 1, limit_mps2: 20, high_pass: " +
         hp +
         "}\n"
         "tilt:\n"
         "  rate_limit_degps: 3\n"
         "  angle_limit_deg: 20\n"
         "  x: {scale: " +
         ts + ", limit_mps2: 5, low_pass: " + lp +
         "}\n"
         "  y: {scale: " +
         ts + ", limit_mps2: 5, low_pass: " + lp +
         "}\n"
         "rotational:\n"
         "  roll: {scale: 1, limit_degps: 100, high_pass: " +
         rot +
         "}\n"
         "  pitch: {scale: 1, limit_degps: 100, high_pass: " +
         rot +
         "}\n"
         "  yaw: {scale: 1, limit_degps: 100, high_pass: " +
         rot + "}\n";
}

inline WashoutParams washout_params(const std::string& yaml, double fs = 40.0) {
  return parse_washout(YamlMap::load_string(yaml, "test.yaml"), fs);
}

}  // namespace aw::cueing::test
