#pragma once
// Builders of the humanoid scenario kinds (thesis ch. 3-4), registered in hil/catalog/registry.cc.
#include "hil/scenario/scenario.h"

namespace moth::hil {

// kind: push_pull (push_pull_scenario.cc). One or two humanoids in the ODE world pushing and/or
// pulling a box, each driven by its own motion generator (QP, QP w/o JT, QP with the friction
// cone, or the PD of eq. 4.17); summary.json carries the thesis' metrics.
void build_push_pull_scenario(config::Map& root, const config::Document& doc, Scenario& out);

}  // namespace moth::hil
