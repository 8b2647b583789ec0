#pragma once
// The identified table delay file: written by the table-delay calibration (kind
// table_calibration), read by compensation.delay_from.
//   xy_delay_s: 0.00757   hexa_delay_s: 0.0030   identified_by: "..."   xy_fit_percent: 99.9 ...
#include <string>

#include "hil/config/reader.h"

namespace moth::hil::config {

struct TableDelayRecord {
  double xy_delay_s{};
  double hexa_delay_s{};
  std::string identified_by;  // the scenario that wrote it
  double xy_fit_percent{};
  double hexa_fit_percent{};
};

// Reads the root mapping of such a file; errors are recorded (file:line:col).
TableDelayRecord read_table_delay(Map& root);
// Loads and reads a file; throws ConfigError with every problem.
TableDelayRecord read_table_delay_file(const std::string& path);
void write_table_delay_file(const std::string& path, const TableDelayRecord& record);  // throws

}  // namespace moth::hil::config
