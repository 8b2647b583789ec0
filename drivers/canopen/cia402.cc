#include "drivers/canopen/cia402.h"

namespace moth::drivers::canopen::cia402 {

const char* to_string(State state) {
  switch (state) {
    case State::kNotReadyToSwitchOn:
      return "Not ready to switch on";
    case State::kSwitchOnDisabled:
      return "Switch on disabled";
    case State::kReadyToSwitchOn:
      return "Ready to switch on";
    case State::kSwitchedOn:
      return "Switched on";
    case State::kOperationEnabled:
      return "Operation enabled";
    case State::kQuickStopActive:
      return "Quick stop active";
    case State::kFaultReactionActive:
      return "Fault reaction active";
    case State::kFault:
      return "Fault";
    case State::kUnknown:
      return "unknown state";
  }
  return "unknown state";
}

State decode_statusword(std::uint16_t sw) noexcept {
  if ((sw & 0x4F) == 0x00) return State::kNotReadyToSwitchOn;
  if ((sw & 0x4F) == 0x40) return State::kSwitchOnDisabled;
  if ((sw & 0x6F) == 0x21) return State::kReadyToSwitchOn;
  if ((sw & 0x6F) == 0x23) return State::kSwitchedOn;
  if ((sw & 0x6F) == 0x27) return State::kOperationEnabled;
  if ((sw & 0x6F) == 0x07) return State::kQuickStopActive;
  if ((sw & 0x4F) == 0x0F) return State::kFaultReactionActive;
  if ((sw & 0x4F) == 0x08) return State::kFault;
  return State::kUnknown;
}

std::uint16_t state_bits(State state) noexcept {
  switch (state) {
    case State::kNotReadyToSwitchOn:
      return 0x0000;
    case State::kSwitchOnDisabled:
      return 0x0040;
    case State::kReadyToSwitchOn:
      return 0x0021;
    case State::kSwitchedOn:
      return 0x0023;
    case State::kOperationEnabled:
      return 0x0027;
    case State::kQuickStopActive:
      return 0x0007;
    case State::kFaultReactionActive:
      return 0x000F;
    case State::kFault:
      return 0x0008;
    case State::kUnknown:
      return 0x004F;
  }
  return 0x004F;
}

std::uint16_t DriveStateMachine::statusword(std::uint16_t extra_bits) const noexcept {
  std::uint16_t sw = state_bits(state_) | statusword::kRemote | extra_bits;
  switch (state_) {
    case State::kReadyToSwitchOn:
    case State::kSwitchedOn:
    case State::kOperationEnabled:
    case State::kQuickStopActive:
    case State::kFaultReactionActive:
      sw |= statusword::kVoltageEnabled;
      break;
    default:
      break;
  }
  // Outside Quick stop active and the fault states, bit 5 (quick stop, active low) reads 1.
  if (state_ == State::kSwitchOnDisabled || state_ == State::kNotReadyToSwitchOn) {
    sw &= static_cast<std::uint16_t>(~statusword::kQuickStop);
  }
  return sw;
}

void DriveStateMachine::apply_controlword(std::uint16_t cw) noexcept {
  const bool fault_reset_edge =
      (cw & controlword::kFaultReset) != 0 && (last_controlword_ & controlword::kFaultReset) == 0;
  last_controlword_ = cw;
  if (state_ == State::kFault) {
    if (fault_reset_edge) state_ = State::kSwitchOnDisabled;  // transition 15
    return;
  }
  if ((cw & controlword::kFaultReset) != 0) return;  // bit 7 set: no other command acts
  const bool disable_voltage = (cw & 0x02) == 0;
  const bool quick_stop = (cw & 0x06) == 0x02;
  const bool shutdown = (cw & 0x07) == 0x06;
  const bool switch_on = (cw & 0x0F) == 0x07;  // also "disable operation"
  const bool enable_operation = (cw & 0x0F) == 0x0F;
  switch (state_) {
    case State::kSwitchOnDisabled:
      if (shutdown) state_ = State::kReadyToSwitchOn;  // 2
      break;
    case State::kReadyToSwitchOn:
      if (disable_voltage || quick_stop) {
        state_ = State::kSwitchOnDisabled;  // 7
      } else if (switch_on) {
        state_ = State::kSwitchedOn;  // 3
      }
      break;
    case State::kSwitchedOn:
      if (disable_voltage || quick_stop) {
        state_ = State::kSwitchOnDisabled;  // 10
      } else if (shutdown) {
        state_ = State::kReadyToSwitchOn;  // 6
      } else if (enable_operation) {
        state_ = State::kOperationEnabled;  // 4
      }
      break;
    case State::kOperationEnabled:
      if (disable_voltage) {
        state_ = State::kSwitchOnDisabled;  // 9
      } else if (quick_stop) {
        state_ = State::kQuickStopActive;  // 11
      } else if (shutdown) {
        state_ = State::kReadyToSwitchOn;  // 8
      } else if (switch_on) {
        state_ = State::kSwitchedOn;  // 5
      }
      break;
    case State::kQuickStopActive:
      if (disable_voltage) state_ = State::kSwitchOnDisabled;  // 12
      break;
    default:
      break;
  }
}

void DriveStateMachine::advance() noexcept {
  switch (state_) {
    case State::kNotReadyToSwitchOn:
      state_ = State::kSwitchOnDisabled;  // 1
      break;
    case State::kQuickStopActive:
      state_ = State::kSwitchOnDisabled;  // 12
      break;
    case State::kFaultReactionActive:
      state_ = State::kFault;  // 14
      break;
    default:
      break;
  }
}

void DriveStateMachine::raise_fault() noexcept {
  if (state_ != State::kFault) state_ = State::kFaultReactionActive;  // 13
}

void DriveStateMachine::reset() noexcept {
  state_ = State::kNotReadyToSwitchOn;
  last_controlword_ = 0;
}

}  // namespace moth::drivers::canopen::cia402
