// moth: the command-line program. Each subcommand lives in its own file (commands.h).
#include <cstdio>

#include "tools/cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{
      "moth: a hardware-in-the-loop real-time executive for massive-object transportation research"};
  app.set_version_flag("--version", "moth " MOTH_VERSION);
  app.require_subcommand(1);
  moth::cli::add_run_command(app);
  moth::cli::add_check_config_command(app);
  moth::cli::add_bench_command(app);
  moth::cli::add_qp_command(app);
  moth::cli::add_robot_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return 0;
}
