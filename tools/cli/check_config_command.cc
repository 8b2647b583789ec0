// moth check-config FILE...: validates configuration files, printing every problem found as
// file:line:col: key: what was expected, got what.
#include <cstdio>
#include <string>
#include <vector>

#include "hil/catalog/catalog.h"
#include "tools/cli/commands.h"

namespace moth::cli {

void add_check_config_command(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = app.add_subcommand("check-config", "Validate configuration files; non-zero exit on any error");
  cmd->add_option("files", *files, "Scenario files (YAML)")->required();
  cmd->callback([files] {
    int failed = 0;
    for (const auto& file : *files) {
      try {
        const hil::Scenario scenario = hil::load_scenario(file);
        std::printf("%s: ok (%s, %zu tasks)\n", file.c_str(), scenario.kind.c_str(), scenario.tasks.size());
      } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        ++failed;
      }
    }
    if (failed > 0) throw CLI::RuntimeError(1);
  });
}

}  // namespace moth::cli
