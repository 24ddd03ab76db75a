#include "aircraft/simulation.hpp"

#include <cvode/cvode_ls.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

#include "aircraft/dense_lu.hpp"
#include "aircraft/earth_frames.hpp"

namespace aw::aircraft {

namespace {

bool same_controls(const ControlInputs& a, const ControlInputs& b) {
  return a.elevator == b.elevator && a.aileron == b.aileron && a.rudder == b.rudder &&
         a.throttle == b.throttle && a.flaps_deg == b.flaps_deg && a.brake_left == b.brake_left &&
         a.brake_right == b.brake_right && a.pitch_trim == b.pitch_trim;
}

std::span<double> span_of(N_Vector v) {
  return {N_VGetArrayPointer(v), static_cast<std::size_t>(N_VGetLength(v))};
}

// CVODE 6.4 keeps a stop time once set; "no stop" is one far beyond any frame.
constexpr double no_stop_s = 1e9;

// Adams' highest order. CVODE's predictor costs order^2 vector operations a step; at
// tolerances of 1e-8 a rigid body seldom profits from orders above 6, so the cap makes each
// step cheaper than the few extra steps it takes cost (measured on the tumbling body of
// bench_aircraft_core: 7 % more steps, 10 % less time than the default 12).
constexpr int adams_max_order = 6;

// BDF: steps between difference-quotient Jacobians (CVODE's default is 51). A Jacobian
// costs one right-hand side per state; a stale one less stiff than the model only slows
// Newton's convergence, and a convergence failure brings a fresh one (one stiffer than
// the model: see jacobian_reuse_age_s). With a linear hold every frame ends on a
// step, so at 40 Hz the default evaluated one every 1.3 s, 2 % of the frames, each three
// times the cost of a whole frame (bench_simulator, cruise: p99 31 us with 51, 8 us with
// 1000).
constexpr long bdf_jacobian_steps = 1000;

// BDF: a restart (CVodeReInit) makes CVODE ask for a new Jacobian at its first step,
// though the state is the one the last Jacobian was taken near. So the first Jacobian
// after a restart is the last one computed, if it is at most this old. A Jacobian less
// stiff than the model (one without a wheel that has touched down) is safe to start
// from: Newton fails to converge with it, and CVODE shortens the step and asks again. One
// stiffer than the model is not: its Newton matrix damps the corrections of the states
// the lost stiffness acted on, and the iteration can pass its convergence test with the
// step wrong. So a wheel's lift-off (a rising contact root, where BDF goes on without a
// restart) drops the kept one and takes a fresh one at the next step (refresh_jacobian);
// and a restart made for a brake's release (brakes_released), whose friction slope
// CVODE's own Jacobian, kept for up to bdf_jacobian_steps steps, would still hold, takes
// a fresh one too. Without the two, at 40 Hz the take-off stayed on its brakes 50 ms too
// long and pitched up at 11 deg/s instead of 6.7, and the rough runway's lift-offs turned
// the heading by 0.4 deg (a kept Jacobian) or 0.24 deg (CVODE's own): off the same runs at
// 1e-9 tolerances.
// The last Jacobian taken with each set of loaded contacts is kept too (KeptJacobian,
// ForceModel::loaded_contacts), and at a lift-off or a touchdown the one of the set now
// loaded, if this recent and taken with no brake released since, serves in place of a
// fresh one: it has the contacts the model has, with their slopes of up to a second
// before. On the rough runway's lift-off, where the wheels leave and touch the bumps some
// twenty times, it saves 12 of the vibrations' 24 fresh Jacobians.
constexpr double jacobian_reuse_age_s = 1.0;

// CVODE's own steps between Newton matrix setups (its MSBP), restored after a setup forced
// for a fresh Jacobian (Simulation::refresh_jacobian).
constexpr long bdf_setup_steps = 20;

// The least growth of the step CVODE takes (its eta_max_fx; default 1.5: a step is kept
// until its error test allows half as long again). Where each frame ends on a step, the
// frame's rest is split into equal steps (Simulation::integrate_to), and a step that may
// grow only by half at a time stays on the even split below the size it could take.
constexpr double least_step_growth = 1.01;

// IntegrationMethod::automatic: how far above the root-watch band (event_guard_m) the CG
// must be before Adams takes over from BDF.
constexpr double adams_clearance_m = 10.0;

// Adds the counters CVODE keeps (and CVodeReInit zeroes) of `more` to `total`.
void add_solver_counts(IntegratorStats& total, const IntegratorStats& more) {
  total.steps += more.steps;
  total.rhs_evaluations += more.rhs_evaluations;
  total.jacobian_evaluations += more.jacobian_evaluations;
  total.linear_solver_setups += more.linear_solver_setups;
  total.error_test_failures += more.error_test_failures;
}

// Whether a brake command has fallen to half or less of what it was when the kept
// Jacobian was taken, counted from 0.05 (about mu_roll / (mu_brake - mu_roll)) so that
// the tyres' friction slope, which the brake scales, has at least halved: two refreshes
// for a release within one frame under the linear hold (the first frame's Jacobian is
// taken as its ramp begins), four for one ramped over a second, none for brakes applied.
// A non-finite command is a released brake, as the gear takes it.
bool brakes_released(const std::array<double, 2>& at_jacobian, const ControlInputs& now) {
  const auto brake = [](double b) { return std::isfinite(b) ? std::clamp(b, 0.0, 1.0) : 0.0; };
  const auto released = [&](double was, double is) {
    return brake(was) + 0.05 > 2.0 * (brake(is) + 0.05);
  };
  return released(at_jacobian[0], now.brake_left) || released(at_jacobian[1], now.brake_right);
}

bool all_finite(std::span<const double> x) {
  for (const double v : x) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

bool state_error_weights(std::span<const double> x, double rtol, double atol, std::span<double> w) {
  constexpr double resolution = 16.0 * std::numeric_limits<double>::epsilon();
  bool valid = true;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double scale = std::abs(x[i]);
    w[i] = i < 3 ? 1.0 / std::max(atol, resolution * scale) : 1.0 / (rtol * scale + atol);
    valid = valid && std::isfinite(scale) && w[i] > 0.0 && std::isfinite(w[i]);
  }
  return valid;
}

// The C callbacks: unpack, call the pure function, pack. An exception becomes a fatal
// return (-1) with its message kept for advance_to; a non-finite derivative becomes a
// recoverable one (+1), so CVODE retries with a smaller step.
struct Simulation::Callbacks {
  static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* sim = static_cast<Simulation*>(user);
    try {
      const std::span<double> out = span_of(ydot);
      if (sim->holding_linearly_ && t < sim->hold_end_s_) {
        const double w = sim->hold_weight(t);
        Environment env = sim->env_;
        env.gust_b_mps = sim->gust_from_b_mps_ + w * (env.gust_b_mps - sim->gust_from_b_mps_);
        env.gust_rate_b_radps = sim->gust_rate_from_b_radps_ +
                                w * (env.gust_rate_b_radps - sim->gust_rate_from_b_radps_);
        state_derivative(sim->params_, sim->forces_.get(), env, t, span_of(y), sim->controls_at(t),
                         out);
      } else {
        state_derivative(sim->params_, sim->forces_.get(), sim->env_, t, span_of(y), sim->controls_,
                         out);
      }
      return all_finite(out) ? 0 : 1;
    } catch (const std::exception& e) {
      sim->model_error_ = e.what();
    } catch (...) {
      sim->model_error_ = "unknown exception in the right-hand side";
    }
    return -1;
  }

