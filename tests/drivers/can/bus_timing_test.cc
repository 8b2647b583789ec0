// Worst-case frame times for the bus-load budget, against hand counts.
#include "drivers/can/bus_timing.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace moth::drivers::can {
namespace {

TEST(BusTiming, ClassicalStandardIdIs55Plus10BitsPerByte) {
  // 34 + 8 s stuffed bits, floor((33 + 8 s) / 4) stuff bits, 13 unstuffed (Davis et al. 2007).
  for (std::size_t s = 0; s <= 8; ++s) {
    EXPECT_EQ(classical_worst_case_bits(s, false), 55 + 10 * s) << s << " bytes";
  }
  EXPECT_EQ(classical_worst_case_bits(0, false), 55u);   // SYNC without counter
  EXPECT_EQ(classical_worst_case_bits(1, false), 65u);   // SYNC with its counter
  EXPECT_EQ(classical_worst_case_bits(6, false), 115u);  // CiA 402 RPDO/TPDO, 2 + 4 bytes
  EXPECT_EQ(classical_worst_case_bits(8, false), 135u);
}

TEST(BusTiming, ClassicalExtendedIdIs80Plus10BitsPerByte) {
  for (std::size_t s = 0; s <= 8; ++s) {
    EXPECT_EQ(classical_worst_case_bits(s, true), 80 + 10 * s) << s << " bytes";
  }
}

TEST(BusTiming, ClassicalTimeAtOneMegabit) {
  const FrameCost c = worst_case_frame_cost(8, false, false, false, {1'000'000, 0});
  EXPECT_EQ(c.nominal_bits, 135u);
  EXPECT_EQ(c.data_bits, 0u);
  EXPECT_NEAR(c.time_s, 135e-6, 1e-12);
  EXPECT_NEAR(worst_case_frame_cost(6, false, false, false, {500'000, 0}).time_s, 230e-6, 1e-12);
}

TEST(BusTiming, FdSixtyFourBytesWithBitRateSwitch) {
  // Hand count, 11-bit id, 64 bytes: arbitration SOF..BRS 17 bits + 4 stuff bits, trailer
  // ACK + delimiter + EOF + IFS 12 bits: 33 nominal bits. Data phase ESI + DLC + 512 = 517 bits,
  // dynamic stuff floor((17 + 517 - 1) / 4) - 4 = 129, stuff count + CRC-21 = 25 bits with 8 fixed
  // stuff bits, CRC delimiter 1: 680 bits.
  const FrameCost c = worst_case_frame_cost(64, false, true, true, {1'000'000, 5'000'000});
  EXPECT_EQ(c.nominal_bits, 33u);
  EXPECT_EQ(c.data_bits, 680u);
  EXPECT_NEAR(c.time_s, 33e-6 + 680 / 5e6, 1e-12);
  // Without BRS every bit is at the nominal rate.
  const FrameCost slow = worst_case_frame_cost(64, false, true, false, {1'000'000, 5'000'000});
  EXPECT_EQ(slow.nominal_bits, 713u);
  EXPECT_EQ(slow.data_bits, 0u);
}

TEST(BusTiming, FdSmallFrameUsesCrc17) {
  // 8 bytes: head 69, dynamic stuff floor(85 / 4) - 4 = 17, stuff count + CRC-17 = 21 bits with
  // 7 fixed stuff bits, delimiter 1: 115 data-phase bits.
  const FrameCost c = worst_case_frame_cost(8, false, true, true, {1'000'000, 2'000'000});
  EXPECT_EQ(c.data_bits, 115u);
  EXPECT_EQ(c.nominal_bits, 33u);
}

TEST(BusTiming, RefusesLengthsTheFormatCannotCarry) {
  EXPECT_THROW((void)classical_worst_case_bits(9, false), std::invalid_argument);
  EXPECT_THROW((void)worst_case_frame_cost(13, false, true, true, {1'000'000, 5'000'000}),
               std::invalid_argument);
  EXPECT_THROW((void)worst_case_frame_cost(8, false, false, false, {0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace moth::drivers::can
