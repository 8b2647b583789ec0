#include "hil/config/rig_layout_reader.h"

#include <cstdio>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>

namespace moth::hil::config {
namespace {

using drivers::rig::NodeKind;
using drivers::rig::NodeSpec;
using drivers::rig::RigLayout;

struct Reading {
  RigLayout rig;
  drivers::rig::RigDevices devices;
  std::map<std::string, std::size_t> bus_index;
  // Where each node was given, for the cross checks.
  std::vector<Where> node_where;
};

// The bus a device names; an unknown name is an error listing the buses.
std::size_t read_bus(Map& map, Reading& r) {
  const std::string name = map.string("bus");
  if (name.empty()) return 0;
  auto it = r.bus_index.find(name);
  if (it != r.bus_index.end()) return it->second;
  std::string known;
  for (const auto& b : r.rig.buses) known += (known.empty() ? "" : ", ") + b.name;
  map.where("bus").error("expected one of the rig's buses (" + known + "), got '" + name + "'");
  return 0;
}

void read_axes(Map& device, const std::string& device_name, std::size_t count, Reading& r) {
  List axes = device.list("axes");
  if (!axes.present()) return;
  if (axes.size() != count) {
    axes.where().error("expected " + std::to_string(count) + " axes, got " +
                       std::to_string(axes.size()));
  }
  for (std::size_t i = 0; i < axes.size(); ++i) {
    Map a = axes.map_at(i);
    NodeSpec node;
    node.kind = NodeKind::kCia402Axis;
    node.device = device_name + "." + a.string("name");
    node.bus = read_bus(a, r);
    node.node_id = static_cast<std::uint8_t>(a.integer("node_id", 1, 127));
    a.done();
    r.rig.nodes.push_back(node);
    r.node_where.push_back(axes.where_at(i));
  }
}

constexpr double kDeg = std::numbers::pi / 180.0;

void read_xy_parameters(Map& xy, drivers::rig::RigDevices& d) {
  d.xy_counts_per_m = xy.number_or("counts_per_m", d.xy_counts_per_m, Range::positive());
  d.xy_max_following_error_m =
      xy.number_or("max_following_error_m", d.xy_max_following_error_m, Range::positive());
}

void read_hexa_parameters(Map& hexa, drivers::rig::RigDevices& d) {
  d.hexa_counts_per_rad =
      hexa.number_or("counts_per_rad", d.hexa_counts_per_rad, Range::positive());
  d.hexa_max_following_error_rad =
      hexa.number_or("max_following_error_rad", d.hexa_max_following_error_rad, Range::positive());
  d.hexa_max_step_rad = hexa.number_or("max_step_rad", d.hexa_max_step_rad, Range::positive());
  auto g = hexa.map_if("geometry");
  if (!g) return;
  drivers::SymmetricHexaParams& p = d.hexa_geometry_params;
  const std::size_t before = g->error_count();
  p.base_radius_m = g->number_or("base_radius_m", p.base_radius_m, Range::positive());
  p.platform_radius_m = g->number_or("platform_radius_m", p.platform_radius_m, Range::positive());
  p.base_half_spacing_rad = g->number_or("base_half_spacing_deg", p.base_half_spacing_rad / kDeg,
                                         Range::closed(0.0, 60.0)) *
                            kDeg;
  p.platform_half_spacing_rad =
      g->number_or("platform_half_spacing_deg", p.platform_half_spacing_rad / kDeg,
                   Range::closed(0.0, 60.0)) *
      kDeg;
  p.crank_length_m = g->number_or("crank_length_m", p.crank_length_m, Range::positive());
  p.rod_length_m = g->number_or("rod_length_m", p.rod_length_m, Range::positive());
  p.crank_limit_rad =
      g->number_or("crank_limit_rad", p.crank_limit_rad, Range::closed(0.01, std::numbers::pi));
  if (g->error_count() == before) {
    try {
      d.hexa_geometry = drivers::make_symmetric_hexa_geometry(p);
    } catch (const std::invalid_argument& e) {
      g->where().error(std::string("not a working HEXA: ") + e.what());
    }
  }
  g->done();
}

void read_ft_parameters(Map& ft, drivers::rig::RigDevices& d) {
  d.ft_layout.counts_per_N =
      ft.number_or("counts_per_N", d.ft_layout.counts_per_N, Range::positive());
  d.ft_layout.counts_per_Nm =
      ft.number_or("counts_per_Nm", d.ft_layout.counts_per_Nm, Range::positive());
}

void read_arm_parameters(Map& arm, std::uint8_t node_id, drivers::rig::RigDevices& d) {
  drivers::slave_arm::ArmProfile& p = d.arm_profile;
  const std::size_t before = arm.error_count();
  p.bit_rate_switch = arm.boolean_or("bit_rate_switch", p.bit_rate_switch);
  p.linear_velocity_resolution_mps = arm.number_or(
      "linear_velocity_resolution_mps", p.linear_velocity_resolution_mps, Range::positive());
  p.angular_velocity_resolution_radps = arm.number_or(
      "angular_velocity_resolution_radps", p.angular_velocity_resolution_radps, Range::positive());
  p.position_resolution_m =
      arm.number_or("position_resolution_m", p.position_resolution_m, Range::positive());
  p.angle_resolution_rad =
      arm.number_or("angle_resolution_rad", p.angle_resolution_rad, Range::positive());
  if (arm.error_count() == before && node_id != 0) {
    drivers::slave_arm::ArmProfile check = p;
    check.node_id = node_id;
    try {
      drivers::slave_arm::validate(check);
    } catch (const std::invalid_argument& e) {
      arm.where().error(e.what());
    }
  }
}

// Every identifier a node sends or receives in the cycle, for the clash check.
std::vector<std::uint32_t> node_ids_on_bus(const NodeSpec& n) {
  switch (n.kind) {
    case NodeKind::kCia402Axis:
    case NodeKind::kSlaveArm:
      return {0x180u + n.node_id, 0x200u + n.node_id, 0x700u + n.node_id,
              0x080u + n.node_id, 0x580u + n.node_id, 0x600u + n.node_id};
    case NodeKind::kFtSensor:
      return {n.command_id, n.sample_ids[0], n.sample_ids[1]};
  }
  return {};
}

void check_clashes(Reading& r) {
  // (bus, id) -> the node that uses it.
  std::map<std::pair<std::size_t, std::uint32_t>, std::size_t> used;
  for (std::size_t i = 0; i < r.rig.nodes.size(); ++i) {
    const NodeSpec& n = r.rig.nodes[i];
    for (std::uint32_t id : node_ids_on_bus(n)) {
      if (id == 0x080u || id == 0x000u) {
        r.node_where[i].error(n.device + ": identifier 0x080/0x000 is the SYNC/NMT of the bus");
        continue;
      }
      auto [it, fresh] = used.emplace(std::make_pair(n.bus, id), i);
      if (!fresh && it->second != i) {
        // One message per node: the first identifier it shares (two CANopen nodes with one
        // node id share all six, which is one mistake).
        const NodeSpec& other = r.rig.nodes[it->second];
        const bool same_node_id = n.kind != NodeKind::kFtSensor &&
                                  other.kind != NodeKind::kFtSensor && n.node_id == other.node_id;
        char text[16];
        std::snprintf(text, sizeof text, "0x%03X", id);
        r.node_where[i].error(
            same_node_id ? n.device + ": node id " + std::to_string(n.node_id) + " on bus '" +
                               r.rig.buses[n.bus].name + "' is already taken by " + other.device
                         : n.device + " uses identifier " + text + " on bus '" +
                               r.rig.buses[n.bus].name + "', already used by " + other.device);
        break;
      }
    }
  }
}

}  // namespace

bool is_rig_file(Map& root) { return root.has("buses"); }

RigLayout read_rig_layout(Map& root) { return read_rig_file(root).layout; }

RigFile read_rig_file(Map& root) {
  Reading r;
  RigLayout& rig = r.rig;
  rig.name = root.string_or("name", "rig");
  rig.rate_hz = root.number_or("rate_hz", rig.rate_hz, Range::closed(1.0, 20000.0));
  rig.budget_percent =
      root.number_or("budget_percent", rig.budget_percent, Range::closed(1.0, 100.0));
  rig.heartbeat_period_s = root.number_or("heartbeat_period_ms", rig.heartbeat_period_s * 1e3,
                                          Range::closed(1.0, 65535.0)) *
                           1e-3;
  List buses = root.list("buses");
  for (std::size_t i = 0; i < buses.size(); ++i) {
    Map b = buses.map_at(i);
    drivers::rig::BusSpec bus;
    bus.name = b.string("name");
    bus.timing.nominal_bps =
        static_cast<std::uint32_t>(b.integer_or("bitrate_bps", 1'000'000, 10'000, 1'000'000));
    bus.timing.data_bps =
        static_cast<std::uint32_t>(b.integer_or("data_bitrate_bps", 0, 0, 12'000'000));
    if (bus.timing.data_bps != 0 && bus.timing.data_bps < bus.timing.nominal_bps) {
      b.where("data_bitrate_bps")
          .error("expected a data bit rate >= bitrate_bps (" +
                 std::to_string(bus.timing.nominal_bps) + ")");
    }
    if (!bus.name.empty() && !r.bus_index.emplace(bus.name, rig.buses.size()).second) {
      b.where("name").error("bus '" + bus.name + "' is given twice");
    }
    b.done();
    rig.buses.push_back(bus);
  }
  if (buses.present() && buses.size() == 0) buses.where().error("expected at least one bus");

  Map devices = root.map("devices");
  if (auto xy = devices.map_if("xy_table")) {
    read_axes(*xy, "xy_table", 2, r);
    read_xy_parameters(*xy, r.devices);
    xy->done();
  }
  if (auto hexa = devices.map_if("hexa_table")) {
    read_axes(*hexa, "hexa_table", 6, r);
    read_hexa_parameters(*hexa, r.devices);
    hexa->done();
  }
  if (auto ft = devices.map_if("ft_sensor")) {
    NodeSpec node;
    node.kind = NodeKind::kFtSensor;
    node.device = "ft_sensor";
    node.bus = read_bus(*ft, r);
    node.command_id = static_cast<std::uint32_t>(ft->integer("command_id", 1, 0x7FF));
    const std::vector<double> ids = ft->numbers("sample_ids", 2, Range::closed(1, 0x7FF));
    if (ids.size() == 2) {
      node.sample_ids[0] = static_cast<std::uint32_t>(ids[0]);
      node.sample_ids[1] = static_cast<std::uint32_t>(ids[1]);
    }
    read_ft_parameters(*ft, r.devices);
    r.node_where.push_back(ft->where());
    ft->done();
    rig.nodes.push_back(node);
  }
  if (auto arm = devices.map_if("slave_arm")) {
    NodeSpec node;
    node.kind = NodeKind::kSlaveArm;
    node.device = "slave_arm";
    node.bus = read_bus(*arm, r);
    node.node_id = static_cast<std::uint8_t>(arm->integer("node_id", 1, 127));
    read_arm_parameters(*arm, node.node_id, r.devices);
    r.node_where.push_back(arm->where());
    arm->done();
    rig.nodes.push_back(node);
  }
  devices.done();
  if (root.error_count() == 0) check_clashes(r);
  return RigFile{std::move(r.rig), std::move(r.devices)};
}

std::vector<std::string> check_budget(const RigLayout& rig) {
  std::vector<std::string> messages;
  for (const drivers::can::BusLoad& load : drivers::rig::bus_loads(rig)) {
    if (load.load_percent <= rig.budget_percent) continue;
    char text[256];
    std::snprintf(text, sizeof text,
                  "bus '%s': worst-case load %.1f %% at %.0f Hz (%.2f frames per cycle) is over "
                  "the budget of %.0f %% (moth busload shows its frames)",
                  load.name.c_str(), load.load_percent, rig.rate_hz, load.frames_per_cycle,
                  rig.budget_percent);
    messages.emplace_back(text);
  }
  return messages;
}

}  // namespace moth::hil::config
