// A flight: one aircraft integrated with CVODE (SUNDIALS 6.4) from frame to frame with
// piecewise-constant controls.
//
//   Simulation sim(aircraft.params, aircraft.forces, initial, environment);
//   for each frame: sim.advance_to(t, controls); publish(sim.state());
//
// The right-hand side is evaluate_motion() (equations_of_motion.hpp); this class only
// owns the solver, the per-frame inputs and the events.
//
// Method: Adams-Moulton (orders 1-12) with fixed-point iteration by default. A rigid body
// with aerodynamic forces is not stiff and the tolerances are tight (1e-8), where the
// high orders of Adams take long steps at one or two right-hand-side evaluations per
// step and need no Jacobian. BDF with a dense Newton solver is there for stiff cases
// (stiff landing-gear springs, fast actuators), chosen in the aircraft file.
//
// Discontinuities: the controls and the turbulence velocity are constant over a frame
// and may jump between frames; CVODE is restarted (CVodeReInit) at a frame boundary only
// when they changed, so an unchanged input keeps the step size and order history. A root
// of a force model's event function (e.g. a wheel touching) restarts it there too.
// Ground impact (CG height above ground crossing zero downwards) stops the flight.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "aircraft/aircraft_params.hpp"
#include "aircraft/aircraft_state.hpp"
#include "aircraft/cvode_handles.hpp"
#include "aircraft/environment.hpp"
#include "aircraft/equations_of_motion.hpp"
#include "aircraft/rigid_body_state.hpp"
#include "aircraft/turbulence.hpp"

namespace aw::aircraft {

struct InitialCondition {
  Geodetic position;     // of the CG
  EulerAngles attitude;  // 3-2-1 w.r.t. local NED
  enum class VelocityAxes { ned, body };
  VelocityAxes velocity_axes = VelocityAxes::ned;
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();   // w.r.t. the Earth
  Eigen::Vector3d omega_b_radps = Eigen::Vector3d::Zero();  // body rate w.r.t. the Earth
};

// The rigid-body state an initial condition describes, in the aircraft's Earth model (the
// flat-Earth origin lies at height 0 below the initial position).
RigidBodyState rigid_body_state_from(const AircraftParams& params, const InitialCondition& initial);

struct EnvironmentSettings {
  Eigen::Vector3d wind_ned_mps = Eigen::Vector3d::Zero();
  TurbulenceParams turbulence;
  double ground_elevation_m = 0.0;  // above the ellipsoid (flat Earth: above the datum)
};

struct IntegratorStats {
  long steps = 0;
  long rhs_evaluations = 0;
  long reinits = 0;  // restarts at control changes, turbulence updates and events
  long root_returns = 0;
};

class Simulation {
 public:
  Simulation(AircraftParams params, std::shared_ptr<const ForceModel> forces,
             const InitialCondition& initial, const EnvironmentSettings& environment = {},
             const ControlInputs& controls = {});
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;
  Simulation(Simulation&&) = delete;
  Simulation& operator=(Simulation&&) = delete;
  ~Simulation();

  // Integrates to t_s (>= time_s()) with the controls held constant. Returns early,
  // with the state at the impact, if the CG hits the ground. Throws SundialsError if the
  // integrator fails (the message names the call and, for a model failure, the reason).
  void advance_to(double t_s, const ControlInputs& controls);

  AircraftState state() const;
  double time_s() const { return t_; }
  const RigidBodyState& rigid_body_state() const { return body_; }
  std::span<const double> model_state() const;
  bool ground_impact() const { return impacted_; }
  IntegratorStats stats() const;

  // Replace the state (trim result, scenario start); restarts the integrator.
  void set_state(double t_s, const RigidBodyState& state, std::span<const double> model_x = {});
  void set_initial_condition(const InitialCondition& initial, double t_s = 0.0);
  // Changes the wind, the turbulence level or the ground between frames (scenario
  // events); restarts the integrator, as any discontinuity in the inputs does. A new
  // turbulence level or seed restarts the forming filters.
  void set_environment(const EnvironmentSettings& environment);
  // The state an initial condition describes, in this aircraft's Earth model.
  RigidBodyState state_from(const InitialCondition& initial) const;

  const AircraftParams& params() const { return params_; }
  const Environment& environment() const { return env_; }

  // The CVODE callbacks need these; not for other callers.
  struct Callbacks;

 private:
  void restart();
  void copy_out_of_solver();

  AircraftParams params_;
  std::shared_ptr<const ForceModel> forces_;
  Environment env_;
  EnvironmentSettings settings_;
  DrydenTurbulence turbulence_;
  ControlInputs controls_;
  std::size_t n_model_ = 0;
  double t_ = 0.0;
  RigidBodyState body_;
  bool impacted_ = false;
  long reinits_ = 0;
  long root_returns_ = 0;
  long steps_before_reinit_ = 0;  // CVodeReInit zeroes CVODE's counters
  long rhs_before_reinit_ = 0;
  std::string model_error_;  // set by a callback that caught an exception
  std::vector<int> roots_found_;

  // Declared so that CVODE's memory is freed first and the context last.
  SunContext context_;
  SunVector y_;
  SunMatrix matrix_;
  SunLinearSolver linear_solver_;
  SunNonlinearSolver nonlinear_solver_;
  CvodeMemory cvode_;
};

}  // namespace aw::aircraft
