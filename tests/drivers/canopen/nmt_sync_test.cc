#include <gtest/gtest.h>

#include "drivers/canopen/nmt.h"
#include "drivers/canopen/sync.h"

namespace moth::drivers::canopen {
namespace {

TEST(Nmt, CommandFramesAreCommandThenNode) {
  const can::CanFrame start = make_nmt_command(NmtCommand::kStart, 5);
  EXPECT_EQ(start.id, 0x000u);
  ASSERT_EQ(start.len, 2);
  EXPECT_EQ(start.data[0], 0x01);
  EXPECT_EQ(start.data[1], 5);
  EXPECT_EQ(make_nmt_command(NmtCommand::kStop, 0).data[0], 0x02);
  EXPECT_EQ(make_nmt_command(NmtCommand::kEnterPreOperational, 1).data[0], 0x80);
  EXPECT_EQ(make_nmt_command(NmtCommand::kResetNode, 1).data[0], 0x81);
  EXPECT_EQ(make_nmt_command(NmtCommand::kResetCommunication, 1).data[0], 0x82);
  EXPECT_THROW((void)make_nmt_command(NmtCommand::kStart, 128), std::invalid_argument);
}

TEST(Nmt, SlaveBootsAndFollowsCommands) {
  NmtSlave slave(5);
  EXPECT_TRUE(slave.initialising());
  EXPECT_FALSE(slave.on_frame(make_nmt_command(NmtCommand::kStart, 5)));  // not booted yet
  const can::CanFrame boot_up = slave.boot();
  EXPECT_EQ(boot_up.id, 0x705u);
  ASSERT_EQ(boot_up.len, 1);
  EXPECT_EQ(boot_up.data[0], 0x00);
  EXPECT_EQ(slave.state(), NmtState::kPreOperational);
  EXPECT_FALSE(slave.on_frame(make_nmt_command(NmtCommand::kStart, 6)));  // another node
  EXPECT_EQ(slave.state(), NmtState::kPreOperational);
  EXPECT_TRUE(slave.on_frame(make_nmt_command(NmtCommand::kStart, 5)));
  EXPECT_EQ(slave.state(), NmtState::kOperational);
  EXPECT_TRUE(slave.on_frame(make_nmt_command(NmtCommand::kStop, 0)));  // broadcast
  EXPECT_EQ(slave.state(), NmtState::kStopped);
  EXPECT_TRUE(slave.on_frame(make_nmt_command(NmtCommand::kResetCommunication, 5)));
  EXPECT_TRUE(slave.initialising());
  EXPECT_EQ(slave.take_reset_request(), NmtCommand::kResetCommunication);
  EXPECT_EQ(slave.take_reset_request(), std::nullopt);
}

TEST(Sync, CounterRunsOneTo240AndWraps) {
  SyncProducer producer;
  for (int k = 1; k <= 240; ++k) {
    const can::CanFrame frame = producer.next_frame();
    ASSERT_EQ(frame.id, 0x080u);
    ASSERT_EQ(frame.len, 1);
    ASSERT_EQ(frame.data[0], k);
  }
  EXPECT_EQ(producer.next_frame().data[0], 1);
  EXPECT_EQ(producer.next_frame().data[0], 2);
  EXPECT_EQ(producer.frames_made(), 242u);
  EXPECT_THROW(SyncProducer(241), std::invalid_argument);
}

TEST(Sync, ConsumerReportsCounterAndSkips) {
  SyncProducer producer;
  SyncConsumer consumer;
  for (int k = 0; k < 239; ++k) {
    const SyncEvent event = consumer.on_frame(producer.next_frame());
    ASSERT_TRUE(event.is_sync);
    ASSERT_EQ(event.skipped, 0);
  }
  (void)producer.next_frame();                                           // 240 lost
  (void)producer.next_frame();                                           // 1 lost
  const SyncEvent after_gap = consumer.on_frame(producer.next_frame());  // 2
  EXPECT_EQ(after_gap.counter, 2);
  EXPECT_EQ(after_gap.skipped, 2);
  EXPECT_EQ(consumer.skipped_total(), 2u);
  EXPECT_FALSE(consumer.on_frame(make_nmt_command(NmtCommand::kStart, 1)).is_sync);
}

}  // namespace
}  // namespace moth::drivers::canopen
