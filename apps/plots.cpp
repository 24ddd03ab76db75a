#include "apps/plots.hpp"

#include <fmt/format.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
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
                 "# re-run with: gnuplot {1}/{2}.gp\n"
                 "set key top right font ',8' noautotitle\n"
                 "set grid\n"
                 "set xlabel '{3}'\n",
                 csv.string(), dir.string(), stem, x.label);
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
    fmt::format_to(out, "set terminal {}\nset output '{}/{}.{}'\n",
                   fmt::format(fmt::runtime(terminal), 360 * rows), dir.string(), stem,
                   png ? "png" : "svg");
    fmt::format_to(out, "set multiplot layout {},{}\n{}unset multiplot\n", rows, columns, body);
  }
  return s;
}

bool draw_plots(const std::filesystem::path& csv, const std::filesystem::path& dir,
                const std::string& stem, const std::vector<PlotPanel>& panels, std::string& error,
                const PlotAxis& x) {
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
  const std::string command =
      "gnuplot '" + script.string() + "' 2>'" + (dir / (stem + ".gnuplot.log")).string() + "'";
  const int rc = std::system(command.c_str());
  if (rc != 0) {
    error = fmt::format("gnuplot failed (exit {}); see {}", WEXITSTATUS(rc),
                        (dir / (stem + ".gnuplot.log")).string());
    return false;
  }
  std::filesystem::remove(dir / (stem + ".gnuplot.log"));
  return true;
}

}  // namespace aw::apps
