#pragma once
// Each `moth` subcommand registers itself on the CLI11 app. One file per command family.
#include <CLI/CLI.hpp>

namespace moth::cli {

void add_run_command(CLI::App& app);           // moth run            (run_command.cc)
void add_check_config_command(CLI::App& app);  // moth check-config   (check_config_command.cc)
void add_bench_command(CLI::App& app);         // moth bench rt       (bench_command.cc)
// moth bench cycle|friction|stepping (humanoid_bench_command.cc), on bench's subcommand.
void add_humanoid_bench_commands(CLI::App& bench);
void add_qp_command(CLI::App& app);            // moth qp bench|random|dump|conflicts
void add_qp_dump_command(CLI::App& qp);        // moth qp dump        (qp_dump_command.cc)
void add_qp_conflicts_command(CLI::App& qp);   // moth qp conflicts   (qp_conflicts_command.cc)
void add_robot_command(CLI::App& app);         // moth robot info     (robot_command.cc)
void add_busload_command(CLI::App& app);       // moth busload        (busload_command.cc)
void add_mon_command(CLI::App& app);           // moth mon [echo]     (mon_command.cc)
void add_record_command(CLI::App& app);        // moth record         (record_command.cc)
void add_plot_command(CLI::App& app);          // moth plot           (plot_command.cc)
void add_operator_command(CLI::App& app);      // moth operator       (operator_command.cc)
void add_devsim_command(CLI::App& app);        // moth devsim         (devsim_command.cc)
void add_fit_command(CLI::App& app);           // moth fit            (fit_command.cc)
void add_statics_command(CLI::App& app);       // moth statics        (statics_command.cc)

}  // namespace moth::cli
