// Platform pose in the world frame W (thesis 5.2.1: origin at the base centre, x forward,
// y right, z down). A joint S_i given in the platform body frame b sits in W at
//     A_i = p + R(yaw, pitch, roll) S_i                       (thesis eqs. 3.1-3.7)
// with R = Rz(yaw) Ry(pitch) Rx(roll), the 3-2-1 rotation of aerospace practice.
// p_w_m is absolute in W, so the neutral upper platform sits at negative z,
// (0, 0, -Geometry::neutral_height_m); head_frame.hpp converts displacements from neutral
// (and washout outputs referenced to the pilot's head) into a Pose.
// Units: metres and radians.
#pragma once

#include <Eigen/Core>

namespace aw::platform {

struct Pose {
  Eigen::Vector3d p_w_m = Eigen::Vector3d::Zero();  // upper-platform centre in W
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
};

// R_wb: rotates vectors from the platform body frame b into W (thesis eq. 3.7).
Eigen::Matrix3d rotation_wb(double roll_rad, double pitch_rad, double yaw_rad);
inline Eigen::Matrix3d rotation_wb(const Pose& pose) {
  return rotation_wb(pose.roll_rad, pose.pitch_rad, pose.yaw_rad);
}

}  // namespace aw::platform
