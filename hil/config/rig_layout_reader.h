#pragma once
// The CAN layout of a rig file (config/rig/*.yaml): its buses and the nodes of its devices.
//   name: space-rig
//   rate_hz: 1000               # SYNC rate, the executive's cycle
//   budget_percent: 60          # worst-case load a bus may carry (moth busload, check-config)
//   heartbeat_period_ms: 100    # producer time moth sets on every CANopen node
//   buses:                      # in this order `--can IF[,IF...]` maps them to interfaces
//     - {name: xy, bitrate_bps: 1000000}
//     - {name: fd, bitrate_bps: 1000000, data_bitrate_bps: 5000000}   # CAN FD with BRS
//   devices:
//     xy_table:   {axes: [{name: x, bus: xy, node_id: 1}, {name: y, bus: xy, node_id: 2}],
//                  counts_per_m: 1e7, max_following_error_m: 0.02}
//     hexa_table: {axes: [6 x {name, bus, node_id}], counts_per_rad: 1335088.4,
//                  max_following_error_rad: 0.2, max_step_rad: 0.02,
//                  geometry: {base_radius_m: 0.25, platform_radius_m: 0.15,
//                             base_half_spacing_deg: 10, platform_half_spacing_deg: 50,
//                             crank_length_m: 0.1, rod_length_m: 0.35, crank_limit_rad: 1.2}}
//     ft_sensor:  {bus: ft, command_id: 0x064, sample_ids: [0x001, 0x002],
//                  counts_per_N: 16, counts_per_Nm: 500}
//     slave_arm:  {bus: arm, node_id: 1, bit_rate_switch: true,
//                  linear_velocity_resolution_mps: 1e-7, angular_velocity_resolution_radps: 1e-6,
//                  position_resolution_m: 1e-8, angle_resolution_rad: 1e-8}
// Every device parameter is optional; drivers/rig/rig_devices.h has the defaults.
// Checked here: bus names unique, every device on a bus that exists, node ids 1..127 and
// unique per bus, no two devices sending the same identifier on one bus, 2 X-Y and 6 HEXA
// axes. The budget is checked by check_budget(), so that `moth busload` can still print a rig
// that is over it.
#include <string>
#include <vector>

#include "drivers/rig/rig_devices.h"
#include "drivers/rig/rig_layout.h"
#include "hil/config/reader.h"

namespace moth::hil::config {

struct RigFile {
  drivers::rig::RigLayout layout;
  drivers::rig::RigDevices devices;
};

RigFile read_rig_file(Map& root);
// The layout alone (the device parameters are still read and checked).
drivers::rig::RigLayout read_rig_layout(Map& root);

// True when a file's root looks like a rig file (it has `buses`).
[[nodiscard]] bool is_rig_file(Map& root);

// One message per bus over rig.budget_percent at rig.rate_hz, naming the bus, its load and
// its frame count; empty when every bus fits.
[[nodiscard]] std::vector<std::string> check_budget(const drivers::rig::RigLayout& rig);

}  // namespace moth::hil::config
