// SocketCanTransport on real vcan interfaces (tools/vcan-run -n 4 creates vcan0..vcan3).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <linux/can/error.h>

#include <array>
#include <chrono>
#include <vector>

#include "can_test_util.h"
#include "drivers/can/socketcan_transport.h"

namespace moth::drivers::can {
namespace {

using test::data_frame;

std::int64_t realtime_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

SocketCanOptions on(const char* interface) {
  SocketCanOptions options;
  options.interface = interface;
  return options;
}

std::vector<CanFrame> drain(Transport& transport) {
  std::array<CanFrame, 64> buffer{};
  std::vector<CanFrame> all;
  for (;;) {
    const IoResult got = transport.receive(buffer);
    EXPECT_EQ(got.status, CanStatus::kOk);
    all.insert(all.end(), buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(got.count));
    if (got.count < buffer.size()) return all;
  }
}

TEST(SocketCanVcan, TwoTransportsExchangeFrames) {
  SocketCanTransport a(on("vcan0"));
  SocketCanTransport b(on("vcan0"));
  CanFrame extended = data_frame(0x1234567, 3, 7);
  extended.extended = true;
  CanFrame remote = data_frame(0x601, 0);
  remote.remote = true;
  const std::array frames{data_frame(0x181, 8, 1), extended, remote, data_frame(0x7FF, 0)};
  const std::int64_t before_ns = realtime_now_ns();
  const IoResult sent = a.send(frames);
  ASSERT_EQ(sent.status, CanStatus::kOk);
  ASSERT_EQ(sent.count, frames.size());
  const std::vector<CanFrame> got = drain(b);
  const std::int64_t after_ns = realtime_now_ns();
  ASSERT_EQ(got.size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(got[i].id, frames[i].id) << i;
    EXPECT_EQ(got[i].len, frames[i].len) << i;
    EXPECT_EQ(got[i].extended, frames[i].extended) << i;
    EXPECT_EQ(got[i].remote, frames[i].remote) << i;
    for (std::size_t k = 0; k < frames[i].len; ++k) EXPECT_EQ(got[i].data[k], frames[i].data[k]);
    EXPECT_EQ(got[i].interface_index, b.interface_index());
    // The kernel stamps on arrival, between our two clock readings (same CLOCK_REALTIME).
    EXPECT_GE(got[i].receive_time_ns, before_ns) << i;
    EXPECT_LE(got[i].receive_time_ns, after_ns) << i;
    if (i > 0) {
      EXPECT_GE(got[i].receive_time_ns, got[i - 1].receive_time_ns) << i;
    }
  }
  EXPECT_TRUE(drain(a).empty());  // no own messages by default
  EXPECT_EQ(a.counters().frames_sent, frames.size());
  EXPECT_EQ(b.counters().frames_received, frames.size());
}

TEST(SocketCanVcan, RawFilterPassesOnlyListedIds) {
  SocketCanTransport sender(on("vcan1"));
  SocketCanOptions options = on("vcan1");
  options.filters = {CanFilter::exact(0x181), CanFilter::exact(0x282)};
  SocketCanTransport receiver(options);
  (void)sender.send(std::array{data_frame(0x180, 1), data_frame(0x181, 1), data_frame(0x282, 1),
                               data_frame(0x283, 1)});
  const std::vector<CanFrame> got = drain(receiver);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].id, 0x181u);
  EXPECT_EQ(got[1].id, 0x282u);
}

TEST(SocketCanVcan, FdRoundTrip) {
  SocketCanOptions options = on("vcan2");
  options.fd_frames = true;
  SocketCanTransport a(options);
  SocketCanTransport b(options);
  CanFrame frame = data_frame(0x123, 64, 100);
  frame.fd = true;
  frame.bit_rate_switch = true;
  ASSERT_EQ(a.send(std::array{frame}).count, 1u);
  const std::vector<CanFrame> got = drain(b);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(got[0].fd);
  EXPECT_TRUE(got[0].bit_rate_switch);
  EXPECT_EQ(got[0].len, 64);
  EXPECT_EQ(got[0].data[63], 163);
  // A classical transport refuses FD frames before the kernel sees them.
  SocketCanTransport classical(on("vcan2"));
  EXPECT_EQ(classical.send(std::array{frame}).status, CanStatus::kInvalidFrame);
  EXPECT_EQ(classical.counters().send_dropped, 1u);
}

