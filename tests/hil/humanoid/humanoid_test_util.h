#pragma once
// Helpers for the push/pull scenario tests: run a shipped scenario in stepped mode, optionally
// shortened, and print its metrics (so a failing run shows every figure).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "hil/catalog/catalog.h"
#include "hil/scenario/run_stepped.h"

namespace moth::hil::humanoid_test {

inline std::string shipped(const std::string& name) {
  return std::string(MOTH_SOURCE_DIR) + "/config/scenarios/" + name;
}

inline const std::string kConfig = std::string(MOTH_SOURCE_DIR) + "/config";

// The shipped scenario `name` with "../" made absolute and `edits` applied, written to a private
// temp file `out_name` (unique per test: ctest runs tests in parallel).
inline std::string scenario_copy(const std::string& name, const std::string& out_name,
                                 const std::vector<std::pair<std::string, std::string>>& edits) {
  std::ifstream in(kConfig + "/scenarios/" + name);
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  const auto replace_all = [&text](const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos;
         at = text.find(from, at + to.size())) {
      text.replace(at, from.size(), to);
    }
  };
  replace_all("../", kConfig + "/");
  for (const auto& [from, to] : edits) replace_all(from, to);
  const auto dir = std::filesystem::temp_directory_path() / "moth-humanoid-test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / out_name).string();
  std::ofstream(path) << text;
  return path;
}

inline RunOutcome run_file(const std::string& path, double duration_s = -1.0,
                           rt::ClockKind clock = rt::ClockKind::kStepped) {
  Scenario scenario = load_scenario(path);
  RunOptions options;
  options.clock = clock;
  options.keep_rows = true;
  if (duration_s > 0.0) options.duration_s = duration_s;
  return run_scenario(scenario, options);
}

inline void print_metrics(const char* label, const RunOutcome& run) {
  std::printf("%s: state %d, fault '%s', cycles %llu\n", label, static_cast<int>(run.result.state),
              run.result.fault.c_str(), static_cast<unsigned long long>(run.result.cycles));
  for (const auto& [key, value] : run.metrics.entries()) {
    if (key.rfind("task_", 0) == 0) continue;
    std::printf("  %-34s %.6g\n", key.c_str(), value);
  }
}

}  // namespace moth::hil::humanoid_test
