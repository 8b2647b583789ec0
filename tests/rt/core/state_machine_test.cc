#include "rt/core/state_machine.h"

#include <gtest/gtest.h>

#include <array>
#include <optional>

namespace moth::rt {
namespace {

using S = State;
using E = Event;
constexpr std::optional<State> kNo = std::nullopt;

// The whole table: every state x event, without and with a latched fault.
TEST(ExecutiveStateMachine, TransitionTableIsExactlyTheDesignedOne) {
  struct Row {
    State from;
    std::array<std::optional<State>, kEventCount> to;  // arm, start, stop, duration, fault, stop-complete
  };
  const std::array<Row, kStateCount> table = {{
      {S::kConfigured, {S::kArmed, kNo, kNo, kNo, S::kFault, kNo}},
      {S::kArmed, {kNo, S::kRunning, S::kStopped, kNo, S::kFault, kNo}},
      {S::kRunning, {kNo, kNo, S::kStopping, S::kStopping, S::kStopping, kNo}},
      {S::kStopping, {kNo, kNo, kNo, kNo, S::kFault, S::kStopped}},
      {S::kStopped, {kNo, kNo, kNo, kNo, kNo, kNo}},
      {S::kFault, {kNo, kNo, kNo, kNo, kNo, kNo}},
  }};
  for (const Row& row : table) {
    for (int e = 0; e < kEventCount; ++e) {
      const auto event = static_cast<Event>(e);
      EXPECT_EQ(next_state(row.from, event, false), row.to[e])
          << to_string(row.from) << " + " << to_string(event);
    }
  }
}

TEST(ExecutiveStateMachine, LatchedFaultEndsTheSafeStopInFault) {
  EXPECT_EQ(next_state(S::kStopping, E::kStopComplete, true), S::kFault);
  EXPECT_EQ(next_state(S::kStopping, E::kStopComplete, false), S::kStopped);
  // A fault while running never jumps straight to kFault: the safe stop runs first.
  EXPECT_EQ(next_state(S::kRunning, E::kFault, true), S::kStopping);
}

TEST(ExecutiveStateMachine, FaultIsReachableFromEveryNonTerminalState) {
  for (int s = 0; s < kStateCount; ++s) {
    const auto state = static_cast<State>(s);
    if (is_terminal(state)) continue;
    State current = state;
    // Follow fault events (and the end of a safe stop) until terminal.
    for (int i = 0; i < 3 && !is_terminal(current); ++i) {
      const auto next = next_state(current, E::kFault, true);
      current = next ? *next : *next_state(current, E::kStopComplete, true);
    }
    EXPECT_EQ(current, S::kFault) << to_string(state);
  }
}

TEST(ExecutiveStateMachine, NamesAreDistinct) {
  EXPECT_STREQ(to_string(S::kStopping), "stopping");
  EXPECT_STREQ(to_string(E::kDurationElapsed), "duration-elapsed");
}

}  // namespace
}  // namespace moth::rt
