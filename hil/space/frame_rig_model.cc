#include "hil/space/frame_rig_model.h"

#include <cmath>
#include <stdexcept>

namespace moth::hil {

namespace rig = drivers::rig;

rig::RigLayout default_space_rig_layout() {
  rig::RigLayout layout;
  layout.name = "space-rig";
  const char* buses[] = {"xy", "hexa-a", "hexa-b", "hexa-c", "slave"};
  for (const char* name : buses) {
    rig::BusSpec bus;
    bus.name = name;
    bus.timing.nominal_bps = 1'000'000;
    layout.buses.push_back(bus);
  }
  layout.buses.back().timing.data_bps = 5'000'000;
  const char* xy[] = {"x", "y"};
  for (int i = 0; i < 2; ++i) {
    rig::NodeSpec node;
    node.device = std::string("xy_table.") + xy[i];
    node.bus = 0;
    node.node_id = static_cast<std::uint8_t>(1 + i);
    layout.nodes.push_back(node);
  }
  for (int i = 0; i < 6; ++i) {
    rig::NodeSpec node;
    node.device = "hexa_table.arm" + std::to_string(i + 1);
    node.bus = static_cast<std::size_t>(1 + i / 2);
    node.node_id = static_cast<std::uint8_t>(1 + i);
    layout.nodes.push_back(node);
  }
  rig::NodeSpec ft;
  ft.device = "ft_sensor";
  ft.kind = rig::NodeKind::kFtSensor;
  ft.bus = 4;
  ft.command_id = 0x064;
  ft.sample_ids[0] = 0x001;
  ft.sample_ids[1] = 0x002;
  layout.nodes.push_back(ft);
  rig::NodeSpec arm;
  arm.device = "slave_arm";
  arm.kind = rig::NodeKind::kSlaveArm;
  arm.bus = 4;
  arm.node_id = 10;
  layout.nodes.push_back(arm);
  return layout;
}

std::vector<const rig::NodeSpec*> nodes_of(const rig::RigLayout& layout,
                                           const std::string& prefix) {
  std::vector<const rig::NodeSpec*> out;
  for (const rig::NodeSpec& node : layout.nodes) {
    if (node.device.rfind(prefix, 0) == 0) out.push_back(&node);
  }
  return out;
}

namespace {

const rig::NodeSpec& the_node(const rig::RigLayout& layout, const std::string& device) {
  const auto nodes = nodes_of(layout, device);
  if (nodes.empty()) {
    throw std::invalid_argument("rig '" + layout.name + "': no device " + device +
                                " in its devices");
  }
  return *nodes.front();
}

std::vector<const rig::NodeSpec*> axes_of(const rig::RigLayout& layout, const std::string& prefix,
                                          std::size_t count) {
  auto nodes = nodes_of(layout, prefix);
  if (nodes.size() != count) {
    throw std::invalid_argument("rig '" + layout.name + "': expected " + std::to_string(count) +
                                " " + prefix.substr(0, prefix.size() - 1) + " axes, got " +
                                std::to_string(nodes.size()));
  }
  return nodes;
}

std::uint32_t period_us(double period_s) {
  return static_cast<std::uint32_t>(std::lround(period_s * 1e6));
}

}  // namespace

drivers::XyTableModel xy_table_model(const FrameRigModel& model, double period_s) {
  const auto nodes = axes_of(model.layout, "xy_table.", 2);
  drivers::XyTableModel xy;
  for (int i = 0; i < 2; ++i) {
    drivers::CspAxisModel& axis = i == 0 ? xy.x : xy.y;
    axis.name = i == 0 ? "x" : "y";
    axis.unit = "m";
    axis.node_id = nodes[static_cast<std::size_t>(i)]->node_id;
    axis.counts_per_unit = model.devices.xy_counts_per_m;
    axis.position_min = model.tables.xy_min_m(i);
    axis.position_max = model.tables.xy_max_m(i);
    axis.max_step_per_cycle = model.tables.xy_max_speed_mps(i) * period_s;
    axis.max_following_error = model.devices.xy_max_following_error_m;
    axis.heartbeat_producer_ms =
        static_cast<std::uint16_t>(std::lround(model.layout.heartbeat_period_s * 1e3));
    axis.heartbeat_timeout_ms = 5u * axis.heartbeat_producer_ms / 2u;
    axis.cycle_period_us = period_us(period_s);
  }
  return xy;
}

drivers::HexaTableModel hexa_table_model(const FrameRigModel& model, double period_s) {
  const auto nodes = axes_of(model.layout, "hexa_table.", 6);
  drivers::CspAxisModel base;
  base.unit = "rad";
  base.counts_per_unit = model.devices.hexa_counts_per_rad;
  base.max_step_per_cycle = model.devices.hexa_max_step_rad;
  base.max_following_error = model.devices.hexa_max_following_error_rad;
  base.heartbeat_producer_ms =
      static_cast<std::uint16_t>(std::lround(model.layout.heartbeat_period_s * 1e3));
  base.heartbeat_timeout_ms = 5u * base.heartbeat_producer_ms / 2u;
  base.cycle_period_us = period_us(period_s);
  drivers::HexaTableModel hexa =
      drivers::make_hexa_table_model(model.devices.hexa_geometry, base, 1);
  for (std::size_t i = 0; i < 6; ++i) hexa.arms[i].node_id = nodes[i]->node_id;
  return hexa;
}

plant::RigEmulatorModel rig_emulator_model(const FrameRigModel& model, bool with_slave_arm) {
  plant::RigEmulatorModel emu;
  emu.bus_count = model.layout.buses.size();
  const auto xy = axes_of(model.layout, "xy_table.", 2);
  const auto hexa = axes_of(model.layout, "hexa_table.", 6);
  for (std::size_t i = 0; i < 2; ++i) {
    emu.xy[i] = {xy[i]->bus, xy[i]->node_id, model.devices.xy_counts_per_m, 0};
  }
  for (std::size_t i = 0; i < 6; ++i) {
    emu.hexa[i] = {hexa[i]->bus, hexa[i]->node_id, model.devices.hexa_counts_per_rad, 0};
  }
  emu.hexa_geometry = model.devices.hexa_geometry;
  emu.tables = model.tables;
  emu.heartbeat_ms = static_cast<std::uint16_t>(std::lround(model.layout.heartbeat_period_s * 1e3));
  emu.slave_arm = with_slave_arm;
  emu.slave_rig = model.slave_rig;
  if (with_slave_arm) {
    const rig::NodeSpec& ft = the_node(model.layout, "ft_sensor");
    const rig::NodeSpec& arm = the_node(model.layout, "slave_arm");
    emu.ft_bus = ft.bus;
    emu.ft_layout = model.devices.ft_layout;
    emu.ft_layout.command_id = ft.command_id;
    emu.ft_layout.sample_ids = {ft.sample_ids[0], ft.sample_ids[1]};
    emu.arm_bus = arm.bus;
    emu.arm_profile = model.devices.arm_profile;
    emu.arm_profile.node_id = arm.node_id;
  }
  return emu;
}

}  // namespace moth::hil
