// aeroworks: the simulator, its tools and its DDS peers behind one command.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <new>

#include "apps/commands.hpp"
#include "apps/signals.hpp"
#include "aw/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "AeroWorks: a 6DOF flight simulator that drives a Stewart motion platform through a "
      "classical washout, and shares its state over DDS."};
  app.set_version_flag("--version", fmt::format("aeroworks {}", aw::version));
  app.require_subcommand(0, 1);
  int exit_code = 0;
  aw::apps::register_run_command(app, exit_code);
  aw::apps::register_trim_command(app, exit_code);
  aw::apps::register_ik_command(app, exit_code);
  aw::apps::register_monitor_command(app, exit_code);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::bad_alloc&) {
    fmt::print(stderr, "aeroworks: error: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "aeroworks: error: {}\n", e.what());
    return 1;
  }
  if (app.get_subcommands().empty()) {
    fmt::print("{}", app.help());
  }
  return aw::apps::end_by_stop_signal(exit_code);
}
