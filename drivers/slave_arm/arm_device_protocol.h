#pragma once
// The arm side of the slave arm's profile (arm_profile.h), no physics: keeps the newest command
// RPDO received between SYNCs, latches it at SYNC, and encodes the state TPDO. What an emulated
// arm (plant/devices/slave_arm_device.h) or a test speaks. A SYNC with no command since the
// previous one holds the last command (as a CSP drive holds its set-point) and flags it in the
// status word. Allocation-free after configure.
#include <cstdint>

#include "drivers/can/can_frame.h"
#include "drivers/slave_arm/arm_profile.h"

namespace moth::drivers::slave_arm {

class ArmDeviceProtocol {
 public:
  void configure(const ArmProfile& profile);  // throws on a bad profile
  void reset() noexcept;                      // disabled, zero command

  // True when `frame` is on the command id (malformed ones are counted and ignored).
  bool on_frame(const can::CanFrame& frame) noexcept;
  // At SYNC: the newest command received since the previous SYNC becomes the latched one.
  void latch(std::uint8_t sync_counter) noexcept;

  [[nodiscard]] const ArmCommand& command() const noexcept { return latched_; }
  [[nodiscard]] bool enabled() const noexcept { return (latched_.control & kControlEnable) != 0; }
  [[nodiscard]] bool fault_reset_requested() const noexcept {
    return (latched_.control & kControlFaultReset) != 0;
  }
  [[nodiscard]] bool command_missed() const noexcept { return command_missed_; }
  [[nodiscard]] std::uint8_t sync_counter() const noexcept { return sync_counter_; }

  // The state TPDO answering the latched SYNC; kStatusCommandMissed is added when due.
  // Returns the saturated fields (see encode_state).
  std::uint16_t encode(const Vector6& pose_W, const Vector6& velocity_W, std::uint16_t status,
                       can::CanFrame& frame) noexcept;

  [[nodiscard]] std::uint64_t malformed_commands() const noexcept { return malformed_; }
  [[nodiscard]] const ArmProfile& profile() const noexcept { return profile_; }

 private:
  ArmProfile profile_;
  ArmCommand pending_{};
  bool received_ = false;
  ArmCommand latched_{};
  bool command_missed_ = false;
  std::uint8_t sync_counter_ = 0;
  std::uint64_t malformed_ = 0;
};

}  // namespace moth::drivers::slave_arm
