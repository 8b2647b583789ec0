#include "drivers/can/in_process_bus.h"

#include <gtest/gtest.h>
#include <linux/can/error.h>

#include <array>

#include "can_test_util.h"
#include "rt/core/alloc_guard.h"

namespace moth::drivers::can {
namespace {

using test::data_frame;

// Reads what the endpoint holds (at most 16 frames here).
std::vector<CanFrame> drain(Transport& endpoint) {
  std::array<CanFrame, 16> buffer{};
  const IoResult got = endpoint.receive(buffer);
  EXPECT_EQ(got.status, CanStatus::kOk);
  return {buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(got.count)};
}

TEST(InProcessBus, BroadcastsToEveryOtherEndpointWithTimeAndInterface) {
  InProcessBus bus({{}, {}, {}}, /*interface_index=*/7);
  bus.set_time_ns(1'000'000);
  const std::array<CanFrame, 2> frames{data_frame(0x181, 6, 10), data_frame(0x281, 2, 20)};
  const IoResult sent = bus.endpoint(0).send(frames);
  EXPECT_EQ(sent.status, CanStatus::kOk);
  EXPECT_EQ(sent.count, 2u);

  EXPECT_TRUE(drain(bus.endpoint(0)).empty());  // no self-receive by default
  for (std::size_t e : {1u, 2u}) {
    const std::vector<CanFrame> got = drain(bus.endpoint(e));
    ASSERT_EQ(got.size(), 2u);
    EXPECT_EQ(got[0].id, 0x181u);
    EXPECT_EQ(got[0].len, 6);
    EXPECT_EQ(got[0].data[5], 15);
    EXPECT_EQ(got[1].id, 0x281u);
    EXPECT_EQ(got[1].data[1], 21);
    EXPECT_EQ(got[0].receive_time_ns, 1'000'000);
    EXPECT_EQ(got[0].interface_index, 7);
    EXPECT_EQ(bus.endpoint(e).counters().frames_received, 2u);
  }
  EXPECT_EQ(bus.endpoint(0).counters().frames_sent, 2u);

  bus.set_time_ns(2'000'000);  // the stamp is the time of sending, as the caller gives it
  (void)bus.endpoint(1).send(std::array{data_frame(0x100, 0)});
  EXPECT_EQ(drain(bus.endpoint(2)).at(0).receive_time_ns, 2'000'000);
  EXPECT_EQ(drain(bus.endpoint(0)).size(), 1u);
}

TEST(InProcessBus, FiltersAndInverseFilters) {
  EndpointConfig only_181;
  only_181.filters = {CanFilter::exact(0x181)};
  EndpointConfig all_but_181;
  all_but_181.filters = {CanFilter::exact(0x181).inverted()};
  EndpointConfig none;
  none.filters = {};
  InProcessBus bus({{}, only_181, all_but_181, none});
  (void)bus.endpoint(0).send(
      std::array{data_frame(0x181, 1), data_frame(0x182, 1), data_frame(0x700, 1)});
  const auto got_only = drain(bus.endpoint(1));
  ASSERT_EQ(got_only.size(), 1u);
  EXPECT_EQ(got_only[0].id, 0x181u);
  const auto got_others = drain(bus.endpoint(2));
  ASSERT_EQ(got_others.size(), 2u);
  EXPECT_EQ(got_others[0].id, 0x182u);
  EXPECT_EQ(got_others[1].id, 0x700u);
  EXPECT_TRUE(drain(bus.endpoint(3)).empty());
}

TEST(InProcessBus, OwnMessagesOnRequest) {
  EndpointConfig own;
  own.receive_own_messages = true;
  InProcessBus bus({own, {}});
  (void)bus.endpoint(0).send(std::array{data_frame(0x10, 1)});
  EXPECT_EQ(drain(bus.endpoint(0)).size(), 1u);
  EXPECT_EQ(drain(bus.endpoint(1)).size(), 1u);
}

TEST(InProcessBus, FullQueueDropsAndCounts) {
  EndpointConfig small;
  small.queue_capacity = 3;
  InProcessBus bus({{}, small});
  std::array<CanFrame, 5> frames{};
  for (std::size_t i = 0; i < frames.size(); ++i) frames[i] = data_frame(0x100 + i, 1);
  const IoResult sent = bus.endpoint(0).send(frames);
  EXPECT_EQ(sent.count, 5u);  // the bus took them; the receiver lost two, as on a real bus
  const auto got = drain(bus.endpoint(1));
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0].id, 0x100u);  // the oldest are kept: a full queue drops the newcomer
  EXPECT_EQ(got[2].id, 0x102u);
  EXPECT_EQ(bus.endpoint(1).counters().receive_dropped, 2u);
  // The ring wraps: after draining, the queue takes three more.
  (void)bus.endpoint(0).send(std::span(frames).first(3));
  EXPECT_EQ(drain(bus.endpoint(1)).size(), 3u);
  EXPECT_EQ(bus.endpoint(1).counters().receive_dropped, 2u);
}

