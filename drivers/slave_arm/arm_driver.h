#pragma once
// The host side of the slave arm's profile (arm_profile.h): encodes the velocity command,
// decodes the state TPDO, checks that the state answers the SYNC it should, and turns the arm's
// fault bit into a fault.
//
// Per executive cycle: encode_command() for the RPDO (step 4); on_frame() for every frame
// drained (the answers to the previous SYNC), then finish_cycle(expected_sync_counter) with the
// counter of that previous SYNC (0: none expected yet, as in the first cycle). The state TPDO
// carries the counter it answers, so a late or repeated answer cannot pass for a fresh one: no
// TPDO with the expected counter is a missing TPDO (counted); max_consecutive_missing in a row
// is a fault. The status word's fault bit is a fault at once. Faults latch until reset().
// Allocation-free after configure(); never blocks; time is passed in.
#include <cstdint>

#include "drivers/can/can_frame.h"
#include "drivers/slave_arm/arm_profile.h"
#include "rt/core/status.h"

namespace moth::drivers::slave_arm {

struct ArmDriverConfig {
  ArmProfile profile;
  int max_consecutive_missing = 3;  // N; >= 1
};

// Throws std::invalid_argument naming the field.
void validate(const ArmDriverConfig& config);

struct ArmHealth {
  std::uint64_t cycles = 0;
  std::uint64_t states = 0;               // well-formed state TPDOs received
  std::uint64_t missing = 0;              // cycles without the expected state
  std::uint64_t wrong_counter = 0;        // states answering another SYNC (late, repeated)
  std::uint64_t extra_states = 0;         // more than one state in a cycle
  std::uint64_t malformed = 0;            // frames on the state id that fail decode_state
  std::uint64_t command_saturations = 0;  // commands with a field clipped to its range
  int consecutive_missing = 0;
};

struct ArmReading {
  Vector6 pose_W{};      // [m; rad], the last good state's (held when not fresh)
  Vector6 velocity_W{};  // [m/s; rad/s]
  std::uint16_t status = 0;
  std::uint8_t sync_counter = 0;  // the SYNC the last good state answered
  bool fresh = false;
};

class ArmDriver {
 public:
  void configure(const ArmDriverConfig& config);  // throws on a bad config
  void reset() noexcept;

  // The command RPDO. A field beyond its range is clipped and counted (see encode_command).
  void encode_command(const Vector6& velocity_W, bool enable, bool fault_reset,
                      can::CanFrame& frame) noexcept;

  // One frame drained this cycle. True when it is on the arm's state id.
  bool on_frame(const can::CanFrame& frame) noexcept;
  [[nodiscard]] rt::Status finish_cycle(std::uint8_t expected_sync_counter,
                                        ArmReading& out) noexcept;

  [[nodiscard]] const ArmHealth& health() const noexcept { return health_; }
  [[nodiscard]] bool faulted() const noexcept { return !fault_.empty(); }
  [[nodiscard]] const char* fault_reason() const noexcept { return fault_.text; }
  [[nodiscard]] const ArmProfile& profile() const noexcept { return config_.profile; }

 private:
  ArmDriverConfig config_;
  ArmHealth health_;
  ArmState received_{};
  int received_count_ = 0;
  ArmReading last_{};
  rt::FaultText fault_;
};

}  // namespace moth::drivers::slave_arm
