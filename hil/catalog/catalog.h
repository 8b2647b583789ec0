#pragma once
// Every scenario kind this build knows, and the loader that dispatches on `kind:`.
#include <string>
#include <vector>

#include "hil/scenario/scenario.h"

namespace moth::hil {

// The kinds (registry.cc: one line each).
const std::vector<ScenarioKind>& scenario_kinds();

// Loads and validates a scenario file: the common keys, then the kind's builder, then unknown
// keys. Throws config::ConfigError listing every problem (file:line:col: key: expected ...).
Scenario load_scenario(const std::string& path);

}  // namespace moth::hil
