// Known samples of every topic for the two-process tests: sample k of a topic has the
// value k + i / 64 in its i-th number (exact in binary), so a receiver can rebuild
// exactly what the sender wrote from k alone (carried in time_s or in the stamp's order)
// and compare every field.
#pragma once

#include <cstdint>
#include <cstring>

#include "aeroworks_topics.h"

namespace aw::comms::dds::testing {

class Numbers {
 public:
  explicit Numbers(double k) : k_(k) {}
  double next() { return k_ + static_cast<double>(i_++) / 64.0; }
  template <std::size_t N>
  void fill(double (&a)[N]) {
    for (double& x : a) x = next();
  }

 private:
  double k_;
  int i_ = 0;
};

inline AeroWorks_AircraftState aircraft_state(double k) {
  AeroWorks_AircraftState s{};
  Numbers n(k);
  s.time_s = k;
  s.latitude_rad = n.next();
  s.longitude_rad = n.next();
  s.altitude_m = n.next();
  n.fill(s.position_ecef_m);
  n.fill(s.velocity_ned_mps);
  n.fill(s.velocity_body_mps);
  n.fill(s.euler_rad);
  n.fill(s.quaternion_nb);
  n.fill(s.omega_body_radps);
  s.airspeed_mps = n.next();
  s.alpha_rad = n.next();
  s.beta_rad = n.next();
  n.fill(s.f_head_body_mps2);
  s.load_factor_z = n.next();
  return s;
}

inline AeroWorks_MotionCue motion_cue(double k) {
  AeroWorks_MotionCue s{};
  Numbers n(k);
  s.time_s = k;
  n.fill(s.f_head_in_mps2);
  n.fill(s.omega_head_in_radps);
  n.fill(s.f_highpass_mps2);
  n.fill(s.omega_highpass_radps);
  n.fill(s.tilt_rad);
  n.fill(s.position_w_m);
  n.fill(s.attitude_w_rad);
  return s;
}

inline AeroWorks_PlatformState platform_state(double k) {
  AeroWorks_PlatformState s{};
  Numbers n(k);
  s.time_s = k;
  n.fill(s.position_w_m);
  n.fill(s.attitude_w_rad);
  n.fill(s.leg_length_m);
  n.fill(s.servo_angle_rad);
  for (int i = 0; i < 6; ++i) {
    s.maestro_target_qus[i] = static_cast<std::uint16_t>(4000 + 100 * i + static_cast<int>(k));
  }
  s.pose_limited = true;
  s.out_of_range = false;
  s.com_connected = true;
  return s;
}

inline AeroWorks_SimStatus sim_status(double k) {
  AeroWorks_SimStatus s{};
  s.time_s = k;
  s.mode = AeroWorks_SIM_PAUSED;
  s.com_connected = true;
  s.out_of_range = true;
  s.frame_rate_hz = 40.0;
  s.frame_compute_s = 0.25e-3;
  s.frame_jitter_s = 0.125e-3;
  s.frames = 1000 + static_cast<std::uint64_t>(k);
  s.overruns = 3;
  std::strncpy(s.fault_text, "none: paused by the instructor", sizeof s.fault_text - 1);
  return s;
}

// Inputs keep their numbers inside the ranges check_input() accepts.
inline AeroWorks_ControlInput control_input(std::int64_t stamp_ns) {
  AeroWorks_ControlInput s{};
  s.stamp_ns = stamp_ns;
  s.pitch_stick = 0.25;
  s.roll_stick = -0.5;
  s.rudder_pedal = 0.125;
  s.throttle = 0.75;
  s.flaps_deg = 10.0;
  s.brake_left = 0.0;
  s.brake_right = 1.0;
  s.pause = false;
  return s;
}

inline AeroWorks_MotionInput motion_input(std::int64_t stamp_ns) {
  AeroWorks_MotionInput s{};
  s.stamp_ns = stamp_ns;
  s.f_head_body_mps2[0] = 1.5;
  s.f_head_body_mps2[1] = -0.25;
  s.f_head_body_mps2[2] = -9.80665;
  s.omega_head_body_radps[0] = 0.125;
  s.omega_head_body_radps[1] = -0.0625;
  s.omega_head_body_radps[2] = 0.03125;
  s.pause = true;
  return s;
}

}  // namespace aw::comms::dds::testing
