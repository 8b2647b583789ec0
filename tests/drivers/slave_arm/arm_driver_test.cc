// The slave-arm driver and the arm side of the profile on an in-process CAN FD bus: the
// command/state exchange at the CAN.md timing, a missing TPDO, a state answering the wrong
// SYNC, the arm's fault bit, and no allocation per cycle.
#include "drivers/slave_arm/arm_driver.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "drivers/can/in_process_bus.h"
#include "drivers/slave_arm/arm_device_protocol.h"
#include "rt/core/alloc_guard.h"

namespace moth::drivers::slave_arm {
namespace {

can::EndpointConfig fd_endpoint() {
  can::EndpointConfig config;
  config.fd_frames = true;
  return config;
}

std::uint8_t sync_counter_of(int k) { return static_cast<std::uint8_t>(1 + (k - 1) % 240); }

class ArmBus : public ::testing::Test {
 protected:
  ArmBus() : bus_({fd_endpoint(), fd_endpoint()}) {}
  void SetUp() override {
    ArmDriverConfig config;
    config.profile.node_id = 9;
    driver_.configure(config);
    arm_.configure(config.profile);
  }
  can::Transport& host() { return bus_.endpoint(0); }
  can::Transport& device() { return bus_.endpoint(1); }

  // Host cycle k: drain and finish with the previous SYNC's counter, then the command.
  rt::Status host_cycle(int k, const Vector6& command, ArmReading& reading) {
    std::array<can::CanFrame, 8> frames;
    const can::IoResult got = host().receive(frames);
    for (std::size_t i = 0; i < got.count; ++i) (void)driver_.on_frame(frames[i]);
    const rt::Status status = driver_.finish_cycle(k > 1 ? sync_counter_of(k - 1) : 0, reading);
    can::CanFrame rpdo;
    driver_.encode_command(command, true, false, rpdo);
    EXPECT_EQ(host().send({&rpdo, 1}).count, 1u);
    return status;
  }
  // The arm at SYNC k: latch what came before, "move" (pose = the command integrated by the
  // test), answer; then take in the command sent after SYNC k.
  void device_cycle(int k, std::uint16_t status = kStatusEnabled, bool answer = true,
                    int counter_offset = 0) {
    arm_.latch(static_cast<std::uint8_t>(sync_counter_of(k) + counter_offset));
    for (int i = 0; i < 6; ++i) pose_[i] += arm_.command().velocity_W[i] * 1e-3;
    can::CanFrame tpdo;
    (void)arm_.encode(pose_, arm_.command().velocity_W, status, tpdo);
    if (answer) {
      EXPECT_EQ(device().send({&tpdo, 1}).count, 1u);
    }
    std::array<can::CanFrame, 8> frames;
    const can::IoResult got = device().receive(frames);
    for (std::size_t i = 0; i < got.count; ++i) (void)arm_.on_frame(frames[i]);
  }