TEST(SocketCanVcan, MissingInterfaceIsAClearError) {
  try {
    SocketCanTransport transport(on("vcan9"));
    FAIL() << "opened vcan9";
  } catch (const CanOpenError& error) {
    EXPECT_STREQ(error.what(), "no CAN interface 'vcan9'");
  }
}

TEST(SocketCanVcan, FloodIsCountedNeverSilent) {
  // A tiny send buffer and a tiny receive buffer that is not read while the sender floods.
  // vcan hands each frame on at once, so the loss may show on either side (EAGAIN/ENOBUFS on
  // send, or SO_RXQ_OVFL at the receiver); both are counted exactly.
  SocketCanOptions send_options = on("vcan3");
  send_options.send_buffer_bytes = 1;  // the kernel rounds up to its minimum
  SocketCanTransport sender(send_options);
  SocketCanOptions receive_options = on("vcan3");
  receive_options.receive_buffer_bytes = 1;
  SocketCanTransport receiver(receive_options);

  std::array<CanFrame, 64> batch{};
  for (std::size_t i = 0; i < batch.size(); ++i) batch[i] = data_frame(0x100 + i, 8);
  std::uint64_t attempted = 0;
  std::uint64_t queued = 0;
  for (int round = 0; round < 200; ++round) {
    const IoResult result = sender.send(batch);
    attempted += batch.size();
    queued += result.count;
    EXPECT_NE(result.status, CanStatus::kIoError) << sender.last_errno();
  }
  const TransportCounters& sent = sender.counters();
  EXPECT_EQ(sent.frames_sent, queued);
  EXPECT_EQ(sent.frames_sent + sent.send_dropped, attempted);
  if (sent.send_dropped > 0) {
    EXPECT_GT(sent.send_queue_full, 0u);
  }

  std::vector<CanFrame> got = drain(receiver);
  // SO_RXQ_OVFL reports the socket's drop count with the next frame it queues, so drops after
  // the last queued frame are not visible yet: one more frame, sent once the receiver has room,
  // carries the count of everything dropped before it.
  const IoResult last = sender.send(std::array{data_frame(0x7ff, 1)});
  ASSERT_EQ(last.count, 1u);
  attempted += 1;
  queued += 1;
  const std::vector<CanFrame> tail = drain(receiver);
  got.insert(got.end(), tail.begin(), tail.end());
  ASSERT_FALSE(tail.empty());
  EXPECT_EQ(tail.back().id, 0x7ffu);
  EXPECT_EQ(sent.frames_sent, queued);
  EXPECT_EQ(sent.frames_sent + sent.send_dropped, attempted);
  const TransportCounters& received = receiver.counters();
  EXPECT_EQ(received.frames_received, got.size());
  // Every frame the kernel took reached the receiver or is in its drop count; the tiny receive
  // buffer (a few frames) cannot have held 12800.
  EXPECT_EQ(received.frames_received + received.receive_dropped, sent.frames_sent);
  EXPECT_GT(sent.send_dropped + received.receive_dropped, 0u);
  RecordProperty("send_dropped", static_cast<int>(sent.send_dropped));
  RecordProperty("receive_dropped", static_cast<int>(received.receive_dropped));
}

TEST(SocketCanVcan, InjectedErrorFrameIsDecoded) {
  // vcan carries what a raw socket sends, CAN_ERR_FLAG frames included, to sockets whose
  // CAN_RAW_ERR_FILTER has the class bit (the default mask has bus-off).
  SocketCanTransport injector(on("vcan0"));
  SocketCanTransport watcher(on("vcan0"));
  SocketCanOptions deaf_options = on("vcan0");
  deaf_options.error_mask = 0;
  SocketCanTransport deaf(deaf_options);
  CanFrame bus_off;
  bus_off.error = true;
  bus_off.id = CAN_ERR_BUSOFF;
  bus_off.len = CAN_ERR_DLC;
  ASSERT_EQ(injector.send(std::array{bus_off}).status, CanStatus::kOk) << injector.last_errno();
  const std::vector<CanFrame> got = drain(watcher);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(got[0].error);
  EXPECT_EQ(got[0].id, CAN_ERR_BUSOFF);
  EXPECT_EQ(watcher.counters().error_frames, 1u);
  EXPECT_EQ(watcher.counters().bus_state, BusState::kBusOff);
  EXPECT_TRUE(drain(deaf).empty());
}

}  // namespace
}  // namespace moth::drivers::can
