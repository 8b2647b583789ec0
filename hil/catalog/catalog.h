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
// The same from a parsed document: a scenario made in memory (moth fit's variants of a file, with
// the document named after the file so that its relative paths resolve as the file's do).
Scenario load_scenario(config::Document doc);

}  // namespace moth::hil
