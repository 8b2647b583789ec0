#pragma once
// The whole space HIL rig emulated behind its CAN frames: eight CiA 402 CSP drives (X-Y x, y;
// the HEXA's six cranks) on drivers/canopen's DeviceNode, the F/T sensor and the slave arm, all
// on the buses of a rig layout, in front of plant/rig's models unchanged: TableServo (the X-Y +
// HEXA servo) and SlaveRig (arm, grip, F/T sensor).
//
// SYNC-driven (plant/devices/README.md, "The rig emulator"): service() reads every bus in frame
// order; a SYNC latches what came before it on that bus (RPDOs, the arm's command, the F/T
// commands). When the same SYNC counter has been seen on every bus, the physics advances one
// period, once:
//   X-Y targets (counts -> m) and the HEXA's six crank targets (forward kinematics -> platform
//   pose) are TableServo's command; TableServo's actual pose goes back as counts (X-Y) and as
//   crank angles (inverse kinematics of the actual HEXA pose);
//   SlaveRig steps with the arm's latched velocity command and the grip where the tables now
//   hold it; the F/T device measures SlaveRig's true wrench in the sensor frame;
// then every device answers that SYNC (TPDOs, the F/T sample, the arm's state).
// A drive that is not in Operation enabled holds its position (its target is ignored).
//
// The frame path makes the tables' transport delay (out in cycle k, latched at SYNC k+1,
// answered in k+2), so the servo model must carry none: configure() refuses a
// transport_delay_s other than 0. Allocation-free after construction; time is passed in.
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "control/math/vector6.h"
#include "drivers/can/transport.h"
#include "drivers/canopen/device_node.h"
#include "drivers/ft/ft_layout.h"
#include "drivers/hexa/hexa_geometry.h"
#include "drivers/slave_arm/arm_profile.h"
#include "plant/devices/fault_injection.h"
#include "plant/devices/ft_sensor_device.h"
#include "plant/devices/slave_arm_device.h"
#include "plant/rig/slave_rig.h"
#include "plant/rig/table_servo.h"
#include "rt/core/status.h"

namespace moth::plant {

// One emulated drive: where it sits and how its counts map to its unit (m or rad).
struct EmulatedAxis {
  std::size_t bus = 0;
  std::uint8_t node_id = 1;
  double counts_per_unit = 1e7;
  std::int32_t zero_offset_counts = 0;
};

struct RigEmulatorModel {
  std::size_t bus_count = 1;
  std::array<EmulatedAxis, 2> xy{};    // x, y (m)
  std::array<EmulatedAxis, 6> hexa{};  // cranks 1..6 (rad)
  drivers::HexaGeometry hexa_geometry;
  TableServoModel tables;  // transport delays 0: the frames make the latency
  std::uint16_t heartbeat_ms = 100;
  bool slave_arm = false;  // the F/T sensor and the arm are on the buses
  SlaveRigModel slave_rig;
  std::size_t ft_bus = 0;
  drivers::ft::FtLayout ft_layout;
  std::size_t arm_bus = 0;
  drivers::slave_arm::ArmProfile arm_profile;
};

class RigEmulator {
 public:
  // One transport per bus (the emulator's side), in the model's bus order; they outlive it.
  // Throws std::invalid_argument on a bad model (naming the field).
  RigEmulator(const RigEmulatorModel& model, std::span<drivers::can::Transport* const> buses,
              double period_s);
  ~RigEmulator();
  RigEmulator(const RigEmulator&) = delete;
  RigEmulator& operator=(const RigEmulator&) = delete;

  // Power on at rest at `home` (rig frame, [x y z roll pitch yaw]): the drives report it, the
  // nodes send their boot-up. Throws when the HEXA cannot reach `home`.
  void power_on(const control::Pose6& home, std::int64_t now_ns);
  // Simulation only, before the run's first cycle: the rig at rest at `pose` at once (a real
  // rig would have to move there), every drive's TPDO sent again with its new position.
  void reposition(const control::Pose6& pose) noexcept;
  // Everything received on every bus, in frame order, then the heartbeats.
  void service(std::int64_t now_ns) noexcept;

