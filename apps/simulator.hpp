// One frame of the whole AeroWorks chain (DESIGN.md, "Data flow"), in order:
//
//   1. inputs     the pilot's controls for this frame (scenario, joystick or DDS: chosen
//                 by the caller), sampled once at the start of the frame
//   2. aircraft   integrated over the frame (CVODE) with the controls moving linearly
//                 from the last frame's to these, reached at the frame's end
//                 (ControlHold::linear: a ramp stays a ramp, a step takes one frame),
//                 unless the run is paused or frozen by a fault
//   3. cue        specific force and angular rate at the pilot's head, from the aircraft
//                 or, with an outside simulator, from a MotionInput sample
//   4. washout    classical washout: the head's pose relative to neutral
//   5. supervisor what the platform may do now (engage, pause hold, wash out, park)
//   6. limits     head pose -> platform-centre pose -> workspace, leg/servo position,
//                 speed and acceleration limits (platform/motion_limiter.hpp)
//   7. actuators  leg lengths, servo angles and Maestro targets of the limited pose
// Steps 3-7 use this frame's aircraft state, so the command sent at the end of a frame
// answers the input sampled at its start: the motion transport delay is one frame.
// The caller sends the result (serial, DDS), logs it and paces the loop.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "aircraft/aircraft_params.hpp"
#include "aircraft/simulation.hpp"
#include "apps/motion_supervisor.hpp"
#include "apps/scenario.hpp"
#include "cueing/classical_washout.hpp"
#include "cueing/cue_scoring.hpp"
#include "platform/geometry.hpp"
#include "platform/motion_limiter.hpp"

namespace aw::apps {

// Everything a run reads from files, loaded and validated before the first frame.
struct RunSetup {
  Scenario scenario;
  aircraft::Aircraft aircraft;
  cueing::WashoutParams washout;
  platform::Geometry geometry;
  platform::ActuatorLimits limits;
};
// Throws with the file, key and line of the first bad value.
RunSetup load_run_setup(const Scenario& scenario);

// An outside simulator's cue (the FSUIPC replacement of the thesis): used instead of the
// built-in aircraft for step 3.
struct ExternalCue {
  Eigen::Vector3d f_head_b_mps2 = {0.0, 0.0, -9.80665};
  Eigen::Vector3d omega_b_radps = Eigen::Vector3d::Zero();
  bool paused = false;
};

struct FrameOutput {
  double t_s = 0.0;
  aircraft::ControlInputs controls;
  aircraft::AircraftState aircraft;
  cueing::WashoutOutput washout;
  platform::Pose head_request;       // after the supervisor: head pose relative to neutral
  platform::LimitedCommand command;  // what goes to the actuators
  Eigen::Vector3d platform_displacement_m = Eigen::Vector3d::Zero();  // centre from neutral
  std::array<double, 6> leg_lengths_m{};           // base joint to platform joint
  std::array<double, 6> servo_angles_deg{};        // arm angles; 0 for linear actuators
  std::array<std::uint16_t, 6> maestro_targets{};  // quarter-us; 0 for linear actuators
  MotionState motion = MotionState::parked;
  bool paused = false;  // by the run, or by the outside simulator of an ExternalCue
  bool frozen = false;  // the aircraft stopped: fault or ground impact
  std::string fault;    // why it is frozen
};

class Simulator {
 public:
  explicit Simulator(RunSetup setup);

  // One frame (see the header comment). external replaces the aircraft's cue when given.
  const FrameOutput& frame(const aircraft::ControlInputs& controls,
                           const std::optional<ExternalCue>& external = std::nullopt);

  // Scenario events and operator commands, applied before the next frame.
  void apply(const Event& event);
  void pause();
  void resume();
  void engage() { supervisor_.engage(); }
  void park() { supervisor_.park(); }
  void input_lost() { supervisor_.input_lost(); }
  // The source is back: the platform blends back into the cue. An outside simulator's cue
  // that was being washed out restarts the washout at rest in the neutral cue: through the
  // loss the washout filtered the last sample held, and its state (a tilt, adapted filters)
  // says nothing of the new one, whose first sample is then an onset from neutral.
  void input_restored();
  // The actuators are known to rest at an earlier frame's command (the servos held the
  // last targets that reached them while their link was down): the pose and actuator
  // positions the limiter commanded then. The limiter goes on from there at rest, and the
  // supervisor blends from there (the head pose of that command) back into the cue (or
  // starts its park or washout over), so the platform returns smoothly instead of in one
  // frame.
  void actuators_rest_at(const platform::Pose& pose, const platform::PerLeg& positions);
  // The actuators are known to hold an earlier frame's command (the frames since did not
  // reach them: the link refused them), but the motion goes on: the limiter alone goes on
  // from there at rest, within the actuators' speed and acceleration, towards what the
  // supervisor asks, whose transitions (a park) run on undisturbed.
  void actuators_held_at(const platform::Pose& pose, const platform::PerLeg& positions);
  // The limiter's command at rest in the park pose (what servos that never heard a frame
  // of this run hold).
  const platform::LimitedCommand& park_command() const { return park_command_; }
  // The actuators are taken to rest in the park pose, where the run began: for servos
  // that hear their first command only now (a link first connected mid-run), the place
  // they were last left. The supervisor blends from the park into the cue over the engage
  // time, as a rise from park does.
  void actuators_rest_in_park();

  bool parked() const { return supervisor_.parked(); }
  double dt_s() const { return dt_; }
  const RunSetup& setup() const { return setup_; }
  const FrameOutput& last() const { return out_; }
  aircraft::IntegratorStats integrator_stats() const { return sim_->stats(); }
  cueing::CueScores cue_scores() const;
  const platform::MotionLimiterState& limiter() const { return limiter_; }

 private:
  void start_aircraft();
  void freeze(const std::string& why);

  RunSetup setup_;
  double dt_;
  std::unique_ptr<aircraft::Simulation> sim_;
  aircraft::EnvironmentSettings environment_;
  cueing::WashoutState washout_;
  cueing::VestibularModel vestibular_;
  cueing::ScoringState scoring_;
  MotionSupervisor supervisor_;
  platform::MotionLimiterState limiter_;
  platform::LimitedCommand park_command_;  // the limiter's command at rest in the park pose
  FrameOutput out_;
  std::int64_t frames_ = 0;  // frames computed: out_.t_s is where the next one starts
  bool paused_ = false;
  bool outside_paused_ = false;    // the last frame's ExternalCue was paused
  bool cue_from_outside_ = false;  // the last frame's cue was an ExternalCue
  bool frozen_ = false;
  std::string fault_;
};

}  // namespace aw::apps
