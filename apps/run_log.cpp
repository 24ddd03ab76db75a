#include "apps/run_log.hpp"

#include <functional>

#include "common/units.hpp"

namespace aw::apps {
namespace {

using units::to_deg;

struct Column {
  std::string name;
  std::function<double(const FrameOutput&)> value;
};

std::vector<Column> make_columns() {
  std::vector<Column> c;
  const auto add = [&](std::string name, std::function<double(const FrameOutput&)> f) {
    c.push_back({std::move(name), std::move(f)});
  };
  // Time and aircraft state.
  add("t_s", [](const FrameOutput& f) { return f.t_s; });
  add("lat_deg", [](const FrameOutput& f) { return to_deg(f.aircraft.position.lat_rad); });
  add("lon_deg", [](const FrameOutput& f) { return to_deg(f.aircraft.position.lon_rad); });
  add("alt_m", [](const FrameOutput& f) { return f.aircraft.position.alt_m; });
  add("h_agl_m", [](const FrameOutput& f) { return f.aircraft.height_agl_m; });
  const char* xyz[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    add(std::string("ecef_") + xyz[i] + "_m",
        [i](const FrameOutput& f) { return f.aircraft.position_ecef_m[i]; });
  }
  const char* ned[3] = {"vn", "ve", "vd"};
  for (int i = 0; i < 3; ++i) {
    add(std::string(ned[i]) + "_mps",
        [i](const FrameOutput& f) { return f.aircraft.v_ned_mps[i]; });
  }
  const char* uvw[3] = {"u", "v", "w"};
  for (int i = 0; i < 3; ++i) {
    add(std::string(uvw[i]) + "_mps", [i](const FrameOutput& f) { return f.aircraft.v_b_mps[i]; });
  }
  add("roll_deg", [](const FrameOutput& f) { return to_deg(f.aircraft.euler.roll_rad); });
  add("pitch_deg", [](const FrameOutput& f) { return to_deg(f.aircraft.euler.pitch_rad); });
  add("heading_deg", [](const FrameOutput& f) { return to_deg(f.aircraft.euler.yaw_rad); });
  const char* pqr[3] = {"p", "q", "r"};
  for (int i = 0; i < 3; ++i) {
    add(std::string(pqr[i]) + "_dps",
        [i](const FrameOutput& f) { return to_deg(f.aircraft.omega_b_radps[i]); });
  }
  add("airspeed_mps", [](const FrameOutput& f) { return f.aircraft.airspeed_mps; });
  add("alpha_deg", [](const FrameOutput& f) { return to_deg(f.aircraft.alpha_rad); });
  add("beta_deg", [](const FrameOutput& f) { return to_deg(f.aircraft.beta_rad); });
  add("load_factor", [](const FrameOutput& f) { return f.aircraft.load_factor; });
  // The washout's input and its intermediates (the seven signals of thesis 8.5.2).
  for (int i = 0; i < 3; ++i) {
    add(std::string("f") + xyz[i] + "_head_mps2",
        [i](const FrameOutput& f) { return f.washout.f_head_b_mps2[i]; });
  }
  for (int i = 0; i < 3; ++i) {
    add(std::string("wo_hp_f") + xyz[i] + "_mps2",
        [i](const FrameOutput& f) { return f.washout.a_hp_w_mps2[i]; });
  }
  for (int i = 0; i < 2; ++i) {
    add(std::string("wo_lp_f") + xyz[i] + "_mps2",
        [i](const FrameOutput& f) { return f.washout.f_lp_b_mps2[i]; });
  }
  for (int i = 0; i < 3; ++i) {
    add(std::string("wo_hp_") + pqr[i] + "_dps",
        [i](const FrameOutput& f) { return to_deg(f.washout.omega_hp_radps[i]); });
  }
  const char* rpy[3] = {"roll", "pitch", "yaw"};
  for (int i = 0; i < 3; ++i) {
    add(std::string("wo_rot_") + rpy[i] + "_deg",
        [i](const FrameOutput& f) { return to_deg(f.washout.beta_rot_rad[i]); });
  }
  add("wo_tilt_roll_deg", [](const FrameOutput& f) { return to_deg(f.washout.tilt_rad[0]); });
  add("wo_tilt_pitch_deg", [](const FrameOutput& f) { return to_deg(f.washout.tilt_rad[1]); });
  for (int i = 0; i < 3; ++i) {
    add(std::string("wo_head_") + xyz[i] + "_m",
        [i](const FrameOutput& f) { return f.washout.pose.p_w_m[i]; });
  }
  // The commanded platform: centre displacement from neutral and attitude, after limits.
  for (int i = 0; i < 3; ++i) {
    add(std::string("plat_") + xyz[i] + "_m",
        [i](const FrameOutput& f) { return f.platform_displacement_m[i]; });
  }
  add("plat_roll_deg", [](const FrameOutput& f) { return to_deg(f.command.pose.roll_rad); });
  add("plat_pitch_deg", [](const FrameOutput& f) { return to_deg(f.command.pose.pitch_rad); });
  add("plat_yaw_deg", [](const FrameOutput& f) { return to_deg(f.command.pose.yaw_rad); });
  for (std::size_t i = 0; i < 6; ++i) {
    add("leg" + std::to_string(i + 1) + "_m",
        [i](const FrameOutput& f) { return f.leg_lengths_m[i]; });
  }
  for (std::size_t i = 0; i < 6; ++i) {
    add("servo" + std::to_string(i + 1) + "_deg",
        [i](const FrameOutput& f) { return f.servo_angles_deg[i]; });
  }
  for (std::size_t i = 0; i < 6; ++i) {
    add("target" + std::to_string(i + 1) + "_qus",
        [i](const FrameOutput& f) { return f.maestro_targets[i]; });
  }
  // Controls and indicators.
  add("elevator", [](const FrameOutput& f) { return f.controls.elevator; });
  add("aileron", [](const FrameOutput& f) { return f.controls.aileron; });
  add("rudder", [](const FrameOutput& f) { return f.controls.rudder; });
  add("throttle", [](const FrameOutput& f) { return f.controls.throttle; });
  add("flaps_deg", [](const FrameOutput& f) { return f.controls.flaps_deg; });
  add("brake_left", [](const FrameOutput& f) { return f.controls.brake_left; });
  add("brake_right", [](const FrameOutput& f) { return f.controls.brake_right; });
  add("out_of_range", [](const FrameOutput& f) { return f.command.out_of_range ? 1.0 : 0.0; });
  add("pose_limited", [](const FrameOutput& f) { return f.command.pose_limited ? 1.0 : 0.0; });
  add("rate_limited", [](const FrameOutput& f) { return f.command.rate_limited ? 1.0 : 0.0; });
  add("paused", [](const FrameOutput& f) { return f.paused ? 1.0 : 0.0; });
  add("frozen", [](const FrameOutput& f) { return f.frozen ? 1.0 : 0.0; });
  add("motion_state", [](const FrameOutput& f) { return static_cast<double>(f.motion); });
  add("washout_faults",
      [](const FrameOutput& f) { return static_cast<double>(f.washout.fault_count); });
  return c;
}

const std::vector<Column>& columns() {
  static const std::vector<Column> c = make_columns();
  return c;
}

}  // namespace

const std::vector<std::string>& run_log_columns() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Column& c : columns()) n.push_back(c.name);
    return n;
  }();
  return names;
}

void run_log_row(const FrameOutput& frame, std::vector<double>& row) {
  const auto& c = columns();
  row.resize(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) row[i] = c[i].value(frame);
}

}  // namespace aw::apps