  // BDF's Jacobian of the right-hand side (Simulation::jacobian_at): by forward
  // differences, or after a restart or a lift-off one kept from before it.
  static int jacobian(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix jac, void* user,
                      N_Vector f_perturbed, N_Vector weights, N_Vector /*tmp3*/) {
    auto* sim = static_cast<Simulation*>(user);
    // Nothing may throw through CVODE: a failure is fatal.
    try {
      return sim->jacobian_at(t, y, fy, jac, f_perturbed, weights);
    } catch (const std::exception& e) {
      sim->model_error_ = e.what();
    } catch (...) {
      sim->model_error_ = "unknown exception in the Jacobian";
    }
    return -1;
  }

  static int error_weights(N_Vector y, N_Vector ewt, void* user) {
    const auto* sim = static_cast<const Simulation*>(user);
    return state_error_weights(span_of(y), sim->params_.integrator.rtol,
                               sim->params_.integrator.atol, span_of(ewt))
               ? 0
               : -1;
  }

  static int roots(sunrealtype t, N_Vector y, sunrealtype* g, void* user) {
    auto* sim = static_cast<Simulation*>(user);
    try {
      sim->root_values(t, span_of(y),
                       std::span<double>(g, static_cast<std::size_t>(sim->n_roots_)));
      return 0;
    } catch (const std::exception& e) {
      sim->model_error_ = e.what();
    } catch (...) {
      sim->model_error_ = "unknown exception in a root function";
    }
    return -1;
  }

