#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "common/units.hpp"
#include "cueing/classical_washout.hpp"
#include "platform/pose.hpp"
#include "washout_fixtures.hpp"

using namespace aw::cueing;
using aw::cueing::test::washout_params;
using aw::cueing::test::washout_yaml;
using aw::units::deg;
using aw::units::g0;

namespace {

WashoutInput at_rest() {
  WashoutInput in;
  in.f_head_b_mps2 = {0.0, 0.0, -g0};
  return in;
}

// Runs `seconds` of a constant input after one frame at rest; returns the last output.
WashoutOutput run(const WashoutParams& p, WashoutState& s, const WashoutInput& in, double seconds) {
  WashoutOutput out;
  const int frames = static_cast<int>(std::lround(seconds * p.sample_rate_hz));
  for (int n = 0; n < frames; ++n) out = washout_step(p, s, in);
  return out;
}

}  // namespace

TEST_CASE("a sustained specific force: 3rd-order high-pass returns the head to neutral") {
  const WashoutParams p = washout_params(washout_yaml(3));
  WashoutState s = make_washout_state(p);
  washout_step(p, s, at_rest());
  WashoutInput in = at_rest();
  const double f = 1.5;
  in.f_head_b_mps2.x() = f;
  // Onset: the head first moves forward, the direction of the felt acceleration.
  const WashoutOutput early = run(p, s, in, 0.5);
  CHECK(early.pose.p_w_m.x() > 0.005);
  double max_tilt_rate = 0.0;
  double previous_pitch = early.tilt_rad.y();
  WashoutOutput out;
  for (int n = 0; n < 120 * 40; ++n) {
    out = washout_step(p, s, in);
    max_tilt_rate = std::max(max_tilt_rate, std::abs(out.tilt_rad.y() - previous_pitch) * 40.0);
    previous_pitch = out.tilt_rad.y();
  }
  CHECK(std::abs(out.pose.p_w_m.x()) < 1e-4);
  CHECK(std::abs(out.pose.p_w_m.z()) < 1e-4);
  CHECK(std::abs(out.pose.pitch_rad - std::asin(f / g0)) < 0.1 * deg);
  CHECK(max_tilt_rate <= 3.0 * deg * (1.0 + 1e-12));
  CHECK(max_tilt_rate > 2.9 * deg);  // the limit was active
}

TEST_CASE("a sustained specific force: 2nd-order high-pass leaves the offset f / wn^2") {
  SUBCASE("without tilt coordination the input reaches the high-pass unchanged") {
    const WashoutParams p = washout_params(washout_yaml(2, 0.0));
    WashoutState s = make_washout_state(p);
    washout_step(p, s, at_rest());
    WashoutInput in = at_rest();
    in.f_head_b_mps2.y() = -0.8;
    const WashoutOutput out = run(p, s, in, 60.0);
    // Analogue: f / wn^2. The high-pass is the bilinear map pre-warped at wn, whose s is
    // wn / tan(wn T / 2) (z - 1) / (z + 1), and position is its output integrated twice by
    // trapezoids, whose s is (2 / T) (z - 1) / (z + 1): at DC the offset is f / wn^2 times
    // (x / tan x)^2, x = wn T / 2 (0.99935 at 40 Hz).
    const double x = 2.5 / 40.0 / 2.0;
    const double warp = std::pow(x / std::tan(x), 2.0);
    CHECK(out.pose.p_w_m.y() == doctest::Approx(-0.8 / (2.5 * 2.5) * warp).epsilon(1e-6).scale(0));
    CHECK(out.pose.roll_rad == 0.0);
  }
  SUBCASE("with tilt the residual L_IS f + g of the tilted cab is what is offset") {
    // Settled pitch theta = asin(f/g): a_W,x = f cos(theta) - g sin(theta) = f (cos - 1).
    const WashoutParams p = washout_params(washout_yaml(2, 1.0));
    WashoutState s = make_washout_state(p);
    washout_step(p, s, at_rest());
    WashoutInput in = at_rest();
    const double f = 1.2;
    in.f_head_b_mps2.x() = f;
    const WashoutOutput out = run(p, s, in, 90.0);
    const double theta = std::asin(f / g0);
    CHECK(out.pose.pitch_rad == doctest::Approx(theta).epsilon(1e-9));
    CHECK(out.pose.p_w_m.x() ==
          doctest::Approx(f * (std::cos(theta) - 1.0) / (2.5 * 2.5)).epsilon(1e-3).scale(0));
  }
}

