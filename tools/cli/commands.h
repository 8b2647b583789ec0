#pragma once
// Each `moth` subcommand registers itself on the CLI11 app. One file per command family.
#include <CLI/CLI.hpp>

namespace moth::cli {

void add_run_command(CLI::App& app);           // moth run            (run_command.cc)
void add_check_config_command(CLI::App& app);  // moth check-config   (check_config_command.cc)
void add_bench_command(CLI::App& app);         // moth bench rt       (bench_command.cc)
void add_qp_command(CLI::App& app);            // moth qp bench|random (qp_command.cc)
void add_robot_command(CLI::App& app);         // moth robot info     (robot_command.cc)

}  // namespace moth::cli
