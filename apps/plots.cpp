#include "apps/plots.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace aw::apps {

std::vector<PlotPanel> motion_panels() {
  return {
      {"Specific force at the pilot's head (body axes)",
       "m/s^2",
       {"fx_head_mps2", "fy_head_mps2", "fz_head_mps2"}},
      {"High-pass filtered specific force (platform inertial frame)",
       "m/s^2",
       {"wo_hp_fx_mps2", "wo_hp_fy_mps2", "wo_hp_fz_mps2"}},
      {"Simulator position", "m", {"plat_x_m", "plat_y_m", "plat_z_m"}},
      {"Low-pass specific force, tilt channel", "m/s^2", {"wo_lp_fx_mps2", "wo_lp_fy_mps2"}},
      {"Body angular rates", "deg/s", {"p_dps", "q_dps", "r_dps"}},
      {"High-pass filtered angular rates", "deg/s", {"wo_hp_p_dps", "wo_hp_q_dps", "wo_hp_r_dps"}},
      {"Platform angles (tilt + integrated rates)",
       "deg",
       {"plat_roll_deg", "plat_pitch_deg", "plat_yaw_deg"}},
      {"Leg lengths", "m", {"leg1_m", "leg2_m", "leg3_m", "leg4_m", "leg5_m", "leg6_m"}},
  };
}

namespace {

// The columns the panels need, read from the CSV into a gnuplot datablock: gnuplot then
// parses a few columns once instead of every column of the log for every curve, which
// for an 80-column log was nearly all of the drawing time.
struct Datablock {
  std::string text;                                        // "$log << EOD ... EOD"
  std::vector<std::pair<std::string, std::size_t>> index;  // column name -> 1-based position
  std::size_t at(const std::string& name) const {
    for (const auto& [n, i] : index) {
      if (n == name) return i;
    }
    return 0;
  }
};

// A path as a gnuplot string: single quotes, in which only a doubled quote is special.
// A line break would end the command it stands in, so such a path is refused.
std::string gnuplot_string(const std::filesystem::path& path) {
  const std::string text = path.string();
  if (text.find_first_of("\n\r") != std::string::npos) {
    throw std::runtime_error("cannot plot into a path with a line break: " + text);
  }
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("''") : std::string(1, c);
  return quoted + "'";
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t from = 0;
  for (;;) {
    const std::size_t comma = line.find(',', from);
    fields.push_back(
        line.substr(from, comma == std::string::npos ? std::string::npos : comma - from));
    if (comma == std::string::npos) return fields;
    from = comma + 1;
  }
}

Datablock read_datablock(const std::filesystem::path& csv, const std::vector<PlotPanel>& panels,
                         const PlotAxis& x) {
  std::ifstream in(csv);
  std::string line;
  if (!in || !std::getline(in, line)) throw std::runtime_error("cannot read " + csv.string());
  const std::vector<std::string> header = split_csv_line(line);
  Datablock b;
  std::vector<std::size_t> source;  // positions in the CSV, in datablock order
  const auto want = [&](const std::string& name) {
    if (b.at(name) != 0) return;
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error(csv.string() + ": no column '" + name + "'");
    source.push_back(static_cast<std::size_t>(it - header.begin()));
    b.index.emplace_back(name, source.size());
  };
  want(x.column);
  for (const PlotPanel& p : panels) {
    for (const std::string& c : p.columns) want(c);
  }
  auto out = std::back_inserter(b.text);
  fmt::format_to(out, "$log << EOD\n");
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = split_csv_line(line);
    for (std::size_t i = 0; i < source.size(); ++i) {
      const std::string& v = source[i] < fields.size() ? fields[source[i]] : std::string("NaN");
      fmt::format_to(out, "{}{}", i == 0 ? "" : " ", v.empty() ? "NaN" : v);
    }
    fmt::format_to(out, "\n");
  }
  fmt::format_to(out, "EOD\n");
  return b;
}

}  // namespace

std::string gnuplot_script(const std::filesystem::path& csv, const std::filesystem::path& dir,
                           const std::string& stem, const std::vector<PlotPanel>& panels,
                           const PlotAxis& x) {
  const Datablock data = read_datablock(csv, panels, x);
  const std::size_t rows = (panels.size() + 1) / 2;
  const std::size_t columns = panels.size() > 1 ? 2 : 1;
  std::string s;
  auto out = std::back_inserter(s);
  fmt::format_to(out,
                 "# Drawn by aeroworks from {0} (the columns it plots are in $log below);\n"
                 "# re-run with: gnuplot {1}\n"
                 "set key top right font ',8' noautotitle\n"
                 "set grid\n"
                 "set xlabel '{2}'\n",
                 gnuplot_string(csv), gnuplot_string(dir / (stem + ".gp")), x.label);
  s += data.text;
  std::string body;
  auto b = std::back_inserter(body);
  for (const PlotPanel& p : panels) {
    fmt::format_to(b, "set title \"{}\"\nset ylabel '{}'\nplot ", p.title, p.ylabel);
    for (std::size_t i = 0; i < p.columns.size(); ++i) {
      fmt::format_to(b, "$log using {}:{} with {} lw 1.5 title '{}'{}", data.at(x.column),
                     data.at(p.columns[i]), x.style, p.columns[i],
                     i + 1 < p.columns.size() ? ", \\\n     " : "\n");
    }
  }
  for (const char* terminal :
       {"pngcairo noenhanced size 1600,{} font ',9'", "svg noenhanced size 1600,{} font ',9'"}) {
    const bool png = terminal[0] == 'p';
    fmt::format_to(out, "set terminal {}\nset output {}\n",
                   fmt::format(fmt::runtime(terminal), 360 * rows),
                   gnuplot_string(dir / (stem + (png ? ".png" : ".svg"))));
    fmt::format_to(out, "set multiplot layout {},{}\n{}unset multiplot\n", rows, columns, body);
  }
  return s;
}

