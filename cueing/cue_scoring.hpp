// Objective scores of a motion-cueing run: the aircraft's motion and the platform's cue
// both pass through the vestibular model (cueing/vestibular.hpp) and are compared per
// channel (x, y, z specific force; roll, pitch, yaw rate):
//   RMS error     sqrt(mean((perceived_platform - perceived_aircraft)^2))
//   correlation   Pearson's r of the two perceived signals (0 when one is constant)
//   false cues    the platform's perceived signal is above threshold while the aircraft's
//                 is below it or of the opposite sign; counted as episodes and seconds.
// The platform's specific force is the cab's (gravity in the tilted cab plus its own
// acceleration, WashoutOutput::f_cue_b_mps2). Units: m/s^2, rad/s, seconds.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "cueing/classical_washout.hpp"
#include "cueing/vestibular.hpp"

namespace aw::cueing {

struct ChannelScore {
  double rms_error = 0.0;
  double correlation = 0.0;
  std::uint64_t false_cue_count = 0;
  double false_cue_s = 0.0;
};

struct CueScores {
  std::array<ChannelScore, 3> specific_force;  // x, y, z (m/s^2)
  std::array<ChannelScore, 3> angular_rate;    // roll, pitch, yaw (rad/s)
  double duration_s = 0.0;
};

// Running sums of one channel.
struct ChannelAccumulator {
  double n = 0.0, sum_x = 0.0, sum_y = 0.0, sum_xx = 0.0, sum_yy = 0.0, sum_xy = 0.0, sum_ee = 0.0;
  bool in_false_cue = false;
  std::uint64_t false_cue_count = 0;
  double false_cue_frames = 0.0;
};

struct ScoringState {
  VestibularMemory aircraft;
  VestibularMemory platform;
  std::array<ChannelAccumulator, 6> channels;  // f_x, f_y, f_z, p, q, r
  bool started = false;
};

ScoringState make_scoring_state(const VestibularModel& model);

// Adds one frame of perceived aircraft motion (f, omega) and platform cue.
void score_frame(const VestibularModel& model, const PerceptionParams& params, ScoringState& state,
                 const Eigen::Vector3d& f_aircraft_mps2,
                 const Eigen::Vector3d& omega_aircraft_radps,
                 const Eigen::Vector3d& f_platform_mps2,
                 const Eigen::Vector3d& omega_platform_radps);
// The same from a washout frame; held frames (fault, pause) are not scored.
void score_frame(const VestibularModel& model, const PerceptionParams& params, ScoringState& state,
                 const WashoutOutput& frame);

CueScores scores(const ScoringState& state, double sample_period_s);

}  // namespace aw::cueing