TEST_CASE("a constant angular rate: the platform angle starts the right way, then returns") {
  for (int axis = 0; axis < 3; ++axis) {
    const WashoutParams p = washout_params(washout_yaml(3));
    WashoutState s = make_washout_state(p);
    washout_step(p, s, at_rest());
    WashoutInput in = at_rest();
    const double rate = (axis == 1 ? -10.0 : 10.0) * deg;
    in.omega_b_radps[axis] = rate;
    const auto angle = [axis](const WashoutOutput& o) {
      return axis == 0 ? o.pose.roll_rad : axis == 1 ? o.pose.pitch_rad : o.pose.yaw_rad;
    };
    const WashoutOutput first = washout_step(p, s, in);
    CAPTURE(axis);
    CHECK(angle(first) * rate > 0.0);
    CHECK(first.omega_cue_b_radps[axis] * rate > 0.0);
    // HP2 (zeta 1, wn 1) then 1/s: angle(t) = rate t e^{-t}, peak rate / e at t = 1 s.
    const WashoutOutput peak = run(p, s, in, 1.0 - 1.0 / 40.0);
    CHECK(angle(peak) == doctest::Approx(rate / std::numbers::e).epsilon(0.01).scale(0));
    const WashoutOutput late = run(p, s, in, 30.0);
    CHECK(std::abs(angle(late)) < 1e-4 * deg * 100);
  }
}

TEST_CASE("at low frequency the tilted cab gives the pilot the aircraft's specific force") {
  // Settled tilt: the cab's gravity in body axes, R^T (0, 0, -g), equals the aircraft's f_x
  // and f_y (for a single axis exactly; with both, roll after pitch gives f_y cos(theta)).
  const WashoutParams p = washout_params(washout_yaml(3));
  for (const auto& [fx, fy] : {std::pair{1.0, 0.0}, std::pair{0.0, -1.3}, std::pair{0.9, 0.7}}) {
    WashoutState s = make_washout_state(p);
    washout_step(p, s, at_rest());
    WashoutInput in = at_rest();
    in.f_head_b_mps2 = {fx, fy, -std::sqrt(g0 * g0 - fx * fx - fy * fy)};
    const WashoutOutput out = run(p, s, in, 150.0);
    const double theta = std::asin(fx / g0);
    CAPTURE(fx);
    CAPTURE(fy);
    CHECK(out.f_cue_b_mps2.x() == doctest::Approx(fx).epsilon(1e-6).scale(1.0));
    CHECK(out.f_cue_b_mps2.y() == doctest::Approx(fy * std::cos(theta)).epsilon(1e-6).scale(1.0));
    // The felt magnitude is gravity's: |f_cue| = g.
    CHECK(out.f_cue_b_mps2.norm() == doctest::Approx(g0).epsilon(1e-6));
    // Independent check of the cue from the pose alone.
    const Eigen::Vector3d gravity_in_cab =
        aw::platform::rotation_wb(out.pose.roll_rad, out.pose.pitch_rad, out.pose.yaw_rad)
            .transpose() *
        Eigen::Vector3d(0, 0, -g0);
    CHECK((gravity_in_cab - out.f_cue_b_mps2).norm() < 1e-5);
  }
}

