// A flight: one aircraft integrated with CVODE (SUNDIALS 6.4) from frame to frame with
// piecewise-constant or piecewise-linear controls.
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
// (stiff landing-gear springs, fast actuators), chosen in the aircraft file. Automatic
// (`method: auto`) keeps both: BDF while the CG is inside the band where the roots are
// watched (event_guard_m, which holds every gear contact), Adams once it is
// adams_clearance_m (10 m) above that band. It starts with BDF, which serves everywhere.
// The switch happens at a frame's start and restarts the incoming method from the current
// state (IntegratorStats::method_switches).
// Measured on the SportStar's roll in the air (bench_simulator): at each of the roll's
// onsets both methods' error tests drop the order and the step, for 4 to 8 steps in each
// of two frames, but an Adams step needs no Newton matrix: those frames cost 15 to 30 us
// with Adams and 30 to 44 us with BDF.
//
// Discontinuities: under ControlHold::step the controls and the turbulence velocity are
// constant over a frame and may jump between frames; an unchanged input keeps CVODE's
// step size and order history. What a change needs depends on the method, measured on a
// throttle ramp held per frame against its exact solution (test_simulation, tolerances
// 1e-9):
//  - Adams interpolates past derivatives, and a jump in them escapes its error test:
//    without a restart the velocity is wrong by 8e-6 relative. Adams restarts
//    (CVodeReInit) at every change; with the restarts the error is 6e-16 in velocity and
//    1.5e-9 in position.
//  - BDF interpolates past states, which stay continuous; its error test sees the kink
//    and shortens the step. It needs no restart as long as no step ran past the frame's
//    end with the old inputs (CVODE's normal mode steps beyond the output time and
//    interpolates back): while the inputs keep changing, each frame's end is a stop time
//    (CVodeSetStopTime), and only the first frame of a change restarts. Relative errors
//    3.4e-9 in velocity, 1.5e-9 in position: its history spans the jumps between frames,
//    and the steps its error test accepts after them err by a few times the tolerance.
// A root of a force model's event function where the force jumps (a wheel touching down)
// restarts it too; one where the model says it does not (ForceModel::
// continuous_at_rising_root: the wheel leaving the ground, its force already zero) takes
// a fresh BDF Jacobian at the next step instead, or the one kept for the contacts then
// loaded (ForceModel::loaded_contacts), if recent.
//
// Under ControlHold::linear (what the simulator uses) the inputs instead move linearly
// over each frame from the last frame's values to the new ones, so they are continuous
// and only their slope changes between frames. A scenario's ramp, sampled once a frame,
// is then the ramp itself instead of a staircase; a step becomes a one-frame ramp, and a
// sampled joystick or turbulence signal a polyline. Every frame ends on a step, so no
// step straddles a kink, and neither method restarts: BDF's error test sees the kinks,
// and so does Adams', since the derivatives no longer jump (the ramp test of
// test_simulation, at 1e-9: relative velocity errors of 1.4e-10 for Adams, 8e-10 for
// BDF). The price is latency: a new input takes effect over the frame instead of at its
// start, half a frame later on average (12.5 ms at 40 Hz). Measured on the SportStar's
// take-off at 40 Hz and tolerances of 1e-6 (bench_simulator): 3064 steps and 346
// error-test failures under the step hold, 2333 and 21 under the linear one.
//
// A frame that ends on a step: CVODE alone cuts the step that would pass the frame's end
// to land on it, however short that leaves it, and the next frame starts from that short
// step, which the error test lets grow only a few times a step (by (1 / 6 e)^(1/(q+1)),
// 3.4 times at order 5 for an error e of 1e-4 of the tolerance). On the rough runway,
// steps of 10 ms were followed by one of 0.4 ms and three more to grow back. Instead the
// frame's rest is split into equal steps no longer than the one CVODE would take next
// (to within rounding)
// (even_stop_s), each a stop; and CVODE may lengthen a step by 1 % (least_step_growth),
// where by default it keeps a step until it may grow by half, so that the steps of a
// frame, once shortened by the split, track what the error test allows. Measured on the
// simulator's scenarios at 40 Hz (frame_profile): the vibrations' steps 4263 -> 3182,
// right-hand sides 5810 -> 4212, Newton matrix setups 1277 -> 245 and error-test failures
// 146 -> 52, frames of more than two steps or a Jacobian 787 -> 295 (without the Jacobians
// kept per set of loaded contacts; with them 3193 steps, 236 setups, 300 frames); the
// landing's steps 1589 -> 1458 and setups 246 -> 119. The take-off, one step a frame on its ground
// roll, then takes more Newton iterations (right-hand sides 1991 -> 2320): its steps err nearer the
// tolerance (the next step CVODE would take is 1.0 to 1.3 frames long, not 2). Its heading at 34 s
// is 0.025 deg and its height 0.011 m from the run at 1e-9 (0.018 deg and 0.022 m before).
//
// Events: ground impact (CG height above ground crossing zero downwards) stops the
// flight; a force model's roots land a step on their events. CVODE checks root functions
// at every step, which costs an interpolation and a call per step, so they are watched only
// while the CG is within event_guard_m() of the ground. Far from it, the root functions'
// signs are compared between the start and the end of each frame, and a frame across which
// one changed is integrated again from its start with the roots watched: no event is
// lost, however far from the ground it happens.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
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
  long rhs_evaluations = 0;       // excluding those of difference-quotient Jacobians
  long jacobian_evaluations = 0;  // difference-quotient Jacobians computed (BDF)
  long jacobians_reused = 0;      // restarts and lift-offs that began with a kept Jacobian (BDF)
  long jacobian_refreshes = 0;    // fresh Jacobians taken without a restart (lift-offs)
  long linear_solver_setups = 0;  // Newton matrix factorisations (BDF)
  long error_test_failures = 0;
  long reinits = 0;  // restarts at control changes, turbulence updates and events
  long root_returns = 0;
  long frames_repeated = 0;  // integrated again because an unwatched root changed sign
  long method_switches = 0;  // IntegrationMethod::automatic: Adams to BDF or back
};

