#include "cueing/vestibular.hpp"

#include "cueing/filter_design.hpp"

namespace aw::cueing {

VestibularModel make_vestibular_model(const PerceptionParams& p, double fs) {
  VestibularModel m;
  const double ta = p.canal_adaptation_time_constant_s, tl = p.canal_long_time_constant_s;
  // tau s / (tau s + 1), each pre-warped at its corner 1/tau.
  m.canal.stages.push_back(bilinear({{0.0, ta, 0.0}, {0.0, ta, 1.0}}, fs, 1.0 / ta));
  m.canal.stages.push_back(bilinear({{0.0, tl, 0.0}, {0.0, tl, 1.0}}, fs, 1.0 / tl));
  const double k = p.otolith_gain, a = p.otolith_lead_time_constant_s;
  const double l = p.otolith_long_time_constant_s, s = p.otolith_short_time_constant_s;
  m.otolith.stages.push_back(bilinear({{0.0, k * a, k}, {l * s, l + s, 1.0}}, fs, 0.0));
  return m;
}

VestibularMemory make_vestibular_memory(const VestibularModel& model,
                                        const Eigen::Vector3d& f_rest) {
  VestibularMemory m;
  for (std::size_t i = 0; i < 3; ++i) {
    m.canal[i] = make_memory(model.canal);
    m.otolith[i] = make_memory(model.otolith);
    set_steady_state(model.otolith, m.otolith[i], f_rest[static_cast<Eigen::Index>(i)]);
  }
  return m;
}

Perceived perceive(const VestibularModel& model, VestibularMemory& memory, const Eigen::Vector3d& f,
                   const Eigen::Vector3d& omega) {
  Perceived out;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto e = static_cast<Eigen::Index>(i);
    out.omega_radps[e] = cascade_step(model.canal, memory.canal[i], omega[e]);
    out.f_mps2[e] = cascade_step(model.otolith, memory.otolith[i], f[e]);
  }
  return out;
}

}  // namespace aw::cueing