TEST_CASE("non-finite input never reaches the output: the last valid state is held") {
  const WashoutParams p = washout_params(washout_yaml(3));
  WashoutState clean = make_washout_state(p);
  WashoutState faulty = make_washout_state(p);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  int faults = 0;
  for (int n = 0; n < 400; ++n) {
    WashoutInput in = at_rest();
    in.f_head_b_mps2.x() = 2.0 * std::sin(0.05 * n);
    in.omega_b_radps.z() = 0.2 * std::cos(0.03 * n);
    const WashoutOutput expected = washout_step(p, clean, in);
    if (n % 37 == 5) {
      WashoutInput bad = in;
      if (n % 3 == 0) bad.f_head_b_mps2.y() = nan;
      if (n % 3 == 1) bad.omega_b_radps.x() = -inf;
      if (n % 3 == 2) bad.f_head_b_mps2.z() = (n % 2 == 0) ? inf : 1e300;  // or absurd
      const WashoutOutput held = washout_step(p, faulty, bad);
      ++faults;
      CHECK(held.held);
      CHECK(held.fault_count == static_cast<std::uint64_t>(faults));
      CHECK(std::isfinite(held.pose.p_w_m.norm() + held.pose.roll_rad + held.pose.pitch_rad +
                          held.pose.yaw_rad));
    }
    // The faulty run skipped the bad frames and otherwise matches the clean one exactly.
    const WashoutOutput got = washout_step(p, faulty, in);
    CHECK(got.pose.p_w_m == expected.pose.p_w_m);
    CHECK(got.pose.pitch_rad == expected.pose.pitch_rad);
    CHECK(got.pose.yaw_rad == expected.pose.yaw_rad);
  }
  CHECK(faulty.fault_count == static_cast<std::uint64_t>(faults));
}

TEST_CASE("pause freezes the pose, and the resume goes on as if there had been no pause") {
  const WashoutParams p = washout_params(washout_yaml(3));
  WashoutState s = make_washout_state(p), plain = s;
  washout_step(p, s, at_rest());
  washout_step(p, plain, at_rest());
  WashoutInput in = at_rest();
  in.f_head_b_mps2.x() = 2.0;
  in.f_head_b_mps2.y() = -0.6;
  in.omega_b_radps.x() = 15.0 * deg;
  const WashoutOutput before = run(p, s, in, 0.8);
  run(p, plain, in, 0.8);
  WashoutInput paused = in;
  paused.paused = true;
  paused.f_head_b_mps2.x() = -3.0;  // whatever comes while paused is not filtered
  paused.omega_b_radps.x() = -20.0 * deg;
  for (int n = 0; n < 80; ++n) {
    const WashoutOutput frozen = washout_step(p, s, paused);
    CHECK(frozen.held);
    CHECK(frozen.pose.p_w_m == before.pose.p_w_m);
    CHECK(frozen.pose.roll_rad == before.pose.roll_rad);
  }
  // 20 s after the resume, frame by frame the same as the run that was never paused: the
  // high-pass filters keep the memory that washes the integrators' velocity out. (Restarted
  // at the resume, they lost it, and the head drifted on at the velocity it had.)
  int differ = 0;
  WashoutOutput a, b;
  for (int n = 0; n < 800; ++n) {
    a = washout_step(p, s, in);
    b = washout_step(p, plain, in);
    if (a.pose.p_w_m != b.pose.p_w_m || a.pose.roll_rad != b.pose.roll_rad ||
        a.pose.pitch_rad != b.pose.pitch_rad)
      ++differ;
  }
  CHECK(differ == 0);
  CHECK(std::abs(a.pose.p_w_m.y()) < 1e-3);  // and back near neutral: no drift
}

