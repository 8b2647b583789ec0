#pragma once
// Helpers for the teleoperation scenario tests: run a shipped scenario in stepped mode, or a
// copy of it (space_test::scenario_copy: relative paths made absolute, edits applied).
#include <string>

#include "hil/catalog/catalog.h"
#include "hil/scenario/run_stepped.h"
#include "space_test_util.h"

namespace moth::hil::teleop_test {

using space_test::kConfig;
using space_test::scenario_copy;

inline std::string shipped(const std::string& name) { return kConfig + "/scenarios/" + name; }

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
