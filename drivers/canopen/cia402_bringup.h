#pragma once
// Master side of CiA 402: brings one drive from whatever state it reports to Operation
// enabled through the standard commands, one step per received statusword, with a timeout per
// step. A Fault is reset once (0 -> 1 of bit 7); a drive that stays in a state longer than the
// step timeout fails the bring-up with the node and the state it was stuck in. Non-blocking
// and allocation-free: the caller runs the cycle (SYNC, TPDO in, RPDO out) and asks step() for
// the controlword to send.
#include <cstdint>
#include <optional>

#include "drivers/canopen/cia402.h"
#include "rt/core/status.h"

namespace moth::drivers::canopen::cia402 {

struct BringupOptions {
  std::int64_t step_timeout_ns = 500'000'000;  // per state, including "no statusword yet"
  int max_fault_resets = 1;
};

enum class BringupStatus : std::uint8_t { kInProgress, kDone, kFailed };

struct BringupStep {
  BringupStatus status = BringupStatus::kInProgress;
  std::uint16_t controlword = controlword::kCmdDisableVoltage;
};

// The command that moves a drive in `state` one step towards Operation enabled, and the state
// it should reach (Operation enabled itself for Operation enabled).
std::uint16_t command_towards_operation(State state) noexcept;
State next_state_towards_operation(State state) noexcept;

class Bringup {
 public:
  explicit Bringup(std::uint8_t node_id, BringupOptions options = {});

  void start(std::int64_t now_ns) noexcept;
  // statusword: the one received for this cycle, nullopt when none came.
  BringupStep step(std::optional<std::uint16_t> statusword, std::int64_t now_ns) noexcept;

  [[nodiscard]] BringupStatus status() const noexcept { return status_; }
  [[nodiscard]] State last_state() const noexcept { return state_; }
  [[nodiscard]] const rt::FaultText& fault_reason() const noexcept { return reason_; }

 private:
  BringupStep fail_stuck(std::int64_t now_ns) noexcept;

  std::uint8_t node_id_;
  BringupOptions options_;
  BringupStatus status_ = BringupStatus::kInProgress;
  bool seen_statusword_ = false;
  State state_ = State::kUnknown;
  std::int64_t state_since_ns_ = 0;
  std::uint16_t last_controlword_ = controlword::kCmdDisableVoltage;
  int fault_resets_ = 0;
  bool reset_bit_low_sent_ = false;
  rt::FaultText reason_;
};

}  // namespace moth::drivers::canopen::cia402
