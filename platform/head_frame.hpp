// Poses relative to neutral, and poses referenced to the pilot's head (thesis 5.2.3).
//
// Pose::p_w_m is absolute in W: the upper-platform centre, with W's origin at the base
// centre and z down, so the neutral centre is at (0, 0, -neutral_height_m). Washout and
// the ik tool speak of displacements from neutral instead; these functions convert.
//
// The head frame h is b translated by the constant offset h_b (Geometry::head_offset_b_m).
// A washout output (head displacement d from the head's neutral position, in W, and a
// rotation R about the head) places the centre at
//     p = p_neutral + d + (I - R) h_b,
// because the head sits at p + R h_b and sat at p_neutral + h_b. Units: m, rad.
#pragma once

#include <Eigen/Core>

#include "platform/geometry.hpp"
#include "platform/pose.hpp"

namespace aw::platform {

// Displacement from neutral (in W) and rotation about the platform centre.
Pose pose_from_neutral(const Geometry& geometry, const Eigen::Vector3d& displacement_w_m,
                       double roll_rad, double pitch_rad, double yaw_rad);
// The inverse: the centre's displacement from neutral.
Eigen::Vector3d displacement_from_neutral(const Geometry& geometry, const Pose& pose);

// Head displacement from its neutral position (in W) and rotation about the head.
Pose pose_from_head(const Geometry& geometry, const Eigen::Vector3d& head_displacement_w_m,
                    double roll_rad, double pitch_rad, double yaw_rad);
// The head's position in W at a pose.
Eigen::Vector3d head_position_w_m(const Geometry& geometry, const Pose& pose);
// The inverse of pose_from_head: the head's displacement from its neutral position (in W) as
// p_w_m, with the pose's rotation (about the head).
Pose head_pose_from(const Geometry& geometry, const Pose& pose);

}  // namespace aw::platform
