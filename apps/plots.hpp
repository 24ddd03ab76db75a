// Plots of a run's log.csv through gnuplot, as PNG and SVG: the seven signals of thesis
// 8.5.2 (body specific force, high-pass filtered specific force, simulator position,
// tilt-channel low-pass specific force, body angular rates, high-pass filtered angular
// rates, integrated angles) plus the leg lengths. The gnuplot script is written next to
// the images (plots.gp) so a user can restyle and re-run it.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace aw::apps {

struct PlotPanel {
  std::string title;
  std::string ylabel;
  std::vector<std::string> columns;  // log.csv columns plotted against the x axis
};

// The thesis's seven panels plus leg lengths, by log column name.
std::vector<PlotPanel> motion_panels();

// The horizontal axis of every panel: a log column and its label.
struct PlotAxis {
  std::string column = "t_s";
  std::string label = "t [s]";
  std::string style = "lines";  // gnuplot's "with" clause: lines, linespoints, ...
};

// The gnuplot script that draws `panels` from `csv` into stem.png and stem.svg in `dir`;
// the plotted columns are copied into the script, which thus re-runs on its own. Throws
// when the CSV cannot be read or lacks a column.
std::string gnuplot_script(const std::filesystem::path& csv, const std::filesystem::path& dir,
                           const std::string& stem, const std::vector<PlotPanel>& panels,
                           const PlotAxis& x = {});

// Removes stem.png and stem.svg from dir (plots that do not belong to the log beside them).
void remove_plots(const std::filesystem::path& dir, const std::string& stem);

// Writes the script and runs gnuplot on it. Returns false (with the reason in `error`)
// when gnuplot is missing or fails; the log itself is unaffected. While gnuplot draws,
// `cancelled` is asked every 50 ms: when it says yes (a stop signal during a long log's
// plots), gnuplot is ended, its half-written images are removed and the call returns false.
bool draw_plots(const std::filesystem::path& csv, const std::filesystem::path& dir,
                const std::string& stem, const std::vector<PlotPanel>& panels, std::string& error,
                const PlotAxis& x = {}, const std::function<bool()>& cancelled = {});

}  // namespace aw::apps
