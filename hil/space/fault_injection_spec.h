#pragma once
// Fault injections named the way a user writes them, resolved against a rig layout:
//   KIND@TIME_S[:TARGET]   (moth devsim --inject), or in a scenario
//   rig: {inject: [{kind: KIND, at_s: TIME_S, target: TARGET}]}
// KIND: plant/devices/fault_injection.h. TARGET: for heartbeat_loss, emcy, missing_tpdo and
// drive_fault a drive by its layout device name (xy_table.x, hexa_table.arm3; default the
// layout's first drive, xy_table.x); for bus_off a bus name (default the first bus); none for
// ft_pair_mismatch. Errors throw std::invalid_argument saying what was expected.
#include <string>

#include "drivers/rig/rig_layout.h"
#include "plant/devices/fault_injection.h"

namespace moth::hil {

[[nodiscard]] plant::InjectedFault resolve_injection(const drivers::rig::RigLayout& layout,
                                                     plant::InjectedFaultKind kind, double at_s,
                                                     const std::string& target);
[[nodiscard]] plant::InjectedFault parse_injection(const drivers::rig::RigLayout& layout,
                                                   const std::string& spec);

}  // namespace moth::hil