TEST_CASE("the same IIR set gives the same motion at 40 Hz and 400 Hz") {
  // A surge and a pitch rate for 3 s: the surge's high-pass motion and the tilt (rate
  // limited) with the pitch rate's high-pass, at either rate. The bilinear map integrates
  // by trapezoids, which takes a step between two samples for a ramp over that sample
  // period: the response lags the step by half a period, 12.5 ms at 40 Hz and 1.25 ms at
  // 400 Hz. With that lag the two agree along the whole path, against the motion's own
  // size (a value at one instant can sit near a zero crossing, where any difference is
  // large relatively).
  const auto trajectory_at = [](double fs) {
    const WashoutParams p = washout_params(washout_yaml(3), fs);
    WashoutState s = make_washout_state(p);
    washout_step(p, s, at_rest());
    WashoutInput in = at_rest();
    in.f_head_b_mps2.x() = 1.0;
    in.omega_b_radps.y() = 8.0 * deg;
    std::vector<aw::platform::Pose> path;  // path[n]: n sample periods after the step
    path.push_back(aw::platform::Pose{});
    for (int n = 1; n <= static_cast<int>(std::lround(3.0 * fs)); ++n)
      path.push_back(washout_step(p, s, in).pose);
    return path;
  };
  const auto slow = trajectory_at(40.0), fast = trajectory_at(400.0);
  // The fast path at time t, linearly between its samples.
  const auto fast_at = [&](double t_s, auto field) {
    const double k = t_s * 400.0;
    const auto i = static_cast<std::size_t>(std::floor(k));
    const double w = k - static_cast<double>(i);
    return (1.0 - w) * field(fast[i]) + w * field(fast[i + 1]);
  };
  const auto x_of = [](const aw::platform::Pose& p) { return p.p_w_m.x(); };
  const auto pitch_of = [](const aw::platform::Pose& p) { return p.pitch_rad; };
  const double lag_s = (1.0 / 40.0 - 1.0 / 400.0) / 2.0;
  double dx = 0.0, x = 0.0, dpitch = 0.0, pitch = 0.0;
  for (std::size_t n = 1; n + 1 < slow.size(); ++n) {
    const double t = static_cast<double>(n) / 40.0 - lag_s;
    dx = std::max(dx, std::abs(slow[n].p_w_m.x() - fast_at(t, x_of)));
    x = std::max(x, std::abs(slow[n].p_w_m.x()));
    dpitch = std::max(dpitch, std::abs(slow[n].pitch_rad - fast_at(t, pitch_of)));
    pitch = std::max(pitch, std::abs(slow[n].pitch_rad));
  }
  CAPTURE(dx);
  CAPTURE(x);
  CAPTURE(dpitch);
  CAPTURE(pitch);
  CHECK(x > 0.01);  // it moves: centimetres and degrees
  CHECK(pitch > 2.0 * deg);
  // 0.6 % and 0.2 %. (With L_IS a frame behind the tilt, the surge's path was 4 % off.)
  CHECK(dx < 0.01 * x);
  CHECK(dpitch < 0.01 * pitch);
}

TEST_CASE("Euler-rate transforms are inverse to each other and the identity when level") {
  const Eigen::Matrix3d t = body_to_euler_rates(0.2, -0.15);
  CHECK((t * euler_to_body_rates(0.2, -0.15) - Eigen::Matrix3d::Identity()).norm() < 1e-14);
  CHECK((body_to_euler_rates(0.0, 0.0) - Eigen::Matrix3d::Identity()).norm() == 0.0);
}

TEST_CASE("thesis 8.7.4 roll manoeuvre: tilt with the rotation, back, then the opposite sense") {
  // -15 deg/s roll for 3 s, 6 s steady, +15 deg/s for 3 s. The platform rolls with the
  // start of each rotation, washes back, and the end of each rotation gives a high-pass
  // spike and a roll of the opposite sense (thesis Fig. 8.10).
  const WashoutParams p = washout_params(washout_yaml(3));
  WashoutState s = make_washout_state(p);
  washout_step(p, s, at_rest());
  const auto frame_at = [&](double rate_degps) {
    WashoutInput in = at_rest();
    in.omega_b_radps.x() = rate_degps * deg;
    return washout_step(p, s, in);
  };
  double min_roll_first = 0.0, max_roll_pause = 0.0, max_hp_after_first = 0.0;
  for (int n = 0; n < 120; ++n)
    min_roll_first = std::min(min_roll_first, frame_at(-15).pose.roll_rad);
  for (int n = 0; n < 240; ++n) {
    const WashoutOutput o = frame_at(0.0);
    max_roll_pause = std::max(max_roll_pause, o.pose.roll_rad);
    max_hp_after_first = std::max(max_hp_after_first, o.omega_hp_radps.x());
  }
  double max_roll_second = 0.0;
  for (int n = 0; n < 120; ++n)
    max_roll_second = std::max(max_roll_second, frame_at(15).pose.roll_rad);
  CHECK(min_roll_first < -3.0 * deg);       // rolled left with the left roll
  CHECK(max_hp_after_first > 10.0 * deg);   // the spike when the rotation stops
  CHECK(max_roll_pause > 3.0 * deg);        // then rolled right: "the rotation has ended"
  CHECK(max_roll_second > max_roll_pause);  // and right again with the right roll
  // HP2 with zeta = 1 and wn = 1: a 15 deg/s step peaks at 15/e deg.
  CHECK(-min_roll_first == doctest::Approx(15.0 * deg / std::numbers::e).epsilon(0.01).scale(0));
}
