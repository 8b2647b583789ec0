#pragma once
// The identified table delay file: written by the table-delay calibration (kind
// table_calibration), read by compensation.delay_from.
//   xy_delay_s: 0.00757   hexa_delay_s: 0.0030   identified_by: "..."   xy_fit_percent: 99.9 ...
//   rig_backend: "simulated"   rig_hash: "3f0c..."   rig: ["period_s=0.001", ...]
// The last three say which rig the delay belongs to (hil/space/rig_identity.h); a file
// without them predates that record, and every run that reads it is warned.
#include <string>
#include <vector>

#include "hil/config/reader.h"

namespace moth::hil::config {

struct TableDelayRecord {
  double xy_delay_s{};
  double hexa_delay_s{};
  std::string identified_by;  // the scenario that wrote it
  double xy_fit_percent{};
  double hexa_fit_percent{};
  // The rig the delay was identified on; empty in a file written before moth recorded it.
  std::string rig_backend;
  std::string rig_hash;
  std::vector<std::string> rig;  // the rig's identity, one "key=value" per entry
};

// Reads the root mapping of such a file; errors are recorded (file:line:col).
TableDelayRecord read_table_delay(Map& root);
// Loads and reads a file; throws ConfigError with every problem.
TableDelayRecord read_table_delay_file(const std::string& path);
void write_table_delay_file(const std::string& path, const TableDelayRecord& record);  // throws

}  // namespace moth::hil::config