  [[nodiscard]] const TableServo& tables() const noexcept { return servo_; }
  [[nodiscard]] const SlaveRig& slave_rig() const noexcept { return rig_; }
  // The wrench the F/T sensor carries (world frame, before its errors) after the last step.
  [[nodiscard]] const control::Wrench6& true_wrench_W() const noexcept { return true_wrench_W_; }
  [[nodiscard]] std::uint64_t steps() const noexcept { return steps_; }
  // The physics' first fault (a servo limit, the HEXA out of reach); the devices then hold.
  [[nodiscard]] bool faulted() const noexcept { return !fault_.empty(); }
  [[nodiscard]] const char* fault_reason() const noexcept { return fault_.text; }
  [[nodiscard]] drivers::canopen::DeviceNode& node(int axis) noexcept;  // 0-1 X-Y, 2-7 HEXA

  // Fault injection (fault_injection.h), set at configure time; throws std::invalid_argument
  // on a drive or bus out of range, or an F/T fault without the F/T sensor. Each fires once,
  // at the first physics step at or after its time.
  void set_injected_faults(std::span<const InjectedFault> faults);
  // Steps since the run started (every drive in Operation enabled); 0 before.
  [[nodiscard]] std::uint64_t run_steps() const noexcept { return run_steps_; }
  // How many injected faults have fired, and the run step of the last one.
  [[nodiscard]] std::size_t injected_fired() const noexcept { return fired_; }
  [[nodiscard]] std::uint64_t last_injection_step() const noexcept { return last_injection_step_; }
  // A bus on which SYNC stopped (after a service() that read everything queued, its counter
  // is two or more behind the newest; at once for an injected bus_off) while the run was on: the
  // physics steps without it; its drives hold their last target (a drive's SYNC loss reaction), the
  // arm on it gets a zero velocity (its command watchdog).
  [[nodiscard]] bool bus_dead(std::size_t bus) const noexcept { return bus_dead_[bus] != 0; }

 private:
  class Drive;
  void on_frame(std::size_t bus, const drivers::can::CanFrame& frame, std::int64_t now_ns) noexcept;
  void step(std::uint8_t counter) noexcept;
  void report_actual() noexcept;
  void fire_injections() noexcept;
  void step_if_synced(std::uint8_t counter) noexcept;  // once every live bus has its SYNC

  RigEmulatorModel model_;
  double period_s_;
  std::vector<drivers::can::Transport*> buses_;
  std::array<std::unique_ptr<Drive>, 8> drives_;
  std::array<std::unique_ptr<drivers::canopen::DeviceNode>, 8> nodes_;
  TableServo servo_;
  SlaveRig rig_;
  FtSensorDevice ft_;
  SlaveArmDevice arm_;
  std::vector<std::uint8_t> bus_counter_;  // the last SYNC counter seen per bus
  std::uint8_t stepped_counter_ = 0;
  bool stepped_once_ = false;
  drivers::HexaPose hexa_pose_;   // FK's warm start
  std::array<double, 8> held_{};  // each drive's target while not enabled (m, rad)
  control::Wrench6 true_wrench_W_{control::Wrench6::Zero()};
  std::uint64_t steps_ = 0;
  rt::FaultText fault_;
  std::vector<std::uint8_t> bus_dead_;
  std::uint8_t newest_counter_ = 0;  // the last SYNC counter received on any bus
  bool run_started_ = false;
  std::uint64_t run_steps_ = 0;
  std::vector<InjectedFault> injected_;  // by time
  std::size_t fired_ = 0;
  std::uint64_t last_injection_step_ = 0;
  bool ft_swapped_ = false;
};

}  // namespace moth::plant
