// What aeroworks run publishes on DDS, field by field (comms/idl/aeroworks_topics.idl), so
// that the run and every reader (aeroworks monitor) give each field the same meaning:
//
//   AircraftState  the frame's aircraft: geodetic and ECEF position of the CG, NED and body
//                  velocity over the Earth, Euler angles [roll, pitch, yaw] and q_nb
//                  [w, x, y, z] (body -> NED), body rates, true airspeed, alpha, beta,
//                  specific force at the pilot's head (body axes), n_z = -f_z / g at the CG.
//   MotionCue      the washout's input (specific force and angular rate at the head, body
//                  axes), its high-passed channels (acceleration in W, body rates), tilt
//                  coordination [roll, pitch], and the head pose it asks for relative to
//                  neutral (log.csv wo_head_*), before the supervisor and the limits.
//   PlatformState  the platform-centre pose actually commanded, absolute in W (at neutral
//                  z is the neutral height, negative: z points down), leg lengths, servo
//                  angles in rad (0 for linear actuators), Maestro targets, the limited,
//                  OUT OF RANGE and COM flags.
//   SimStatus      mode: FAULT when the aircraft is frozen (fault_text says why), PARKING
//                  while the platform moves to its park pose, PARKED once there, PAUSED
//                  when paused, otherwise RUNNING; COM, OUT OF RANGE, the nominal rate, the last
//                  frame's compute time, the standard deviation of the wake-up lateness, frames,
//                  overruns.
// SI units throughout. The fill functions write into caller-owned samples: no allocation.
#pragma once

#include <cstdint>
#include <optional>

#include "aeroworks_topics.h"
#include "apps/simulator.hpp"
#include "comms/dds/endpoint.hpp"

namespace aw::apps {

// The loop's own figures that SimStatus carries.
struct FrameTiming {
  double rate_hz = 0.0;
  double compute_s = 0.0;  // the last frame
  double jitter_s = 0.0;   // standard deviation of wake-up lateness so far
  std::uint64_t frames = 0;
  std::uint64_t overruns = 0;
};

AeroWorks_SimMode sim_mode_of(const FrameOutput& f);
const char* to_string(AeroWorks_SimMode mode);

void fill_aircraft_state(const FrameOutput& f, AeroWorks_AircraftState& out);
void fill_motion_cue(const FrameOutput& f, AeroWorks_MotionCue& out);
void fill_platform_state(const FrameOutput& f, bool com_connected, AeroWorks_PlatformState& out);
void fill_sim_status(const FrameOutput& f, bool com_connected, const FrameTiming& timing,
                     AeroWorks_SimStatus& out);

// The state writers of a run. publish() sends the state streams every frame
// and SimStatus (transient-local) whenever its mode, COM, OUT OF RANGE or fault text
// changes, and otherwise every status_period_s of simulation time. A failed write is
// counted, never thrown: the platform's frame loop goes on without its displays.
// Without aircraft_state (an outside simulator's MotionInput drives the run, and the
// built-in aircraft is not flown) no AircraftState writer is created: a display then sees
// no aircraft from this run, rather than one standing still at the scenario's start.
class DdsPublisher {
 public:
  explicit DdsPublisher(const comms::dds::Participant& participant, bool aircraft_state = true,
                        double status_period_s = 0.25);

  void publish(const FrameOutput& f, bool com_connected, const FrameTiming& timing);

  std::uint64_t samples_written() const { return written_; }
  std::uint64_t write_errors() const { return errors_; }
  std::uint64_t status_written() const { return status_written_; }

 private:
  template <class T>
  void write(const comms::dds::Writer<T>& writer, const T& sample);

  std::optional<comms::dds::Writer<AeroWorks_AircraftState>> aircraft_writer_;
  comms::dds::Writer<AeroWorks_MotionCue> cue_writer_;
  comms::dds::Writer<AeroWorks_PlatformState> platform_writer_;
  comms::dds::Writer<AeroWorks_SimStatus> status_writer_;
  AeroWorks_AircraftState aircraft_{};
  AeroWorks_MotionCue cue_{};
  AeroWorks_PlatformState platform_{};
  AeroWorks_SimStatus status_{};
  AeroWorks_SimStatus last_status_{};
  bool status_sent_ = false;
  double status_period_s_;
  double next_status_t_s_ = 0.0;
  std::uint64_t written_ = 0, errors_ = 0, status_written_ = 0;
};

}  // namespace aw::apps