// Where a step from t_s should end to reach end_s in equal steps no longer than step_s
// (to within rounding): end_s itself if step_s reaches it, else t_s plus the rest divided
// by the number of such steps it needs. Simulation::integrate_to takes frames that end on a
// step this way, one stop a step, with CVODE's next step size.
double even_stop_s(double t_s, double end_s, double step_s);

// While the CG is less than this height above the ground at the start of an interval of
// dt_s at speed_mps, the root functions are watched (see the header comment): twice the
// distance covered at that speed plus 20 m, so only a body that more than doubles its
// speed within one frame could cross the band unwatched.
double event_guard_m(double speed_mps, double dt_s);

// How the controls given to advance_to, and the turbulence sampled for the interval, move
// over it.
enum class ControlHold {
  step,    // held from the interval's start: a step at each change
  linear,  // from the last interval's values at its start to these at its end
};

// The error weights CVODE's tests use, for a state vector laid out as pack_state does
// (the model's states after): 1 / (rtol |x_i| + atol), but for the CG's position, whose
// three components are held to an absolute tolerance, max(atol, 16 eps |x_i|) (the floor:
// what a double resolves there, 2.3e-8 m at the Earth's radius). Relative to the Earth's
// centre (or to the flat origin) rtol would allow an ECEF component 64 m of local error at
// 1e-5, which the error test then never sees: a trimmed SportStar cruise at its file's
// tolerances ended 300 s 2.2 m off the same flight at 1e-10, and 3.5 mm with these
// weights, in 8 % fewer steps (test_flight). Returns false, as CVODE's own rule does, where
// a weight is not positive and finite (atol 0 at a zero state, a non-finite state).
bool state_error_weights(std::span<const double> x, double rtol, double atol, std::span<double> w);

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

  // Integrates to t_s (>= time_s()) with the controls held or moving linearly to these
  // (see ControlHold and the header comment). Returns early,
  // with the state at the impact, if the CG hits the ground. Throws SundialsError if the
  // integrator fails (the message names the call and, for a model failure, the reason).
  void advance_to(double t_s, const ControlInputs& controls, ControlHold hold = ControlHold::step);
  // The controls the right-hand side sees at t_s within the last interval: under a linear
  // hold, between those of the interval before at its start and the last ones at its end.
  ControlInputs controls_at(double t_s) const;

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
  // Restarts the integrator at t_ from the current state (CVodeReInit).
  void restart();
  // BDF: a fresh Jacobian at the next step, without a restart (a wheel's lift-off); and the
  // end of that request, once the Jacobian is taken, at a restart or at a switch of method.
  void refresh_jacobian();
  void end_jacobian_refresh();
  // CVODE's Jacobian and setup frequencies put back to this class's; CVODE's return code.
  int restore_setup_frequencies() noexcept;
  // After a restart: the Jacobian CVODE asks for first is looked for among the kept ones
  // (jacobian_at).
  void offer_kept_jacobian();
  // A CVODE memory for Adams (fixed point) or BDF (dense Newton), with its solvers.
  CvodeMemory make_integrator(bool adams);
  // IntegrationMethod::automatic: continues with Adams or BDF from the current state.
  void use_method(bool adams);
  // CVODE's own counters since the last restart (steps, right-hand sides, Jacobians,
  // setups, error-test failures).
  IntegratorStats solver_counts() const;
  void copy_out_of_solver();
  // The linear hold's weight of the interval's end inputs at t_s (1 under a step hold).
  double hold_weight(double t_s) const;
  // Watches (or stops watching) the root functions; watching restarts the integrator.
  void watch_roots(bool on);
  // The root functions at (t_s, x): the CG's height above the ground, then the force
  // model's.
  void root_values(double t_s, std::span<const double> x, std::span<double> g) const;
  // One CVODE integration to t_s; false if the flight ended in a ground impact. With
  // stop_at_end_ the last step ends at t_s.
  bool integrate_to(double t_s);
  // Ending on a step at t_s: where the next step should end, the rest to t_s split evenly
  // into steps no longer than CVODE's next one (to within rounding).
  double next_stop_s(double t_s) const;
  bool solver_is_past(double t_s) const;

  AircraftParams params_;
  std::shared_ptr<const ForceModel> forces_;
  Environment env_;
  EnvironmentSettings settings_;
  DrydenTurbulence turbulence_;
  ControlInputs controls_;
  // A linear hold over [hold_start_s_, hold_end_s_]: the inputs at its start.
  bool holding_linearly_ = false;
  bool stop_at_end_ = false;  // this frame ends on a step (advance_to)
  double hold_start_s_ = 0.0;
  double hold_end_s_ = 0.0;
  ControlInputs controls_from_;
  Eigen::Vector3d gust_from_b_mps_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gust_rate_from_b_radps_ = Eigen::Vector3d::Zero();
  std::size_t n_model_ = 0;
  double t_ = 0.0;
  RigidBodyState body_;
  bool impacted_ = false;
  long reinits_ = 0;
  long root_returns_ = 0;
  long frames_repeated_ = 0;
  long method_switches_ = 0;
  // CVODE's work counters up to the last CVodeReInit, which zeroes them.
  IntegratorStats before_reinit_;
  int n_roots_ = 0;
  bool roots_watched_ = false;
  bool adams_ = true;                  // the method in use
  std::vector<double> frame_start_y_;  // for integrating a frame again
  std::vector<double> roots_at_start_;
  std::vector<double> roots_at_end_;
  bool roots_at_end_valid_ = false;
  std::string model_error_;  // set by a callback that caught an exception
  std::vector<int> roots_found_;
  // A BDF Jacobian (column-major) with what it was taken at: the time, the brake commands
  // (left, right; brakes_released) and the contacts loaded (contacts_loaded), if the force
  // model says.
  struct KeptJacobian {
    std::optional<std::uint64_t> contacts;
    double t_s = 0.0;
    std::array<double, 2> brakes{};
    std::vector<double> data;
  };
  // The last one computed, kept for the next restart; empty when none was computed on the
  // current state's trajectory.
  KeptJacobian last_jacobian_;
  // The last ones taken, one a set of loaded contacts: at a lift-off or a touchdown the one
  // of the set now loaded, if recent, has the contacts the model has (its slopes are those
  // of up to jacobian_reuse_age_s before: a few per cent, measured on the rough runway).
  std::array<KeptJacobian, 8> kept_jacobians_;
  // BDF's Jacobian at (t_s, y) into jac (see the callback).
  int jacobian_at(double t_s, N_Vector y, N_Vector fy, SUNMatrix jac, N_Vector f_perturbed,
                  N_Vector weights);
  // The contacts loaded at (t_s, x) (ForceModel::loaded_contacts); nullopt if the force
  // model does not say.
  std::optional<std::uint64_t> contacts_loaded(double t_s, std::span<const double> x) const;
  const KeptJacobian* kept_jacobian(std::optional<std::uint64_t> contacts, double t_s,
                                    std::size_t size) const;
  void keep_jacobian();  // the one just computed (last_jacobian_), under its contacts
  void forget_jacobians();
  bool reuse_jacobian_ = false;       // the next Jacobian CVODE asks for may be a kept one
  bool refreshing_jacobian_ = false;  // refresh_jacobian's frequencies are set
  long jacobians_refreshed_ = 0;
  long jacobians_reused_ = 0;

  // Declared so that CVODE's memory is freed first and the context last.
  SunContext context_;
  SunVector y_;
  SunMatrix matrix_;
  SunLinearSolver linear_solver_;
  SunNonlinearSolver nonlinear_solver_;
  CvodeMemory cvode_;        // the method in use
  CvodeMemory other_cvode_;  // IntegrationMethod::automatic: the other one, idle
};

}  // namespace aw::aircraft
