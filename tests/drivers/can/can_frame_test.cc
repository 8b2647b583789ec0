#include "drivers/can/can_frame.h"

#include <gtest/gtest.h>

#include <cstddef>

namespace moth::drivers::can {
namespace {

TEST(CanFrame, FixedLayout) {
  EXPECT_EQ(sizeof(CanFrame), 88u);
  EXPECT_EQ(offsetof(CanFrame, receive_time_ns), 0u);
  EXPECT_EQ(offsetof(CanFrame, id), 8u);
  EXPECT_EQ(offsetof(CanFrame, interface_index), 12u);
  EXPECT_EQ(offsetof(CanFrame, len), 16u);
  EXPECT_EQ(sizeof(CanFrame::data), kFdMaxData);
}

TEST(CanFrame, Validity) {
  CanFrame frame;
  frame.id = 0x7FF;
  frame.len = 8;
  EXPECT_TRUE(is_valid(frame));
  frame.id = 0x800;  // 12 bits in an 11-bit frame
  EXPECT_FALSE(is_valid(frame));
  frame.extended = true;
  EXPECT_TRUE(is_valid(frame));
  frame.id = 0x2000'0000;  // 30 bits
  EXPECT_FALSE(is_valid(frame));
  frame = CanFrame{};
  frame.len = 9;  // classical CAN carries at most 8 bytes
  EXPECT_FALSE(is_valid(frame));
  frame.fd = true;
  EXPECT_FALSE(is_valid(frame));  // 9 is not an FD length either
  for (int len : {12, 16, 20, 24, 32, 48, 64}) {
    frame.len = static_cast<std::uint8_t>(len);
    EXPECT_TRUE(is_valid(frame)) << len;
  }
  frame.remote = true;  // FD has no remote frames
  EXPECT_FALSE(is_valid(frame));
  frame = CanFrame{};
  frame.bit_rate_switch = true;  // BRS exists only in FD
  EXPECT_FALSE(is_valid(frame));
}

TEST(CanFilter, ExactMatchesOneIdInOneFormat) {
  CanFrame frame;
  frame.id = 0x181;
  const CanFilter filter = CanFilter::exact(0x181);
  EXPECT_TRUE(filter.matches(frame));
  frame.remote = true;  // remote requests for the id match too (RTR is not in the mask)
  EXPECT_TRUE(filter.matches(frame));
  frame.extended = true;  // the same number as a 29-bit id is another identifier
  EXPECT_FALSE(filter.matches(frame));
  EXPECT_TRUE(CanFilter::exact(0x181, true).matches(frame));
  frame = CanFrame{};
  frame.id = 0x182;
  EXPECT_FALSE(filter.matches(frame));
  EXPECT_TRUE(filter.inverted().matches(frame));
  EXPECT_TRUE(CanFilter{}.matches(frame));  // mask 0 matches everything
}

TEST(CanFilter, MaskSelectsARange) {
  // Node ids 1..127 of TPDO1 (0x180 + node): the top four bits fixed.
  const CanFilter tpdo1{0x180, 0x780 | kEffFlag};
  CanFrame frame;
  frame.id = 0x185;
  EXPECT_TRUE(tpdo1.matches(frame));
  frame.id = 0x205;
  EXPECT_FALSE(tpdo1.matches(frame));
  EXPECT_TRUE(tpdo1.inverted().matches(frame));
}

}  // namespace
}  // namespace moth::drivers::can
