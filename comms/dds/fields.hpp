// Every number of every topic, by name (with its unit suffix, as in the IDL): for CSV logs
// and displays. for_each_field(sample, f) calls f(name, value) once per scalar, arrays
// element by element ("leg_length_m[0]"), booleans and enums as numbers.
#pragma once

#include <cstddef>
#include <string>

#include "aeroworks_topics.h"

namespace aw::comms::dds {

namespace detail {
template <class F, class V, std::size_t N>
void each(F& f, const char* name, const V (&a)[N]) {
  for (std::size_t i = 0; i < N; ++i) {
    f(std::string(name) + "[" + std::to_string(i) + "]", static_cast<double>(a[i]));
  }
}
template <class F, class V>
void each(F& f, const char* name, const V& v) {
  f(std::string(name), static_cast<double>(v));
}
}  // namespace detail

#define AW_FIELD(member) detail::each(f, #member, s.member)

template <class F>
void for_each_field(const AeroWorks_AircraftState& s, F f) {
  AW_FIELD(time_s);
  AW_FIELD(latitude_rad);
  AW_FIELD(longitude_rad);
  AW_FIELD(altitude_m);
  AW_FIELD(position_ecef_m);
  AW_FIELD(velocity_ned_mps);
  AW_FIELD(velocity_body_mps);
  AW_FIELD(euler_rad);
  AW_FIELD(quaternion_nb);
  AW_FIELD(omega_body_radps);
  AW_FIELD(airspeed_mps);
  AW_FIELD(alpha_rad);
  AW_FIELD(beta_rad);
  AW_FIELD(f_head_body_mps2);
  AW_FIELD(load_factor_z);
}

template <class F>
void for_each_field(const AeroWorks_MotionCue& s, F f) {
  AW_FIELD(time_s);
  AW_FIELD(f_head_in_mps2);
  AW_FIELD(omega_head_in_radps);
  AW_FIELD(f_highpass_mps2);
  AW_FIELD(omega_highpass_radps);
  AW_FIELD(tilt_rad);
  AW_FIELD(position_w_m);
  AW_FIELD(attitude_w_rad);
}

template <class F>
void for_each_field(const AeroWorks_PlatformState& s, F f) {
  AW_FIELD(time_s);
  AW_FIELD(position_w_m);
  AW_FIELD(attitude_w_rad);
  AW_FIELD(leg_length_m);
  AW_FIELD(servo_angle_rad);
  AW_FIELD(maestro_target_qus);
  AW_FIELD(pose_limited);
  AW_FIELD(out_of_range);
  AW_FIELD(com_connected);
}

template <class F>
void for_each_field(const AeroWorks_SimStatus& s, F f) {
  AW_FIELD(time_s);
  AW_FIELD(mode);
  AW_FIELD(com_connected);
  AW_FIELD(out_of_range);
  AW_FIELD(frame_rate_hz);
  AW_FIELD(frame_compute_s);
  AW_FIELD(frame_jitter_s);
  AW_FIELD(frames);
  AW_FIELD(overruns);
}

template <class F>
void for_each_field(const AeroWorks_ControlInput& s, F f) {
  AW_FIELD(stamp_ns);
  AW_FIELD(pitch_stick);
  AW_FIELD(roll_stick);
  AW_FIELD(rudder_pedal);
  AW_FIELD(throttle);
  AW_FIELD(flaps_deg);
  AW_FIELD(brake_left);
  AW_FIELD(brake_right);
  AW_FIELD(pause);
}

template <class F>
void for_each_field(const AeroWorks_MotionInput& s, F f) {
  AW_FIELD(stamp_ns);
  AW_FIELD(f_head_body_mps2);
  AW_FIELD(omega_head_body_radps);
  AW_FIELD(pause);
}

#undef AW_FIELD

}  // namespace aw::comms::dds
