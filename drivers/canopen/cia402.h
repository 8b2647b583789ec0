#pragma once
// CiA 402 (IEC 61800-7-201) device control: the controlword (0x6040) and statusword (0x6041)
// bits, the standard decode of the statusword into the power drive system's state, and the
// drive-side state machine (what an emulated drive runs).
//
//   Not ready to switch on -(auto)-> Switch on disabled -(Shutdown)-> Ready to switch on
//   -(Switch on)-> Switched on -(Enable operation)-> Operation enabled
//   Operation enabled -(Quick stop)-> Quick stop active -(done)-> Switch on disabled
//   any -(fault)-> Fault reaction active -(done)-> Fault -(0->1 of controlword bit 7)->
//   Switch on disabled
#include <cstdint>

namespace moth::drivers::canopen::cia402 {

inline constexpr std::uint16_t kControlwordIndex = 0x6040;
inline constexpr std::uint16_t kStatuswordIndex = 0x6041;
inline constexpr std::uint16_t kModesOfOperationIndex = 0x6060;
inline constexpr std::uint16_t kModesOfOperationDisplayIndex = 0x6061;
inline constexpr std::uint16_t kPositionActualIndex = 0x6064;
inline constexpr std::uint16_t kTargetPositionIndex = 0x607A;
inline constexpr std::uint16_t kInterpolationPeriodIndex = 0x60C2;
inline constexpr std::int8_t kModeCyclicSynchronousPosition = 8;

namespace controlword {
inline constexpr std::uint16_t kSwitchOn = 1u << 0;
inline constexpr std::uint16_t kEnableVoltage = 1u << 1;
inline constexpr std::uint16_t kQuickStop = 1u << 2;  // active low: 0 requests a quick stop
inline constexpr std::uint16_t kEnableOperation = 1u << 3;
inline constexpr std::uint16_t kFaultReset = 1u << 7;
inline constexpr std::uint16_t kHalt = 1u << 8;
// The device-control commands (CiA 402 table 5-2), as the master sends them.
inline constexpr std::uint16_t kCmdShutdown = 0x0006;
inline constexpr std::uint16_t kCmdSwitchOn = 0x0007;
inline constexpr std::uint16_t kCmdDisableVoltage = 0x0000;
inline constexpr std::uint16_t kCmdQuickStop = 0x0002;
inline constexpr std::uint16_t kCmdDisableOperation = 0x0007;
inline constexpr std::uint16_t kCmdEnableOperation = 0x000F;
inline constexpr std::uint16_t kCmdFaultReset = 0x0080;  // acts on the 0 -> 1 edge
}  // namespace controlword

namespace statusword {
inline constexpr std::uint16_t kReadyToSwitchOn = 1u << 0;
inline constexpr std::uint16_t kSwitchedOn = 1u << 1;
inline constexpr std::uint16_t kOperationEnabled = 1u << 2;
inline constexpr std::uint16_t kFault = 1u << 3;
inline constexpr std::uint16_t kVoltageEnabled = 1u << 4;
inline constexpr std::uint16_t kQuickStop = 1u << 5;  // 0: quick stop active
inline constexpr std::uint16_t kSwitchOnDisabled = 1u << 6;
inline constexpr std::uint16_t kWarning = 1u << 7;
inline constexpr std::uint16_t kRemote = 1u << 9;
inline constexpr std::uint16_t kTargetReached = 1u << 10;
inline constexpr std::uint16_t kInternalLimit = 1u << 11;
inline constexpr std::uint16_t kFollowingCommand = 1u << 12;  // CSP: target value followed
inline constexpr std::uint16_t kFollowingError = 1u << 13;
}  // namespace statusword

enum class State : std::uint8_t {
  kNotReadyToSwitchOn,
  kSwitchOnDisabled,
  kReadyToSwitchOn,
  kSwitchedOn,
  kOperationEnabled,
  kQuickStopActive,
  kFaultReactionActive,
  kFault,
  kUnknown,  // a statusword that matches no state
};

const char* to_string(State state);

// The standard decode (CiA 402 table 5-3), bits 0-3, 5 and 6.
State decode_statusword(std::uint16_t statusword) noexcept;
// The state bits of a statusword in `state` (the rest zero; a drive ORs in its other bits).
std::uint16_t state_bits(State state) noexcept;

// The drive side. Transitions happen when apply_controlword() sees a command; the automatic
// ones (after power on, quick stop done, fault reaction done) when advance() is called (an
// emulated drive calls it once per period, after its own quick-stop or fault ramp).
class DriveStateMachine {
 public:
  [[nodiscard]] State state() const noexcept { return state_; }
  // The statusword for the state, with the voltage-enabled, remote and extra bits.
  [[nodiscard]] std::uint16_t statusword(std::uint16_t extra_bits = 0) const noexcept;
  [[nodiscard]] bool operation_enabled() const noexcept {
    return state_ == State::kOperationEnabled;
  }

  void apply_controlword(std::uint16_t controlword) noexcept;
  // Automatic transitions: Not ready -> Switch on disabled, Quick stop active -> Switch on
  // disabled, Fault reaction active -> Fault.
  void advance() noexcept;
  // The drive detected a fault (transition 13).
  void raise_fault() noexcept;
  // Power on again (state Not ready to switch on).
  void reset() noexcept;

 private:
  State state_ = State::kNotReadyToSwitchOn;
  std::uint16_t last_controlword_ = 0;
};

}  // namespace moth::drivers::canopen::cia402
