// Error-frame decoding on synthetic frames laid out as SocketCAN's controllers send them.
#include <gtest/gtest.h>
#include <linux/can/error.h>

#include "drivers/can/transport.h"

namespace moth::drivers::can {
namespace {

CanFrame error_frame(std::uint32_t classes, std::uint8_t controller = 0) {
  CanFrame frame;
  frame.error = true;
  frame.id = classes;
  frame.len = CAN_ERR_DLC;
  frame.data[1] = controller;
  return frame;
}

TEST(ErrorFrame, ControllerStatesAndBusOff) {
  TransportCounters counters;
  decode_error_frame(error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_TX_WARNING), counters);
  EXPECT_EQ(counters.bus_state, BusState::kErrorWarning);
  decode_error_frame(error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_PASSIVE), counters);
  EXPECT_EQ(counters.bus_state, BusState::kErrorPassive);
  decode_error_frame(error_frame(CAN_ERR_BUSOFF), counters);
  EXPECT_EQ(counters.bus_state, BusState::kBusOff);
  // A late "back to active" cannot clear bus-off; only a restart does.
  decode_error_frame(error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_ACTIVE), counters);
  EXPECT_EQ(counters.bus_state, BusState::kBusOff);
  decode_error_frame(error_frame(CAN_ERR_RESTARTED), counters);
  EXPECT_EQ(counters.bus_state, BusState::kErrorActive);
  decode_error_frame(error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_OVERFLOW), counters);

  EXPECT_EQ(counters.error_frames, 6u);
  EXPECT_EQ(counters.error_warning_events, 1u);
  EXPECT_EQ(counters.error_passive_events, 1u);
  EXPECT_EQ(counters.bus_off_events, 1u);
  EXPECT_EQ(counters.restarts, 1u);
  EXPECT_EQ(counters.controller_overflows, 1u);
  EXPECT_EQ(counters.bus_state, BusState::kErrorActive);
}

TEST(ErrorFrame, DataFramesAreIgnored) {
  TransportCounters counters;
  CanFrame frame;
  frame.id = CAN_ERR_BUSOFF;  // the same bits in an ordinary frame mean nothing
  decode_error_frame(frame, counters);
  EXPECT_EQ(counters.error_frames, 0u);
  EXPECT_EQ(counters.bus_state, BusState::kErrorActive);
}

}  // namespace
}  // namespace moth::drivers::can
