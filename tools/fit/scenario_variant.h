#pragma once
// A scenario file run with another slave rig: the file's own document with its `slave_rig:`
// replaced by the given rig, inline (every key), parsed under the file's name so its other
// paths (payload, tables, delay record) resolve as the file's do. Nothing is written to disk.
#include <string>

#include "hil/scenario/scenario.h"
#include "plant/rig/slave_rig.h"

namespace moth::tools::fit {

// The slave rig the scenario file runs with today (its `slave_rig:` file and inline keys).
// Throws hil::config::ConfigError when the file or its rig cannot be read.
plant::SlaveRigModel scenario_slave_rig(const std::string& scenario_path);

// The scenario of `scenario_path` with `rig` as its slave rig. Throws ConfigError like
// hil::load_scenario.
hil::Scenario load_with_slave_rig(const std::string& scenario_path,
                                  const plant::SlaveRigModel& rig);

}  // namespace moth::tools::fit
