// The motion cue a pilot's head receives from a sequence of cab poses (for scoring the
// motion the platform really made, after its limits), by finite differences over the
// frame period T:
//     a_W   = (p[n] - 2 p[n-1] + p[n-2]) / T^2            head acceleration in W
//     f_b   = R_wb(beta[n])^T (a_W - (0, 0, g))            specific force in cab axes
//     w_b   = T_s(beta[n])^-1 (beta[n] - beta[n-1]) / T    cab body rate
// R_wb = Rz Ry Rx (platform/pose.hpp); the poses are those of the pilot's head, in W.
// At rest, level, f_b = (0, 0, -g). Units: m, rad, s, m/s^2, rad/s.
#pragma once

#include <Eigen/Core>

#include "platform/pose.hpp"

namespace aw::cueing {

struct CabCue {
  Eigen::Vector3d f_b_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_b_radps = Eigen::Vector3d::Zero();
};

CabCue cab_cue(const platform::Pose& now, const platform::Pose& previous,
               const platform::Pose& before_previous, double sample_period_s, double gravity_mps2);

}  // namespace aw::cueing