TEST(InProcessBus, InvalidAndFdFramesOnAClassicalEndpoint) {
  EndpointConfig fd;
  fd.fd_frames = true;
  InProcessBus bus({{}, fd, {}});
  CanFrame fd_frame = data_frame(0x123, 0);
  fd_frame.fd = true;
  fd_frame.bit_rate_switch = true;
  fd_frame.len = 64;
  fd_frame.data[63] = 0xAB;
  // A classical endpoint cannot send FD: the batch stops there and the rest count as dropped.
  const IoResult refused =
      bus.endpoint(0).send(std::array{data_frame(1, 1), fd_frame, data_frame(2, 1)});
  EXPECT_EQ(refused.status, CanStatus::kInvalidFrame);
  EXPECT_EQ(refused.count, 1u);
  EXPECT_EQ(bus.endpoint(0).counters().frames_sent, 1u);
  EXPECT_EQ(bus.endpoint(0).counters().send_dropped, 2u);
  (void)drain(bus.endpoint(1));
  (void)drain(bus.endpoint(2));

  // Sent by an FD endpoint, it reaches only FD endpoints (here: none but the sender, which
  // does not self-receive; so send one from endpoint 1 and check the classical ones).
  EXPECT_EQ(bus.endpoint(1).send(std::array{fd_frame}).status, CanStatus::kOk);
  EXPECT_TRUE(drain(bus.endpoint(0)).empty());
  EXPECT_TRUE(drain(bus.endpoint(2)).empty());
}

TEST(InProcessBus, FdRoundTripBetweenFdEndpoints) {
  EndpointConfig fd;
  fd.fd_frames = true;
  InProcessBus bus({fd, fd});
  CanFrame frame = data_frame(0x1ABCDEF, 48, 3);
  frame.extended = true;
  frame.fd = true;
  frame.error_passive = true;
  EXPECT_EQ(bus.endpoint(0).send(std::array{frame}).count, 1u);
  const auto got = drain(bus.endpoint(1));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(got[0].fd && got[0].extended && got[0].error_passive);
  EXPECT_EQ(got[0].len, 48);
  EXPECT_EQ(got[0].data[47], 50);
}

TEST(InProcessBus, ErrorFramesByErrorMaskAndDecoded) {
  EndpointConfig watcher;
  watcher.error_mask = CAN_ERR_BUSOFF | CAN_ERR_CRTL;
  watcher.filters = {};  // error frames bypass the data filters
  InProcessBus bus({{}, watcher, {}});
  CanFrame bus_off;
  bus_off.error = true;
  bus_off.id = CAN_ERR_BUSOFF;
  bus_off.len = CAN_ERR_DLC;
  (void)bus.endpoint(0).send(std::array{bus_off});
  EXPECT_EQ(drain(bus.endpoint(1)).size(), 1u);
  EXPECT_TRUE(drain(bus.endpoint(2)).empty());  // error mask 0: no error frames
  EXPECT_EQ(bus.endpoint(1).counters().error_frames, 1u);
  EXPECT_EQ(bus.endpoint(1).counters().bus_state, BusState::kBusOff);
}

TEST(InProcessBus, SendAndReceiveDoNotAllocate) {
  InProcessBus bus(std::vector<EndpointConfig>(2));
  std::array<CanFrame, 8> frames{};
  for (std::size_t i = 0; i < frames.size(); ++i) frames[i] = data_frame(0x200 + i, 8);
  std::array<CanFrame, 8> received{};
  rt::AllocationCounter counter;
  std::size_t total = 0;
  for (int cycle = 0; cycle < 100; ++cycle) {
    bus.set_time_ns(cycle * 1'000'000LL);
    total += bus.endpoint(0).send(frames).count;
    total += bus.endpoint(1).receive(received).count;
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(total, 1600u);
}

TEST(InProcessBus, ZeroCapacityIsAConfigureError) {
  EndpointConfig bad;
  bad.queue_capacity = 0;
  const std::vector<EndpointConfig> configs{EndpointConfig{}, bad};
  EXPECT_THROW(InProcessBus{configs}, std::invalid_argument);
}

}  // namespace
}  // namespace moth::drivers::can
