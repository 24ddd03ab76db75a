// Parameters of the classical washout (thesis Fig. 4.5, Reid & Nahon 1985), read from a
// data/washout/*.yaml file and designed for one sample rate. Const after loading: the
// washout's memory lives in WashoutState (cueing/classical_washout.hpp).
//
// File layout (every key carries its unit):
//   design_sample_rate_hz: 40        # optional for prototype/butterworth filters; required
//                                    # when a filter is `fir` or raw `coefficients`
//   gravity_mps2: 9.80665            # optional
//   integrator: trapezoidal          # or rectangular (thesis 4.1.3)
//   translational:                   # x, y, z: inertial acceleration, gravity removed
//     x: {scale: 0.5, limit_mps2: 4, high_pass: <filter>}
//   tilt:                            # x -> pitch, y -> roll (tilt coordination)
//     rate_limit_degps: 3
//     angle_limit_deg: 8
//     x: {scale: 1, limit_mps2: 1.7, low_pass: <filter>}
//   rotational:                      # roll, pitch, yaw body rates
//     roll: {scale: 0.5, limit_degps: 40, high_pass: <filter>}
//   perception: {...}                # optional, cueing/perception_params.hpp
// A <filter> is one of
//   {type: prototype, order: 1|2|3, omega_n_radps, zeta (orders 2, 3), omega_b_radps (3)}
//   {type: butterworth, order, cutoff_radps}
//   {type: fir, order, cutoff_hz}               windowed-sinc (thesis 4.3)
//   {type: coefficients, b: [...], a: [...]}    MATLAB filter(b, a)
// Load-time checks, each naming file, line and key: a filter must be stable; the
// translational high-pass needs two zeros at DC (else the double integrator drifts), the
// rotational one at least one; the tilt low-pass must have unit DC gain; a prototype's
// frequencies must lie below a quarter of the sample rate; a set with a design sample
// rate is only accepted at that rate.
#pragma once

#include <array>
#include <filesystem>

#include "common/yaml_reader.hpp"
#include "cueing/filter_cascade.hpp"
#include "cueing/integrator.hpp"
#include "cueing/perception_params.hpp"

namespace aw::cueing {

// Scale, then clamp to +/- limit (Reid & Nahon's per-channel scaling and limiting).
struct ChannelGain {
  double scale = 1.0;
  double limit = 0.0;  // in the channel's unit (m/s^2 or rad/s), > 0
};

struct WashoutParams {
  double sample_rate_hz = 40.0;
  double gravity_mps2 = 9.80665;
  IntegratorKind integrator = IntegratorKind::trapezoidal;

  std::array<ChannelGain, 3> translational;  // x, y, z
  std::array<FilterCascade, 3> translational_high_pass;

  std::array<ChannelGain, 2> tilt;  // x (-> pitch), y (-> roll)
  std::array<FilterCascade, 2> tilt_low_pass;
  double tilt_rate_limit_radps = 0.0;
  double tilt_angle_limit_rad = 0.0;

  std::array<ChannelGain, 3> rotational;  // roll, pitch, yaw
  std::array<FilterCascade, 3> rotational_high_pass;

  PerceptionParams perception;

  double sample_period_s() const { return 1.0 / sample_rate_hz; }
};

// Reads and designs a washout set for the given sample rate. Throws aw::YamlError naming
// file, line and key for any problem.
WashoutParams load_washout(const std::filesystem::path& file, double sample_rate_hz);
WashoutParams parse_washout(const YamlMap& root, double sample_rate_hz);

}  // namespace aw::cueing
