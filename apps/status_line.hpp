// The terminal's view of a run: one status line rewritten in place with the indicators of
// the thesis's control application (8.5.5) — COM (platform link), OUT OF RANGE (held 3 s
// after a limit was reached) and PAUSE — or, in --fast mode, a progress bar.
#pragma once

#include <string>

namespace aw::apps {

// The link to the Maestro: stalled is connected with its output full (the device takes
// nothing: frames are dropped).
enum class ComState { connected, stalled, disconnected, reconnecting, off };

struct StatusView {
  double t_s = 0.0;
  // Whether the built-in aircraft flies; with an outside simulator's motion (--source
  // dds-motion) the line names that source instead of the idle aircraft's state.
  bool aircraft_flies = true;
  double alt_m = 0.0;
  double airspeed_mps = 0.0;
  double roll_deg = 0.0;
  double pitch_deg = 0.0;
  double heading_deg = 0.0;
  double plat_x_m = 0.0, plat_y_m = 0.0, plat_z_m = 0.0;
  double plat_roll_deg = 0.0, plat_pitch_deg = 0.0, plat_yaw_deg = 0.0;
  ComState com = ComState::off;
  bool out_of_range = false;
  bool paused = false;
  bool parking = false;  // the platform on its way to the park pose: shown instead of PAUSE
  bool parked = false;   // the platform at rest in its park pose: shown instead of PAUSE
  std::string fault;     // empty when none
};

// One line, without a newline. With colour, indicators use the thesis's colours (COM green
// or red, OUT OF RANGE red, PAUSE yellow) as ANSI escapes.
std::string format_status(const StatusView& v, bool colour);

// "[#########.........]  45% 27.0/60.0 s" for --fast runs.
std::string format_progress(double t_s, double duration_s, int width = 30);

}  // namespace aw::apps
