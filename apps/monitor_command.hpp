// `aeroworks monitor`: the reference cockpit display, a DDS peer that subscribes to the
// simulator's topics and prints a compact live line a few times a second.
#pragma once

#include <CLI/CLI.hpp>

namespace aw::apps {

// Registers the subcommand; its exit status goes to exit_code (0 once anything was heard,
// 3 when nothing was).
void add_monitor_command(CLI::App& app, int& exit_code);

}  // namespace aw::apps
