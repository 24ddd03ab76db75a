#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>

#include "common/units.hpp"
#include "platform/feasibility.hpp"
#include "platform/inverse_kinematics.hpp"
#include "platform/motion_limiter.hpp"
#include "reference_platforms.hpp"

using namespace aw::platform;
using aw::units::deg;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Every property a command must have, whatever the request was.
struct CommandChecks {
  int outside_limits = 0;
  int too_fast = 0;
  int inconsistent = 0;
  int infeasible = 0;
  int stale_ik = 0;  // the command's IK is not its pose's
  void check(const Geometry& g, const ActuatorLimits& lim, const PerLeg& before,
             const LimitedCommand& c, double dt) {
    const InverseKinematics pose_ik = inverse_kinematics(g, c.pose);
    const PerLeg ik = actuator_positions(g, pose_ik);
    for (std::size_t i = 0; i < kLegs; ++i) {
      if (!(std::abs(pose_ik.leg_lengths_m[i] - c.ik.leg_lengths_m[i]) <= 1e-12) ||
          !(std::abs(pose_ik.servo_angles_rad[i] - c.ik.servo_angles_rad[i]) <= 1e-12)) {
        ++stale_ik;
      }
      if (!(c.positions[i] >= lim.min[i] && c.positions[i] <= lim.max[i])) ++outside_limits;
      const double step = std::abs(c.positions[i] - before[i]);
      if (!(step <= lim.max_speed[i] * std::min(dt, kMaxFrameStep_s) * (1 + 1e-9) + 1e-15)) {
        ++too_fast;
      }
      if (!(std::abs(ik[i] - c.positions[i]) < 1e-9)) ++inconsistent;
    }
    if (!is_feasible(g, c.pose)) ++infeasible;
  }
};

Pose random_request(const Geometry& g, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> kind(0, 9);
  Pose p = neutral_pose(g);
  const double scale = g.neutral_height_m;
  const double extreme[] = {kNaN, kInf, -kInf, 1e6, -1e6, 1e300, -1e-300};
  std::uniform_int_distribution<int> pick(0, 6);
  std::uniform_int_distribution<int> component(0, 5);
  switch (kind(rng)) {
    case 0:  // one component extreme
    case 1: {
      const double v = extreme[pick(rng)];
      const int c = component(rng);
      if (c < 3) p.p_w_m[c] = v;
      if (c == 3) p.roll_rad = v;
      if (c == 4) p.pitch_rad = v;
      if (c == 5) p.yaw_rad = v;
      break;
    }
    case 2:  // far outside, all axes
      p.p_w_m += 2.0 * scale * Eigen::Vector3d(u(rng), u(rng), u(rng));
      p.roll_rad = 3 * u(rng);
      p.pitch_rad = 3 * u(rng);
      p.yaw_rad = 3 * u(rng);
      break;
    default:  // around the workspace edge
      p.p_w_m += 0.3 * scale * Eigen::Vector3d(u(rng), u(rng), u(rng));
      p.roll_rad = 0.5 * u(rng);
      p.pitch_rad = 0.5 * u(rng);
      p.yaw_rad = 0.7 * u(rng);
  }
  return p;
}

}  // namespace

TEST_CASE("fuzz: random and extreme requests never give a command outside limits") {
  for (const Geometry* g : {&testing::model(), &testing::full_size()}) {
    const ActuatorLimits lim = actuator_limits(*g);
    MotionLimiterState state = initial_limiter_state(*g);
    std::mt19937 rng(77);
    std::uniform_int_distribution<int> dt_kind(0, 19);
    const double bad_dt[] = {0.0, -0.025, kNaN, kInf, 1e6};
    std::uniform_int_distribution<int> pick(0, 4);
    CommandChecks checks;
    // Acceleration beyond the bound, not counted as a stop, at a steady frame rate: the
    // braking bounds are for one frame length, and a frame of 0.1 s leaves speeds that
    // frames of 25 ms take a few frames to bring back within them.
    int unaccounted_jolts = 0;
    double last_dt = 0.0;
    int steady_frames = 0;
    for (int frame = 0; frame < 40000; ++frame) {
      const double dt = dt_kind(rng) == 0 ? bad_dt[pick(rng)] : 0.025;
      const PerLeg before = state.positions;
      const PerLeg v_before = state.velocities;
      const auto stops_before = state.abrupt_stops;
      const LimitedCommand c = limit_motion(*g, lim, state, random_request(*g, rng), dt);
      checks.check(*g, lim, before, c, std::isfinite(dt) && dt > 0 ? dt : 0.0);
      if (!(std::isfinite(dt) && dt > 0)) continue;  // a hold: counted when moving
      steady_frames = dt == last_dt ? steady_frames + 1 : 0;
      last_dt = dt;
      if (steady_frames < 20) continue;
      for (std::size_t i = 0; i < kLegs; ++i) {
        if (std::abs(c.velocities[i] - v_before[i]) >
                lim.max_acceleration[i] * dt * (1 + 1e-9) + 1e-12 &&
            state.abrupt_stops == stops_before) {
          ++unaccounted_jolts;
          break;
        }
      }
    }
    CHECK(unaccounted_jolts == 0);
    CHECK(checks.outside_limits == 0);
    CHECK(checks.too_fast == 0);
    CHECK(checks.inconsistent == 0);
    CHECK(checks.infeasible == 0);
    CHECK(checks.stale_ik == 0);
    CHECK(state.rejected_frames > 0);
    CHECK(state.pose_limited_frames > 0);
  }
}

