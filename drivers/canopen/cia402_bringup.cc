#include "drivers/canopen/cia402_bringup.h"

namespace moth::drivers::canopen::cia402 {

std::uint16_t command_towards_operation(State state) noexcept {
  switch (state) {
    case State::kSwitchOnDisabled:
      return controlword::kCmdShutdown;
    case State::kReadyToSwitchOn:
      return controlword::kCmdSwitchOn;
    case State::kSwitchedOn:
    case State::kOperationEnabled:
      return controlword::kCmdEnableOperation;
    case State::kQuickStopActive:
      return controlword::kCmdDisableVoltage;
    case State::kFault:
      return controlword::kCmdFaultReset;
    default:
      return controlword::kCmdDisableVoltage;
  }
}

State next_state_towards_operation(State state) noexcept {
  switch (state) {
    case State::kNotReadyToSwitchOn:
    case State::kQuickStopActive:
    case State::kFault:
      return State::kSwitchOnDisabled;
    case State::kSwitchOnDisabled:
      return State::kReadyToSwitchOn;
    case State::kReadyToSwitchOn:
      return State::kSwitchedOn;
    case State::kSwitchedOn:
    case State::kOperationEnabled:
      return State::kOperationEnabled;
    case State::kFaultReactionActive:
      return State::kFault;
    case State::kUnknown:
      return State::kSwitchOnDisabled;
  }
  return State::kSwitchOnDisabled;
}

Bringup::Bringup(std::uint8_t node_id, BringupOptions options)
    : node_id_(node_id), options_(options) {}

void Bringup::start(std::int64_t now_ns) noexcept {
  status_ = BringupStatus::kInProgress;
  seen_statusword_ = false;
  state_ = State::kUnknown;
  state_since_ns_ = now_ns;
  last_controlword_ = controlword::kCmdDisableVoltage;
  fault_resets_ = 0;
  reset_bit_low_sent_ = false;
  reason_.clear();
}

BringupStep Bringup::fail_stuck(std::int64_t now_ns) noexcept {
  status_ = BringupStatus::kFailed;
  const double ms = static_cast<double>(now_ns - state_since_ns_) / 1e6;
  if (!seen_statusword_) {
    reason_.set("node %u: CiA 402 bring-up: no statusword (TPDO) received for %.0f ms", node_id_,
                ms);
  } else {
    reason_.set(
        "node %u: CiA 402 bring-up stuck in '%s' for %.0f ms (sent controlword 0x%04X, "
        "expected '%s')",
        node_id_, to_string(state_), ms, last_controlword_,
        to_string(next_state_towards_operation(state_)));
  }
  return {status_, controlword::kCmdDisableVoltage};
}

BringupStep Bringup::step(std::optional<std::uint16_t> statusword, std::int64_t now_ns) noexcept {
  if (status_ == BringupStatus::kFailed) return {status_, controlword::kCmdDisableVoltage};
  if (statusword) {
    const State state = decode_statusword(*statusword);
    if (!seen_statusword_ || state != state_) {
      seen_statusword_ = true;
      state_ = state;
      state_since_ns_ = now_ns;
    }
  }
  if (seen_statusword_ && state_ == State::kOperationEnabled) {
    status_ = BringupStatus::kDone;
    last_controlword_ = controlword::kCmdEnableOperation;
    return {status_, last_controlword_};
  }
  status_ = BringupStatus::kInProgress;
  if (now_ns - state_since_ns_ > options_.step_timeout_ns) return fail_stuck(now_ns);
  std::uint16_t cw = command_towards_operation(state_);
  if (seen_statusword_ && state_ == State::kFault) {
    // The reset acts on the rising edge of bit 7: send it low first, then high, once each.
    if (!reset_bit_low_sent_) {
      cw = controlword::kCmdDisableVoltage;
      reset_bit_low_sent_ = true;
    } else if (last_controlword_ != controlword::kCmdFaultReset) {
      if (fault_resets_ >= options_.max_fault_resets) {
        status_ = BringupStatus::kFailed;
        reason_.set("node %u: CiA 402 bring-up: drive still in Fault after %d fault reset(s)",
                    node_id_, fault_resets_);
        return {status_, controlword::kCmdDisableVoltage};
      }
      ++fault_resets_;
      cw = controlword::kCmdFaultReset;
    }
  } else {
    reset_bit_low_sent_ = false;
  }
  if (!seen_statusword_) cw = controlword::kCmdDisableVoltage;
  last_controlword_ = cw;
  return {status_, cw};
}

}  // namespace moth::drivers::canopen::cia402
