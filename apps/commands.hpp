// The subcommands of `aeroworks`. Each lives in its own file and registers its options and
// a callback on the application; the callback stores the process exit status in exit_code
// (0 success; non-zero as each command documents) and throws only for errors that main()
// reports as "aeroworks: error: ...".
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>

namespace aw::apps {

// A number within [lo, hi]. CLI::Range lets "nan" through, since every comparison with NaN
// is false; this check does not.
inline CLI::Validator finite_range(double lo, double hi) {
  const std::string range =
      "[" + CLI::detail::to_string(lo) + ", " + CLI::detail::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) {
        double v = 0.0;
        if (CLI::detail::lexical_cast(text, v) && v >= lo && v <= hi) return std::string();
        return "Value " + text + " not a number in " + range;
      },
      "NUMBER in " + range);
}

// A file or folder name that must not be empty: an empty argument (an unset variable in a
// script) would otherwise fall back to a default or do nothing, without a word.
inline CLI::Validator non_empty_name(const std::string& what) {
  return CLI::Validator(
      [what](const std::string& name) {
        return name.empty() ? "needs " + what + ", not an empty one" : std::string();
      },
      "NAME");
}

// The folder of --out: made if missing, and tried for writing, before any work is done. A
// file in its place, a folder that cannot be made or one that cannot be written in is a
// usage error of --out (exit status 105), with the system's reason.
void prepare_out_folder(const std::filesystem::path& dir);  // out_folder.cpp

void register_run_command(CLI::App& app, int& exit_code);   // run_command.cpp
void register_trim_command(CLI::App& app, int& exit_code);  // trim_command.cpp
void register_ik_command(CLI::App& app, int& exit_code);    // ik_command.cpp
// aeroworks monitor, the reference cockpit display: exit status 3 when nothing was heard.
void register_monitor_command(CLI::App& app, int& exit_code);  // monitor_command.cpp

}  // namespace aw::apps
