#pragma once
// summary.json: what a run did, for people and for scripts (keys are a contract).
#include <string>

#include "hil/scenario/runner.h"

namespace moth::hil {

void write_summary_json(const std::string& path, const Scenario& scenario,
                        const rt::ExecutiveConfig& config, const RunOutcome& outcome);

// JSON text of the same (for tests and for printing).
std::string summary_json(const Scenario& scenario, const rt::ExecutiveConfig& config,
                         const RunOutcome& outcome);

}  // namespace moth::hil
