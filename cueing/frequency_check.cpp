#include "cueing/frequency_check.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "common/units.hpp"
#include "cueing/classical_washout.hpp"

namespace aw::cueing {

namespace {

constexpr double pi = std::numbers::pi;

GainPhase measure(const WashoutParams& p, CueAxis axis, double amplitude, double w) {
  WashoutState s = make_washout_state(p);
  WashoutInput rest;
  rest.f_head_b_mps2 = {0.0, 0.0, -p.gravity_mps2};
  washout_step(p, s, rest);
  const double t = p.sample_period_s();
  const double period = 2.0 * pi / w;
  // Settle for at least four periods and 30 s (the slowest washout poles are ~0.3 rad/s),
  // then fit over at least three periods and 10 s, both whole periods.
  const double settle = std::ceil(std::max(4.0, 30.0 / period)) * period;
  const double span = std::ceil(std::max(3.0, 10.0 / period)) * period;
  const auto settle_frames = static_cast<long>(std::lround(settle / t));
  const auto total_frames = settle_frames + static_cast<long>(std::lround(span / t));
  const auto index = static_cast<Eigen::Index>(static_cast<int>(axis) % 3);
  const bool rotational = static_cast<int>(axis) >= 3;
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (long n = 1; n <= total_frames; ++n) {
    const double time = static_cast<double>(n) * t;
    const double x = amplitude * std::sin(w * time);
    WashoutInput in = rest;
    if (rotational) {
      in.omega_b_radps[index] = x;
    } else {
      in.f_head_b_mps2[index] += x;
    }
    const WashoutOutput out = washout_step(p, s, in);
    if (n <= settle_frames) continue;
    const double cue = rotational ? out.omega_cue_b_radps[index] : out.f_cue_b_mps2[index];
    const Eigen::Vector3d basis(1.0, std::sin(w * time), std::cos(w * time));
    normal += basis * basis.transpose();
    rhs += basis * cue;
  }
  const Eigen::Vector3d c = normal.ldlt().solve(rhs);
  // cue - c0 = G A sin(w t + phi) = G A cos(phi) sin(w t) + G A sin(phi) cos(w t)
  return {w, std::hypot(c(1), c(2)) / amplitude, units::to_deg(std::atan2(c(2), c(1)))};
}

}  // namespace

std::vector<double> omct_frequencies_radps() {
  std::vector<double> w;
  for (int k = -5; k <= 6; ++k) w.push_back(std::pow(10.0, k / 5.0));
  return w;
}

AxisResponse cue_frequency_response(const WashoutParams& p, CueAxis axis, double amplitude,
                                    const std::vector<double>& frequencies) {
  AxisResponse r;
  r.axis = axis;
  bool has_1_radps = false;
  for (double w : frequencies) {
    r.points.push_back(measure(p, axis, amplitude, w));
    if (std::abs(w - 1.0) < 1e-12) {
      r.at_1_radps = r.points.back();
      has_1_radps = true;
    }
  }
  if (!has_1_radps) r.at_1_radps = measure(p, axis, amplitude, 1.0);
  return r;
}

std::array<AxisResponse, 6> omct_check(const WashoutParams& p) {
  std::array<AxisResponse, 6> out;
  const std::vector<double> w = omct_frequencies_radps();
  for (int i = 0; i < 6; ++i) {
    const double amplitude = i < 3 ? 0.1 : 1.0 * units::deg;
    out[static_cast<std::size_t>(i)] =
        cue_frequency_response(p, static_cast<CueAxis>(i), amplitude, w);
  }
  return out;
}

}  // namespace aw::cueing
