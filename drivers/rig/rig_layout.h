#pragma once
// A rig as CAN sees it: its buses and, on each, the nodes of the devices. This is the part of a
// rig file (config/rig/*.yaml, read by hil/config/rig_layout_reader.h) that says which frames
// go where; `moth busload` and `moth check-config` compute each bus's worst-case load from it,
// and the back-ends open one transport per bus in this order (`--can IF[,IF...]` maps them).
// Configure-time data only.
#include <cstdint>
#include <string>
#include <vector>

#include "drivers/can/bus_load.h"

namespace moth::drivers::rig {

struct BusSpec {
  std::string name;
  can::BitTiming timing;  // data_bps > 0: a CAN FD bus with bit-rate switch
};

enum class NodeKind : std::uint8_t {
  kCia402Axis,  // a drive of the X-Y or HEXA table (CSP, one RPDO and one TPDO per SYNC)
  kFtSensor,    // the F/T sensor (its own two-frame protocol)
  kSlaveArm,    // the slave arm (its CANopen-style profile)
};

struct NodeSpec {
  std::string device;  // "xy_table.x", "hexa_table.arm3", "ft_sensor", "slave_arm"
  NodeKind kind = NodeKind::kCia402Axis;
  std::size_t bus = 0;       // index into RigLayout::buses
  std::uint8_t node_id = 0;  // CANopen node id 1..127 (the F/T sensor: 0, it has none)
  // F/T sensor: the identifiers of its command frame and of its two sample frames.
  std::uint32_t command_id = 0;
  std::uint32_t sample_ids[2]{};
};

struct RigLayout {
  std::string name;
  double rate_hz = 1000.0;          // SYNC rate: the executive's cycle
  double budget_percent = 60.0;     // the most worst-case load a bus may carry
  double heartbeat_period_s = 0.1;  // producer time set on every CANopen node (0x1017)
  std::vector<BusSpec> buses;
  std::vector<NodeSpec> nodes;
};

// Every frame each bus carries per cycle, in bus order: the SYNC (with its counter), each
// node's cyclic frames and its heartbeat (at its average rate). Configure-time traffic (NMT,
// SDO) and event frames (EMCY) are left to the margin above the budget.
[[nodiscard]] std::vector<can::BusBudget> budget_frames(const RigLayout& rig);

// The buses' loads at rig.rate_hz (or rate_hz when > 0).
[[nodiscard]] std::vector<can::BusLoad> bus_loads(const RigLayout& rig, double rate_hz = 0.0);

}  // namespace moth::drivers::rig
