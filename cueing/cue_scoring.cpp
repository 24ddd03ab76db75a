#include "cueing/cue_scoring.hpp"

#include <cmath>

namespace aw::cueing {

namespace {

void accumulate(ChannelAccumulator& c, double x, double y, double threshold) {
  c.n += 1.0;
  c.sum_x += x;
  c.sum_y += y;
  c.sum_xx += x * x;
  c.sum_yy += y * y;
  c.sum_xy += x * y;
  c.sum_ee += (y - x) * (y - x);
  const bool felt = std::abs(y) > threshold;
  const bool aircraft_felt = std::abs(x) > threshold;
  const bool false_cue = felt && (!aircraft_felt || x * y < 0.0);
  if (false_cue) {
    if (!c.in_false_cue) ++c.false_cue_count;
    c.false_cue_frames += 1.0;
  }
  c.in_false_cue = false_cue;
}

ChannelScore score_of(const ChannelAccumulator& c, double t) {
  ChannelScore s;
  if (c.n == 0.0) return s;
  s.rms_error = std::sqrt(c.sum_ee / c.n);
  const double vx = c.sum_xx - c.sum_x * c.sum_x / c.n;
  const double vy = c.sum_yy - c.sum_y * c.sum_y / c.n;
  const double cov = c.sum_xy - c.sum_x * c.sum_y / c.n;
  // A constant signal (variance at rounding level) has no correlation.
  const double eps = 1e-12 * (c.sum_xx + c.sum_yy + 1e-300);
  s.correlation = (vx > eps && vy > eps) ? cov / std::sqrt(vx * vy) : 0.0;
  s.false_cue_count = c.false_cue_count;
  s.false_cue_s = c.false_cue_frames * t;
  return s;
}

}  // namespace

ScoringState make_scoring_state(const VestibularModel& model) {
  ScoringState s;
  s.aircraft = make_vestibular_memory(model, Eigen::Vector3d::Zero());
  s.platform = make_vestibular_memory(model, Eigen::Vector3d::Zero());
  return s;
}

void score_frame(const VestibularModel& model, const PerceptionParams& params, ScoringState& s,
                 const Eigen::Vector3d& f_a, const Eigen::Vector3d& w_a, const Eigen::Vector3d& f_p,
                 const Eigen::Vector3d& w_p) {
  if (!s.started) {
    // Both heads start adapted to their first specific force (at rest: gravity).
    s.aircraft = make_vestibular_memory(model, f_a);
    s.platform = make_vestibular_memory(model, f_p);
    s.started = true;
  }
  const Perceived a = perceive(model, s.aircraft, f_a, w_a);
  const Perceived p = perceive(model, s.platform, f_p, w_p);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto e = static_cast<Eigen::Index>(i);
    accumulate(s.channels[i], a.f_mps2[e], p.f_mps2[e], params.specific_force_threshold_mps2[i]);
    accumulate(s.channels[i + 3], a.omega_radps[e], p.omega_radps[e],
               params.rotation_threshold_radps[i]);
  }
}

void score_frame(const VestibularModel& model, const PerceptionParams& params, ScoringState& s,
                 const WashoutOutput& frame) {
  if (frame.held) return;
  score_frame(model, params, s, frame.f_head_b_mps2, frame.omega_b_radps, frame.f_cue_b_mps2,
              frame.omega_cue_b_radps);
}

CueScores scores(const ScoringState& s, double t) {
  CueScores out;
  for (std::size_t i = 0; i < 3; ++i) {
    out.specific_force[i] = score_of(s.channels[i], t);
    out.angular_rate[i] = score_of(s.channels[i + 3], t);
  }
  out.duration_s = s.channels[0].n * t;
  return out;
}

}  // namespace aw::cueing
