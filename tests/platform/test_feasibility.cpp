#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "common/units.hpp"
#include "platform/feasibility.hpp"
#include "reference_platforms.hpp"

using namespace aw::platform;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Where along from -> to a pose lies, if it lies on that line (component-wise).
double fraction_along(const Pose& from, const Pose& to, const Pose& p) {
  const double t = (p.roll_rad - from.roll_rad) / (to.roll_rad - from.roll_rad);
  CHECK((interpolate(from, to, t).p_w_m - p.p_w_m).norm() < 1e-12);
  CHECK(interpolate(from, to, t).pitch_rad == doctest::Approx(p.pitch_rad));
  CHECK(interpolate(from, to, t).yaw_rad == doctest::Approx(p.yaw_rad));
  return t;
}

// The IK a pull-back hands over is its pose's own, leg by leg.
bool carries_its_ik(const Geometry& g, const PullBack& r) {
  const InverseKinematics ik = inverse_kinematics(g, r.pose);
  for (std::size_t i = 0; i < kLegs; ++i) {
    if (!(std::abs(ik.leg_lengths_m[i] - r.ik.leg_lengths_m[i]) <= 1e-12)) return false;
    if (!(std::abs(ik.servo_angles_rad[i] - r.ik.servo_angles_rad[i]) <= 1e-12)) return false;
  }
  return r.ik.reachable;
}

}  // namespace

TEST_CASE("a feasible request passes unchanged") {
  const Geometry& g = testing::model();
  testing::RandomPoses poses(g, testing::model_range(), 1);
  for (int k = 0; k < 100; ++k) {
    const Pose p = poses.next();
    const PullBack r = pull_back(g, neutral_pose(g), p);
    CHECK_FALSE(r.limited);
    CHECK(r.pose.p_w_m == p.p_w_m);
    CHECK(r.pose.roll_rad == p.roll_rad);
    CHECK(carries_its_ik(g, r));
  }
}

TEST_CASE("an infeasible request is pulled back along the line to the workspace boundary") {
  for (const Geometry* g : {&testing::model(), &testing::full_size()}) {
    const Pose start = neutral_pose(*g);
    Pose request = start;
    request.p_w_m += Eigen::Vector3d(0.3, -0.2, 0.1) * g->neutral_height_m;
    request.roll_rad = 0.6;
    request.pitch_rad = -0.3;
    request.yaw_rad = 0.4;
    REQUIRE_FALSE(is_feasible(*g, request));
    const PullBack r = pull_back(*g, start, request);
    CHECK(r.limited);
    CHECK(is_feasible(*g, r.pose));
    CHECK(carries_its_ik(*g, r));
    const double t = fraction_along(start, request, r.pose);
    CHECK(t > 0.0);
    CHECK(t < 1.0);
    // The boundary: 1e-4 of the line further along is infeasible.
    CHECK_FALSE(is_feasible(*g, interpolate(start, request, t + 1e-4)));
  }
}

TEST_CASE("NaN, infinities and absurd sizes never come back as a command") {
  const Geometry& g = testing::model();
  const Pose last = testing::RandomPoses(g, testing::model_range(), 2).next();
  const double bad_values[] = {kNaN, kInf, -kInf, 1e6, -1e6, 1e300};
  for (double bad : bad_values) {
    for (int component = 0; component < 6; ++component) {
      Pose request = last;
      if (component < 3) request.p_w_m[component] = bad;
      if (component == 3) request.roll_rad = bad;
      if (component == 4) request.pitch_rad = bad;
      if (component == 5) request.yaw_rad = bad;
      const PullBack r = pull_back(g, last, request);
      CHECK(r.limited);
      CHECK(is_feasible(g, r.pose));
      CHECK(carries_its_ik(g, r));
      if (!std::isfinite(bad)) {
        CHECK(r.pose.p_w_m == last.p_w_m);  // holds the last feasible pose
      }
    }
  }
}

TEST_CASE("an infeasible 'last feasible' pose is not trusted: the line starts at neutral") {
  const Geometry& g = testing::full_size();
  Pose bogus = neutral_pose(g);
  bogus.p_w_m.z() -= 5.0;
  Pose request = neutral_pose(g);
  request.p_w_m.x() += 1.0;
  const PullBack r = pull_back(g, bogus, request);
  CHECK(is_feasible(g, r.pose));
  CHECK(carries_its_ik(g, r));
  CHECK(r.pose.p_w_m.z() == doctest::Approx(neutral_pose(g).p_w_m.z()));
  CHECK(r.pose.p_w_m.x() > 0.2);  // the full-size base surges more than 0.2 m
}

TEST_CASE("servo limits: a pose that needs more than the travel is not feasible") {
  const Geometry& g = testing::model();
  Pose pose = neutral_pose(g);
  pose.p_w_m.z() -= 0.015;  // 15 mm heave up lifts every arm by about 37 deg
  const Feasibility f = assess(g, pose);
  CHECK(f.feasible());
  pose.p_w_m.z() -= 0.015;  // 30 mm needs more than the 60 deg travel
  const Feasibility g2 = assess(g, pose);
  CHECK_FALSE(g2.feasible());
  CHECK_FALSE(g2.within_limits);
}

