#pragma once
// YAML -> models for the space HIL rig: payload, tables, delay-time compensation, and the
// identified table delay file that connects the calibration scenario to the HIL scenarios.
//
// Every reader takes a mapping that holds either `file: <path>` (relative to the file it is
// written in), inline keys, or both: the file is read first, inline keys override it.
//   payload:      {file: ../payloads/payload-4500kg.yaml}
//   payload:      {mass_kg: 300, inertia_kgm2: [4.48, 4.56, 4.57]}   # 3: diagonal, 9: row-major
//   tables:       {file: ../rig/tables.yaml, xy_table: {response: {transport_delay_s: 0.003}}}
//   compensation: {mode: predict, delay_from: ../rig/table-delay.yaml}   # or delay_s: 0.0076
// Errors are recorded with file:line:col and the key path, as every config error.
#include <string>

#include "control/dtc/delay_compensation.h"
#include "control/payload/payload_dynamics.h"
#include "hil/config/reader.h"
#include "plant/rig/table_servo.h"

namespace moth::hil {

// Mass and inertia; validated (positive mass, symmetric positive definite inertia).
control::PayloadModel read_payload(config::Map& map, const config::Document& doc);

// X-Y and HEXA tables: response and limits; validated. Starts from TableServoModel{}'s defaults.
plant::TableServoModel read_tables(config::Map& map, const config::Document& doc);

// mode off | predict; the delays from delay_s / hexa_delay_s or from a table-delay file.
control::DelayCompensationModel read_compensation(config::Map& map, const config::Document& doc);

// The file the calibration writes and compensation.delay_from reads.
struct TableDelayRecord {
  double xy_delay_s{};
  double hexa_delay_s{};
  std::string identified_by;  // the scenario that wrote it
  double xy_fit_percent{};
  double hexa_fit_percent{};
};
TableDelayRecord read_table_delay_file(const std::string& path);  // throws config::ConfigError
void write_table_delay_file(const std::string& path, const TableDelayRecord& record);  // throws

}  // namespace moth::hil
