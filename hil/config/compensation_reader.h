#pragma once
// compensation: delay-time compensation of the table command, control::DelayCompensationModel.
//   compensation: {mode: off}
//   compensation: {mode: predict, delay_from: ../rig/table-delay.yaml}   # the calibration's file
//   compensation: {mode: predict, delay_s: 0.0076, hexa_delay_s: 0.003, prediction_step_s: 0.001}
// Validated where read; a delay_from file that cannot be opened is reported at delay_from.
#include "control/dtc/delay_compensation.h"
#include "hil/config/reader.h"

namespace moth::hil::config {

control::DelayCompensationModel read_compensation(Map& map, const Document& doc);

}  // namespace moth::hil::config
