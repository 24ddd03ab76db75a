// Feasibility of a pose and the pull-back of an infeasible request.
//
// A pose is feasible when its numbers are finite, every servo closed form is reachable,
// every actuator (leg length, or servo arm angle) lies inside its limits, and the
// mechanism's Jacobian is well conditioned (kappa <= max_condition_number, thesis 3.4.2;
// see jacobian.hpp). A servo also needs transmission: the component of the rod's unit
// vector along the arm tip's direction of motion must be at least kMinServoTransmission
// (rod and arm at least 11.5 deg from lining up). Where they line up the arm angle
// solution folds over (|L| = sqrt(M^2 + N^2)): the arm can no longer push the rod, and
// the closed form's two branches meet. Every leg (or servo rod) must also rise from its
// lower end to the platform: the same leg lengths put the platform mirrored through the
// base's plane, which the actuators could only reach through the flat singular pose.
//
// pull_back never returns the request as it came when it is infeasible: it moves along
// the straight line in (x, y, z, roll, pitch, yaw) from the last feasible pose towards
// the request and bisects to the boundary, returning the feasible end: first to the
// actuator limits, then, only if the Jacobian is ill conditioned there, to the full test.
// A centre beyond any reachable place (1e6 m) is first clamped to a box that contains the
// whole workspace, so the bisection always ends at a fine resolution. Angles outside roll,
// yaw in [-pi, pi] and pitch in [-pi/2, pi/2], up to two turns, are read as the rotation
// they name, in those ranges, with no limit flagged for it (a roll of 360 deg is the
// neutral attitude); larger angles (a roll of 40 rad) are cut at the ranges' ends and
// pulled back. A request with a NaN or infinity returns the last feasible pose.
// Units: m, rad.
#pragma once

#include "platform/geometry.hpp"
#include "platform/inverse_kinematics.hpp"
#include "platform/jacobian.hpp"
#include "platform/pose.hpp"

namespace aw::platform {

struct Feasibility {
  bool finite = false;
  bool reachable = false;
  bool within_limits = false;
  bool well_conditioned = false;
  Conditioning conditioning;
  InverseKinematics ik;
  bool feasible() const { return finite && reachable && within_limits && well_conditioned; }
};

// Everything about one pose (for reports and the ik tool).
Feasibility assess(const Geometry& geometry, const Pose& pose);
// The same verdict, stopping at the first failed test (for the per-frame limiter).
bool is_feasible(const Geometry& geometry, const Pose& pose);
// The same, keeping the IK it computed: the pose's whole IK when it returns true.
bool is_feasible(const Geometry& geometry, const Pose& pose, InverseKinematics& ik);

inline constexpr double kMinServoTransmission = 0.2;  // sin(11.5 deg)

bool is_finite(const Pose& pose);
// Every actuator of an IK solution inside its position limits (and servo transmission).
bool within_limits(const Geometry& geometry, const InverseKinematics& ik);
// Finite, reachable and within limits, computing the IK leg by leg into ik and stopping
// at the first leg that fails (the Jacobian is not looked at).
bool actuators_feasible(const Geometry& geometry, const Pose& pose, InverseKinematics& ik);

// Half the size of a box around neutral that contains every feasible pose's translation.
double reach_bound_m(const Geometry& geometry);

struct PullBack {
  Pose pose;             // feasible
  InverseKinematics ik;  // of pose
  bool limited = false;  // the request was not feasible as it came
};

// Bisection resolution along the line: 10 micrometres (angles weighed by Lc), about one
// Maestro quarter-microsecond step on the desktop model's 25 mm servo arms.
inline constexpr double kPullBackResolution_m = 1e-5;

PullBack pull_back(const Geometry& geometry, const Pose& last_feasible, const Pose& request);

// Component-wise straight line between two poses, t in [0, 1].
Pose interpolate(const Pose& from, const Pose& to, double t);

}  // namespace aw::platform
