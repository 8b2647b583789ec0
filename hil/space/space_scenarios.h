#pragma once
// Builders of the space HIL scenario kinds (thesis ch. 2), registered in
// hil/catalog/registry.cc. One declaration per kind; each helper adds its own lines.
#include "hil/scenario/scenario.h"

namespace moth::hil {

// kind: table_calibration (calibration_scenario.cc). Excites the X-Y table (x) and then the
// HEXA (z) with a chirp, records commanded vs actual, identifies each table's response delay
// and writes it where the HIL scenarios read it (write_delay_to).
void build_table_calibration_scenario(config::Map& root, const config::Document& doc,
                                      Scenario& out);

// kind: cor_collision (cor_scenario.cc). Throws a payload against an undamped spring contact
// through the tables; reports the coefficient of restitution against theory.
void build_cor_collision_scenario(config::Map& root, const config::Document& doc, Scenario& out);

// kind: space_hil (teleop_scenario.cc). The §2.4-2.5 teleoperation experiments: scripted
// operator, virtual arm and payload on earth, the delay line, the slave-arm law on orbit, the
// HIL payload driven by the F/T wrench through the tables, and the rig plant.
void build_space_hil_scenario(config::Map& root, const config::Document& doc, Scenario& out);

}  // namespace moth::hil
