// moth check-config FILE...: validates configuration files, printing every problem found as
// file:line:col: key: what was expected, got what. A file may be a scenario or a standalone
// model file (payload, tables, slave rig, teleop gains, table delay, robot URDF); the kind is
// told from its contents or folder (hil/config/model_file.h), and the output says which kind it
// was checked as. Exit status 2 when any file has an error (bad input, as for `moth run`).
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "control/rbd/urdf_loader.h"
#include "hil/catalog/catalog.h"
#include "hil/config/model_file.h"
#include "tools/cli/commands.h"

namespace moth::cli {
namespace {

// Checks one file; prints "FILE: ok (...)" or its errors. Returns the number of errors.
std::size_t check_file(const std::string& file) {
  using hil::config::FileKind;
  FileKind kind = FileKind::kUnknown;
  try {
    kind = hil::config::detect_file_kind(file);
    switch (kind) {
      case FileKind::kScenario: {
        const hil::Scenario scenario = hil::load_scenario(file);
        for (const hil::ScenarioWarning& w : scenario.warnings) {
          std::fprintf(stderr, "%s: warning [%s]: %s\n", file.c_str(), w.key.c_str(),
                       w.message.c_str());
        }
        std::printf("%s: ok (checked as a scenario of kind %s, %zu tasks)\n", file.c_str(),
                    scenario.kind.c_str(), scenario.tasks.size());
        return 0;
      }
      case FileKind::kRobot: {
        const control::rbd::Model model = control::rbd::load_urdf_file(file);
        std::printf("%s: ok (checked as a robot: '%s', %d joints, %.3f kg)\n", file.c_str(),
                    model.name.c_str(), model.njoints, model.mass_kg);
        return 0;
      }
      case FileKind::kUnknown:
        std::fprintf(stderr,
                     "%s: cannot tell what kind of file this is: no 'kind:' key (a scenario) and "
                     "none of the keys of a payload, tables, slave rig, teleop gains or table "
                     "delay file, nor a .urdf robot\n",
                     file.c_str());
        return 1;
      default: {
        const std::vector<std::string> errors = hil::config::check_model_file(file, kind);
        for (const std::string& e : errors) std::fprintf(stderr, "%s\n", e.c_str());
        if (errors.empty()) {
          std::printf("%s: ok (checked as a %s file)\n", file.c_str(),
                      hil::config::kind_name(kind));
        } else {
          std::fprintf(stderr, "%s: %zu error(s) (checked as a %s file)\n", file.c_str(),
                       errors.size(), hil::config::kind_name(kind));
        }
        return errors.size();
      }
    }
  } catch (const hil::config::ConfigError& e) {
    for (const std::string& m : e.messages()) std::fprintf(stderr, "%s\n", m.c_str());
    if (kind != FileKind::kUnknown) {
      std::fprintf(stderr, "%s: %zu error(s) (checked as a %s file)\n", file.c_str(),
                   e.messages().size(), hil::config::kind_name(kind));
    }
    return e.messages().size();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    if (kind != FileKind::kUnknown) {
      std::fprintf(stderr, "%s: 1 error(s) (checked as a %s file)\n", file.c_str(),
                   hil::config::kind_name(kind));
    }
    return 1;
  }
}

}  // namespace

void add_check_config_command(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = app.add_subcommand("check-config",
                                     "Validate scenario and model files (payload, tables, slave "
                                     "rig, teleop, robot); exit 2 on any error");
  cmd->add_option("files", *files, "Scenario or model files (YAML, or URDF for a robot)")
      ->required();
  cmd->callback([files] {
    std::size_t failed = 0;
    for (const auto& file : *files) failed += check_file(file) > 0 ? 1 : 0;
    if (failed > 0) throw CLI::RuntimeError(2);  // bad input, as `moth run` (README)
  });
}

}  // namespace moth::cli
