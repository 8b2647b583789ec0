#pragma once
// The space_hil scenario's own key `metrics` (the models it reads are in hil/config:
// payload_reader.h, tables_reader.h, compensation_reader.h, teleop_reader.h, slave_rig_reader.h).
//   metrics: {momentum_window_s: [1, 40], settle_band: 0.02}   # the §2.4.1 impulse/momentum check
#include "hil/config/reader.h"

namespace moth::hil {

struct TeleopMetricsConfig {
  bool momentum_check{};    // report momentum_required_Ns, impulse_measured_Ns, settle_time_s
  double window_start_s{};  // the step of v_s,r
  double window_end_s{};
  double settle_band{0.02};  // settled: |v_s - v_s,r| within this fraction of the step
};
TeleopMetricsConfig read_teleop_metrics(config::Map& map);

}  // namespace moth::hil
