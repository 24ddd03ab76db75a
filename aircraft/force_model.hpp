// The seam between the equations of motion and what pushes on the aircraft.
//
// The rigid-body equations (thesis eqs. 6.1-6.17) need, at each right-hand-side
// evaluation, the sum of aerodynamic, propulsive and ground forces and their moment about
// the centre of mass (F_A,T and M_A,T in eqs. 6.5 and 6.17). A ForceModel computes that
// Wrench from a FlightCondition (what the airframe experiences at that instant) and the
// pilot's ControlInputs, which are held constant over one frame. A force model may carry
// states of its own (engine power lag, propeller rpm, actuator lags): the integrator
// appends them to the rigid-body state and integrates them with it.
//
// Frames and units: body axes (x nose, y right wing, z down), SI, moments about the CG.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace aw::aircraft {

struct Wrench {
  Eigen::Vector3d force_b_n = Eigen::Vector3d::Zero();    // about nothing: a free vector
  Eigen::Vector3d moment_b_nm = Eigen::Vector3d::Zero();  // about the centre of mass
  // Angular momentum of spinning parts (engine, propeller) in body axes, for the
  // gyroscopic term of eq. 6.16: dh/dt|b + omega x (J omega + h_rotor) = M.
  Eigen::Vector3d rotor_momentum_b_kgm2ps = Eigen::Vector3d::Zero();
};

// Pilot and autopilot commands, constant over one frame. Surface commands are fractions of
// full deflection with the sign convention of DESIGN.md: positive elevator, aileron and
// rudder give negative pitching, rolling and yawing moments (trailing edge down, right
// aileron down, rudder trailing edge left).
struct ControlInputs {
  double elevator = 0.0;     // -1..1 of maximum deflection
  double aileron = 0.0;      // -1..1
  double rudder = 0.0;       // -1..1 (also steers the nose wheel where the data says so)
  double throttle = 0.0;     // 0..1
  double flaps_deg = 0.0;    // commanded flap deflection
  double brake_left = 0.0;   // 0..1
  double brake_right = 0.0;  // 0..1
  double pitch_trim = 0.0;   // -1..1, added to the elevator before limiting
};

// The atmosphere at the aircraft, SI.
struct AirState {
  double density_kgpm3 = 1.225;
  double pressure_pa = 101325.0;
  double temperature_k = 288.15;
  double speed_of_sound_mps = 340.294;
  double dynamic_viscosity_pas = 1.7894e-5;
};

// What the airframe experiences at one instant.
struct FlightCondition {
  double t_s = 0.0;
  Eigen::Vector3d v_air_b_mps = Eigen::Vector3d::Zero();    // air-relative velocity, body axes
  Eigen::Vector3d omega_b_radps = Eigen::Vector3d::Zero();  // body rate w.r.t. inertial space
  // Rotational turbulence (p_g, q_g, r_g): the aerodynamic rate terms use the body rate
  // relative to the air mass, omega_b_radps - gust_rate_b_radps.
  Eigen::Vector3d gust_rate_b_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_ned_mps = Eigen::Vector3d::Zero();  // CG velocity w.r.t. the Earth
  Eigen::Matrix3d r_nb = Eigen::Matrix3d::Identity();   // body -> local NED rotation
  double altitude_m = 0.0;    // geometric height above mean sea level (WGS-84 ellipsoid)
  double height_agl_m = 1e9;  // CG height above the ground surface below it
  double ground_elevation_m = 0.0;
  AirState air;
};

class ForceModel {
 public:
  virtual ~ForceModel() = default;

  // Number of states of the model's own (engine, actuators); 0 for none.
  virtual std::size_t state_size() const { return 0; }
  // Initial values of those states for the given controls (e.g. engine at the power the
  // throttle asks for, surfaces at their commands).
  virtual void initial_state(const ControlInputs& /*controls*/, std::span<double> /*x*/) const {}
  // The same at a known flight condition, for states whose equilibrium depends on it
  // (propeller speed at the current airspeed, an alpha-rate filter at the current alpha).
  virtual void initial_state_at(const FlightCondition& /*condition*/, const ControlInputs& controls,
                                std::span<double> x) const {
    initial_state(controls, x);
  }

  // Wrench about the CG, and the derivatives of the model's own states. Pure: no member
  // changes, so CVODE may call it at any trial point. x and xdot have state_size() items.
  virtual Wrench evaluate(const FlightCondition& condition, const ControlInputs& controls,
                          std::span<const double> x, std::span<double> xdot) const = 0;

  // The wing span over which rotational turbulence is defined (MIL-F-8785C), m; 0: the
  // model feels no rotational gusts.
  virtual double span_m() const { return 0.0; }

  // Root functions the integrator should watch (e.g. a wheel touching the ground), so the
  // step lands on the event instead of stepping over it. Values change sign at the event,
  // and rise through zero where the model loses stiffness (a wheel leaving the ground:
  // the integrator then drops the Jacobian it kept, which still has that stiffness).
  // They see the condition's geometry, kinematics and heights; its air data are left at
  // their defaults (the integrator evaluates roots at every step, and none needs them).
  // At a root the integrator restarts (the force may jump there), unless
  // continuous_at_rising_root says the force is continuous across root i rising through
  // zero at this state: then BDF goes on with its history and takes a fresh Jacobian (or
  // the one kept for the contacts now loaded: loaded_contacts).
  virtual std::size_t root_count() const { return 0; }
  virtual void roots(const FlightCondition& /*condition*/, std::span<const double> /*x*/,
                     std::span<double> /*g*/) const {}
  virtual bool continuous_at_rising_root(std::size_t /*i*/, const FlightCondition& /*condition*/,
                                         std::span<const double> /*x*/) const {
    return false;
  }
  // The contacts that carry load at this condition, bit i for root i: those whose force
  // and stiffness act (a wheel pressed into the runway whose damper does not pull its force
  // to zero). With it the integrator keeps a Jacobian for each set of loaded contacts and
  // takes the one of the set after a lift-off or a touchdown; without it (nullopt, the
  // default, or more than 64 roots) it takes fresh ones after a lift-off, and after a
  // restart the last one taken, if recent. Same inputs as roots.
  virtual std::optional<std::uint64_t> loaded_contacts(const FlightCondition& /*condition*/,
                                                       std::span<const double> /*x*/) const {
    return std::nullopt;
  }
};

}  // namespace aw::aircraft
