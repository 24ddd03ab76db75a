// Vestibular perception model for scoring motion cues (beyond the thesis), per axis:
//   semicircular canals (Telban & Cardullo 2005), angular rate in, perceived rate out:
//       H_scc(s) = (tau_a s / (tau_a s + 1)) (tau_L s / (tau_L s + 1))
//   otoliths (Young & Meiry 1968), specific force in, perceived specific force out:
//       H_oto(s) = K (tau_a s + 1) / ((tau_L s + 1)(tau_s s + 1))
// with the constants of cueing/perception_params.hpp, discretised by the bilinear transform.
// A perceived signal below its threshold is not felt (cueing/cue_scoring.hpp uses this for
// false cues). Telban & Cardullo's canal lead term (1 + 0.06 s) is left out: it acts above
// 16 rad/s, beyond the washout's band, and would make the model improper.
// Units: rad/s and m/s^2 in and out.
#pragma once

#include <Eigen/Core>
#include <array>

#include "cueing/filter_cascade.hpp"
#include "cueing/perception_params.hpp"

namespace aw::cueing {

struct VestibularModel {
  FilterCascade canal;    // one axis; the same for roll, pitch and yaw
  FilterCascade otolith;  // one axis; the same for x, y and z
};

VestibularModel make_vestibular_model(const PerceptionParams& params, double sample_rate_hz);

struct VestibularMemory {
  std::array<CascadeMemory, 3> canal;
  std::array<CascadeMemory, 3> otolith;
};

// Memory in the steady state of a head at rest with specific force f_rest (no rotation).
VestibularMemory make_vestibular_memory(const VestibularModel& model,
                                        const Eigen::Vector3d& f_rest_mps2);

struct Perceived {
  Eigen::Vector3d f_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_radps = Eigen::Vector3d::Zero();
};

Perceived perceive(const VestibularModel& model, VestibularMemory& memory,
                   const Eigen::Vector3d& f_mps2, const Eigen::Vector3d& omega_radps);

}  // namespace aw::cueing
