#pragma once
// Faults the emulated rig can be told to commit at a given time of the run, so that every CAN
// fault the host must detect can be produced on demand, in-process (the scenario's
// `rig: {inject: [...]}`) and in `moth devsim --inject KIND@TIME_S[:TARGET]`:
//   heartbeat_loss    the drive's heartbeat producer stops (everything else goes on);
//   emcy              the drive sends EMCY 0x2310 (current, device output side), register 0x03,
//                     and enters Fault (CiA 402 fault reaction);
//   missing_tpdo      the drive stops sending its TPDO (it still follows its RPDOs);
//   drive_fault       the drive enters Fault without an EMCY (only its statusword says so);
//   ft_pair_mismatch  the F/T sensor sends the two frames of each sample in the wrong order;
//   bus_off           an error frame with CAN_ERR_BUSOFF goes out on the bus, as the host's
//                     controller reports entering bus-off.
// Time is run time: physics steps since the first one with every drive in Operation enabled,
// times the period, so in-process and devsim runs inject at the same SYNC.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace moth::plant {

enum class InjectedFaultKind : std::uint8_t {
  kHeartbeatLoss,
  kEmcy,
  kMissingTpdo,
  kDriveFault,
  kFtPairMismatch,
  kBusOff,
};

[[nodiscard]] const char* to_string(InjectedFaultKind kind) noexcept;
[[nodiscard]] std::optional<InjectedFaultKind> injected_fault_kind(std::string_view name) noexcept;
// "heartbeat_loss, emcy, ...": for error messages.
[[nodiscard]] std::string injected_fault_kinds();
// Whether the kind targets one drive (else a bus, or the F/T sensor).
[[nodiscard]] bool targets_drive(InjectedFaultKind kind) noexcept;

inline constexpr std::uint16_t kInjectedEmcyCode = 0x2310;
inline constexpr std::uint8_t kInjectedEmcyRegister = 0x03;

struct InjectedFault {
  InjectedFaultKind kind = InjectedFaultKind::kHeartbeatLoss;
  double at_s = 0.0;    // run time
  int drive = 0;        // the emulator's drive index: 0-1 X-Y x, y; 2-7 HEXA cranks 1-6
  std::size_t bus = 0;  // bus_off: the bus's index in the layout
};

}  // namespace moth::plant
