// Inverse kinematics of the Stewart platform (thesis eqs. 3.1-3.10):
//     A_i = p + R S_i,   l_i = A_i - B_i,   |l_i| = leg length.
// For a rotary servo the arm angle alpha_i solves |A_i - H_i(alpha_i)| = s (rod length s,
// arm length a, arm plane heading beta_i; see geometry.hpp). Expanding the square gives
//     N cos(alpha) + M sin(alpha) = L,
//     L = |l|^2 - (s^2 - a^2),  M = -2 a l_z,  N = 2 a (cos(beta) l_x + sin(beta) l_y),
// (M carries a minus sign because W is z down: the platform lies at negative l_z), so
//     alpha = asin(L / sqrt(M^2 + N^2)) - atan2(N, M),
// reachable only when |L| <= sqrt(M^2 + N^2). The branch taken is the one with the arm
// pointing along +beta (|alpha| < 90 deg for any sensible layout). Units: m, rad.
#pragma once

#include <Eigen/Core>

#include "platform/geometry.hpp"
#include "platform/pose.hpp"

namespace aw::platform {

struct InverseKinematics {
  Joints platform_w_m{};      // A_i in W
  Joints rod_base_w_m{};      // H_i for rotary servos, B_i for linear actuators
  PerLeg leg_lengths_m{};     // |A_i - B_i|
  PerLeg servo_angles_rad{};  // alpha_i; NaN where unreachable; 0 for linear actuators
  bool reachable = true;      // every servo closed form has a solution
};

InverseKinematics inverse_kinematics(const Geometry& geometry, const Eigen::Vector3d& p_w_m,
                                     const Eigen::Matrix3d& r_wb);
InverseKinematics inverse_kinematics(const Geometry& geometry, const Pose& pose);

// The closed-form arm angle for one leg vector l = A_i - B_i; NaN when unreachable.
double servo_arm_angle(double arm_length_m, double rod_length_m, double beta_rad,
                       const Eigen::Vector3d& leg_w_m);

// Leg i alone (A_i, |l_i|, and for servos alpha_i and H_i) into ik; false when the servo
// cannot reach (ik.reachable is then cleared). inverse_kinematics() runs it for every leg;
// the feasibility test runs it leg by leg and stops at the first leg out of limits.
bool solve_leg(const Geometry& geometry, std::size_t leg, const Eigen::Vector3d& p_w_m,
               const Eigen::Matrix3d& r_wb, InverseKinematics& ik);

// What the actuators are commanded to: leg lengths (linear) or arm angles (rotary).
PerLeg actuator_positions(const Geometry& geometry, const InverseKinematics& ik);

}  // namespace aw::platform
