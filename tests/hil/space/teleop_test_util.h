#pragma once
// Helpers for the teleoperation scenario tests: run a shipped scenario in stepped mode, or a
// copy of it (in a private temp folder, with its relative paths made absolute) with edits.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "hil/catalog/catalog.h"
#include "hil/scenario/run_stepped.h"

namespace moth::hil::teleop_test {

inline const std::string kConfig = std::string(MOTH_SOURCE_DIR) + "/config";

inline std::string shipped(const std::string& name) { return kConfig + "/scenarios/" + name; }

// The shipped scenario with "../" made absolute and `edits` applied, written to a temp file.
inline std::string scenario_copy(const std::string& name, const std::string& out_name,
                                 const std::vector<std::pair<std::string, std::string>>& edits) {
  std::ifstream in(shipped(name));
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  auto replace_all = [&text](const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos;
         at = text.find(from, at + to.size())) {
      text.replace(at, from.size(), to);
    }
  };
  replace_all("../", kConfig + "/");
  for (const auto& [from, to] : edits) replace_all(from, to);
  const auto dir = std::filesystem::temp_directory_path() / "moth-teleop-space-test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / out_name).string();
  std::ofstream(path) << text;
  return path;
}

// Runs a scenario file in stepped mode; rows are kept only when asked (70 s of 60 signals is
// ~90 MB).
inline RunOutcome run_file(const std::string& path, bool keep_rows = false) {
  Scenario scenario = load_scenario(path);
  RunOptions options;
  options.clock = rt::ClockKind::kStepped;
  options.keep_rows = keep_rows;
  return run_scenario(scenario, options);
}

}  // namespace moth::hil::teleop_test
