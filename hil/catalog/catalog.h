#pragma once
// Every scenario kind this build knows, and the loader that dispatches on `kind:`.
#include <string>
#include <vector>

#include "hil/scenario/scenario.h"

namespace moth::hil {

// The kinds (registry.cc: one line each).
const std::vector<ScenarioKind>& scenario_kinds();

// Kind `combined` (combined_scenario.cc): the tasks of several scenario files in one executive,
// each part's tasks in its file's order, the parts in the list's order:
//   kind: combined
//   duration_s: 10
//   executive: {...}            # the run's; every part must have the same period
//   parts: [hils2.yaml, push-pull-2robots-qp.yaml]   # relative to this file
// A part's own name, duration and executive keys are read and otherwise ignored; a part cannot be
// combined itself; task names must be unique across the parts (signals and metrics are named
// after them). The parts share nothing but the cycle: each builds its models as it would alone.
void build_combined_scenario(config::Map& root, const config::Document& doc, Scenario& out);

// Loads and validates a scenario file: the common keys, then the kind's builder, then unknown
// keys. Throws config::ConfigError listing every problem (file:line:col: key: expected ...).
Scenario load_scenario(const std::string& path);
// The same from a parsed document: a scenario made in memory (moth fit's variants of a file, with
// the document named after the file so that its relative paths resolve as the file's do).
Scenario load_scenario(config::Document doc);

}  // namespace moth::hil
