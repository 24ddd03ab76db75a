#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "common/units.hpp"
#include "cueing/classical_washout.hpp"
#include "cueing/cue_scoring.hpp"
#include "cueing/filter_cascade.hpp"
#include "cueing/integrator.hpp"
#include "cueing/washout_params.hpp"

using namespace aw::cueing;
using aw::units::deg;

namespace {

std::string data_file(const std::string& name) {
  return std::string(AW_SOURCE_DIR) + "/data/washout/" + name;
}

// Sum of |h[n]| of `filter` followed by `integrations` integrators: with every input
// sample bounded by L, the output is bounded by L times this (the l1 norm of the impulse
// response is the induced infinity-norm gain of a linear filter).
double l1_gain(const WashoutParams& p, const FilterCascade& filter, int integrations) {
  FilterCascade chain = filter;
  for (int i = 0; i < integrations; ++i) {
    chain.stages.push_back(integrator(p.integrator, p.sample_period_s()));
  }
  CascadeMemory m = make_memory(chain);
  double sum = 0.0;
  const int frames = static_cast<int>(200.0 * p.sample_rate_hz);
  for (int n = 0; n < frames; ++n) sum += std::abs(cascade_step(chain, m, n == 0 ? 1.0 : 0.0));
  return sum;
}

struct Reach {
  double surge_m, sway_m, heave_m, roll_pitch_rad, yaw_rad;
};

// Worst-case head excursion of a set for any input: the limiter bounds what enters each
// filter. Roll and pitch add the tilt limit to the rotational channel's bound (Euler-rate
// coupling neglected: below 1 % at these angles).
void check_reach(const WashoutParams& p, const Reach& r) {
  const std::array<double, 3> reach = {r.surge_m, r.sway_m, r.heave_m};
  for (std::size_t i = 0; i < 3; ++i) {
    CAPTURE(i);
    CHECK(p.translational[i].limit * l1_gain(p, p.translational_high_pass[i], 2) <= reach[i]);
  }
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(p.tilt_angle_limit_rad +
              p.rotational[i].limit * l1_gain(p, p.rotational_high_pass[i], 1) <=
          r.roll_pitch_rad);
  }
  CHECK(p.rotational[2].limit * l1_gain(p, p.rotational_high_pass[2], 1) <= r.yaw_rad);
}

}  // namespace

TEST_CASE("classical.yaml keeps the small servo platform within +/-3 cm and +/-10 deg") {
  for (double fs : {40.0, 60.0, 100.0, 500.0}) {
    CAPTURE(fs);
    const WashoutParams p = load_washout(data_file("classical.yaml"), fs);
    check_reach(p, {0.03, 0.03, 0.03, 10.0 * deg, 10.0 * deg});
    CHECK(p.tilt_rate_limit_radps == doctest::Approx(3.0 * deg));
  }
}

TEST_CASE("full-size.yaml stays within +/-0.25 m surge and sway, 0.18 m heave, 21 deg") {
  for (double fs : {60.0, 500.0}) {
    const WashoutParams p = load_washout(data_file("full-size.yaml"), fs);
    check_reach(p, {0.25, 0.25, 0.18, 21.0 * deg, 21.0 * deg});
  }
}

TEST_CASE("thesis-fir.yaml holds the 9th-order FIR filters and only runs at 40 Hz") {
  const WashoutParams p = load_washout(data_file("thesis-fir.yaml"), 40.0);
  for (const FilterCascade& f : p.translational_high_pass) {
    REQUIRE(f.stages.size() == 1);
    CHECK(f.stages[0].b.size() == 10);
    CHECK(zeros_at_dc(f) == 2);
  }
  CHECK(p.integrator == IntegratorKind::rectangular);
  check_reach(p, {0.03, 0.03, 0.03, 10.0 * deg, 10.0 * deg});
  try {
    load_washout(data_file("thesis-fir.yaml"), 60.0);
    FAIL("a 40 Hz FIR set must be rejected at 60 Hz");
  } catch (const aw::YamlError& e) {
    const std::string msg = e.what();
    CHECK(msg.find("thesis-fir.yaml:") != std::string::npos);
    CHECK(msg.find(": design_sample_rate_hz: this set was designed for 40 Hz") !=
          std::string::npos);
  }
}

TEST_CASE("scores rank the sets: the larger platform cues a take-off surge more faithfully") {
  // Thesis 8.7.1: brakes released, the specific force steps to 3 m/s^2 forward and stays.
  const auto surge_scores = [](const std::string& file) {
    const WashoutParams p = load_washout(data_file(file), 60.0);
    WashoutState s = make_washout_state(p);
    const VestibularModel model = make_vestibular_model(p.perception, p.sample_rate_hz);
    ScoringState scoring = make_scoring_state(model);
    for (int n = 0; n < 60 * 30; ++n) {
      WashoutInput in;
      if (n >= 60) in.f_head_b_mps2 = {3.0, 0.0, -std::sqrt(9.80665 * 9.80665 - 9.0)};
      score_frame(model, p.perception, scoring, washout_step(p, s, in));
    }
    return scores(scoring, p.sample_period_s()).specific_force[0];
  };
  const ChannelScore small = surge_scores("classical.yaml");
  const ChannelScore large = surge_scores("full-size.yaml");
  CHECK(large.rms_error < small.rms_error);
  CAPTURE(small.rms_error);
  CAPTURE(large.rms_error);
  CHECK(small.correlation > 0.0);
  CHECK(large.correlation > 0.0);
  CHECK(large.false_cue_count == 0);
}
