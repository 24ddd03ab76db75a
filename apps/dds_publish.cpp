#include "apps/dds_publish.hpp"

#include <algorithm>
#include <cstring>
#include <exception>

#include "common/units.hpp"

namespace aw::apps {
namespace {

template <std::size_t N>
void put(double (&out)[N], const Eigen::Ref<const Eigen::VectorXd>& v) {
  for (std::size_t i = 0; i < N; ++i) out[i] = v[static_cast<Eigen::Index>(i)];
}

}  // namespace

AeroWorks_SimMode sim_mode_of(const FrameOutput& f) {
  if (f.frozen) return AeroWorks_SIM_FAULT;
  if (f.motion == MotionState::parked) return AeroWorks_SIM_PARKED;
  if (f.motion == MotionState::parking) return AeroWorks_SIM_PARKING;
  if (f.paused) return AeroWorks_SIM_PAUSED;
  return AeroWorks_SIM_RUNNING;
}

const char* to_string(AeroWorks_SimMode mode) {
  switch (mode) {
    case AeroWorks_SIM_RUNNING: return "running";
    case AeroWorks_SIM_PAUSED: return "paused";
    case AeroWorks_SIM_PARKED: return "parked";
    case AeroWorks_SIM_PARKING: return "parking";
    case AeroWorks_SIM_FAULT: return "fault";
  }
  return "?";
}

void fill_aircraft_state(const FrameOutput& f, AeroWorks_AircraftState& out) {
  const aircraft::AircraftState& a = f.aircraft;
  out.time_s = f.t_s;
  out.latitude_rad = a.position.lat_rad;
  out.longitude_rad = a.position.lon_rad;
  out.altitude_m = a.position.alt_m;
  put(out.position_ecef_m, a.position_ecef_m);
  put(out.velocity_ned_mps, a.v_ned_mps);
  put(out.velocity_body_mps, a.v_b_mps);
  out.euler_rad[0] = a.euler.roll_rad;
  out.euler_rad[1] = a.euler.pitch_rad;
  out.euler_rad[2] = a.euler.yaw_rad;
  out.quaternion_nb[0] = a.q_nb.w();
  out.quaternion_nb[1] = a.q_nb.x();
  out.quaternion_nb[2] = a.q_nb.y();
  out.quaternion_nb[3] = a.q_nb.z();
  put(out.omega_body_radps, a.omega_b_radps);
  out.airspeed_mps = a.airspeed_mps;
  out.alpha_rad = a.alpha_rad;
  out.beta_rad = a.beta_rad;
  put(out.f_head_body_mps2, a.f_head_b_mps2);
  out.load_factor_z = a.load_factor;
}

void fill_motion_cue(const FrameOutput& f, AeroWorks_MotionCue& out) {
  const cueing::WashoutOutput& w = f.washout;
  out.time_s = f.t_s;
  put(out.f_head_in_mps2, w.f_head_b_mps2);
  put(out.omega_head_in_radps, w.omega_b_radps);
  put(out.f_highpass_mps2, w.a_hp_w_mps2);
  put(out.omega_highpass_radps, w.omega_hp_radps);
  put(out.tilt_rad, w.tilt_rad);
  put(out.position_w_m, w.pose.p_w_m);
  out.attitude_w_rad[0] = w.pose.roll_rad;
  out.attitude_w_rad[1] = w.pose.pitch_rad;
  out.attitude_w_rad[2] = w.pose.yaw_rad;
}

void fill_platform_state(const FrameOutput& f, bool com_connected, AeroWorks_PlatformState& out) {
  const platform::Pose& p = f.command.pose;
  out.time_s = f.t_s;
  put(out.position_w_m, p.p_w_m);
  out.attitude_w_rad[0] = p.roll_rad;
  out.attitude_w_rad[1] = p.pitch_rad;
  out.attitude_w_rad[2] = p.yaw_rad;
  for (std::size_t i = 0; i < 6; ++i) {
    out.leg_length_m[i] = f.leg_lengths_m[i];
    out.servo_angle_rad[i] = f.servo_angles_deg[i] * units::deg;
    out.maestro_target_qus[i] = f.maestro_targets[i];
  }
  out.pose_limited = f.command.pose_limited;
  out.out_of_range = f.command.out_of_range;
  out.com_connected = com_connected;
}

void fill_sim_status(const FrameOutput& f, bool com_connected, const FrameTiming& timing,
                     AeroWorks_SimStatus& out) {
  out.time_s = f.t_s;
  out.mode = sim_mode_of(f);
  out.com_connected = com_connected;
  out.out_of_range = f.command.out_of_range;
  out.frame_rate_hz = timing.rate_hz;
  out.frame_compute_s = timing.compute_s;
  out.frame_jitter_s = timing.jitter_s;
  out.frames = timing.frames;
  out.overruns = timing.overruns;
  // A bounded string<80>: cut, always terminated, never allocated.
  const std::size_t n = std::min(f.fault.size(), sizeof out.fault_text - 1);
  std::memcpy(out.fault_text, f.fault.data(), n);
  out.fault_text[n] = '\0';
}

DdsPublisher::DdsPublisher(const comms::dds::Participant& participant, bool aircraft_state,
                           double status_period_s)
    : cue_writer_(participant),
      platform_writer_(participant),
      status_writer_(participant),
      status_period_s_(status_period_s) {
  if (aircraft_state) aircraft_writer_.emplace(participant);
}

template <class T>
void DdsPublisher::write(const comms::dds::Writer<T>& writer, const T& sample) {
  try {
    writer.write(sample);
    ++written_;
  } catch (const std::exception&) {
    ++errors_;
  }
}

void DdsPublisher::publish(const FrameOutput& f, bool com_connected, const FrameTiming& timing) {
  if (aircraft_writer_) {
    fill_aircraft_state(f, aircraft_);
    write(*aircraft_writer_, aircraft_);
  }
  fill_motion_cue(f, cue_);
  fill_platform_state(f, com_connected, platform_);
  write(cue_writer_, cue_);
  write(platform_writer_, platform_);

  fill_sim_status(f, com_connected, timing, status_);
  const bool changed = !status_sent_ || status_.mode != last_status_.mode ||
                       status_.com_connected != last_status_.com_connected ||
                       status_.out_of_range != last_status_.out_of_range ||
                       std::strcmp(status_.fault_text, last_status_.fault_text) != 0;
  if (changed || f.t_s >= next_status_t_s_) {
    write(status_writer_, status_);
    ++status_written_;
    last_status_ = status_;
    status_sent_ = true;
    next_status_t_s_ = f.t_s + status_period_s_;
  }
}

}  // namespace aw::apps
