// moth: the command-line program. Each subcommand lives in its own file (commands.h).
// Exit status: 0 success, 1 a fault (or lost log rows, RT allocations), 2 bad input.
#include <cstdio>

#include "tools/cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{
      "moth: a hardware-in-the-loop real-time executive for massive-object transportation "
      "research"};
  app.set_version_flag("--version", "moth " MOTH_VERSION);
  app.require_subcommand(1);
  moth::cli::add_run_command(app);
  moth::cli::add_check_config_command(app);
  moth::cli::add_bench_command(app);
  moth::cli::add_qp_command(app);
  moth::cli::add_robot_command(app);
  moth::cli::add_busload_command(app);
  moth::cli::add_mon_command(app);
  moth::cli::add_record_command(app);
  moth::cli::add_plot_command(app);
  moth::cli::add_operator_command(app);
  moth::cli::add_devsim_command(app);
  moth::cli::add_fit_command(app);
  moth::cli::add_statics_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a command's own status (1 fault, 2 bad input), already reported
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with status 0; every other parse error (a missing or
    // unknown argument, a value a check rejects) is bad input: status 2, as the README says,
    // not CLI11's own codes (105, 106, ...).
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  return 0;
}
