#include "apps/simulator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "aircraft/airframe.hpp"
#include "aircraft/equations_of_motion.hpp"
#include "aircraft/trim.hpp"
#include "common/units.hpp"
#include "cueing/washout_params.hpp"
#include "platform/feasibility.hpp"
#include "platform/head_frame.hpp"
#include "platform/inverse_kinematics.hpp"
#include "platform/servo_pulse.hpp"

namespace aw::apps {
namespace {

namespace ac = aw::aircraft;
namespace pf = aw::platform;

ac::TurbulenceIntensity intensity_of(const std::string& level) {
  if (level == "light") return ac::TurbulenceIntensity::light;
  if (level == "moderate") return ac::TurbulenceIntensity::moderate;
  if (level == "severe") return ac::TurbulenceIntensity::severe;
  return ac::TurbulenceIntensity::none;
}

Eigen::Vector3d wind_ned(double from_deg, double speed_mps) {
  // A wind from the north blows towards the south: velocity (-V, 0, 0) in NED.
  const double from = from_deg * units::deg;
  return {-speed_mps * std::cos(from), -speed_mps * std::sin(from), 0.0};
}

// The park pose: the platform lowered to 90 % of its deepest feasible heave, found by
// bisection on the geometry's own feasibility test.
pf::Pose park_pose(const pf::Geometry& g) {
  const auto feasible = [&](double down_m) {
    return pf::is_feasible(g, pf::pose_from_neutral(g, {0.0, 0.0, down_m}, 0.0, 0.0, 0.0));
  };
  double lo = 0.0, hi = 0.5;
  if (feasible(hi)) lo = hi;
  for (int i = 0; i < 40 && hi - lo > 1e-5; ++i) {
    const double mid = 0.5 * (lo + hi);
    (feasible(mid) ? lo : hi) = mid;
  }
  pf::Pose p;
  p.p_w_m = {0.0, 0.0, 0.9 * lo};
  return p;
}

// A start whose gear springs would push harder than this many times the aircraft's weight
// is refused: beyond the limit load factors a light aircraft's gear is built for (CS-LSA
// and CS-23 landing cases, 2 to 4), the springs would throw it into the air at the first
// step instead of starting it anywhere a pilot could.
constexpr double max_start_gear_load = 4.0;

// Refuses an untrimmed start with the gear pressed deep into the runway (the scenario's
// alt_m too low for its attitude), naming the scenario's line.
void check_gear_at_start(const Scenario& sc, const ac::Aircraft& aircraft,
                         const ac::Simulation& sim) {
  const auto* airframe = dynamic_cast<const ac::Airframe*>(aircraft.forces.get());
  if (airframe == nullptr || !airframe->params().gear) return;
  const ac::GearParams& gear = *airframe->params().gear;
  const ac::FlightCondition fc =
      ac::flight_condition(aircraft.params, sim.environment(), 0.0, sim.rigid_body_state(), false);
  double spring_n = 0.0;
  double deepest_m = 0.0;
  for (const ac::ContactPoint& c : gear.points) {
    const double h = ac::contact_height_m(gear, c, fc, airframe->params().cg_m, 0.0);
    if (h >= 0.0) continue;
    spring_n += c.spring_npm * -h;
    deepest_m = std::max(deepest_m, -h);
  }
  const double weight_n = aircraft.params.mass.mass_kg * units::g0;
  if (!(spring_n > max_start_gear_load * weight_n)) return;
  throw std::runtime_error(fmt::format(
      "{}:{}: initial.alt_m: the gear is pressed up to {:.3g} m into the runway at the start; "
      "its springs would push with {:.3g} times the aircraft's weight (at most {:g}). Raise "
      "alt_m by {:.3g} m to put the wheels on the runway, or use trim: ground",
      sc.file, sc.initial.alt_line, deepest_m, spring_n / weight_n, max_start_gear_load,
      deepest_m));
}

// Flap settings the scenario sets or ramps to must be ones the aircraft has: its log would
// record a setting its airframe never took. Steps, sines and doublets add to whatever the
// flaps are at: the command is followed over the frames in which it can change, and the
// first frame it leaves the flaps' travel in is said at the line of the additive input
// last begun.
void check_scenario_flaps(const Scenario& scenario, const ac::Aircraft& aircraft) {
  const auto check = [&](double flaps_deg, int line, const std::string& path,
                         const std::string& when) {
    const std::string problem = ac::flap_setting_problem(aircraft, flaps_deg);
    if (!problem.empty()) detail::throw_at(scenario.file, line, path, when + problem);
  };
  if (scenario.initial.flaps_line > 0) {
    check(scenario.initial.controls.flaps_deg, scenario.initial.flaps_line,
          "initial.controls.flaps_deg", "");
  }
  const auto additive = [](const ControlInput& in) {
    return in.control == Control::flaps_deg && in.shape != InputShape::set &&
           in.shape != InputShape::ramp;
  };
  for (const ControlInput& in : scenario.inputs) {
    if (in.control != Control::flaps_deg) continue;
    const std::string at = "inputs[" + std::to_string(in.index) + "].";
    if (in.shape == InputShape::set) check(in.value, in.line, at + "set", "");
    if (in.shape == InputShape::ramp) check(in.value, in.line, at + "ramp", "");
  }
  if (std::none_of(scenario.inputs.begin(), scenario.inputs.end(), additive)) return;
  // The flap command changes only while a flap input runs (a ramp, a sine, a doublet, a
  // step held for a while) and is constant between: the frames that start within each
  // flap input's time, and the one after it, see every value it takes.
  const std::int64_t frames = frame_count(scenario.duration_s, scenario.rate_hz);
  std::vector<std::int64_t> checked;
  for (const ControlInput& in : scenario.inputs) {
    if (in.control != Control::flaps_deg) continue;
    const auto first = static_cast<std::int64_t>(std::ceil(in.t_s * scenario.rate_hz - 1e-9));
    const auto last = static_cast<std::int64_t>(
        std::floor((in.t_s + in.duration_s) * scenario.rate_hz + 1e-9) + 1.0);
    for (std::int64_t k = std::max<std::int64_t>(first, 0); k <= std::min(last, frames - 1); ++k) {
      checked.push_back(k);
    }
  }
  std::sort(checked.begin(), checked.end());
  checked.erase(std::unique(checked.begin(), checked.end()), checked.end());
  for (const std::int64_t k : checked) {
    const double t = frame_start_s(k, scenario.rate_hz);
    const ControlInput* last_begun = nullptr;
    for (const ControlInput& in : scenario.inputs) {
      if (additive(in) && in.t_s <= t) last_begun = &in;
    }
    if (last_begun == nullptr) continue;
    const double flaps_deg = controls_at(scenario, t).flaps_deg;
    check(flaps_deg, last_begun->line,
          "inputs[" + std::to_string(last_begun->index) + "]." + to_string(last_begun->shape),
          "at " + format_number(t) + " s it takes the flaps to " + format_number(flaps_deg) +
              " deg: ");
  }
}

}  // namespace

RunSetup load_run_setup(const Scenario& scenario) {
  RunSetup s;
  s.scenario = scenario;
  s.aircraft = on_scenario_runway(scenario, ac::load_aircraft(scenario.aircraft));
  check_scenario_flaps(scenario, s.aircraft);
  s.washout = cueing::load_washout(scenario.washout, scenario.rate_hz);
  s.geometry = pf::load_geometry(scenario.platform);
  s.limits = pf::actuator_limits(s.geometry);
  return s;
}

Simulator::Simulator(RunSetup setup)
    : setup_(std::move(setup)),
      dt_(1.0 / setup_.scenario.rate_hz),
      washout_(cueing::make_washout_state(setup_.washout)),
      vestibular_(
          cueing::make_vestibular_model(setup_.washout.perception, setup_.scenario.rate_hz)),
      scoring_(cueing::make_scoring_state(vestibular_)),
      supervisor_(park_pose(setup_.geometry), MotionTiming{}),
      limiter_(pf::initial_limiter_state(setup_.geometry)) {
  start_aircraft();
  // Start the limiter where the supervisor starts: parked.
  const pf::Pose parked =
      pf::pose_from_head(setup_.geometry, supervisor_.step(pf::Pose{}, 0.0).p_w_m, 0.0, 0.0, 0.0);
  pf::LimitedCommand c;
  for (int i = 0; i < 400 && (c.pose.p_w_m - parked.p_w_m).norm() > 1e-9; ++i) {
    c = pf::limit_motion(setup_.geometry, setup_.limits, limiter_, parked, 0.1);
  }
  limiter_.velocities = {};
  limiter_.frames = limiter_.limited_frames = limiter_.pose_limited_frames = 0;
  limiter_.rate_limited_frames = limiter_.rejected_frames = limiter_.abrupt_stops = 0;
  limiter_.out_of_range_until_s = -1.0;
  out_.command = c;
  park_command_ = c;
  supervisor_.commanded(pf::head_pose_from(setup_.geometry, c.pose), 0.0);
}

void Simulator::start_aircraft() {
  Scenario& sc = setup_.scenario;
  const InitialCondition& in = sc.initial;
  environment_.ground_elevation_m = in.ground_m();
  for (const Event& e : sc.events) {
    if (e.t_s > 0.0) break;
    if (e.kind == EventKind::turbulence)
      environment_.turbulence.intensity = intensity_of(e.turbulence_level);
    if (e.kind == EventKind::wind)
      environment_.wind_ned_mps = wind_ned(e.wind_from_deg, e.wind_speed_mps);
  }

  ac::InitialCondition ic;
  ic.position = {in.lat_deg * units::deg, in.lon_deg * units::deg, in.alt_m};
  ic.attitude = {in.roll_deg * units::deg, in.pitch_deg * units::deg, in.heading_deg * units::deg};
  if (in.velocity_ned_mps) {
    ic.velocity_axes = ac::InitialCondition::VelocityAxes::ned;
    ic.velocity_mps = {(*in.velocity_ned_mps)[0], (*in.velocity_ned_mps)[1],
                       (*in.velocity_ned_mps)[2]};
  } else {
    ic.velocity_axes = ac::InitialCondition::VelocityAxes::body;
    ic.velocity_mps = {in.airspeed_mps.value_or(0.0), 0.0, 0.0};
  }
  ic.omega_b_radps =
      Eigen::Vector3d(in.body_rates_dps[0], in.body_rates_dps[1], in.body_rates_dps[2]) *
      units::deg;

  std::optional<ac::TrimResult> trimmed;
  if (in.trim != InitialTrim::none) {
    ac::TrimTarget t;
    t.kind = in.trim == InitialTrim::ground ? ac::TrimKind::ground : ac::TrimKind::straight;
    t.airspeed_mps = in.airspeed_mps.value_or(0.0);
    t.altitude_m = in.alt_m;
    t.lat_rad = ic.position.lat_rad;
    t.lon_rad = ic.position.lon_rad;
    t.heading_rad = ic.attitude.yaw_rad;
    t.flaps_deg = in.controls.flaps_deg;
    t.gamma_rad = in.flight_path_deg * units::deg;
    t.ground_elevation_m = environment_.ground_elevation_m;
    if (t.kind == ac::TrimKind::ground) {
      t.throttle = in.controls.throttle;
      t.brake_left = in.controls.brake_left;
      t.brake_right = in.controls.brake_right;
    }
    trimmed = ac::trim(setup_.aircraft, t);
    if (!trimmed->converged) {
      detail::throw_at(sc.file, in.trim_line, "initial.trim",
                       "the aircraft cannot be trimmed so: " + trimmed->message);
    }
    // The trim's controls become the scenario's base controls; flaps and brakes stay.
    aircraft::ControlInputs u = trimmed->controls;
    u.brake_left = in.controls.brake_left;
    u.brake_right = in.controls.brake_right;
    if (t.kind == ac::TrimKind::ground) u.throttle = in.controls.throttle;
    sc.initial.controls = u;
    ic = trimmed->initial;
  }
  sim_ = std::make_unique<ac::Simulation>(setup_.aircraft.params, setup_.aircraft.forces, ic,
                                          environment_, sc.initial.controls);
  if (trimmed) {
    sim_->set_state(0.0, trimmed->state, trimmed->model_x);
  } else {
    check_gear_at_start(sc, setup_.aircraft, *sim_);
  }
  out_.aircraft = sim_->state();
}

void Simulator::freeze(const std::string& why) {
  if (frozen_) return;
  frozen_ = true;
  fault_ = why;
  supervisor_.park();
}

void Simulator::pause() {
  paused_ = true;
  supervisor_.pause();
}

void Simulator::resume() {
  paused_ = false;
  if (!outside_paused_) supervisor_.resume();
}

void Simulator::input_restored() {
  if (cue_from_outside_ && supervisor_.state() == MotionState::washing_out) {
    washout_ = cueing::make_washout_state(setup_.washout);
    washout_.started = true;  // in the steady state of the neutral cue
  }
  supervisor_.input_restored();
}

void Simulator::actuators_rest_at(const pf::Pose& pose, const pf::PerLeg& positions) {
  supervisor_.restart_from(pf::head_pose_from(setup_.geometry, pose));
  actuators_held_at(pose, positions);
}

void Simulator::actuators_held_at(const pf::Pose& pose, const pf::PerLeg& positions) {
  limiter_.pose = pose;
  limiter_.positions = positions;
  limiter_.targets = positions;
  limiter_.velocities = {};
}

void Simulator::actuators_rest_in_park() {
  actuators_rest_at(park_command_.pose, park_command_.positions);
}

void Simulator::apply(const Event& e) {
  switch (e.kind) {
    case EventKind::pause: pause(); break;
    case EventKind::resume: resume(); break;
    case EventKind::park: park(); break;
    case EventKind::release_brakes: break;  // a control input (scenario.cpp)
    case EventKind::turbulence:
    case EventKind::wind: {
      if (e.kind == EventKind::turbulence)
        environment_.turbulence.intensity = intensity_of(e.turbulence_level);
      if (e.kind == EventKind::wind)
        environment_.wind_ned_mps = wind_ned(e.wind_from_deg, e.wind_speed_mps);
      sim_->set_environment(environment_);
      break;
    }
  }
}

const FrameOutput& Simulator::frame(const ac::ControlInputs& controls,
                                    const std::optional<ExternalCue>& external) {
  const pf::Geometry& g = setup_.geometry;
  out_.controls = controls;

  // 2. aircraft
  if (!paused_ && !frozen_ && !external) {
    try {
      sim_->advance_to(sim_->time_s() + dt_, controls, ac::ControlHold::linear);
      out_.aircraft = sim_->state();
      if (sim_->ground_impact()) freeze("ground impact");
      if (!out_.aircraft.f_head_b_mps2.allFinite() || !out_.aircraft.omega_b_radps.allFinite()) {
        freeze("non-finite aircraft state");
      }
    } catch (const std::exception& e) {
      freeze(std::string("aircraft model failed: ") + e.what());
    }
  }
  ++frames_;
  out_.t_s = frame_start_s(frames_, setup_.scenario.rate_hz);  // this frame's end

  // 3. cue at the pilot's head
  cue_from_outside_ = external.has_value();
  cueing::WashoutInput cue;
  if (external) {
    cue.f_head_b_mps2 = external->f_head_b_mps2;
    cue.omega_b_radps = external->omega_b_radps;
    cue.paused = external->paused || paused_;
  } else {
    cue.f_head_b_mps2 = out_.aircraft.f_head_b_mps2;
    cue.omega_b_radps = out_.aircraft.omega_b_radps;
    cue.paused = paused_ || frozen_;
  }

  // 4. washout, and its score against the aircraft's motion
  out_.washout = cueing::washout_step(setup_.washout, washout_, cue);
  cueing::score_frame(vestibular_, setup_.washout.perception, scoring_, out_.washout);

  // 5. supervisor: engage, hold, wash out, park. The outside simulator's pause holds the
  // platform as the run's own does (and its end resumes unless the run is paused too).
  const bool outside_paused = external && external->paused;
  if (outside_paused != outside_paused_) {
    outside_paused_ = outside_paused;
    if (!paused_) outside_paused ? supervisor_.pause() : supervisor_.resume();
  }
  out_.head_request = supervisor_.step(out_.washout.pose, dt_);

  // 6. limits, on the platform-centre pose the head pose asks for
  const pf::Pose& h = out_.head_request;
  const pf::Pose request = pf::pose_from_head(g, h.p_w_m, h.roll_rad, h.pitch_rad, h.yaw_rad);
  out_.command = pf::limit_motion(g, setup_.limits, limiter_, request, dt_);
  // What the platform was commanded, not what was asked: the supervisor's transitions
  // start from it and carry its velocity.
  supervisor_.commanded(pf::head_pose_from(g, out_.command.pose), dt_);
  out_.platform_displacement_m = pf::displacement_from_neutral(g, out_.command.pose);

  // 7. actuators
  const pf::InverseKinematics& ik = out_.command.ik;
  for (std::size_t i = 0; i < 6; ++i) out_.leg_lengths_m[i] = ik.leg_lengths_m[i];
  if (g.type == pf::ActuatorType::rotary_servo) {
    for (std::size_t i = 0; i < 6; ++i)
      out_.servo_angles_deg[i] = units::to_deg(out_.command.positions[i]);
    out_.maestro_targets = pf::maestro_targets(g, out_.command.positions);
  }
  out_.motion = supervisor_.state();
  // Paused by the run, or by the outside simulator whose cue it follows (its washout holds).
  out_.paused = paused_ || (external && external->paused);
  out_.frozen = frozen_;
  out_.fault = fault_;
  return out_;
}

cueing::CueScores Simulator::cue_scores() const {
  return cueing::scores(scoring_, dt_);
}

}  // namespace aw::apps
