#include "drivers/canopen/cia402.h"

#include <gtest/gtest.h>

#include <string>

#include "drivers/canopen/cia402_bringup.h"

namespace moth::drivers::canopen::cia402 {
namespace {

using namespace controlword;

TEST(Cia402, StatuswordDecodeTable) {
  // Statuswords as drives send them (extra bits set where they do not matter).
  EXPECT_EQ(decode_statusword(0x0000), State::kNotReadyToSwitchOn);
  EXPECT_EQ(decode_statusword(0x0250), State::kSwitchOnDisabled);
  EXPECT_EQ(decode_statusword(0x0231), State::kReadyToSwitchOn);
  EXPECT_EQ(decode_statusword(0x0233), State::kSwitchedOn);
  EXPECT_EQ(decode_statusword(0x1637), State::kOperationEnabled);
  EXPECT_EQ(decode_statusword(0x0217), State::kQuickStopActive);
  EXPECT_EQ(decode_statusword(0x021F), State::kFaultReactionActive);
  EXPECT_EQ(decode_statusword(0x0218), State::kFault);
  EXPECT_EQ(decode_statusword(0x0228), State::kFault);
  for (State s : {State::kNotReadyToSwitchOn, State::kSwitchOnDisabled, State::kReadyToSwitchOn,
                  State::kSwitchedOn, State::kOperationEnabled, State::kQuickStopActive,
                  State::kFaultReactionActive, State::kFault}) {
    EXPECT_EQ(decode_statusword(state_bits(s)), s) << to_string(s);
  }
}

TEST(Cia402, DriveStateMachineTransitions) {
  DriveStateMachine drive;
  EXPECT_EQ(drive.state(), State::kNotReadyToSwitchOn);
  drive.apply_controlword(kCmdShutdown);  // ignored until initialised
  EXPECT_EQ(drive.state(), State::kNotReadyToSwitchOn);
  drive.advance();  // 1
  EXPECT_EQ(drive.state(), State::kSwitchOnDisabled);
  drive.apply_controlword(kCmdEnableOperation);  // no shortcut from Switch on disabled
  EXPECT_EQ(drive.state(), State::kSwitchOnDisabled);
  drive.apply_controlword(kCmdShutdown);  // 2
  EXPECT_EQ(drive.state(), State::kReadyToSwitchOn);
  drive.apply_controlword(kCmdSwitchOn);  // 3
  EXPECT_EQ(drive.state(), State::kSwitchedOn);
  drive.apply_controlword(kCmdEnableOperation);  // 4
  EXPECT_EQ(drive.state(), State::kOperationEnabled);
  EXPECT_EQ(decode_statusword(drive.statusword()), State::kOperationEnabled);
  EXPECT_NE(drive.statusword() & statusword::kVoltageEnabled, 0);
  drive.apply_controlword(kCmdDisableOperation);  // 5
  EXPECT_EQ(drive.state(), State::kSwitchedOn);
  drive.apply_controlword(kCmdEnableOperation);
  drive.apply_controlword(kCmdQuickStop);  // 11
  EXPECT_EQ(drive.state(), State::kQuickStopActive);
  EXPECT_EQ(decode_statusword(drive.statusword()), State::kQuickStopActive);
  drive.advance();  // 12
  EXPECT_EQ(drive.state(), State::kSwitchOnDisabled);
  drive.apply_controlword(kCmdShutdown);
  drive.apply_controlword(kCmdSwitchOn);
  drive.apply_controlword(kCmdEnableOperation);
  drive.apply_controlword(kCmdDisableVoltage);  // 9
  EXPECT_EQ(drive.state(), State::kSwitchOnDisabled);
}

TEST(Cia402, FaultResetActsOnTheRisingEdgeOfBit7) {
  DriveStateMachine drive;
  drive.advance();
  drive.apply_controlword(kCmdShutdown);
  drive.raise_fault();  // 13
  EXPECT_EQ(drive.state(), State::kFaultReactionActive);
  EXPECT_EQ(decode_statusword(drive.statusword()), State::kFaultReactionActive);
  drive.advance();  // 14
  EXPECT_EQ(drive.state(), State::kFault);
  drive.apply_controlword(kCmdShutdown);
  EXPECT_EQ(drive.state(), State::kFault);
  drive.apply_controlword(kCmdFaultReset);  // 0x06 -> 0x80: bit 7 rises
  EXPECT_EQ(drive.state(), State::kSwitchOnDisabled);
  drive.raise_fault();
  drive.advance();
  drive.apply_controlword(kCmdFaultReset);  // bit 7 was already high: no edge
  EXPECT_EQ(drive.state(), State::kFault);
  drive.apply_controlword(0x0000);
  drive.apply_controlword(kCmdFaultReset);
  EXPECT_EQ(drive.state(), State::kSwitchOnDisabled);
}

constexpr std::int64_t kMs = 1'000'000;

TEST(Cia402Bringup, FromFaultToOperationEnabledOneCommandPerStep) {
  DriveStateMachine drive;
  drive.advance();
  drive.raise_fault();
  drive.advance();
  Bringup bringup(4);
  bringup.start(0);
  std::int64_t t = 0;
  BringupStep step{};
  int cycles = 0;
  std::string trace;
  for (; cycles < 20; ++cycles, t += kMs) {
    step = bringup.step(drive.statusword(), t);
    if (step.status != BringupStatus::kInProgress) break;
    trace += std::to_string(step.controlword) + " ";
    drive.apply_controlword(step.controlword);
  }
  EXPECT_EQ(step.status, BringupStatus::kDone);
  EXPECT_EQ(drive.state(), State::kOperationEnabled);
  // 0 (bit 7 low), 128 (reset), 6 (shutdown), 7 (switch on), 15 (enable).
  EXPECT_EQ(trace, "0 128 6 7 15 ");
}

TEST(Cia402Bringup, StuckStateTimesOutNamingNodeAndState) {
  Bringup bringup(4, {.step_timeout_ns = 50 * kMs, .max_fault_resets = 1});
  bringup.start(0);
  const std::uint16_t stuck = state_bits(State::kSwitchOnDisabled);
  BringupStep step{};
  std::int64_t t = 0;
  for (; t <= 100 * kMs; t += kMs) {
    step = bringup.step(stuck, t);
    if (step.status == BringupStatus::kFailed) break;
    EXPECT_EQ(step.controlword, kCmdShutdown);
  }
  EXPECT_EQ(step.status, BringupStatus::kFailed);
  EXPECT_EQ(t, 51 * kMs);  // the first step past 50 ms
  EXPECT_STREQ(bringup.fault_reason().text,
               "node 4: CiA 402 bring-up stuck in 'Switch on disabled' for 51 ms (sent "
               "controlword 0x0006, expected 'Ready to switch on')");
  EXPECT_EQ(step.controlword, kCmdDisableVoltage);
}

TEST(Cia402Bringup, NoStatuswordTimesOut) {
  Bringup bringup(9, {.step_timeout_ns = 20 * kMs, .max_fault_resets = 1});
  bringup.start(0);
  BringupStep step{};
  for (std::int64_t t = 0; t <= 30 * kMs && step.status != BringupStatus::kFailed; t += kMs) {
    step = bringup.step(std::nullopt, t);
  }
  EXPECT_EQ(step.status, BringupStatus::kFailed);
  EXPECT_STREQ(bringup.fault_reason().text,
               "node 9: CiA 402 bring-up: no statusword (TPDO) received for 21 ms");
}

}  // namespace
}  // namespace moth::drivers::canopen::cia402
