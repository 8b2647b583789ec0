#include "drivers/axis/csp_axis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "drivers/canopen/cob_id.h"
#include "rt/core/alloc_guard.h"
#include "tests/drivers/axis/axis_test_harness.h"

namespace moth::drivers {
namespace {

using test::AxisRig;
using test::kMs;
using test::linear_model;
namespace cia402 = canopen::cia402;

TEST(CspAxis, ConfigureSetsCspPeriodHeartbeatAndMappingThenEnables) {
  AxisRig rig({linear_model("x", 3)});
  rig.configure();
  const canopen::ObjectDictionary& od = rig.rig().node(0).dictionary();
  EXPECT_EQ(od.find(0x6060, 0)->value, 8u);
  EXPECT_EQ(od.find(0x6061, 0)->value, 8u);
  EXPECT_EQ(od.find(0x60C2, 1)->value, 1u);
  EXPECT_EQ(od.find(0x60C2, 2)->as_int(), -3);
  EXPECT_EQ(od.find(0x1017, 0)->value, 100u);
  EXPECT_EQ(od.find(0x1600, 0)->value, 2u);
  EXPECT_EQ(od.find(0x1600, 1)->value, 0x60400010u);
  EXPECT_EQ(od.find(0x1600, 2)->value, 0x607A0020u);
  EXPECT_EQ(od.find(0x1A00, 1)->value, 0x60410010u);
  EXPECT_EQ(od.find(0x1A00, 2)->value, 0x60640020u);
  EXPECT_EQ(od.find(0x1400, 1)->value, 0x203u);
  EXPECT_EQ(od.find(0x1400, 2)->value, 1u);
  EXPECT_EQ(od.find(0x1800, 1)->value, 0x183u);
  EXPECT_EQ(od.find(0x1800, 2)->value, 1u);
  EXPECT_EQ(rig.rig().node(0).drive().state(), cia402::State::kOperationEnabled);
  EXPECT_EQ(rig.rig().node(0).nmt_state(), canopen::NmtState::kOperational);
  // The first run cycles: a fresh TPDO every cycle, no fault.
  std::vector<AxisFeedback> feedback;
  for (int k = 0; k < 5; ++k) {
    const auto status = rig.cycle({0.0}, feedback);
    ASSERT_EQ(status[0], rt::Status::kOk) << rig.axis(0).fault_reason().text;
    EXPECT_TRUE(feedback[0].fresh) << k;
    EXPECT_EQ(feedback[0].state, cia402::State::kOperationEnabled);
  }
}

TEST(CspAxis, ScalingCountsPerMetreWithOffset) {
  AxisRig rig({linear_model("x", 3)});
  rig.configure();
  CspAxis& axis = rig.axis(0);
  EXPECT_EQ(axis.to_counts(0.0123), 12300 + 1000);
  EXPECT_EQ(axis.to_counts(-0.0000004), 1000);  // rounds to the nearest count
  EXPECT_DOUBLE_EQ(axis.to_position(1000 - 2500), -0.0025);
  // The RPDO for 0.0004 m: controlword 0x000F, target 400 + 1000 = 1400 = 0x578.
  std::vector<AxisFeedback> feedback;
  (void)rig.cycle({}, feedback);
  can::CanFrame frame;
  ASSERT_EQ(axis.command(0.0004, frame), rt::Status::kOk);
  EXPECT_EQ(frame.id, 0x203u);
  ASSERT_EQ(frame.len, 6);
  const std::array<std::uint8_t, 6> expected{0x0F, 0x00, 0x78, 0x05, 0x00, 0x00};
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(frame.data[i], expected[i]) << i;
}

TEST(CspAxis, ActualFollowsTwoCyclesLaterInMetres) {
  AxisRig rig({linear_model("x", 3)});
  rig.configure();
  std::vector<AxisFeedback> feedback;
  std::vector<double> sent;
  for (int k = 0; k < 40; ++k) {
    const double target = 0.0001 * k;  // 0.1 mm per cycle
    const auto status = rig.cycle({target}, feedback);
    ASSERT_EQ(status[0], rt::Status::kOk) << rig.axis(0).fault_reason().text;
    // Read in cycle k: the target sent in cycle k-2 (out in k-2, latched at SYNC k-1).
    if (k >= 2) {
      EXPECT_NEAR(feedback[0].position, sent[static_cast<std::size_t>(k - 2)], 0.5e-6) << k;
      EXPECT_NEAR(feedback[0].following_error, 0.0, 0.5e-6) << k;
    }
    sent.push_back(target);
  }
}

TEST(CspAxis, FollowingErrorFaultsAfterTheConfiguredCycles) {
  AxisRig rig({linear_model("x", 3)});
  rig.configure();
  rig.rig().drive(0).lag_counts = 300;  // 0.3 mm behind; the limit is 0.2 mm for 3 cycles
  std::vector<AxisFeedback> feedback;
  int first_fault = -1;
  for (int k = 0; k < 10 && first_fault < 0; ++k) {
    if (rig.cycle({0.0}, feedback)[0] == rt::Status::kFault) first_fault = k;
  }
  // Cycle 0 reads the answer to the SYNC before the change; the drive lags from its answer to
  // SYNC 0, read in cycle 1; beyond the limit in cycles 1, 2, 3 -> the fault in cycle 3.
  EXPECT_EQ(first_fault, 3);
  EXPECT_STREQ(rig.axis(0).fault_reason().text,
               "axis x (node 3): following error 0.0003 m beyond 0.0002 m for 3 cycles");
}

TEST(CspAxis, LimitAndSpeedViolationsAreRefusedBeforeAnyFrameGoesOut) {
  AxisRig rig({linear_model("x", 3)});
  rig.configure();
  std::vector<AxisFeedback> feedback;
  (void)rig.cycle({0.0}, feedback);
  (void)canopen::test::drain_all(rig.rig().sniffer());
  const std::uint64_t sent_before = rig.rig().master().counters().frames_sent;
  CspAxis& axis = rig.axis(0);
  can::CanFrame frame;
  frame.id = 0x7FF;  // untouched on refusal
  EXPECT_EQ(axis.command(0.25, frame), rt::Status::kFault);
  EXPECT_STREQ(axis.fault_reason().text, "axis x: target 0.25 m outside [-0.2, 0.2] m; not sent");
  EXPECT_EQ(axis.command(0.0006, frame), rt::Status::kFault);
  EXPECT_STREQ(axis.fault_reason().text, "axis x: target 0.25 m outside [-0.2, 0.2] m; not sent");
  EXPECT_STREQ(axis.last_fault().text,
               "axis x: step 0.0006 m in one cycle (target 0.0006 m from 0 m) exceeds the speed "
               "limit of 0.0005 m per cycle; not sent");
  EXPECT_EQ(axis.command(std::nan(""), frame), rt::Status::kFault);
  EXPECT_EQ(frame.id, 0x7FFu);
  EXPECT_EQ(rig.rig().master().counters().frames_sent, sent_before);
  EXPECT_TRUE(canopen::test::drain_all(rig.rig().sniffer()).empty());
  EXPECT_TRUE(axis.faulted());
  // The safe stop: the last accepted target, controlword "disable operation".
  const can::CanFrame disable = axis.disable_frame();
  EXPECT_EQ(canopen::get_u16(&disable.data[0]), 0x0007);
  EXPECT_EQ(static_cast<std::int32_t>(canopen::get_u32(&disable.data[2])), 1000);
}

TEST(CspAxis, DriveFaultDetectedInTheCycleItsStatuswordArrives) {
  AxisRig rig({linear_model("x", 3)});
  rig.configure();
  std::vector<AxisFeedback> feedback;
  for (int k = 0; k < 3; ++k) ASSERT_EQ(rig.cycle({0.0}, feedback)[0], rt::Status::kOk);
  // The drive faults now (between cycles); its next TPDO (answering SYNC k) carries Fault.
  rig.rig().node(0).drive().raise_fault();
  // The drive's state machine only reports it at its next SYNC: the answer read next cycle.
  std::vector<rt::Status> status = rig.cycle({0.0}, feedback);
  // That cycle's TPDO was sent at the previous SYNC (before the fault): still enabled.
  EXPECT_EQ(status[0], rt::Status::kOk);
  status = rig.cycle({0.0}, feedback);
  EXPECT_EQ(status[0], rt::Status::kFault);
  EXPECT_TRUE(feedback[0].fresh);
  EXPECT_EQ(feedback[0].state, cia402::State::kFault);
  EXPECT_STREQ(rig.axis(0).fault_reason().text,
               "axis x (node 3): drive reports Fault (statusword 0x0208)");
}

TEST(CspAxis, MissingTpdoFaultsAfterTheConfiguredCycles) {
  AxisRig rig({linear_model("x", 3)});
  rig.configure();
  std::vector<AxisFeedback> feedback;
  ASSERT_EQ(rig.cycle({0.0}, feedback)[0], rt::Status::kOk);
  rig.rig().mute(0, true);
  // The answer to the last SYNC before muting is still read; then 3 missing cycles.
  std::vector<rt::Status> status;
  int first_fault = -1;
  for (int k = 0; k < 10 && first_fault < 0; ++k) {
    status = rig.cycle({0.0}, feedback);
    if (status[0] == rt::Status::kFault) first_fault = k;
  }
  EXPECT_EQ(first_fault, 3);
  EXPECT_STREQ(rig.axis(0).fault_reason().text, "axis x (node 3): TPDO missing for 3 cycles");
}

TEST(CspAxis, HeartbeatLossFaultsWithinTheTimeoutPlusOneCycle) {
  CspAxisModel model = linear_model("x", 3);
  model.max_missing_tpdo_cycles = 1000;  // let the heartbeat be what detects the silence
  AxisRig rig({model});
  rig.configure();
  std::vector<AxisFeedback> feedback;
  for (int k = 0; k < 150; ++k) ASSERT_EQ(rig.cycle({0.0}, feedback)[0], rt::Status::kOk);
  const std::int64_t last_beat = rig.axis(0).heartbeat().last_heartbeat_ns();
  rig.rig().mute(0, true);
  std::int64_t detected = -1;
  for (int k = 0; k < 400 && detected < 0; ++k) {
    if (rig.cycle({0.0}, feedback)[0] == rt::Status::kFault) detected = rig.rig().now_ns();
  }
  ASSERT_GT(detected, 0);
  EXPECT_GT(detected - last_beat, 250 * kMs);
  EXPECT_LE(detected - last_beat, 251 * kMs);
  EXPECT_NE(std::string(rig.axis(0).fault_reason().text).find("node 3: heartbeat lost"),
            std::string::npos);
}

TEST(CspAxis, EmcyFaultsWithCodeAndRegister) {
  AxisRig rig({linear_model("x", 3)});
  rig.configure();
  std::vector<AxisFeedback> feedback;
  ASSERT_EQ(rig.cycle({0.0}, feedback)[0], rt::Status::kOk);
  rig.rig().node(0).raise_emcy({0x2310, 0x03, {}});
  EXPECT_EQ(rig.cycle({0.0}, feedback)[0], rt::Status::kFault);
  EXPECT_STREQ(rig.axis(0).fault_reason().text,
               "axis x: EMCY from node 3: 0x2310 (current, device output side), register 0x03 "
               "(generic, current)");
}

TEST(CspAxis, BringUpStuckStateNamesNodeAndState) {
  AxisRig rig({linear_model("x", 3), linear_model("y", 4)});
  rig.rig().node(1).hold_drive_state(true);  // node 4 ignores its controlword
  AxisConfigureOptions options;
  options.bringup.step_timeout_ns = 50 * kMs;
  try {
    rig.configure(options);
    FAIL() << "bring-up succeeded with a stuck drive";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what())
                  .find("node 4: CiA 402 bring-up stuck in 'Switch on disabled' for 51 ms (sent "
                        "controlword 0x0006, expected 'Ready to switch on')"),
              std::string::npos)
        << error.what();
  }
}

