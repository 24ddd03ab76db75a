// Platform kinematics per frame: IK with servo angles, FK from the previous frame's pose,
// and pose limiting by bisection in its worst case (a request far outside the workspace,
// so the bisection runs its full number of steps), plus a whole limiter frame.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "platform/feasibility.hpp"
#include "platform/forward_kinematics.hpp"
#include "platform/geometry.hpp"
#include "platform/head_frame.hpp"
#include "platform/inverse_kinematics.hpp"
#include "platform/motion_limiter.hpp"

namespace pf = aw::platform;

namespace {

const pf::Geometry& model() {
  static const pf::Geometry g =
      pf::load_geometry(AW_SOURCE_DIR "/data/platform/aeroworks-model.yaml");
  return g;
}
const pf::Geometry& full_size() {
  static const pf::Geometry g = pf::load_geometry(AW_SOURCE_DIR "/data/platform/full-size.yaml");
  return g;
}

// 1024 seeded feasible poses within a fraction of the workspace.
std::vector<pf::Pose> feasible_poses(const pf::Geometry& g, double scale) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<pf::Pose> poses;
  while (poses.size() < 1024) {
    const double h = g.neutral_height_m * scale;
    const pf::Pose p = pf::pose_from_neutral(
        g, Eigen::Vector3d(0.3 * h * u(rng), 0.3 * h * u(rng), 0.15 * h * u(rng)), 0.3 * u(rng),
        0.3 * u(rng), 0.4 * u(rng));
    if (pf::is_feasible(g, p)) poses.push_back(p);
  }
  return poses;
}

void BM_InverseKinematicsServoAngles(benchmark::State& state) {
  const pf::Geometry& g = model();
  const std::vector<pf::Pose> poses = feasible_poses(g, 1.0);
  std::size_t k = 0;
  for (auto _ : state) {
    const pf::InverseKinematics ik = pf::inverse_kinematics(g, poses[k++ & 1023]);
    benchmark::DoNotOptimize(ik.servo_angles_rad.data());
  }
}
BENCHMARK(BM_InverseKinematicsServoAngles);

void BM_InverseKinematicsLegs(benchmark::State& state) {
  const pf::Geometry& g = full_size();
  const std::vector<pf::Pose> poses = feasible_poses(g, 1.0);
  std::size_t k = 0;
  for (auto _ : state) {
    const pf::InverseKinematics ik = pf::inverse_kinematics(g, poses[k++ & 1023]);
    benchmark::DoNotOptimize(ik.leg_lengths_m.data());
  }
}
BENCHMARK(BM_InverseKinematicsLegs);

// FK of pose k's actuators starting from pose k displaced by one frame (5 mm, 1 deg).
void forward_from_previous(benchmark::State& state, const pf::Geometry& g) {
  const std::vector<pf::Pose> poses = feasible_poses(g, 1.0);
  std::vector<pf::PerLeg> q;
  std::vector<pf::Pose> previous;
  for (const pf::Pose& p : poses) {
    q.push_back(pf::actuator_positions(g, pf::inverse_kinematics(g, p)));
    pf::Pose before = p;
    before.p_w_m += Eigen::Vector3d(0.005, -0.005, 0.003);
    before.roll_rad += 0.017;
    before.yaw_rad -= 0.017;
    previous.push_back(before);
  }
  std::size_t k = 0;
  int worst_iterations = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & 1023;
    const pf::ForwardKinematics fk = pf::forward_kinematics(g, q[i], previous[i]);
    worst_iterations = std::max(worst_iterations, fk.iterations);
    benchmark::DoNotOptimize(fk.pose.p_w_m.data());
  }
  state.counters["max_iterations"] = worst_iterations;
}

void BM_ForwardKinematicsServosFromPreviousFrame(benchmark::State& state) {
  forward_from_previous(state, model());
}
BENCHMARK(BM_ForwardKinematicsServosFromPreviousFrame);

void BM_ForwardKinematicsLegsFromPreviousFrame(benchmark::State& state) {
  forward_from_previous(state, full_size());
}
BENCHMARK(BM_ForwardKinematicsLegsFromPreviousFrame);

// Worst case: a request of 1e6 m along every axis and 10 rad about every axis is clamped
// to the box around the workspace and bisected over the longest line there is.
void pull_back_worst(benchmark::State& state, const pf::Geometry& g) {
  const pf::Pose last = pf::neutral_pose(g);
  pf::Pose request;
  request.p_w_m = Eigen::Vector3d(1e6, -1e6, 1e6);
  request.roll_rad = 10.0;
  request.pitch_rad = -10.0;
  request.yaw_rad = 10.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(request.p_w_m.data());
    const pf::PullBack r = pf::pull_back(g, last, request);
    benchmark::DoNotOptimize(r.pose.p_w_m.data());
  }
}