TEST_CASE("servo speed limit holds frame by frame, and the target is reached") {
  const Geometry& g = testing::model();
  const ActuatorLimits lim = actuator_limits(g);
  for (double rate_hz : {40.0, 60.0, 500.0}) {
    const double dt = 1.0 / rate_hz;
    MotionLimiterState state = initial_limiter_state(g);
    Pose target = neutral_pose(g);
    target.roll_rad = 10.0 * deg;
    target.p_w_m.z() -= 0.005;
    REQUIRE(is_feasible(g, target));
    const PerLeg goal = actuator_positions(g, inverse_kinematics(g, target));
    double largest_move = 0.0;
    for (std::size_t i = 0; i < kLegs; ++i) {
      largest_move = std::max(largest_move, std::abs(goal[i] - state.positions[i]));
    }
    PerLeg last_v{};
    int frames = 0;
    bool reached = false;
    for (; frames < 200 && !reached; ++frames) {
      const PerLeg before = state.positions;
      const LimitedCommand c = limit_motion(g, lim, state, target, dt);
      reached = !c.rate_limited;
      for (std::size_t i = 0; i < kLegs; ++i) {
        const double speed = std::abs(c.positions[i] - before[i]) / dt;
        CHECK(speed <= g.servos.max_speed_radps * (1 + 1e-12));
        // Away from the position limits the acceleration bound holds too.
        CHECK(std::abs(c.velocities[i] - last_v[i]) <=
              g.servos.max_acceleration_radps2 * dt * (1 + 1e-9));
      }
      last_v = c.velocities;
      CHECK_FALSE(c.out_of_range);
    }
    CHECK(reached);
    for (std::size_t i = 0; i < kLegs; ++i) CHECK(state.positions[i] == doctest::Approx(goal[i]));
    // It cannot have got there faster than at full speed all the way.
    CHECK(frames * dt >= largest_move / g.servos.max_speed_radps);
  }
}

TEST_CASE("a fast run into the edge of the workspace brakes within the acceleration bound") {
  // A request sweeping at 200 deg/s (and 0.5 m/s in surge) far past the edge, then held
  // there: the pulled-back target stops at the edge while the actuators follow it at
  // speed. They must brake in time, never harder than the acceleration bound allows, on
  // feasible poses (the full-size platform then slides on along the edge towards the
  // request, slowly, as the pull-back from each new pose finds the edge a little further).
  for (const Geometry* g : {&testing::model(), &testing::full_size()}) {
    const ActuatorLimits lim = actuator_limits(*g);
    for (double rate_hz : {40.0, 500.0}) {
      for (int axis = 0; axis < 3; ++axis) {
        CAPTURE(g->neutral_height_m);
        CAPTURE(rate_hz);
        CAPTURE(axis);
        const double dt = 1.0 / rate_hz;
        MotionLimiterState state = initial_limiter_state(*g);
        int jolts = 0, outside = 0;
        bool raised = false;
        for (int k = 0; k * dt < 4.0; ++k) {
          const double t = std::min(k * dt, 0.5);
          Pose request = neutral_pose(*g);
          if (axis == 0) request.roll_rad = 200.0 * deg * t;
          if (axis == 1) request.pitch_rad = -200.0 * deg * t;
          if (axis == 2) {
            request.p_w_m.x() += 0.5 * g->neutral_height_m * t;
            request.yaw_rad = 200.0 * deg * t;
          }
          const PerLeg v_before = state.velocities;
          const LimitedCommand c = limit_motion(*g, lim, state, request, dt);
          raised = raised || c.out_of_range;
          for (std::size_t i = 0; i < kLegs; ++i) {
            if (std::abs(c.velocities[i] - v_before[i]) >
                lim.max_acceleration[i] * dt * (1 + 1e-9) + 1e-12) {
              ++jolts;
            }
            if (!(c.positions[i] >= lim.min[i] && c.positions[i] <= lim.max[i])) ++outside;
          }
        }
        CHECK(raised);  // the request did run past the edge
        CHECK(jolts == 0);
        CHECK(state.abrupt_stops == 0);
        CHECK(outside == 0);
        CHECK(is_feasible(*g, state.pose));
      }
    }
  }
}