TEST(CspAxis, MissingNodeFailsConfigureNamingIt) {
  AxisRig rig({linear_model("x", 3)});
  rig.rig().mute(0, true);
  AxisConfigureOptions options;
  options.boot_timeout_ns = 100 * kMs;
  try {
    rig.configure(options);
    FAIL();
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(),
                 "CANopen configure: no boot-up message within 100 ms of NMT reset communication "
                 "from node 3 (axis x)");
  }
}

TEST(CspAxis, ModelErrorsNameTheField) {
  CspAxisModel model = linear_model("x", 3);
  model.max_step_per_cycle = 0.0;
  try {
    CspAxis axis(model);
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()),
              "axis x: max_step_per_cycle: expected a finite value > 0, got 0.000000");
  }
  model = linear_model("x", 3);
  model.counts_per_unit = 1e12;  // 0.2 m would be 2e11 counts
  EXPECT_THROW(CspAxis{model}, std::invalid_argument);
  model = linear_model("x", 0);
  EXPECT_THROW(CspAxis{model}, std::invalid_argument);
}

TEST(CspAxis, NothingAllocatesPerCycle) {
  AxisRig rig({linear_model("x", 3)});
  rig.configure();
  std::vector<AxisFeedback> feedback;
  (void)rig.cycle({0.0}, feedback);
  CspAxis& axis = rig.axis(0);
  // The driver's per-cycle calls on frames made up front (the harness's vectors allocate).
  can::CanFrame tpdo;
  tpdo.id = 0x183;
  tpdo.len = 6;
  canopen::put_u16(&tpdo.data[0], 0x1237);
  canopen::put_u32(&tpdo.data[2], 1000);
  const can::CanFrame emcy = canopen::make_emcy_frame(3, {0x2310, 0x03, {}});
  AxisFeedback out;
  can::CanFrame rpdo;
  const std::int64_t now = rig.rig().now_ns();
  rt::AllocationCounter counter;
  bool ok = true;
  for (int k = 0; k < 100; ++k) {
    ok = ok && axis.on_frame(tpdo, now + k * kMs);
    ok = ok && axis.update(now + k * kMs, out) == rt::Status::kOk;
    ok = ok && axis.command(0.0, rpdo) == rt::Status::kOk;
  }
  (void)axis.command(1.0, rpdo);  // refused: the fault text is fixed storage
  (void)axis.on_frame(emcy, now);
  (void)axis.update(now, out);
  (void)axis.disable_frame();
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(ok);
}

}  // namespace
}  // namespace moth::drivers