void BM_PullBackWorstCaseServos(benchmark::State& state) {
  pull_back_worst(state, model());
}
BENCHMARK(BM_PullBackWorstCaseServos);

void BM_PullBackWorstCaseLegs(benchmark::State& state) {
  pull_back_worst(state, full_size());
}
BENCHMARK(BM_PullBackWorstCaseLegs);

// From a pose just inside the boundary to one just outside: every bisection step lands
// near the boundary, so no step can stop at the first leg.
void BM_PullBackAcrossBoundaryServos(benchmark::State& state) {
  const pf::Geometry& g = model();
  pf::Pose out = pf::neutral_pose(g);
  out.p_w_m += Eigen::Vector3d(0.2, 0.1, -0.05);
  out.roll_rad = 0.5;
  const pf::Pose edge = pf::pull_back(g, pf::neutral_pose(g), out).pose;
  const pf::Pose inside = pf::interpolate(pf::neutral_pose(g), edge, 0.99);
  const pf::Pose outside = pf::interpolate(pf::neutral_pose(g), edge, 1.01);
  for (auto _ : state) {
    benchmark::DoNotOptimize(outside.p_w_m.data());
    const pf::PullBack r = pf::pull_back(g, inside, outside);
    benchmark::DoNotOptimize(r.pose.p_w_m.data());
  }
}
BENCHMARK(BM_PullBackAcrossBoundaryServos);

// The rarer second pass: a bound on the condition number that binds before the leg
// limits (the shipped files never do this), so the bisection runs twice.
void BM_PullBackConditioningBoundLegs(benchmark::State& state) {
  pf::Geometry g = full_size();
  g.max_condition_number = 7.3;  // 7.02 at neutral, rising with rotation
  pf::Pose request = pf::neutral_pose(g);
  request.roll_rad = 10.0;
  request.pitch_rad = -10.0;
  request.yaw_rad = 10.0;
  const pf::Pose last = pf::neutral_pose(g);
  const pf::Pose result = pf::pull_back(g, last, request).pose;
  const pf::Feasibility f = pf::assess(g, result);
  // Where the first pass stopped the Jacobian was too ill conditioned.
  if (!f.feasible() || f.conditioning.condition_number < 7.29)
    state.SkipWithError("kappa not binding");
  for (auto _ : state) {
    benchmark::DoNotOptimize(request.p_w_m.data());
    const pf::PullBack r = pf::pull_back(g, last, request);
    benchmark::DoNotOptimize(r.pose.p_w_m.data());
  }
}
BENCHMARK(BM_PullBackConditioningBoundLegs);

// A whole limiter frame with a request that both leaves the workspace and moves faster
// than the actuators: pull-back, rate limiting and FK of the limited actuators.
void BM_LimitMotionFrameServos(benchmark::State& state) {
  const pf::Geometry& g = model();
  const pf::ActuatorLimits limits = pf::actuator_limits(g);
  pf::MotionLimiterState s = pf::initial_limiter_state(g);
  pf::Pose far = pf::neutral_pose(g);
  far.p_w_m.x() += 1.0;
  far.roll_rad = 1.0;
  const pf::Pose near = pf::neutral_pose(g);
  std::size_t k = 0;
  for (auto _ : state) {
    // Alternate every 20 frames so the platform keeps travelling at its limits.
    const pf::LimitedCommand c = pf::limit_motion(g, limits, s, (k++ / 20) % 2 ? far : near, 0.025);
    benchmark::DoNotOptimize(c.positions.data());
  }
}
BENCHMARK(BM_LimitMotionFrameServos);

// The common frame: a feasible request the actuators can follow (a 1 mm, 0.5 Hz surge at
// 40 Hz), so the limiter checks the pose, keeps its IK and passes it through.
void BM_LimitMotionFrameFeasibleServos(benchmark::State& state) {
  const pf::Geometry& g = model();
  const pf::ActuatorLimits limits = pf::actuator_limits(g);
  pf::MotionLimiterState s = pf::initial_limiter_state(g);
  const pf::Pose neutral = pf::neutral_pose(g);
  std::size_t k = 0;
  for (auto _ : state) {
    pf::Pose request = neutral;
    request.p_w_m.x() += 1e-3 * std::sin(2.0 * std::numbers::pi * 0.5 * 0.025 * double(k++));
    const pf::LimitedCommand c = pf::limit_motion(g, limits, s, request, 0.025);
    benchmark::DoNotOptimize(c.positions.data());
  }
  state.counters["limited_frames"] = static_cast<double>(s.limited_frames);
}
BENCHMARK(BM_LimitMotionFrameFeasibleServos);

}  // namespace

BENCHMARK_MAIN();
