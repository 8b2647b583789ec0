#include <gtest/gtest.h>

#include <string>

#include "drivers/canopen/emcy.h"
#include "drivers/canopen/heartbeat.h"

namespace moth::drivers::canopen {
namespace {

constexpr std::int64_t kMs = 1'000'000;

can::CanFrame heartbeat(std::uint8_t node, NmtState state) {
  can::CanFrame frame;
  frame.id = 0x700 + node;
  frame.len = 1;
  frame.data[0] = static_cast<std::uint8_t>(state);
  return frame;
}

TEST(HeartbeatProducer, SendsEveryPeriodWithTheState) {
  HeartbeatProducer producer(4);
  producer.start(100, 0);
  int sent = 0;
  std::int64_t first_ns = -1;
  for (std::int64_t t = 0; t <= 1000 * kMs; t += kMs) {
    if (const auto frame = producer.poll(t, NmtState::kOperational)) {
      if (first_ns < 0) first_ns = t;
      ++sent;
      EXPECT_EQ(frame->id, 0x704u);
      EXPECT_EQ(frame->data[0], 0x05);
    }
  }
  EXPECT_EQ(first_ns, 100 * kMs);
  EXPECT_EQ(sent, 10);  // at 100, 200, ..., 1000 ms
  producer.start(0, 0);
  EXPECT_FALSE(producer.poll(5000 * kMs, NmtState::kOperational));
}

TEST(HeartbeatConsumer, TimeoutDetectedWithinTheConfiguredTimePlusOneCycle) {
  // Producer every 100 ms, consumer timeout 250 ms, checked every 1 ms cycle.
  HeartbeatConsumer consumer(4, 250);
  std::int64_t t = 0;
  consumer.on_frame(heartbeat(4, NmtState::kOperational), t);
  consumer.arm(t);
  std::int64_t last_beat = 0;
  for (; t <= 1000 * kMs; t += kMs) {
    if (t % (100 * kMs) == 0) {
      consumer.on_frame(heartbeat(4, NmtState::kOperational), t);
      last_beat = t;
    }
    ASSERT_EQ(consumer.check(t), rt::Status::kOk) << t;
  }
  // The node goes silent after its beat at 1000 ms.
  std::int64_t detected = -1;
  for (; t <= 2000 * kMs; t += kMs) {
    if (consumer.check(t) == rt::Status::kFault) {
      detected = t;
      break;
    }
  }
  ASSERT_GT(detected, 0);
  EXPECT_GT(detected - last_beat, 250 * kMs);
  EXPECT_LE(detected - last_beat, 250 * kMs + 1 * kMs);
  EXPECT_EQ(consumer.fault(), HeartbeatFault::kTimeout);
  EXPECT_STREQ(consumer.fault_reason().text,
               "node 4: heartbeat lost (none for 251.0 ms, timeout 250.0 ms)");
}

TEST(HeartbeatConsumer, BootUpMidRunIsAFault) {
  HeartbeatConsumer consumer(4, 250);
  consumer.on_frame(heartbeat(4, NmtState::kBootUp), 0);  // before the run: expected
  EXPECT_TRUE(consumer.boot_up_seen());
  consumer.arm(10 * kMs);
  EXPECT_EQ(consumer.check(10 * kMs), rt::Status::kOk);
  consumer.on_frame(heartbeat(4, NmtState::kBootUp), 20 * kMs);
  EXPECT_EQ(consumer.check(21 * kMs), rt::Status::kFault);
  EXPECT_EQ(consumer.fault(), HeartbeatFault::kRebooted);
  EXPECT_NE(
      std::string(consumer.fault_reason().text).find("node 4: boot-up message during the run"),
      std::string::npos);
}

TEST(HeartbeatConsumer, LeavingOperationalIsAFaultAndOtherNodesAreIgnored) {
  HeartbeatConsumer consumer(4, 250);
  consumer.arm(0);
  EXPECT_FALSE(consumer.on_frame(heartbeat(5, NmtState::kBootUp), kMs));
  EXPECT_EQ(consumer.check(kMs), rt::Status::kOk);
  consumer.on_frame(heartbeat(4, NmtState::kPreOperational), 2 * kMs);
  EXPECT_EQ(consumer.check(2 * kMs), rt::Status::kFault);
  EXPECT_STREQ(consumer.fault_reason().text,
               "node 4: left operational (heartbeat reports pre-operational, byte 0x7F)");
}

TEST(Emcy, FrameLayoutAndReportWithCodeAndRegister) {
  EmcyMessage message;
  message.error_code = 0x2310;
  message.error_register = 0x03;
  message.vendor = {1, 2, 3, 4, 5};
  const can::CanFrame frame = make_emcy_frame(3, message);
  EXPECT_EQ(frame.id, 0x083u);
  ASSERT_EQ(frame.len, 8);
  EXPECT_EQ(frame.data[0], 0x10);
  EXPECT_EQ(frame.data[1], 0x23);
  EXPECT_EQ(frame.data[2], 0x03);
  EXPECT_EQ(frame.data[7], 5);

  EmcyConsumer consumer(3);
  EXPECT_EQ(consumer.status(), rt::Status::kOk);
  EXPECT_TRUE(consumer.on_frame(frame));
  EXPECT_EQ(consumer.status(), rt::Status::kFault);
  EXPECT_EQ(consumer.last().error_code, 0x2310);
  EXPECT_EQ(consumer.last().error_register, 0x03);
  EXPECT_STREQ(consumer.fault_reason().text,
               "EMCY from node 3: 0x2310 (current, device output side), register 0x03 (generic, "
               "current)");
}

TEST(Emcy, ErrorResetIsReportedNotAFault) {
  EmcyConsumer consumer(3);
  EXPECT_TRUE(consumer.on_frame(make_emcy_frame(3, {})));
  EXPECT_EQ(consumer.status(), rt::Status::kOk);
  EXPECT_STREQ(consumer.last_message().text,
               "EMCY from node 3: 0x0000 (error reset / no error), register 0x00 (none)");
  EXPECT_FALSE(consumer.on_frame(make_emcy_frame(4, {0x8130, 0x11, {}})));
  EXPECT_EQ(consumer.status(), rt::Status::kOk);
}

TEST(Emcy, CodesInWords) {
  EXPECT_STREQ(describe_emcy_code(0x8611), "following error");
  EXPECT_STREQ(describe_emcy_code(0x4210), "device temperature");
  EXPECT_STREQ(describe_emcy_code(0x8130), "life guard or heartbeat error");
  EXPECT_STREQ(describe_emcy_code(0x3210), "voltage inside the device");
  EXPECT_STREQ(describe_emcy_code(0xFF01), "device specific");
}

}  // namespace
}  // namespace moth::drivers::canopen
