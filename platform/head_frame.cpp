#include "platform/head_frame.hpp"

namespace aw::platform {

Pose pose_from_neutral(const Geometry& geometry, const Eigen::Vector3d& displacement_w_m,
                       double roll_rad, double pitch_rad, double yaw_rad) {
  Pose p = neutral_pose(geometry);
  p.p_w_m += displacement_w_m;
  p.roll_rad = roll_rad;
  p.pitch_rad = pitch_rad;
  p.yaw_rad = yaw_rad;
  return p;
}

Eigen::Vector3d displacement_from_neutral(const Geometry& geometry, const Pose& pose) {
  return pose.p_w_m - neutral_pose(geometry).p_w_m;
}

Pose pose_from_head(const Geometry& geometry, const Eigen::Vector3d& head_displacement_w_m,
                    double roll_rad, double pitch_rad, double yaw_rad) {
  const Eigen::Matrix3d r = rotation_wb(roll_rad, pitch_rad, yaw_rad);
  const Eigen::Vector3d& h = geometry.head_offset_b_m;
  return pose_from_neutral(geometry, head_displacement_w_m + h - r * h, roll_rad, pitch_rad,
                           yaw_rad);
}

Eigen::Vector3d head_position_w_m(const Geometry& geometry, const Pose& pose) {
  return pose.p_w_m + rotation_wb(pose) * geometry.head_offset_b_m;
}

Pose head_pose_from(const Geometry& geometry, const Pose& pose) {
  // pose_from_head's p = p_neutral + d + (I - R) h_b, solved for d.
  const Eigen::Vector3d& h = geometry.head_offset_b_m;
  Pose head = pose;
  head.p_w_m = displacement_from_neutral(geometry, pose) + rotation_wb(pose) * h - h;
  return head;
}

}  // namespace aw::platform
