#pragma once
// The emulated slave arm behind CAN frames: the arm side of the slave-arm profile
// (drivers/slave_arm) in front of plant/rig's SlaveArm (lag, speed trip), which the rig
// emulator steps (directly, or inside SlaveRig with the grip and the sensor).
//
// Per SYNC (plant/devices/README.md):
//   on_frame(f)          for every frame received before the SYNC (command RPDOs);
//   latch(counter)       at the SYNC, with its counter (read from the SYNC frame by the caller):
//                        the newest command becomes the one the physics gets;
//   velocity_command_W() the command for this period's step: the latched velocity when
//                        enabled, zero when disabled;
//   emit(arm, frame)     after the step: the state TPDO answering that SYNC.
// Allocation-free after configure.
#include <cstdint>

#include "control/math/vector6.h"
#include "drivers/can/can_frame.h"
#include "drivers/slave_arm/arm_device_protocol.h"
#include "drivers/slave_arm/arm_profile.h"
#include "plant/rig/slave_arm.h"

namespace moth::plant {

class SlaveArmDevice {
 public:
  void configure(const drivers::slave_arm::ArmProfile& profile);  // throws on a bad profile
  void reset() noexcept;                                          // disabled, zero command

  bool on_frame(const drivers::can::CanFrame& frame) noexcept { return protocol_.on_frame(frame); }
  void latch(std::uint8_t sync_counter) noexcept;

  [[nodiscard]] const control::Twist6& velocity_command_W() const noexcept { return command_W_; }
  [[nodiscard]] bool enabled() const noexcept { return protocol_.enabled(); }
  // The host asks to clear a latched trip; the emulator resets the arm where it stands.
  [[nodiscard]] bool fault_reset_requested() const noexcept {
    return protocol_.fault_reset_requested();
  }

  // The state TPDO: pose, velocity and status of `arm` (enabled; fault and speed-limit trip
  // when the arm has tripped, SlaveArm's only fault).
  void emit(const SlaveArm& arm, drivers::can::CanFrame& frame) noexcept;

  [[nodiscard]] const drivers::slave_arm::ArmDeviceProtocol& protocol() const noexcept {
    return protocol_;
  }

 private:
  drivers::slave_arm::ArmDeviceProtocol protocol_;
  control::Twist6 command_W_{control::Twist6::Zero()};
};

}  // namespace moth::plant
