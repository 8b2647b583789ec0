#pragma once
// YAML -> models for the teleoperation scenarios (kind space_hil): the gains of Table 2.2, the
// communication delay, the scripted operator, the slave side of the rig and what to measure.
//
// Like the readers of space_config.h, a mapping may hold `file: <path>` (relative to the file
// it is written in), inline keys, or both: the file first, inline keys override it.
//   teleop:
//     file: ../teleop/thesis-table-2.2.yaml     # G, K_s, K_c (= Table 2.2's K_v), D, K_t, D_t
//     force_feedback: true                      # false: §2.4.2 "without force feedback"
//     delay_s: 5.0                              # earth <-> orbit, each way; whole periods
//   operator:                                   # piecewise-linear f_m(t); [t, f_x] or
//     master_force_N: [[0, 0], [1, 0], [1, 1.4]]  # [t, fx, fy, fz, tx, ty, tz]
//   slave_rig: {file: ../rig/slave-rig.yaml}     # arm lag and limits, grip K_ft/D_ft, F/T sensor
//   metrics: {momentum_window_s: [1, 40]}       # optional: the §2.4.1 impulse/momentum check
#include <string>

#include "control/teleop/operator_script.h"
#include "control/teleop/slave_arm_law.h"
#include "control/teleop/virtual_arm.h"
#include "control/teleop/virtual_contact.h"
#include "hil/config/reader.h"
#include "plant/rig/slave_rig.h"

namespace moth::hil {

struct TeleopConfig {
  control::SlaveArmLawModel slave_law;
  control::VirtualArmModel virtual_arm;
  control::VirtualContactModel contact;
  double delay_s{};  // one way; the same up and down
};

// Gains (all six-vectors, diagonal) and the delay; validated.
TeleopConfig read_teleop(config::Map& map, const config::Document& doc);

// The breakpoints of f_m(t); validated (non-decreasing times).
control::OperatorScriptModel read_operator(config::Map& map);

// Slave arm, grip coupling and F/T sensor; starts from SlaveRigModel{}'s defaults; validated.
plant::SlaveRigModel read_slave_rig(config::Map& map, const config::Document& doc);

struct TeleopMetricsConfig {
  bool momentum_check{};    // report momentum_required_Ns, impulse_measured_Ns, settle_time_s
  double window_start_s{};  // the step of v_s,r
  double window_end_s{};
  double settle_band{0.02};  // settled: |v_s - v_s,r| within this fraction of the step
};
TeleopMetricsConfig read_teleop_metrics(config::Map& map);

}  // namespace moth::hil
