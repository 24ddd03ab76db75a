#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "cueing/cue_scoring.hpp"

using namespace aw::cueing;
constexpr double pi = std::numbers::pi;

namespace {

struct Run {
  CueScores scores;
  double perceived_amplitude;  // of the aircraft's roll rate, from the canal gain
};

// A roll-rate sine of amplitude amp at w rad/s for `periods` periods; the platform cue is
// `platform_gain` times the aircraft's rate.
Run roll_sine(double amp, double w, int periods, double platform_gain) {
  const PerceptionParams params;
  const double fs = 100.0, t = 1.0 / fs;
  const VestibularModel model = make_vestibular_model(params, fs);
  ScoringState s = make_scoring_state(model);
  const Eigen::Vector3d f(0.0, 0.0, -9.80665);
  const int frames = static_cast<int>(std::lround(periods * 2.0 * pi / w * fs));
  for (int n = 0; n < frames; ++n) {
    const Eigen::Vector3d omega(amp * std::sin(w * n * t), 0.0, 0.0);
    score_frame(model, params, s, f, omega, f, platform_gain * omega);
  }
  const double ta = params.canal_adaptation_time_constant_s;
  const double tl = params.canal_long_time_constant_s;
  const double gain = ta * w / std::hypot(1.0, ta * w) * tl * w / std::hypot(1.0, tl * w);
  return {scores(s, t), amp * gain};
}

}  // namespace

TEST_CASE("a perfect cue scores zero error, full correlation and no false cues") {
  const Run r = roll_sine(0.3, 1.0, 20, 1.0);
  CHECK(r.scores.angular_rate[0].rms_error == 0.0);
  CHECK(r.scores.angular_rate[0].correlation == doctest::Approx(1.0));
  CHECK(r.scores.angular_rate[0].false_cue_count == 0);
  CHECK(r.scores.duration_s == doctest::Approx(20 * 2 * pi).epsilon(1e-3));
  CHECK(r.scores.specific_force[2].rms_error == 0.0);
}

TEST_CASE("a missing cue: the error is the perceived RMS, nothing is falsely cued") {
  const Run r = roll_sine(0.3, 1.0, 40, 0.0);
  // RMS of a sine of the perceived amplitude (the start-up transient is a few per cent).
  CHECK(r.scores.angular_rate[0].rms_error ==
        doctest::Approx(r.perceived_amplitude / std::sqrt(2.0)).epsilon(0.02).scale(0));
  CHECK(r.scores.angular_rate[0].correlation == 0.0);
  CHECK(r.scores.angular_rate[0].false_cue_count == 0);
}

TEST_CASE("a cue of the wrong sign: r = -1, two false cues per period, analytic duration") {
  const double amp = 0.2, w = 1.0;
  const int periods = 30;
  const Run r = roll_sine(amp, w, periods, -1.0);
  const ChannelScore& roll = r.scores.angular_rate[0];
  CHECK(roll.correlation == doctest::Approx(-1.0));
  CHECK(roll.rms_error ==
        doctest::Approx(2.0 * r.perceived_amplitude / std::sqrt(2.0)).epsilon(0.02).scale(0));
  CHECK(roll.false_cue_count >= 2 * periods - 1);
  CHECK(roll.false_cue_count <= 2 * periods + 1);
  // |A sin| above the threshold th for a fraction 1 - (2/pi) asin(th / A) of the time.
  const double th = PerceptionParams{}.rotation_threshold_radps[0];
  const double fraction = 1.0 - 2.0 / pi * std::asin(th / r.perceived_amplitude);
  CHECK(roll.false_cue_s ==
        doctest::Approx(fraction * periods * 2 * pi / w).epsilon(0.02).scale(0));
}

TEST_CASE("held washout frames are not scored") {
  const PerceptionParams params;
  const VestibularModel model = make_vestibular_model(params, 40.0);
  ScoringState s = make_scoring_state(model);
  WashoutOutput frame;
  frame.f_head_b_mps2 = {0, 0, -9.80665};
  frame.held = true;
  score_frame(model, params, s, frame);
  CHECK(scores(s, 1.0 / 40).duration_s == 0.0);
  frame.held = false;
  score_frame(model, params, s, frame);
  CHECK(scores(s, 1.0 / 40).duration_s == doctest::Approx(1.0 / 40));
}
