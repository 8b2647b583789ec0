#include "plant/devices/fault_injection.h"

#include <array>

namespace moth::plant {
namespace {

constexpr std::array<const char*, 6> kNames = {
    "heartbeat_loss", "emcy", "missing_tpdo", "drive_fault", "ft_pair_mismatch", "bus_off"};

}  // namespace

const char* to_string(InjectedFaultKind kind) noexcept {
  return kNames[static_cast<std::size_t>(kind)];
}

std::optional<InjectedFaultKind> injected_fault_kind(std::string_view name) noexcept {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (name == kNames[i]) return static_cast<InjectedFaultKind>(i);
  }
  return std::nullopt;
}

std::string injected_fault_kinds() {
  std::string out;
  for (const char* name : kNames) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}

bool targets_drive(InjectedFaultKind kind) noexcept {
  return kind == InjectedFaultKind::kHeartbeatLoss || kind == InjectedFaultKind::kEmcy ||
         kind == InjectedFaultKind::kMissingTpdo || kind == InjectedFaultKind::kDriveFault;
}

}  // namespace moth::plant
