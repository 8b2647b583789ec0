#include "hil/catalog/catalog.h"
#include "hil/demo/demo_scenario.h"
#include "hil/humanoid/humanoid_scenarios.h"
#include "hil/space/space_scenarios.h"

namespace moth::hil {

const std::vector<ScenarioKind>& scenario_kinds() {
  static const std::vector<ScenarioKind> kinds = {
      {"demo", &build_demo_scenario, "PD-servoed mass tracking a sine; exercises the executive"},
      {"table_calibration", &build_table_calibration_scenario,
       "identifies the tables' response delay (chirp + ARX fit)"},
      {"cor_collision", &build_cor_collision_scenario,
       "payload thrown at an undamped contact through the tables: CoR vs theory"},
      {"space_hil", &build_space_hil_scenario,
       "teleoperated massive-payload HIL (thesis 2.4-2.5): operator, delay line, slave arm, rig"},
      {"push_pull", &build_push_pull_scenario,
       "humanoids pushing/pulling a heavy box in ODE (thesis 3.3, 4.3): QP, QP w/o JT, cone, PD"},
      {"combined", &build_combined_scenario,
       "several scenario files in one executive (e.g. the space HIL chain and two humanoids)"},
  };
  return kinds;
}

}  // namespace moth::hil
