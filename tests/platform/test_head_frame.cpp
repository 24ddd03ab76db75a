#include <doctest/doctest.h>

#include "platform/head_frame.hpp"
#include "reference_platforms.hpp"

using namespace aw::platform;

TEST_CASE("a head displacement without rotation moves the centre by the same vector") {
  const Geometry& g = testing::full_size();
  const Eigen::Vector3d d(0.1, -0.05, 0.02);
  const Pose p = pose_from_head(g, d, 0.0, 0.0, 0.0);
  CHECK((displacement_from_neutral(g, p) - d).norm() < 1e-15);
}

TEST_CASE("a rotation about the head leaves the head where it was") {
  const Geometry& g = testing::full_size();
  const Eigen::Vector3d head_neutral = head_position_w_m(g, neutral_pose(g));
  CHECK((head_neutral - Eigen::Vector3d(0.1, 0.0, -g.neutral_height_m - 1.0)).norm() < 1e-15);
  const Pose p = pose_from_head(g, Eigen::Vector3d::Zero(), 0.2, -0.1, 0.3);
  CHECK((head_position_w_m(g, p) - head_neutral).norm() < 1e-15);
  // Pitching nose-up about a head 1 m above the plate swings the plate centre forward.
  const Pose pitch = pose_from_head(g, Eigen::Vector3d::Zero(), 0.0, 0.1, 0.0);
  CHECK(displacement_from_neutral(g, pitch).x() ==
        doctest::Approx(std::sin(0.1) * 1.0 + 0.1 * (1 - std::cos(0.1))));
}

TEST_CASE("the head moves by the commanded displacement whatever the rotation") {
  const Geometry& g = testing::model();
  const Eigen::Vector3d head_neutral = head_position_w_m(g, neutral_pose(g));
  const Eigen::Vector3d d(0.004, 0.003, -0.002);
  const Pose p = pose_from_head(g, d, -0.1, 0.15, 0.2);
  CHECK((head_position_w_m(g, p) - head_neutral - d).norm() < 1e-15);
  CHECK(p.roll_rad == -0.1);
}

TEST_CASE("head_pose_from undoes pose_from_head, on both platforms") {
  for (const Geometry* g : {&testing::model(), &testing::full_size()}) {
    const Eigen::Vector3d d(-0.01, 0.02, 0.005);
    const Pose centre = pose_from_head(*g, d, 0.12, -0.08, 0.3);
    const Pose head = head_pose_from(*g, centre);
    CHECK((head.p_w_m - d).norm() < 1e-15);
    CHECK(head.roll_rad == 0.12);
    CHECK(head.pitch_rad == -0.08);
    CHECK(head.yaw_rad == 0.3);
    // And the other way round: a centre pose through the head and back.
    const Pose again = pose_from_head(*g, head.p_w_m, head.roll_rad, head.pitch_rad, head.yaw_rad);
    CHECK((again.p_w_m - centre.p_w_m).norm() < 1e-15);
  }
  CHECK(head_pose_from(testing::model(), neutral_pose(testing::model())).p_w_m.norm() == 0.0);
}
