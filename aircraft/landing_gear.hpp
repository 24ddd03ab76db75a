// Landing gear and runway: each contact point is a spring-damper normal to a flat runway
// with rolling, braking and side friction.
//
//   penetration d = -(h_agl - r_n,z - roughness),  r_n = R_nb (p - cg), h_agl of the CG
//   N = max(0, k d + c d_dot)                    (no pull: the tyre never sticks)
//   F_roll = -mu_x N s(v_roll / v_s),  mu_x = mu_roll + brake (mu_brake - mu_roll)
//   F_side = -mu_side N s(v_side / v_y),  s(x) = x / sqrt(1 + x^2)
//   v_y = sqrt(v_s^2 + (v_roll tan(a_c))^2)
// v_roll and v_side are the contact point's ground velocity along and across the wheel's
// heading (steered by the rudder command on steerable wheels); v_s is the slip speed below
// which friction fades to zero, keeping the equations smooth for the integrator. A rolling
// tyre's side force grows with its slip angle atan(v_side / v_roll): a_c is the slip
// angle of 71 % of the peak (s(1)), so mu_side N / a_c is the cornering stiffness. With
// a_c = 5.95 deg the slope at zero slip is JSBSim's default cornering curve's (Pacejka's
// formula with stiffness 0.06 /deg, shape 2.8, curvature 1.03: 0.168 mu N per degree),
// and within 0.1 of it up to 12 deg. a_c = 0 leaves only v_s: a tyre that slides sideways
// only once it moves at more than v_s across its heading, whatever its rolling speed.
// Forces are summed in the runway (NED) frame, rotated to body axes, and their moments
// taken about the CG (thesis eq. 6.20). Roughness adds a height profile along the rolled
// distance: A (sin(2 pi s / L) + 0.5 sin(2 pi s / (0.37 L))) / 1.5. SI throughout.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>
#include <string>
#include <vector>

#include "aircraft/force_model.hpp"
#include "common/yaml_reader.hpp"

namespace aw::aircraft {

enum class BrakeGroup { none, left, right };

struct ContactPoint {
  std::string name;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // aircraft reference frame
  double spring_npm = 0.0;
  double damping_nspm = 0.0;
  double rolling_friction = 0.02;
  double braking_friction = 0.8;
  double side_friction = 0.8;
  double max_steer_rad = 0.0;  // nose-wheel steering at full rudder command
  BrakeGroup brake = BrakeGroup::none;
};

// The runway's elevation is the environment's ground elevation (FlightCondition's
// height_agl_m is measured from it); the data give only its surface profile.
struct RunwayParams {
  double roughness_amplitude_m = 0.0;
  double roughness_wavelength_m = 10.0;
};

struct GearParams {
  std::vector<ContactPoint> points;
  double slip_speed_mps = 0.05;
  double cornering_slip_rad = 0.0;  // a_c above; 0: none
  RunwayParams runway;
};

struct GearOutput {
  Eigen::Vector3d force_b_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_b_nm = Eigen::Vector3d::Zero();  // about the CG
  int points_in_contact = 0;
};

// Height of the runway surface above its elevation at a rolled distance.
double runway_roughness_m(const RunwayParams& r, double distance_m);

// Height of each contact point above the runway surface (negative: pressed in).
double contact_height_m(const GearParams& p, const ContactPoint& c, const FlightCondition& fc,
                        const Eigen::Vector3d& cg_m, double rolled_distance_m);

// contact_height_m's sign, for the integrator's root functions: near the runway the height
// itself; higher above the flat runway than twice the tallest bump (the profile never
// exceeds its amplitude), the height above the flat runway, with no profile evaluated.
double contact_root_m(const GearParams& p, const ContactPoint& c, const FlightCondition& fc,
                      const Eigen::Vector3d& cg_m, double rolled_distance_m);

// Whether the contact's normal force is continuous where it leaves the ground here (its
// height rising through zero). It is max(0, k d + c v_down) with the compression d going
// to zero: zero on both sides where the contact point moves up (c v_down <= 0: the damper
// took the force to zero before the tyre left the runway), a jump from c v_down to zero
// where it still moves down while the runway's profile falls away faster under it.
bool contact_leaves_smoothly(const ContactPoint& c, const FlightCondition& fc,
                             const Eigen::Vector3d& cg_m);

// A contact's normal force, max(0, k d + c v_down) while pressed in (compression d), with
// the contact point's arm from the CG (body axes) and velocity (NED) it was taken from:
// zero clear of the runway, and where the damper pulls the force to zero as the tyre
// springs back.
struct ContactLoad {
  double normal_n = 0.0;
  Eigen::Vector3d r_b_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_ned_mps = Eigen::Vector3d::Zero();
};
ContactLoad contact_load(const GearParams& p, const ContactPoint& c, const FlightCondition& fc,
                         const Eigen::Vector3d& cg_m, double rolled_distance_m);

GearOutput gear_wrench(const GearParams& p, const FlightCondition& fc, const ControlInputs& u,
                       const Eigen::Vector3d& cg_m, double rolled_distance_m);

// Reads `{roughness_amplitude_m, roughness_wavelength_m}` (both optional): the amplitude
// in [0, 0.5] m, the wavelength positive.
RunwayParams read_runway_params(const YamlMap& runway);

// Reads `gear: {slip_speed_mps, [cornering_slip_deg], [runway: {roughness_amplitude_m,
// roughness_wavelength_m}], contacts: [...]}`; at least three contact points.
GearParams read_gear_params(const YamlMap& gear);

}  // namespace aw::aircraft