TEST_CASE("OUT OF RANGE is raised by a pulled-back request and held for 3 s") {
  const Geometry& g = testing::full_size();
  const ActuatorLimits lim = actuator_limits(g);
  MotionLimiterState state = initial_limiter_state(g);
  const double dt = 0.025;
  Pose too_far = neutral_pose(g);
  too_far.p_w_m.x() += 2.0;
  const LimitedCommand first = limit_motion(g, lim, state, too_far, dt);
  CHECK(first.pose_limited);
  CHECK(first.out_of_range);
  int held = 1;
  for (int k = 0; k < 200; ++k) {
    const LimitedCommand c = limit_motion(g, lim, state, neutral_pose(g), dt);
    CHECK_FALSE(c.pose_limited);
    if (c.out_of_range) ++held;
  }
  // Raised at the first frame and held for 3 s of frame time (to within one frame).
  CHECK(held * dt >= 3.0);
  CHECK(held * dt <= 3.0 + 1.001 * dt);
  CHECK(state.pose_limited_frames == 1);
  CHECK(state.limited_frames >= 1);
  CHECK(state.frames == 201);
}

TEST_CASE("a feasible slow request is followed exactly at any frame rate, with no limiting") {
  // The stopping bound keeps an actuator able to stop on its target. A target that moves
  // on smoothly is followed: its motion per frame is not a gap to stop in, whatever the
  // rate (40 Hz to the loop's 1000 Hz).
  constexpr double kPi = 3.141592653589793;
  for (const Geometry* g : {&testing::full_size(), &testing::model()}) {
    const ActuatorLimits lim = actuator_limits(*g);
    for (double rate_hz : {40.0, 200.0, 1000.0}) {
      CAPTURE(rate_hz);
      MotionLimiterState state = initial_limiter_state(*g);
      const double dt = 1.0 / rate_hz;
      double worst = 0.0;
      for (int k = 0; k * dt < 10.0; ++k) {
        // From rest: 1 - cos, 0.2 Hz. Surge of 2 cm (peak 0.013 m/s, 0.016 m/s^2) and
        // roll of 2 deg (peak 1.3 deg/s): slow against either platform's actuators.
        const double s = 1.0 - std::cos(2 * kPi * 0.2 * k * dt);
        const Pose request =
            pose_from_neutral(*g, Eigen::Vector3d(0.01 * s, 0, 0), 1.0 * deg * s, 0, 0);
        const LimitedCommand c = limit_motion(*g, lim, state, request, dt);
        worst = std::max(worst, (c.pose.p_w_m - request.p_w_m).norm() +
                                    std::abs(c.pose.roll_rad - request.roll_rad));
      }
      CHECK(worst < 1e-12);
      CHECK(state.limited_frames == 0);
      CHECK(state.rate_limited_frames == 0);
    }
  }
}

TEST_CASE("a small step is reached without overshoot at any frame rate") {
  // A step the accelerations cannot take in one frame: the actuators speed up, then
  // brake onto the target and stay there.
  const Geometry& g = testing::model();
  const ActuatorLimits lim = actuator_limits(g);
  for (double rate_hz : {40.0, 200.0, 1000.0}) {
    CAPTURE(rate_hz);
    const double dt = 1.0 / rate_hz;
    MotionLimiterState state = initial_limiter_state(g);
    Pose target = neutral_pose(g);
    target.pitch_rad = 1.5 * deg;
    const PerLeg start = state.positions;
    const PerLeg goal = actuator_positions(g, inverse_kinematics(g, target));
    int overshoots = 0;
    for (int k = 0; k * dt < 2.0; ++k) {
      limit_motion(g, lim, state, target, dt);
      for (std::size_t i = 0; i < kLegs; ++i) {
        // Past the goal, seen from the start, by more than rounding.
        if ((state.positions[i] - goal[i]) * (goal[i] - start[i]) > 1e-15) ++overshoots;
      }
    }
    CHECK(overshoots == 0);
    for (std::size_t i = 0; i < kLegs; ++i) CHECK(state.positions[i] == doctest::Approx(goal[i]));
  }
}
