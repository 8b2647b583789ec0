#pragma once
// teleop and operator: the teleoperation laws' gains (thesis Table 2.2), the communication
// delay, and the scripted operator.
//   teleop:
//     file: ../teleop/thesis-table-2.2.yaml     # G, K_s, K_c (= Table 2.2's K_v), D, K_t, D_t
//     force_feedback: true                      # false: §2.4.2 "without force feedback"
//     delay_s: 5.0                              # earth <-> orbit, each way; whole periods
//   operator:                                   # piecewise-linear f_m(t); [t, f_x] or
//     master_force_N: [[0, 0], [1, 0], [1, 1.4]]  # [t, fx, fy, fz, tx, ty, tz]
// The gains file first, inline keys override it. Validated where read: non-negative gains, a
// delay of whole periods of the executive (period_s), non-decreasing operator times.
#include "control/teleop/operator_script.h"
#include "control/teleop/slave_arm_law.h"
#include "control/teleop/virtual_arm.h"
#include "control/teleop/virtual_contact.h"
#include "hil/config/reader.h"

namespace moth::hil::config {

struct TeleopConfig {
  control::SlaveArmLawModel slave_law;
  control::VirtualArmModel virtual_arm;
  control::VirtualContactModel contact;
  double delay_s{};  // one way; the same up and down
};

// Gains (all six-vectors, diagonal) and the delay, checked against the cycle period_s.
TeleopConfig read_teleop(Map& map, const Document& doc, double period_s);

// The breakpoints of f_m(t).
control::OperatorScriptModel read_operator(Map& map);

}  // namespace moth::hil::config