TEST_CASE("where the condition number bound binds first, the pull-back stops on that bound") {
  Geometry g = testing::full_size();
  g.max_condition_number = 7.3;  // 7.02 at neutral, rising with rotation
  const Pose start = neutral_pose(g);
  Pose request = start;
  request.roll_rad = 0.3;
  request.pitch_rad = -0.3;
  request.yaw_rad = 0.3;
  const Feasibility far = assess(g, request);
  REQUIRE_FALSE(far.feasible());
  const PullBack r = pull_back(g, start, request);
  CHECK(r.limited);
  CHECK(carries_its_ik(g, r));
  const Feasibility f = assess(g, r.pose);
  CHECK(f.feasible());
  const double t = fraction_along(start, request, r.pose);
  CHECK(t > 0.0);
  // The actuators could go further: the stop is the conditioning bound.
  InverseKinematics ik;
  CHECK(actuators_feasible(g, interpolate(start, request, std::min(1.0, t * 1.01)), ik));
  CHECK(f.conditioning.condition_number == doctest::Approx(7.3).epsilon(1e-3));
  CHECK_FALSE(is_feasible(g, interpolate(start, request, t + 1e-4)));
}

TEST_CASE("a servo whose rod lines up with its arm is not feasible, inside its angle travel") {
  const Geometry& g = testing::model();
  InverseKinematics ik = inverse_kinematics(g, neutral_pose(g));
  REQUIRE(within_limits(g, ik));
  // Put upper joint 0 on the arm's own line, one rod length beyond the level horn tip:
  // the arm angle (0) is mid-travel, but the arm can no longer push the rod.
  const Eigen::Vector3d arm = ik.rod_base_w_m[0] - g.base_w_m[0];
  ik.platform_w_m[0] = ik.rod_base_w_m[0] + g.servos.rod_length_m * arm.normalized();
  CHECK(std::abs(ik.servo_angles_rad[0]) < 1e-12);
  CHECK_FALSE(within_limits(g, ik));
  // Tilting the rod 30 deg up from the arm's line gives transmission sin(30) = 0.5: fine.
  const Eigen::Vector3d up(0.0, 0.0, -1.0);
  ik.platform_w_m[0] =
      ik.rod_base_w_m[0] +
      g.servos.rod_length_m * (std::cos(0.5236) * arm.normalized() + std::sin(0.5236) * up);
  CHECK(within_limits(g, ik));
}

TEST_CASE("the platform mirrored through the base's plane has the same legs but is not feasible") {
  // The full-size base and platform joints each lie in a plane, so a translation mirrors
  // the neutral platform's joints through the base's plane: every leg keeps its length
  // and points down instead of up.
  const Geometry& g = testing::full_size();
  const double base_z = g.base_w_m[0].z();
  const double joint_z = g.platform_b_m[0].z();
  for (std::size_t i = 0; i < kLegs; ++i) {
    REQUIRE(g.base_w_m[i].z() == doctest::Approx(base_z));
    REQUIRE(g.platform_b_m[i].z() == doctest::Approx(joint_z));
  }
  const Pose neutral = neutral_pose(g);
  Pose mirrored = neutral;
  // A_z = p_z + S_z goes to 2 B_z - A_z.
  mirrored.p_w_m.z() = 2.0 * base_z - 2.0 * joint_z - neutral.p_w_m.z();
  const InverseKinematics up = inverse_kinematics(g, neutral);
  const InverseKinematics down = inverse_kinematics(g, mirrored);
  for (std::size_t i = 0; i < kLegs; ++i) {
    CHECK(down.leg_lengths_m[i] == doctest::Approx(up.leg_lengths_m[i]));
    CHECK(down.platform_w_m[i].z() > base_z);  // below the base joints (W is z down)
  }
  CHECK(is_feasible(g, neutral));
  const Feasibility f = assess(g, mirrored);
  CHECK_FALSE(f.within_limits);
  CHECK_FALSE(f.feasible());
  CHECK_FALSE(is_feasible(g, mirrored));
  // The pull-back from neutral towards it stops on this side of the base.
  const PullBack r = pull_back(g, neutral, mirrored);
  CHECK(r.limited);
  for (std::size_t i = 0; i < kLegs; ++i) CHECK(r.ik.platform_w_m[i].z() < base_z);
}

TEST_CASE("an attitude given in other angles is that attitude, not a request past the limits") {
  // 360 deg of roll, or 180 deg of roll, pitch and yaw at once, is the neutral attitude;
  // 370 deg of roll is 10 deg. The answer must be the same rotation, feasible, and not
  // flagged as pulled back.
  using aw::units::deg;
  for (const Geometry* g : {&testing::model(), &testing::full_size()}) {
    const Pose neutral = neutral_pose(*g);
    const double cases[][3] = {{360.0, 0.0, 0.0},    {0.0, 0.0, -360.0}, {180.0, 180.0, 180.0},
                               {370.0, 0.0, 0.0},    {-355.0, 0.0, 0.0}, {0.0, 360.0, 5.0},
                               {180.0, 175.0, 180.0}};
    for (const auto& c : cases) {
      CAPTURE(c[0]);
      CAPTURE(c[1]);
      CAPTURE(c[2]);
      Pose request = neutral;
      request.roll_rad = c[0] * deg;
      request.pitch_rad = c[1] * deg;
      request.yaw_rad = c[2] * deg;
      const PullBack r = pull_back(*g, neutral, request);
      CHECK_FALSE(r.limited);
      CHECK(is_feasible(*g, r.pose));
      CHECK(carries_its_ik(*g, r));
      CHECK((rotation_wb(r.pose) - rotation_wb(request)).norm() < 1e-12);
      CHECK(std::abs(r.pose.roll_rad) <= 10.0 * deg + 1e-12);
      CHECK(std::abs(r.pose.pitch_rad) <= 5.0 * deg + 1e-12);
      CHECK(std::abs(r.pose.yaw_rad) <= 5.0 * deg + 1e-12);
    }
  }
}
