#pragma once
// compensation: delay-time compensation of the table command, control::DelayCompensationModel.
//   compensation: {mode: off}
//   compensation: {mode: predict, delay_from: ../rig/table-delay.yaml}   # the calibration's file
//   compensation: {mode: predict, delay_s: 0.0076, hexa_delay_s: 0.003, prediction_step_s: 0.001}
// Validated where read; a delay_from file that cannot be opened is reported at delay_from.
#include <string>

#include "control/dtc/delay_compensation.h"
#include "hil/config/reader.h"
#include "hil/config/table_delay_file.h"

namespace moth::hil::config {

// The delay file `delay_from` named, as read (present false without one): the scenario compares
// the rig it records with its own (hil/space/rig_identity.h).
struct DelayFileRead {
  bool present{false};
  std::string path;  // resolved against the scenario's folder
  TableDelayRecord record;
};

control::DelayCompensationModel read_compensation(Map& map, const Document& doc,
                                                  DelayFileRead* delay_file = nullptr);

}  // namespace moth::hil::config