  static void error_handler(int /*code*/, const char* module, const char* function, char* msg,
                            void* user) {
    // Keep CVODE's text for the exception instead of printing it to stderr.
    auto* sim = static_cast<Simulation*>(user);
    if (sim->model_error_.empty()) {
      sim->model_error_ = std::string(module) + " " + function + ": " + msg;
    }
  }
};

Simulation::Simulation(AircraftParams params, std::shared_ptr<const ForceModel> forces,
                       const InitialCondition& initial, const EnvironmentSettings& environment,
                       const ControlInputs& controls)
    : params_(std::move(params)),
      forces_(std::move(forces)),
      settings_(environment),
      turbulence_(environment.turbulence),
      controls_(controls),
      n_model_(forces_ != nullptr ? forces_->state_size() : 0),
      context_(make_context()) {
  const IntegratorParams& tol = params_.integrator;
  if (!(std::isfinite(tol.rtol) && tol.rtol >= 0.0 && std::isfinite(tol.atol) && tol.atol > 0.0)) {
    throw std::invalid_argument(
        "Simulation: the integrator's rtol must be finite and >= 0, "
        "its atol finite and > 0");
  }
  env_.wind_ned_mps = environment.wind_ned_mps;
  env_.ground_elevation_m = environment.ground_elevation_m;
  env_.flat_origin = {initial.position.lat_rad, initial.position.lon_rad, 0.0};

  const auto n = static_cast<sunindextype>(rigid_body_state_size + n_model_);
  y_ = make_serial_vector(n, context_.get());
  N_VConst(0.0, y_.get());

  const IntegrationMethod method = params_.integrator.method;
  // Automatic starts with BDF, which serves everywhere; the first frame away from the
  // ground hands over to Adams (advance_to).
  adams_ = method == IntegrationMethod::adams;
  cvode_ = make_integrator(adams_);
  if (method == IntegrationMethod::automatic) other_cvode_ = make_integrator(!adams_);
  n_roots_ = 1 + static_cast<int>(forces_ != nullptr ? forces_->root_count() : 0);
  roots_found_.assign(static_cast<std::size_t>(n_roots_), 0);
  roots_at_start_.assign(roots_found_.size(), 0.0);
  roots_at_end_.assign(roots_found_.size(), 0.0);
  frame_start_y_.assign(static_cast<std::size_t>(n), 0.0);
  // Roots start unwatched; the first frame decides (watch_roots restarts when it starts).
  // The idle method's memory gets its roots when it takes over (use_method).
  check(CVodeRootInit(cvode_.get(), 0, nullptr), "CVodeRootInit");

  set_initial_condition(initial, 0.0);
}

Simulation::~Simulation() = default;

CvodeMemory Simulation::make_integrator(bool adams) {
  const auto n = static_cast<sunindextype>(rigid_body_state_size + n_model_);
  CvodeMemory cvode(
      check_ptr(CVodeCreate(adams ? CV_ADAMS : CV_BDF, context_.get()), "CVodeCreate"));
  void* mem = cvode.get();
  check(CVodeInit(mem, &Callbacks::rhs, 0.0, y_.get()), "CVodeInit");
  check(CVodeWFtolerances(mem, &Callbacks::error_weights), "CVodeWFtolerances");
  check(CVodeSetUserData(mem, this), "CVodeSetUserData");
  check(CVodeSetErrHandlerFn(mem, &Callbacks::error_handler, this), "CVodeSetErrHandlerFn");
  check(CVodeSetMaxNumSteps(mem, 1000000), "CVodeSetMaxNumSteps");
  check(CVodeSetEtaFixedStepBounds(mem, 0.0, least_step_growth), "CVodeSetEtaFixedStepBounds");
  if (adams) {
    check(CVodeSetMaxOrd(mem, adams_max_order), "CVodeSetMaxOrd");
    nonlinear_solver_ = SunNonlinearSolver(
        check_ptr(SUNNonlinSol_FixedPoint(y_.get(), 0, context_.get()), "SUNNonlinSol_FixedPoint"));
    check(CVodeSetNonlinearSolver(mem, nonlinear_solver_.get()), "CVodeSetNonlinearSolver");
  } else {
    // Contiguous copies and an unblocked LU: see dense_lu.hpp.
    matrix_ = make_dense_matrix(n, context_.get());
    linear_solver_ = make_dense_lu_solver(n, context_.get());
    check(CVodeSetLinearSolver(mem, linear_solver_.get(), matrix_.get()), "CVodeSetLinearSolver");
    check(CVodeSetJacEvalFrequency(mem, bdf_jacobian_steps), "CVodeSetJacEvalFrequency");
    check(CVodeSetJacFn(mem, &Callbacks::jacobian), "CVodeSetJacFn");
  }
  return cvode;
}

void Simulation::use_method(bool adams) {
  if (adams == adams_ || other_cvode_.get() == nullptr) return;
  end_jacobian_refresh();  // on the memory it was asked of, before it goes idle
  add_solver_counts(before_reinit_, solver_counts());
  std::swap(cvode_, other_cvode_);
  adams_ = adams;
  // The incoming memory's roots are set up as the outgoing one's were; then it starts
  // afresh from here.
  check(CVodeRootInit(cvode_.get(), roots_watched_ ? n_roots_ : 0,
                      roots_watched_ ? &Callbacks::roots : nullptr),
        "CVodeRootInit");
  check(CVodeReInit(cvode_.get(), t_, y_.get()), "CVodeReInit");
  offer_kept_jacobian();
  ++method_switches_;
}

RigidBodyState rigid_body_state_from(const AircraftParams& params,
                                     const InitialCondition& initial) {
  const Geodetic& p = initial.position;
  const Eigen::Quaterniond q_nb = quaternion_from_euler(initial.attitude);
  const Eigen::Matrix3d r_nb = q_nb.toRotationMatrix();
  RigidBodyState s;
  s.v_b_mps = initial.velocity_axes == InitialCondition::VelocityAxes::ned
                  ? Eigen::Vector3d(r_nb.transpose() * initial.velocity_mps)
                  : initial.velocity_mps;
  if (params.earth.model == EarthModel::flat) {
    s.position_m = {0.0, 0.0, -p.alt_m};  // the origin is below the start point, at height 0
    s.q_wxyz = {q_nb.w(), q_nb.x(), q_nb.y(), q_nb.z()};
    s.omega_b_radps = initial.omega_b_radps;
  } else {
    s.position_m = geodetic_to_ecef(p);
    const Eigen::Matrix3d r_en = ned_to_ecef(p.lat_rad, p.lon_rad);
    const Eigen::Quaterniond q_eb(r_en * r_nb);
    s.q_wxyz = {q_eb.w(), q_eb.x(), q_eb.y(), q_eb.z()};
    // The body turns with the Earth plus its own rate relative to it.
    s.omega_b_radps = initial.omega_b_radps + (r_en * r_nb).transpose() * earth_rate_ecef_radps();
  }
  return s;
}

RigidBodyState Simulation::state_from(const InitialCondition& initial) const {
  return rigid_body_state_from(params_, initial);
}

void Simulation::set_initial_condition(const InitialCondition& initial, double t_s) {
  env_.flat_origin = {initial.position.lat_rad, initial.position.lon_rad, 0.0};
  std::vector<double> model_x(n_model_, 0.0);
  if (forces_ != nullptr) forces_->initial_state(controls_, model_x);
  set_state(t_s, state_from(initial), model_x);
}

void Simulation::set_state(double t_s, const RigidBodyState& state,
                           std::span<const double> model_x) {
  if (!model_x.empty() && model_x.size() != n_model_) {
    throw std::invalid_argument("Simulation::set_state: the force model has " +
                                std::to_string(n_model_) + " states, got " +
                                std::to_string(model_x.size()));
  }
  RigidBodyState s = state;
  const bool finite = s.position_m.allFinite() && s.v_b_mps.allFinite() && s.q_wxyz.allFinite() &&
                      s.omega_b_radps.allFinite() && all_finite(model_x) && std::isfinite(t_s);
  if (!finite || !(s.q_wxyz.norm() > 0.0)) {
    throw std::invalid_argument(
        "Simulation::set_state: the state must be finite with a non-zero quaternion");
  }
  const std::span<double> y = span_of(y_.get());
  s.q_wxyz.normalize();
  pack_state(s, y.first(rigid_body_state_size));
  for (std::size_t i = 0; i < model_x.size(); ++i) y[rigid_body_state_size + i] = model_x[i];
  t_ = t_s;
  body_ = s;
  impacted_ = false;
  forget_jacobians();  // a new trajectory: no Jacobian of it yet
  restart();
}

IntegratorStats Simulation::solver_counts() const {
  IntegratorStats s;
  void* mem = cvode_.get();
  check(CVodeGetNumSteps(mem, &s.steps), "CVodeGetNumSteps");
  check(CVodeGetNumRhsEvals(mem, &s.rhs_evaluations), "CVodeGetNumRhsEvals");
  // CVodeReInit zeroes the integrator's counters, the linear solver's only when CVode is
  // next called: until a step is taken its Jacobian count is taken as the one already
  // added up (a first step that failed with an exception goes uncounted).
  if (!adams_ && s.steps > 0) {
    check(CVodeGetNumJacEvals(mem, &s.jacobian_evaluations), "CVodeGetNumJacEvals");
  }
  check(CVodeGetNumLinSolvSetups(mem, &s.linear_solver_setups), "CVodeGetNumLinSolvSetups");
  check(CVodeGetNumErrTestFails(mem, &s.error_test_failures), "CVodeGetNumErrTestFails");
  return s;
}

void Simulation::refresh_jacobian() {
  if (adams_ || refreshing_jacobian_) return;
  // At the next step: a Newton matrix setup (msbp 1), and one with a fresh Jacobian (msbj
  // 1). The Jacobian callback puts both back.
  check(CVodeSetJacEvalFrequency(cvode_.get(), 1), "CVodeSetJacEvalFrequency");
  check(CVodeSetLSetupFrequency(cvode_.get(), 1), "CVodeSetLSetupFrequency");
  refreshing_jacobian_ = true;
}

int Simulation::restore_setup_frequencies() noexcept {
  const int rc = CVodeSetJacEvalFrequency(cvode_.get(), bdf_jacobian_steps);
  return rc != CV_SUCCESS ? rc : CVodeSetLSetupFrequency(cvode_.get(), bdf_setup_steps);
}

void Simulation::end_jacobian_refresh() {
  if (!std::exchange(refreshing_jacobian_, false)) return;
  check(restore_setup_frequencies(), "CVodeSetJacEvalFrequency / CVodeSetLSetupFrequency");
}

void Simulation::restart() {
  end_jacobian_refresh();  // a restart takes a Jacobian at its first step anyway
  add_solver_counts(before_reinit_, solver_counts());
  check(CVodeReInit(cvode_.get(), t_, y_.get()), "CVodeReInit");
  offer_kept_jacobian();
  roots_at_end_valid_ = false;
  ++reinits_;
}

int Simulation::jacobian_at(double t_s, N_Vector y, N_Vector fy, SUNMatrix jac,
                            N_Vector f_perturbed, N_Vector weights) {
  const auto n = static_cast<std::size_t>(N_VGetLength(y));
  const std::span<double> j_data(SUNDenseMatrix_Data(jac), n * n);
  // A fresh Jacobian asked for without a restart (refresh_jacobian): this is it, and
  // CVODE's frequencies go back.
  const bool refreshing = std::exchange(refreshing_jacobian_, false);
  if (refreshing && restore_setup_frequencies() != CV_SUCCESS) return -1;
  const bool restarting = std::exchange(reuse_jacobian_, false);
  const std::optional<std::uint64_t> contacts = contacts_loaded(t_s, span_of(y));
  const auto take = [&](const std::vector<double>& kept) {
    ++jacobians_reused_;
    std::copy(kept.begin(), kept.end(), j_data.begin());
  };
  // After a restart or a lift-off: the Jacobian last taken with the same contacts loaded,
  // if it is recent; else, after a restart, the last one taken, if recent and taken with
  // no contact loaded that is not loaded now (one that a tyre's damper has unloaded since,
  // still pressed in, would be stiffer than the model; one with fewer contacts is safe:
  // Newton fails with it and CVODE takes a fresh one).
  if (restarting || refreshing) {
    if (const KeptJacobian* kept = kept_jacobian(contacts, t_s, j_data.size())) {
      take(kept->data);
      last_jacobian_ = *kept;
      return 0;
    }
  }
  const KeptJacobian& last = last_jacobian_;
  const bool no_contact_lost =
      !contacts || !last.contacts || (*last.contacts & ~*contacts) == std::uint64_t{0};
  if (restarting && no_contact_lost && last.data.size() == j_data.size() &&
      std::abs(t_s - last.t_s) <= jacobian_reuse_age_s) {
    take(last.data);
    return 0;
  }
  if (refreshing) ++jacobians_refreshed_;
  // Forward differences, one column a state, with CVODE's own increments
  // (cvLsDenseDQJac: sqrt(unit roundoff) relative, with a floor from the step size and
  // the derivative's norm).
  void* mem = cvode_.get();
  double h = 0.0;
  if (CVodeGetErrWeights(mem, weights) < 0 || CVodeGetCurrentStep(mem, &h) < 0) return -1;
  constexpr double roundoff = std::numeric_limits<double>::epsilon();
  const double sqrt_roundoff = std::sqrt(roundoff);
  const double f_norm = N_VWrmsNorm(fy, weights);
  const double min_increment =
      f_norm != 0.0 ? 1000.0 * std::abs(h) * roundoff * static_cast<double>(n) * f_norm : 1.0;
  const std::span<double> x = span_of(y);
  const std::span<const double> w = span_of(weights);
  const std::span<const double> f0 = span_of(fy);
  const std::span<const double> f1 = span_of(f_perturbed);
  for (std::size_t k = 0; k < n; ++k) {
    const double x_k = x[k];
    const double increment = std::max(sqrt_roundoff * std::abs(x_k), min_increment / w[k]);
    x[k] = x_k + increment;
    const int rc = Callbacks::rhs(t_s, y, f_perturbed, this);
    x[k] = x_k;
    if (rc != 0) return rc;
    const double inverse = 1.0 / increment;
    for (std::size_t i = 0; i < n; ++i) j_data[k * n + i] = (f1[i] - f0[i]) * inverse;
  }
  const ControlInputs u = controls_at(t_s);
  last_jacobian_.data.assign(j_data.begin(), j_data.end());
  last_jacobian_.t_s = t_s;
  last_jacobian_.brakes = {u.brake_left, u.brake_right};
  last_jacobian_.contacts = contacts;
  if (contacts) keep_jacobian();
  return 0;
}

std::optional<std::uint64_t> Simulation::contacts_loaded(double t_s,
                                                         std::span<const double> x) const {
  if (forces_ == nullptr) return std::uint64_t{0};
  const RigidBodyState body = unpack_state(x.first(rigid_body_state_size));
  const FlightCondition c = flight_condition(params_, env_, t_s, body, false);
  return forces_->loaded_contacts(c, x.subspan(rigid_body_state_size));
}

const Simulation::KeptJacobian* Simulation::kept_jacobian(std::optional<std::uint64_t> contacts,
                                                          double t_s, std::size_t size) const {
  if (!contacts) return nullptr;
  const ControlInputs u = controls_at(t_s);
  for (const KeptJacobian& k : kept_jacobians_) {
    if (k.data.size() == size && k.contacts == contacts &&
        std::abs(t_s - k.t_s) <= jacobian_reuse_age_s && !brakes_released(k.brakes, u)) {
      return &k;
    }
  }
  return nullptr;
}

void Simulation::keep_jacobian() {
  const std::optional<std::uint64_t>& contacts = last_jacobian_.contacts;
  // One a set of loaded contacts: that set's gives way, else an empty one, else the
  // oldest.
  const auto same = std::find_if(kept_jacobians_.begin(), kept_jacobians_.end(),
                                 [&](const KeptJacobian& k) { return k.contacts == contacts; });
  KeptJacobian* slot = &kept_jacobians_.front();
  if (same != kept_jacobians_.end()) {
    slot = &*same;
  } else {
    for (KeptJacobian& k : kept_jacobians_) {
      if (k.data.empty()) {
        slot = &k;
        break;
      }
      if (k.t_s < slot->t_s) slot = &k;
    }
  }
  *slot = last_jacobian_;
}

void Simulation::forget_jacobians() {
  last_jacobian_.data.clear();
  for (KeptJacobian& k : kept_jacobians_) k.data.clear();
}

void Simulation::offer_kept_jacobian() {
  // The Jacobian function checks what it has: the one kept for the contacts loaded, else
  // the last one, either if recent.
  reuse_jacobian_ = !adams_;
}

void Simulation::copy_out_of_solver() {
  body_ = unpack_state(span_of(y_.get()).first(rigid_body_state_size));
}

double even_stop_s(double t_s, double end_s, double step_s) {
  const double rest = end_s - t_s;
  // Steps that reach end_s to within a rounding error are taken to reach it (CVODE's stop
  // test allows 100 eps (|t| + |h|)). So a step that ends a rounding error short of end_s
  // lands on it, not in two halves: the common case, as a frame's last step, cut by CVODE
  // to land on its end, is the next frame's length give or take the rounding of t. And a
  // rest of k such steps is split into k, not k + 1: once a step is cut to an even split,
  // CVODE keeps it while the error test allows less growth than least_step_growth.
  const double rounding =
      10.0 * std::numeric_limits<double>::epsilon() * (std::abs(end_s) + step_s);
  if (!(step_s > 0.0) || !(rest > step_s + rounding)) return end_s;
  return t_s + rest / std::ceil(rest / (step_s + rounding));
}

double event_guard_m(double speed_mps, double dt_s) {
  const double v = std::isfinite(speed_mps) ? std::abs(speed_mps) : 0.0;
  const double dt = std::isfinite(dt_s) ? std::max(dt_s, 0.0) : 0.0;
  return 2.0 * v * dt + 20.0;
}

void Simulation::root_values(double t_s, std::span<const double> x, std::span<double> g) const {
  const RigidBodyState body = unpack_state(x.first(rigid_body_state_size));
  if (forces_ == nullptr || forces_->root_count() == 0) {
    g[0] = height_above_ground_m(params_, env_, body);
    return;
  }
  // One flight condition serves both: its height above ground is the impact root. The
  // roots are geometry: no air data.
  const FlightCondition c = flight_condition(params_, env_, t_s, body, false);
  g[0] = c.height_agl_m;
  forces_->roots(c, x.subspan(rigid_body_state_size), g.subspan(1));
}

void Simulation::watch_roots(bool on) {
  if (on == roots_watched_) return;
  if (on) {
    check(CVodeRootInit(cvode_.get(), n_roots_, &Callbacks::roots), "CVodeRootInit");
    // CVODE initialises its root bookkeeping at the first step after (re)initialisation.
    restart();
  } else {
    check(CVodeRootInit(cvode_.get(), 0, nullptr), "CVodeRootInit");
  }
  roots_watched_ = on;
}

bool Simulation::solver_is_past(double t_s) const {
  double t_solver = t_s;
  check(CVodeGetCurrentTime(cvode_.get(), &t_solver), "CVodeGetCurrentTime");
  return t_solver > t_s;
}

double Simulation::next_stop_s(double t_s) const {
  void* mem = cvode_.get();
  long steps = 0;
  double h = 0.0;
  double t_solver = t_;
  check(CVodeGetNumSteps(mem, &steps), "CVodeGetNumSteps");
  check(CVodeGetCurrentStep(mem, &h), "CVodeGetCurrentStep");
  check(CVodeGetCurrentTime(mem, &t_solver), "CVodeGetCurrentTime");
  // Before the first step (after a restart) CVODE has no step size of its own yet; past t_
  // (a root inside its last step) a stop before its time is not allowed.
  if (steps == 0 || t_solver != t_) return t_s;
  return even_stop_s(t_, t_s, h);
}

bool Simulation::integrate_to(double t_s) {
  while (t_ < t_s) {
    double t_reached = t_;
    model_error_.clear();
    // Ending on a step at t_s: CVODE alone cuts the last step of the frame short to land
    // on it, as short as the rest happens to be, and the next steps grow back from that
    // size by at most a few times each (its error test). Instead the rest is split into
    // equal steps no longer than CVODE's own (to within rounding), one stop each.
    const double t_out = stop_at_end_ ? next_stop_s(t_s) : t_s;
    if (stop_at_end_) check(CVodeSetStopTime(cvode_.get(), t_out), "CVodeSetStopTime");
    const int rc = CVode(cvode_.get(), t_out, y_.get(), &t_reached, CV_NORMAL);
    if (rc < 0) {
      const std::string why = model_error_;
      check(rc, ("CVode (t = " + std::to_string(t_reached) + " s" +
                 (why.empty() ? std::string(")") : "; " + why + ")"))
                    .c_str());
    }
    t_ = t_reached;
    copy_out_of_solver();
    if (rc != CV_ROOT_RETURN) {
      if (t_out < t_s) continue;
      break;
    }
    ++root_returns_;
    check(CVodeGetRootInfo(cvode_.get(), roots_found_.data()), "CVodeGetRootInfo");
    if (roots_found_[0] < 0) {  // CG height above ground crossing zero downwards
      impacted_ = true;
      return false;
    }
    // A force-model event. Where a root falls (a wheel touches down) the right-hand side
    // jumps: the tyre's damper force starts at c v, not at 0; the integrator restarts.
    // Where one rises (a wheel leaves the ground) the model says whether anything jumps
    // (continuous_at_rising_root): mostly not, as the damper took the tyre's force to
    // zero before the contact point left the runway; then BDF goes on with its history.
    // Either way its Jacobian, and the last one kept, still hold the lost stiffness (see
    // jacobian_reuse_age_s): that one is dropped, and the next step takes the one kept for
    // the contacts now loaded, if recent, or a fresh one.
    // Adams restarts at every root (no Jacobian to refresh, and its history is no help).
    // (The CG's height rising through zero, with no contact root, restarts as well.)
    bool jumps = adams_;
    bool lifted = false;
    const std::span<const double> model_x = span_of(y_.get()).subspan(rigid_body_state_size);
    std::optional<FlightCondition> at_root;
    for (std::size_t i = 1; i < roots_found_.size() && !jumps; ++i) {
      if (roots_found_[i] < 0) jumps = true;
      if (roots_found_[i] <= 0) continue;
      lifted = true;
      if (!at_root) at_root = flight_condition(params_, env_, t_, body_, false);
      jumps = !forces_->continuous_at_rising_root(i - 1, *at_root, model_x);
    }
    jumps = jumps || !lifted;
    for (std::size_t i = 1; i < roots_found_.size(); ++i) {
      if (roots_found_[i] > 0) last_jacobian_.data.clear();
    }
    if (jumps) {
      restart();
    } else {
      refresh_jacobian();
      roots_at_end_valid_ = false;
    }
  }
  t_ = t_s;
  return true;
}

double Simulation::hold_weight(double t_s) const {
  if (!holding_linearly_ || t_s >= hold_end_s_) return 1.0;
  return std::max(0.0, (t_s - hold_start_s_) / (hold_end_s_ - hold_start_s_));
}

ControlInputs Simulation::controls_at(double t_s) const {
  const double w = hold_weight(t_s);
  if (w == 1.0) return controls_;
  const auto lerp = [w](double a, double b) { return a + w * (b - a); };
  const ControlInputs& a = controls_from_;
  const ControlInputs& b = controls_;
  ControlInputs u;
  u.elevator = lerp(a.elevator, b.elevator);
  u.aileron = lerp(a.aileron, b.aileron);
  u.rudder = lerp(a.rudder, b.rudder);
  u.throttle = lerp(a.throttle, b.throttle);
  u.flaps_deg = lerp(a.flaps_deg, b.flaps_deg);
  u.brake_left = lerp(a.brake_left, b.brake_left);
  u.brake_right = lerp(a.brake_right, b.brake_right);
  u.pitch_trim = lerp(a.pitch_trim, b.pitch_trim);
  return u;
}

void Simulation::advance_to(double t_s, const ControlInputs& controls, ControlHold hold) {
  if (impacted_ || !(t_s > t_)) return;
  // Under a linear hold the inputs are continuous, but their slope changes whenever the
  // controls do and when the last interval's ramp ends.
  const bool changed = !same_controls(controls, controls_);
  bool inputs_change = changed || (holding_linearly_ && !same_controls(controls_from_, controls_));
  holding_linearly_ = hold == ControlHold::linear;
  hold_start_s_ = t_;
  hold_end_s_ = t_s;
  controls_from_ = controls_;
  gust_from_b_mps_ = env_.gust_b_mps;
  gust_rate_from_b_radps_ = env_.gust_rate_b_radps;
  controls_ = controls;
  if (settings_.turbulence.intensity != TurbulenceIntensity::none) {
    // Turbulence is sampled once per frame, at the frame's start: held over the frame, or
    // reached at its end under a linear hold.
    const FlightCondition c = flight_condition(params_, env_, t_, body_, false);
    const double span_m = forces_ != nullptr ? forces_->span_m() : 0.0;
    env_.gust_b_mps = turbulence_.step(t_s - t_, c.v_air_b_mps.norm(), c.height_agl_m, span_m);
    env_.gust_rate_b_radps = turbulence_.rate_b_radps();
    inputs_change = true;
    roots_at_end_valid_ = false;  // a root may depend on the air the gust changed
  }
  // Under a step hold Adams needs a restart at every change, BDF only when its last step
  // ran past the frame's start (see the header). Under a linear hold the inputs are
  // continuous and every frame ends on a step: neither needs one.
  // BDF: brakes released since the last Jacobian leave it far stiffer than the tyres now
  // are (see jacobian_reuse_age_s): a restart with a fresh one.
  const bool released =
      !adams_ && !last_jacobian_.data.empty() && brakes_released(last_jacobian_.brakes, controls_);
  if (released) forget_jacobians();
  if (released || (inputs_change && ((adams_ && !holding_linearly_) || solver_is_past(t_)))) {
    restart();
  }

  const double t_start = t_;
  const std::span<double> y = span_of(y_.get());
  std::copy(y.begin(), y.end(), frame_start_y_.begin());
  // The roots at the end of the last frame are those at this one's start, unless the
  // state or the environment changed in between.
  if (roots_at_end_valid_) {
    roots_at_start_.swap(roots_at_end_);
  } else {
    root_values(t_, y, roots_at_start_);
  }
  roots_at_end_valid_ = false;
  const double guard_m = event_guard_m(body_.v_b_mps.norm(), t_s - t_);
  // Automatic method: BDF inside the band where the roots are watched, Adams once clear
  // of it by a margin, so a flight along the band's edge does not switch at every frame.
  if (roots_at_start_[0] < guard_m) {
    use_method(false);
  } else if (roots_at_start_[0] > guard_m + adams_clearance_m) {
    use_method(true);
  }
  watch_roots(roots_at_start_[0] < guard_m);
  // BDF: inputs that changed now will likely change at the next frame too (a ramp,
  // turbulence); ending this frame on a step lets the next one start without a restart.
  // Under a linear hold every frame ends on a step, for both methods: no step straddles the
  // kink at the frame's end, and BDF never needs a restart for a change.
  stop_at_end_ = holding_linearly_ || (!adams_ && inputs_change);
  if (!stop_at_end_) check(CVodeSetStopTime(cvode_.get(), t_s + no_stop_s), "CVodeSetStopTime");

  if (!integrate_to(t_s)) return;
  if (roots_watched_) return;
  // Unwatched roots: an event inside the frame shows as a sign change across it.
  root_values(t_, y, roots_at_end_);
  roots_at_end_valid_ = true;
  bool crossed = false;
  for (std::size_t i = 0; i < roots_at_end_.size(); ++i) {
    crossed = crossed || ((roots_at_start_[i] > 0.0) != (roots_at_end_[i] > 0.0));
  }
  if (!crossed) return;
  roots_at_end_valid_ = false;
  ++frames_repeated_;
  std::copy(frame_start_y_.begin(), frame_start_y_.end(), y.begin());
  t_ = t_start;
  copy_out_of_solver();
  watch_roots(true);  // restarts from the frame's start
  integrate_to(t_s);
}

void Simulation::set_environment(const EnvironmentSettings& environment) {
  const bool new_turbulence = environment.turbulence.intensity != settings_.turbulence.intensity ||
                              environment.turbulence.seed != settings_.turbulence.seed;
  settings_ = environment;
  if (new_turbulence) {
    turbulence_ = DrydenTurbulence(environment.turbulence);
    env_.gust_b_mps.setZero();
    env_.gust_rate_b_radps.setZero();
  }
  env_.wind_ned_mps = environment.wind_ned_mps;
  env_.ground_elevation_m = environment.ground_elevation_m;
  restart();
}

std::span<const double> Simulation::model_state() const {
  return span_of(y_.get()).subspan(rigid_body_state_size);
}

AircraftState Simulation::state() const {
  AircraftState s =
      aircraft_state(params_, forces_.get(), env_, t_, body_, model_state(), controls_);
  s.ground_impact = impacted_;
  return s;
}

IntegratorStats Simulation::stats() const {
  IntegratorStats s = solver_counts();
  add_solver_counts(s, before_reinit_);
  s.frames_repeated = frames_repeated_;
  s.method_switches = method_switches_;
  s.reinits = reinits_;
  s.root_returns = root_returns_;
  s.jacobians_reused = jacobians_reused_;
  s.jacobian_refreshes = jacobians_refreshed_;
  // CVODE counts every call of the Jacobian function, the kept ones among them.
  s.jacobian_evaluations -= jacobians_reused_;
  return s;
}

}  // namespace aw::aircraft
