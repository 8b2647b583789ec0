#include "plant/devices/rig_emulator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "drivers/canopen/cob_id.h"
#include "drivers/hexa/hexa_kinematics.h"
#include "plant/devices/hexa_pose.h"

namespace moth::plant {

namespace can = drivers::can;
namespace canopen = drivers::canopen;

// Defers its node's TPDOs until the physics has stepped for that SYNC.
class RigEmulator::Drive final : public canopen::DeviceApplication {
 public:
  bool synced = false;
  bool on_sync(std::uint8_t /*counter*/, canopen::DeviceNode& /*node*/) override {
    synced = true;
    return false;
  }
};

namespace {

constexpr std::uint32_t kSyncId = 0x080;

void check_bus(std::size_t bus, std::size_t count, const std::string& what) {
  if (bus >= count) {
    throw std::invalid_argument("rig emulator: " + what + " on bus " + std::to_string(bus) +
                                ", but the rig has " + std::to_string(count) + " buses");
  }
}

std::int32_t to_counts(const EmulatedAxis& axis, double value) noexcept {
  const double counts = std::round(value * axis.counts_per_unit) + axis.zero_offset_counts;
  if (!(counts > -2147483648.0 && counts < 2147483647.0)) return counts > 0 ? INT32_MAX : INT32_MIN;
  return static_cast<std::int32_t>(counts);
}

double to_value(const EmulatedAxis& axis, std::int32_t counts) noexcept {
  return (static_cast<double>(counts) - axis.zero_offset_counts) / axis.counts_per_unit;
}

}  // namespace

RigEmulator::RigEmulator(const RigEmulatorModel& model, std::span<can::Transport* const> buses,
                         double period_s)
    : model_(model), period_s_(period_s), buses_(buses.begin(), buses.end()) {
  if (buses_.size() != model_.bus_count) {
    throw std::invalid_argument("rig emulator: " + std::to_string(buses_.size()) +
                                " transports for a rig of " + std::to_string(model_.bus_count) +
                                " buses");
  }
  if (model_.tables.xy_response.transport_delay_s != 0.0 ||
      model_.tables.hexa_response.transport_delay_s != 0.0) {
    throw std::invalid_argument(
        "rig emulator: the tables' transport_delay_s must be 0: the CAN frames make the "
        "2-cycle latency (out in cycle k, latched at SYNC k+1, answered in k+2), it must not "
        "count twice");
  }
  drivers::validate(model_.hexa_geometry);
  servo_.configure(model_.tables, period_s_);
  for (int i = 0; i < 8; ++i) {
    const EmulatedAxis& axis = i < 2 ? model_.xy[i] : model_.hexa[i - 2];
    check_bus(axis.bus, buses_.size(), "drive " + std::to_string(i));
    if (!(std::isfinite(axis.counts_per_unit) && axis.counts_per_unit != 0.0)) {
      throw std::invalid_argument("rig emulator: drive " + std::to_string(i) +
                                  ": counts_per_unit must be finite and non-zero");
    }
    canopen::DeviceNodeConfig config;
    config.node_id = axis.node_id;
    config.heartbeat_ms = model_.heartbeat_ms;
    drives_[i] = std::make_unique<Drive>();
    nodes_[i] = std::make_unique<canopen::DeviceNode>(config, *buses_[axis.bus]);
    nodes_[i]->set_application(drives_[i].get());
  }
  if (model_.slave_arm) {
    check_bus(model_.ft_bus, buses_.size(), "the F/T sensor");
    check_bus(model_.arm_bus, buses_.size(), "the slave arm");
    rig_.configure(model_.slave_rig, period_s_);
    // The frame's count is the sensor's quantum: the model's own quantiser steps aside.
    FtSensorModel ft = model_.slave_rig.ft;
    ft.resolution.setZero();
    ft_.configure(model_.ft_layout, ft);
    arm_.configure(model_.arm_profile);
  }
  bus_counter_.assign(buses_.size(), 0);
  bus_dead_.assign(buses_.size(), 0);
}

RigEmulator::~RigEmulator() = default;

void RigEmulator::set_injected_faults(std::span<const InjectedFault> faults) {
  for (const InjectedFault& f : faults) {
    if (targets_drive(f.kind) && (f.drive < 0 || f.drive >= 8)) {
      throw std::invalid_argument("rig emulator: injected " + std::string(to_string(f.kind)) +
                                  ": drive " + std::to_string(f.drive) + " outside 0..7");
    }
    if (f.kind == InjectedFaultKind::kBusOff) check_bus(f.bus, buses_.size(), "injected bus_off");
    if (f.kind == InjectedFaultKind::kFtPairMismatch && !model_.slave_arm) {
      throw std::invalid_argument(
          "rig emulator: injected ft_pair_mismatch, but this rig has no F/T sensor");
    }
    if (!(std::isfinite(f.at_s) && f.at_s >= 0.0)) {
      throw std::invalid_argument("rig emulator: injected " + std::string(to_string(f.kind)) +
                                  ": time must be >= 0 s");
    }
  }
  injected_.assign(faults.begin(), faults.end());
  std::stable_sort(injected_.begin(), injected_.end(),
                   [](const InjectedFault& a, const InjectedFault& b) { return a.at_s < b.at_s; });
  fired_ = 0;
}

void RigEmulator::fire_injections() noexcept {
  const double now_s = static_cast<double>(run_steps_) * period_s_;
  while (fired_ < injected_.size() && injected_[fired_].at_s <= now_s + 1e-9) {
    const InjectedFault& f = injected_[fired_];
    canopen::DeviceNode* node =
        targets_drive(f.kind) ? nodes_[static_cast<std::size_t>(f.drive)].get() : nullptr;
    switch (f.kind) {
      case InjectedFaultKind::kHeartbeatLoss:
        node->stop_heartbeat();
        break;
      case InjectedFaultKind::kEmcy: {
        canopen::EmcyMessage message;
        message.error_code = kInjectedEmcyCode;
        message.error_register = kInjectedEmcyRegister;
        node->raise_emcy(message);
        break;
      }
      case InjectedFaultKind::kMissingTpdo:
        node->suppress_tpdos(true);
        break;
      case InjectedFaultKind::kDriveFault:
        node->raise_drive_fault();
        break;
      case InjectedFaultKind::kFtPairMismatch:
        ft_swapped_ = true;
        break;
      case InjectedFaultKind::kBusOff: {
        const can::CanFrame frame = can::make_bus_off_error_frame();
        (void)buses_[f.bus]->send({&frame, 1});
        // The host's controller is off the bus from now on: no SYNC will come there (a host
        // in lock-step would otherwise wait for this SYNC's answers, and the rig for its SYNC).
        bus_dead_[f.bus] = 1;
        break;
      }
    }
    last_injection_step_ = run_steps_;
    ++fired_;
  }
}

canopen::DeviceNode& RigEmulator::node(int axis) noexcept {
  return *nodes_[static_cast<std::size_t>(axis)];
}

void RigEmulator::power_on(const control::Pose6& home, std::int64_t now_ns) {
  servo_.reset(home);
  hexa_pose_ = hexa_pose_of(model_.hexa_geometry, servo_.hexa_actual());
  drivers::CrankAngles angles;
  const drivers::HexaStatus ik =
      drivers::inverse_kinematics(model_.hexa_geometry, hexa_pose_, angles);
  if (!ik.ok()) {
    rt::FaultText text;
    drivers::describe(ik, text);
    throw std::invalid_argument(std::string("rig emulator: the HEXA cannot reach its home: ") +
                                text.text);
  }
  held_[0] = servo_.xy_actual_m()(0);
  held_[1] = servo_.xy_actual_m()(1);
  for (int i = 0; i < 6; ++i) held_[2 + i] = angles(i);
  if (model_.slave_arm) {
    rig_.reset(home);
    ft_.reset();
    arm_.reset();
    true_wrench_W_ = rig_.true_wrench_W();
  }
  report_actual();
  for (auto& node : nodes_) node->power_on(now_ns);
  bus_counter_.assign(buses_.size(), 0);
  bus_dead_.assign(buses_.size(), 0);
  newest_counter_ = 0;
  stepped_once_ = false;
  steps_ = 0;
  run_started_ = false;
  run_steps_ = 0;
  fired_ = 0;
  ft_swapped_ = false;
  fault_.clear();
}

void RigEmulator::reposition(const control::Pose6& pose) noexcept {
  servo_.reset(pose);
  hexa_pose_ = hexa_pose_of(model_.hexa_geometry, servo_.hexa_actual());
  drivers::CrankAngles angles;
  if (!drivers::inverse_kinematics(model_.hexa_geometry, hexa_pose_, angles).ok()) {
    fault_.set("HEXA cannot be placed at the first command: out of reach");
    return;
  }
  held_[0] = servo_.xy_actual_m()(0);
  held_[1] = servo_.xy_actual_m()(1);
  for (int i = 0; i < 6; ++i) held_[2 + i] = angles(i);
  if (model_.slave_arm) {
    rig_.reset(pose);
    true_wrench_W_ = rig_.true_wrench_W();
  }
  report_actual();
  for (auto& node : nodes_) node->send_tpdos();
}

void RigEmulator::service(std::int64_t now_ns) noexcept {
  std::array<can::CanFrame, 32> frames{};
  for (std::size_t b = 0; b < buses_.size(); ++b) {
    for (;;) {
      const can::IoResult got = buses_[b]->receive(frames);
      for (std::size_t i = 0; i < got.count; ++i) on_frame(b, frames[i], now_ns);
      if (got.count < frames.size()) break;
    }
  }
  // After everything queued was read: a bus still two or more counters behind the newest SYNC
  // has lost its SYNC (bus-off, cable, the host stopped sending there): step without it.
  if (run_started_ && stepped_once_) {
    bool dead = false;
    for (std::size_t b = 0; b < bus_counter_.size(); ++b) {
      const int behind = (newest_counter_ - bus_counter_[b] + canopen::kSyncCounterOverflow) %
                         canopen::kSyncCounterOverflow;
      if (bus_dead_[b] == 0 && behind >= 2) {
        bus_dead_[b] = 1;
        dead = true;
      }
    }
    if (dead) step_if_synced(newest_counter_);
  }
  for (auto& node : nodes_) node->poll(now_ns);
}

void RigEmulator::on_frame(std::size_t bus, const can::CanFrame& frame,
                           std::int64_t now_ns) noexcept {
  for (int i = 0; i < 8; ++i) {
    const EmulatedAxis& axis = i < 2 ? model_.xy[i] : model_.hexa[i - 2];
    if (axis.bus == bus) nodes_[i]->on_frame(frame, now_ns);
  }
  const bool sync = !frame.extended && !frame.error && frame.id == kSyncId && frame.len >= 1;
  if (model_.slave_arm) {
    if (bus == model_.ft_bus) {
      if (sync) {
        ft_.latch();
      } else {
        (void)ft_.on_frame(frame);
      }
    }
    if (bus == model_.arm_bus) {
      if (sync) {
        arm_.latch(frame.data[0]);
      } else {
        (void)arm_.on_frame(frame);
      }
    }
  }
  if (!sync) return;
  const std::uint8_t counter = frame.data[0];
  bus_counter_[bus] = counter;
  newest_counter_ = counter;
  if (bus_dead_[bus] != 0) {
    bus_dead_[bus] = 0;  // SYNC again: the bus is back
    if (stepped_once_ && stepped_counter_ == counter) {
      // The physics stepped for this SYNC without the bus: its drives answer now.
      for (int i = 0; i < 8; ++i) {
        const EmulatedAxis& axis = i < 2 ? model_.xy[i] : model_.hexa[i - 2];
        if (axis.bus == bus && drives_[i]->synced) {
          drives_[i]->synced = false;
          nodes_[i]->send_tpdos();
        }
      }
    }
  }
  step_if_synced(counter);
}

void RigEmulator::step_if_synced(std::uint8_t counter) noexcept {
  for (std::size_t b = 0; b < bus_counter_.size(); ++b) {
    if (bus_dead_[b] == 0 && bus_counter_[b] != counter) return;
  }
  if (stepped_once_ && stepped_counter_ == counter) return;
  stepped_once_ = true;
  stepped_counter_ = counter;
  step(counter);
}

void RigEmulator::step(std::uint8_t /*counter*/) noexcept {
  if (!run_started_) {
    run_started_ = std::all_of(nodes_.begin(), nodes_.end(),
                               [](const auto& n) { return n->drive().operation_enabled(); });
  }
  if (run_started_) {
    fire_injections();
    ++run_steps_;
  }
  if (fault_.empty()) {
    // The drives' latched targets; a drive not in Operation enabled holds where it is.
    for (int i = 0; i < 8; ++i) {
      const EmulatedAxis& axis = i < 2 ? model_.xy[i] : model_.hexa[i - 2];
      if (nodes_[i]->drive().operation_enabled()) {
        held_[i] = to_value(axis, nodes_[i]->target_position());
      }
    }
    drivers::CrankAngles angles;
    for (int i = 0; i < 6; ++i) angles(i) = held_[2 + i];
    const drivers::FkResult fk =
        drivers::forward_kinematics(model_.hexa_geometry, angles, hexa_pose_);
    if (!fk.status.ok()) {
      rt::FaultText text;
      drivers::describe(fk.status, text);
      fault_.set("HEXA crank targets have no platform pose: %s", text.text);
    } else {
      // The servo model's HEXA has no x-y of its own (TableServo): the X-Y table carries it.
      const control::Pose6 offset = hexa_offset_of(model_.hexa_geometry, hexa_pose_);
      control::Pose6 command;
      command << held_[0], held_[1], offset.tail<4>();
      if (servo_.step(command) != rt::Status::kOk) {
        fault_.set("tables: %s", servo_.fault_reason());
      }
    }
    if (model_.slave_arm && fault_.empty()) {
      // An F/T overload makes SlaveRig::step return kFault with the arm stepped: this device
      // reports the overload bits, the host turns them into its fault.
      control::Twist6 command = arm_.velocity_command_W();
      if (bus_dead_[model_.arm_bus] != 0) command.setZero();  // the arm's command watchdog
      (void)rig_.step(command, servo_.actual_pose(), servo_.actual_velocity());
      true_wrench_W_ = rig_.true_wrench_W();
      ft_.measure(wrench_in_sensor_frame(true_wrench_W_, servo_.actual_pose()));
    }
    report_actual();
    ++steps_;
  }
  // Every device answers this SYNC.
  for (int i = 0; i < 8; ++i) {
    if (drives_[i]->synced) {
      drives_[i]->synced = false;
      nodes_[i]->send_tpdos();
    }
  }
  if (model_.slave_arm) {
    can::CanFrame sample[2];
    if (ft_.emit(sample[0], sample[1])) {
      if (ft_swapped_) std::swap(sample[0], sample[1]);
      (void)buses_[model_.ft_bus]->send(sample);
    }
    can::CanFrame state;
    arm_.emit(rig_.arm(), state);
    (void)buses_[model_.arm_bus]->send({&state, 1});
  }
}

void RigEmulator::report_actual() noexcept {
  for (int i = 0; i < 2; ++i) {
    nodes_[i]->set_position_actual(to_counts(model_.xy[i], servo_.xy_actual_m()(i)));
  }
  const drivers::HexaPose actual = hexa_pose_of(model_.hexa_geometry, servo_.hexa_actual());
  drivers::CrankAngles angles;
  const drivers::HexaStatus ik = drivers::inverse_kinematics(model_.hexa_geometry, actual, angles);
  if (!ik.ok()) {
    if (fault_.empty()) {
      rt::FaultText text;
      drivers::describe(ik, text);
      fault_.set("HEXA actual pose out of reach: %s", text.text);
    }
    return;
  }
  for (int i = 0; i < 6; ++i) {
    nodes_[2 + i]->set_position_actual(to_counts(model_.hexa[i], angles(i)));
  }
}

}  // namespace moth::plant