  can::InProcessBus bus_;
  ArmDriver driver_;
  ArmDeviceProtocol arm_;
  Vector6 pose_{0.5, -0.2, 0.3, 0.0, 0.1, -0.2};
};

TEST_F(ArmBus, CommandIsLatchedAtTheNextSyncAndAnsweredTheCycleAfter) {
  ArmReading reading;
  const Vector6 v = {0.01, -0.02, 0.0, 0.0, 0.0, 0.05};
  for (int k = 1; k <= 300; ++k) {  // past the counter's wrap at 240
    ASSERT_EQ(host_cycle(k, v, reading), rt::Status::kOk) << driver_.fault_reason();
    if (k >= 2) {
      ASSERT_TRUE(reading.fresh) << "cycle " << k;
      EXPECT_EQ(reading.sync_counter, sync_counter_of(k - 1));
      // The command of cycle 1 is latched at SYNC 2, so the state answering SYNC j has moved
      // for j - 1 periods; read in cycle k = j + 1.
      const int periods = k - 2;
      EXPECT_NEAR(reading.pose_W[0], 0.5 + 0.01e-3 * periods, 0.5e-8 + 1e-12) << "cycle " << k;
      EXPECT_NEAR(reading.pose_W[5], -0.2 + 0.05e-3 * periods, 0.5e-8 + 1e-12);
      EXPECT_NEAR(reading.velocity_W[1], k >= 3 ? -0.02 : 0.0, 0.5e-7);
      EXPECT_EQ(reading.status & kStatusCommandMissed, k >= 3 ? 0 : kStatusCommandMissed);
    }
    device_cycle(k);
  }
  EXPECT_EQ(driver_.health().missing, 0u);
  EXPECT_EQ(driver_.health().states, 299u);
}

TEST_F(ArmBus, MissingAndWrongCounterTpdosAreCountedThenAFault) {
  ArmReading reading;
  const Vector6 v{};
  ASSERT_EQ(host_cycle(1, v, reading), rt::Status::kOk);
  device_cycle(1);
  ASSERT_EQ(host_cycle(2, v, reading), rt::Status::kOk);
  EXPECT_TRUE(reading.fresh);
  device_cycle(2, kStatusEnabled, /*answer=*/false);  // no TPDO for SYNC 2
  ASSERT_EQ(host_cycle(3, v, reading), rt::Status::kOk);
  EXPECT_FALSE(reading.fresh);
  EXPECT_EQ(driver_.health().missing, 1u);
  EXPECT_EQ(reading.sync_counter, 1) << "the last good state is held";
  device_cycle(3, kStatusEnabled, true, /*counter_offset=*/-1);  // answers SYNC 2, late
  ASSERT_EQ(host_cycle(4, v, reading), rt::Status::kOk);
  EXPECT_FALSE(reading.fresh);
  EXPECT_EQ(driver_.health().wrong_counter, 1u);
  EXPECT_EQ(driver_.health().missing, 2u);
  device_cycle(4, kStatusEnabled, false);
  EXPECT_EQ(host_cycle(5, v, reading), rt::Status::kFault);  // the 3rd in a row
  EXPECT_STREQ(driver_.fault_reason(),
               "slave arm: no state TPDO (0x189) answering SYNC 4 for 3 consecutive cycles");
}

TEST_F(ArmBus, FaultBitIsAFault) {
  ArmReading reading;
  const Vector6 v{};
  ASSERT_EQ(host_cycle(1, v, reading), rt::Status::kOk);
  device_cycle(1, kStatusFault | kStatusSpeedTrip);  // + command missed: none before SYNC 1
  EXPECT_EQ(host_cycle(2, v, reading), rt::Status::kFault);
  EXPECT_STREQ(driver_.fault_reason(),
               "slave arm reports a fault (status 0x000E: speed-limit trip)");
}

TEST_F(ArmBus, PerCycleCallsDoNotAllocate) {
  ArmReading reading;
  const Vector6 v = {0.01, 0.0, 0.0, 0.0, 0.0, 0.0};
  rt::AllocationCounter counter;
  for (int k = 1; k <= 100; ++k) {
    (void)host_cycle(k, v, reading);
    device_cycle(k, kStatusEnabled, k % 10 != 5);
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(driver_.health().missing, 10u);
}

TEST(ArmDeviceProtocol, HoldsTheLastCommandWhenNoneCame) {
  ArmDeviceProtocol arm;
  arm.configure(ArmProfile{});
  ArmCommand command;
  command.control = kControlEnable;
  command.velocity_W = {0.1, 0, 0, 0, 0, 0};
  can::CanFrame frame;
  (void)encode_command(arm.profile(), command, frame);
  EXPECT_TRUE(arm.on_frame(frame));
  arm.latch(1);
  EXPECT_TRUE(arm.enabled());
  EXPECT_FALSE(arm.command_missed());
  arm.latch(2);
  EXPECT_TRUE(arm.command_missed());
  EXPECT_DOUBLE_EQ(arm.command().velocity_W[0], 0.1);
  (void)arm.encode(Vector6{}, Vector6{}, 0, frame);
  ArmState state;
  ASSERT_EQ(decode_state(arm.profile(), frame, state), ArmDecode::kOk);
  EXPECT_EQ(state.status, kStatusCommandMissed);
  EXPECT_EQ(state.sync_counter, 2);
}

}  // namespace
}  // namespace moth::drivers::slave_arm
