#pragma once
// The executive's states and the only transitions allowed between them.
//
//   configured --arm--> armed --start--> running --stop/duration--> stopping --done--> stopped
//   running --fault--> stopping (safe stop, fault latched) --done--> fault
//   any state --fault--> fault, except running, whose faults end in a safe stop first
//   armed --stop--> stopped (nothing has moved yet)
// The table is a pure function so that it can be tested exhaustively; the executive applies it
// on the RT thread, and the non-RT side only requests events through a lock-free ring.
#include <cstdint>
#include <optional>

namespace moth::rt {

enum class State : std::uint8_t { kConfigured, kArmed, kRunning, kStopping, kStopped, kFault };
enum class Event : std::uint8_t { kArm, kStart, kStop, kDurationElapsed, kFault, kStopComplete };

inline constexpr int kStateCount = 6;
inline constexpr int kEventCount = 6;

const char* to_string(State state) noexcept;
const char* to_string(Event event) noexcept;

// The state after `event`, or nullopt when the event is not allowed in `state` (ignored, and
// counted by the executive). `fault_latched`: a fault happened during this run, so the end of
// the safe stop lands in kFault rather than kStopped.
[[nodiscard]] std::optional<State> next_state(State state, Event event, bool fault_latched) noexcept;

[[nodiscard]] constexpr bool is_terminal(State state) noexcept {
  return state == State::kStopped || state == State::kFault;
}

}  // namespace moth::rt