void remove_plots(const std::filesystem::path& dir, const std::string& stem) {
  std::error_code ignored;
  std::filesystem::remove(dir / (stem + ".png"), ignored);
  std::filesystem::remove(dir / (stem + ".svg"), ignored);
}

bool draw_plots(const std::filesystem::path& csv, const std::filesystem::path& dir,
                const std::string& stem, const std::vector<PlotPanel>& panels, std::string& error,
                const PlotAxis& x, const std::function<bool()>& cancelled) {
  // An older run's images would stand beside this log as its plots whatever happens here:
  // only a gnuplot that ends well leaves any.
  remove_plots(dir, stem);
  const std::filesystem::path script = dir / (stem + ".gp");
  {
    std::ofstream f(script);
    if (!f) {
      error = "cannot write " + script.string();
      return false;
    }
    try {
      f << gnuplot_script(csv, dir, stem, panels, x);
    } catch (const std::exception& e) {
      error = e.what();
      return false;
    }
  }
  if (cancelled && cancelled()) {
    error = "stopped by a signal before drawing; the script is " + script.string();
    return false;
  }
  // gnuplot is started directly, with no shell: the paths are arguments, never a command.
  const std::string log = (dir / (stem + ".gnuplot.log")).string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::string program = "gnuplot", script_arg = script.string();
  char* argv[] = {program.data(), script_arg.data(), nullptr};
  // In a process group of its own: a terminal's Ctrl-C or hang-up reaches this program,
  // which ends the drawing itself (cancelled), not gnuplot half-way through an image. Its
  // signals at their defaults, whatever this program ignores (SIGPIPE, SIGXFSZ: a file
  // size limit then ends gnuplot rather than leaving it a short image to finish).
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF);
  posix_spawnattr_setpgroup(&attributes, 0);
  sigset_t defaults;
  sigemptyset(&defaults);
  for (const int s : {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGXFSZ}) sigaddset(&defaults, s);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  pid_t pid = -1;
  const int spawned = posix_spawnp(&pid, "gnuplot", &actions, &attributes, argv, environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    error = spawned == ENOENT ? std::string("gnuplot not found (Debian package gnuplot)")
                              : fmt::format("cannot start gnuplot: {}", std::strerror(spawned));
    return false;
  }
  // Polled rather than a blocking wait: a signal need not reach this thread (a DDS
  // participant's threads may take it), so EINTR cannot be relied on to notice a stop.
  const auto wait_for = [pid](int& status, int flags) {
    pid_t done = -1;
    do {
      done = waitpid(pid, &status, flags);
    } while (done < 0 && errno == EINTR);
    return done;
  };
  int status = 0;
  bool ended = false;  // ended here, for a stop
  for (;;) {
    const pid_t done = wait_for(status, cancelled ? WNOHANG : 0);
    if (done == pid) break;
    if (done < 0) {
      error = fmt::format("gnuplot: {}", std::strerror(errno));
      return false;
    }
    if (cancelled()) {
      // SIGTERM to its group, and SIGKILL if gnuplot has not gone in 2 s.
      kill(-pid, SIGTERM);
      bool reaped = false;
      for (int i = 0; i < 40 && !reaped; ++i) {
        reaped = wait_for(status, WNOHANG) == pid;
        if (!reaped) usleep(50'000);
      }
      if (!reaped) {
        kill(-pid, SIGKILL);
        wait_for(status, 0);
      }
      ended = true;
      break;
    }
    usleep(50'000);
  }
  // Only a gnuplot that finished well leaves images (a stop that came as it finished does
  // not undo them); any other end leaves none half-drawn.
  if (!ended && WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    std::filesystem::remove(dir / (stem + ".gnuplot.log"));
    return true;
  }
  remove_plots(dir, stem);
  if (ended || (cancelled && cancelled())) {
    std::error_code ignored;
    std::filesystem::remove(log, ignored);
    error = "stopped by a signal while drawing; the script is " + script.string();
    return false;
  }
  error = WIFEXITED(status)
              ? fmt::format("gnuplot failed (exit {}); see {}", WEXITSTATUS(status), log)
              : fmt::format("gnuplot ended by signal {}; see {}", WTERMSIG(status), log);
  return false;
}

}  // namespace aw::apps
