#include "drivers/rig/rig_layout.h"

#include "drivers/slave_arm/arm_profile.h"

#include <cstdio>
#include <stdexcept>

namespace moth::drivers::rig {
namespace {

std::string hex(std::uint32_t id) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%03X", id);
  return text;
}

can::BudgetFrame frame(std::string name, std::uint32_t id, std::size_t bytes, double per_cycle,
                       const BusSpec& bus) {
  can::BudgetFrame f;
  f.name = std::move(name);
  f.id = id;
  f.data_bytes = bytes;
  f.per_cycle = per_cycle;
  (void)bus;
  return f;
}

void add_node_frames(const RigLayout& rig, const NodeSpec& node, can::BusBudget& bus) {
  const BusSpec& spec = rig.buses[node.bus];
  const double heartbeats_per_cycle =
      rig.heartbeat_period_s > 0.0 ? 1.0 / (rig.heartbeat_period_s * rig.rate_hz) : 0.0;
  const std::uint32_t n = node.node_id;
  switch (node.kind) {
    case NodeKind::kCia402Axis:
      bus.frames.push_back(
          frame(node.device + " RPDO1 (controlword, target position)", 0x200 + n, 6, 1.0, spec));
      bus.frames.push_back(
          frame(node.device + " TPDO1 (statusword, position actual)", 0x180 + n, 6, 1.0, spec));
      bus.frames.push_back(
          frame(node.device + " heartbeat", 0x700 + n, 1, heartbeats_per_cycle, spec));
      return;
    case NodeKind::kFtSensor:
      bus.frames.push_back(
          frame(node.device + " sample, first frame (" + hex(node.sample_ids[0]) + ")",
                node.sample_ids[0], 8, 1.0, spec));
      bus.frames.push_back(
          frame(node.device + " sample, second frame (" + hex(node.sample_ids[1]) + ")",
                node.sample_ids[1], 8, 1.0, spec));
      return;
    case NodeKind::kSlaveArm: {
      // drivers/slave_arm/arm_profile.h: one CAN FD command RPDO and one state TPDO per SYNC,
      // both with bit-rate switch.
      if (spec.timing.data_bps == 0) {
        throw std::invalid_argument(node.device + ": its profile uses CAN FD frames, but bus '" +
                                    spec.name + "' has no data_bitrate_bps (a classical bus)");
      }
      can::BudgetFrame command = frame(node.device + " command RPDO (control, velocity)",
                                       0x200 + n, slave_arm::kCommandBytes, 1.0, spec);
      can::BudgetFrame state = frame(node.device + " state TPDO (status, pose, velocity)",
                                     0x180 + n, slave_arm::kStateBytes, 1.0, spec);
      for (can::BudgetFrame* f : {&command, &state}) {
        f->fd = true;
        f->bit_rate_switch = true;
        bus.frames.push_back(*f);
      }
      return;
    }
  }
}

}  // namespace

std::vector<can::BusBudget> budget_frames(const RigLayout& rig) {
  std::vector<can::BusBudget> buses;
  buses.reserve(rig.buses.size());
  for (const BusSpec& spec : rig.buses) {
    can::BusBudget bus;
    bus.name = spec.name;
    bus.timing = spec.timing;
    bus.frames.push_back(frame("SYNC (counter)", 0x080, 1, 1.0, spec));
    buses.push_back(std::move(bus));
  }
  for (const NodeSpec& node : rig.nodes) {
    if (node.bus >= buses.size()) {
      throw std::invalid_argument(node.device + ": bus index " + std::to_string(node.bus) +
                                  " out of range");
    }
    add_node_frames(rig, node, buses[node.bus]);
  }
  return buses;
}

std::vector<can::BusLoad> bus_loads(const RigLayout& rig, double rate_hz) {
  const double rate = rate_hz > 0.0 ? rate_hz : rig.rate_hz;
  std::vector<can::BusLoad> loads;
  for (const can::BusBudget& bus : budget_frames(rig))
    loads.push_back(can::compute_bus_load(bus, rate));
  return loads;
}

}  // namespace moth::drivers::rig
