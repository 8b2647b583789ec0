#include "rt/core/state_machine.h"

namespace moth::rt {

const char* to_string(State state) noexcept {
  switch (state) {
    case State::kConfigured: return "configured";
    case State::kArmed: return "armed";
    case State::kRunning: return "running";
    case State::kStopping: return "stopping";
    case State::kStopped: return "stopped";
    case State::kFault: return "fault";
  }
  return "?";
}

const char* to_string(Event event) noexcept {
  switch (event) {
    case Event::kArm: return "arm";
    case Event::kStart: return "start";
    case Event::kStop: return "stop";
    case Event::kDurationElapsed: return "duration-elapsed";
    case Event::kFault: return "fault";
    case Event::kStopComplete: return "stop-complete";
  }
  return "?";
}

std::optional<State> next_state(State state, Event event, bool fault_latched) noexcept {
  switch (state) {
    case State::kConfigured:
      if (event == Event::kArm) return State::kArmed;
      if (event == Event::kFault) return State::kFault;
      return std::nullopt;
    case State::kArmed:
      if (event == Event::kStart) return State::kRunning;
      if (event == Event::kStop) return State::kStopped;
      if (event == Event::kFault) return State::kFault;
      return std::nullopt;
    case State::kRunning:
      // A fault while running still ends in a safe stop: the rig never gets a jump command.
      if (event == Event::kStop || event == Event::kDurationElapsed || event == Event::kFault) {
        return State::kStopping;
      }
      return std::nullopt;
    case State::kStopping:
      if (event == Event::kStopComplete) return fault_latched ? State::kFault : State::kStopped;
      if (event == Event::kFault) return State::kFault;  // the safe stop itself failed
      return std::nullopt;
    case State::kStopped:
    case State::kFault:
      return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace moth::rt
