// moth fit FIT.yaml [--out FILE] [--max-evaluations N] [--jobs N] [--evaluate-only]
// Fits the simulated slave rig to published figures (tools/fit/README.md): runs the fit's
// scenarios for each candidate, prints one progress line per evaluation on stderr, then the
// table of every figure (thesis, fitted, today's files) and criterion on stdout, and writes the
// fitted rig file (the fit's `output:`, or --out) with that table in its header.
// --evaluate-only runs today's files once and prints the table without searching or writing.
// Exit status 0 done (every criterion holds on the fitted rig), 1 a criterion is broken on the
// fitted rig (the file is still written), 2 bad input.
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "hil/config/reader.h"
#include "tools/cli/commands.h"
#include "tools/fit/fit_config.h"
#include "tools/fit/rig_fit.h"
#include "tools/fit/rig_parameters.h"

namespace moth::cli {
namespace {

struct FitOptions {
  std::string file;
  std::string out;
  std::size_t max_evaluations = 0;
  int jobs = 0;
  bool evaluate_only = false;
};

void print_table(const std::vector<std::string>& lines) {
  for (const std::string& l : lines) std::printf("%s\n", l.c_str());
  std::fflush(stdout);
}

int run_fit(const FitOptions& options) {
  tools::fit::FitConfig config;
  try {
    config = tools::fit::read_fit_config(options.file);
  } catch (const hil::config::ConfigError& e) {
    for (const std::string& m : e.messages()) std::fprintf(stderr, "%s\n", m.c_str());
    return 2;
  }
  if (options.max_evaluations > 0) config.search.max_evaluations = options.max_evaluations;
  if (!options.out.empty()) config.output = options.out;
  const int jobs = options.jobs > 0
                       ? options.jobs
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  try {
    const tools::fit::RigFit fit(config, jobs);
    if (options.evaluate_only) {
      const tools::fit::Evaluation today = fit.evaluate_today();
      if (!today.failure.empty()) std::fprintf(stderr, "moth fit: %s\n", today.failure.c_str());
      for (std::size_t i = 0; i < config.figures.size(); ++i) {
        std::printf(
            "%s: thesis %.5g, today %.5g (%+.1f %%)\n", config.figures[i].name.c_str(),
            config.figures[i].thesis, today.figure_values[i],
            100.0 * (today.figure_values[i] - config.figures[i].thesis) / config.figures[i].thesis);
      }
      std::printf("residual %.6g\n", today.residual);
      return 0;
    }
    std::fprintf(stderr,
                 "moth fit %s: %zu scenarios per evaluation, %zu free parameters, at most %zu "
                 "evaluations, %d jobs\n",
                 config.name.c_str(), config.scenarios.size(), config.parameters.size(),
                 config.search.max_evaluations, jobs);
    const auto progress = [&](std::size_t k, const tools::fit::Evaluation& e,
                              const tools::fit::Evaluation& best) {
      std::string params;
      for (std::size_t i = 0; i < e.parameters.size(); ++i) {
        char b[64];
        std::snprintf(b, sizeof b, "%s%s=%.5g", i ? " " : "", config.parameters[i].name.c_str(),
                      e.parameters[i]);
        params += b;
      }
      std::fprintf(stderr, "moth fit: evaluation %zu/%zu: %s: residual %.6g (best %.6g)%s%s\n", k,
                   config.search.max_evaluations, params.c_str(), e.residual, best.residual,
                   e.failure.empty() ? "" : " failed: ", e.failure.c_str());
    };
    const tools::fit::FitResult result = fit.run(progress);
    print_table(tools::fit::fit_report_lines(config, result, /*with_today=*/true));
    if (!result.fitted.failure.empty()) {
      std::fprintf(stderr, "moth fit: no evaluation succeeded: %s\n",
                   result.fitted.failure.c_str());
      return 1;
    }
    tools::fit::write_slave_rig_file(
        config.output, fit.fitted_rig(result.fitted.parameters), "slave-rig",
        tools::fit::fit_report_lines(config, result, /*with_today=*/false));
    std::fprintf(stderr, "moth fit: wrote %s\n", config.output.c_str());
    for (bool holds : result.fitted.relation_holds) {
      if (!holds) return 1;
    }
    return 0;
  } catch (const hil::config::ConfigError& e) {
    for (const std::string& m : e.messages()) std::fprintf(stderr, "%s\n", m.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "moth fit: %s\n", e.what());
    return 2;
  }
}

}  // namespace

void add_fit_command(CLI::App& app) {
  auto options = std::make_shared<FitOptions>();
  CLI::App* cmd = app.add_subcommand(
      "fit", "Fit the simulated slave rig to published figures (config/fits/*.yaml)");
  cmd->add_option("fit", options->file, "Fit file (config/fits/NAME.yaml)")->required();
  cmd->add_option("--out", options->out, "Write the fitted rig here instead of the fit's output:");
  cmd->add_option("--max-evaluations", options->max_evaluations,
                  "Evaluation budget (default: the fit file's search.max_evaluations)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--jobs", options->jobs,
                  "Scenarios run at once per evaluation (default: the CPU count); the result "
                  "does not depend on it")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--evaluate-only", options->evaluate_only,
                "Run today's files once and print each figure against the thesis; no search");
  cmd->callback([options] {
    const int status = run_fit(*options);
    if (status != 0) throw CLI::RuntimeError(status);
  });
}

}  // namespace moth::cli
