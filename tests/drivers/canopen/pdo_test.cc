#include "drivers/canopen/pdo.h"

#include <gtest/gtest.h>

#include <array>
#include <stdexcept>
#include <string>

namespace moth::drivers::canopen {
namespace {

PdoMapping csp_rpdo(std::uint8_t node) {
  const PdoEntry entries[] = {{0x6040, 0, 16, false}, {0x607A, 0, 32, true}};
  return make_pdo_mapping("RPDO1", 0x200 + node, 1, entries);
}

TEST(Pdo, CspRpdoBytesAreControlwordThenTargetLittleEndian) {
  const PdoMapping mapping = csp_rpdo(3);
  EXPECT_EQ(mapping.byte_length(), 6);
  can::CanFrame frame;
  // -123456 = 0xFFFE1DC0.
  ASSERT_EQ(encode_pdo(mapping, std::array<std::int64_t, 2>{0x000F, -123456}, frame),
            PdoStatus::kOk);
  EXPECT_EQ(frame.id, 0x203u);
  ASSERT_EQ(frame.len, 6);
  const std::array<std::uint8_t, 6> expected{0x0F, 0x00, 0xC0, 0x1D, 0xFE, 0xFF};
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(frame.data[i], expected[i]) << i;

  std::array<std::int64_t, 2> values{};
  ASSERT_EQ(decode_pdo(mapping, frame, values), PdoStatus::kOk);
  EXPECT_EQ(values[0], 0x000F);
  EXPECT_EQ(values[1], -123456);
}

TEST(Pdo, BitFieldsPackFromBitZeroInMappingOrder) {
  // 1 + 7 + 12 (signed) + 4 + 8 = 32 bits.
  const PdoEntry entries[] = {{0x2000, 1, 1, false},
                              {0x2000, 2, 7, false},
                              {0x2000, 3, 12, true},
                              {0x2000, 4, 4, false},
                              {0x2000, 5, 8, false}};
  const PdoMapping mapping = make_pdo_mapping("test", 0x181, 1, entries);
  EXPECT_EQ(mapping.total_bits(), 32u);
  EXPECT_EQ(mapping.byte_length(), 4);
  can::CanFrame frame;
  // Hand layout: bit 0 = 1; bits 1..7 = 0x55; bits 8..19 = -2 (0xFFE); bits 20..23 = 0x9;
  // bits 24..31 = 0xA5. Word = 0xA59FFEAB -> bytes AB FE 9F A5.
  ASSERT_EQ(encode_pdo(mapping, std::array<std::int64_t, 5>{1, 0x55, -2, 0x9, 0xA5}, frame),
            PdoStatus::kOk);
  ASSERT_EQ(frame.len, 4);
  EXPECT_EQ(frame.data[0], 0xAB);
  EXPECT_EQ(frame.data[1], 0xFE);
  EXPECT_EQ(frame.data[2], 0x9F);
  EXPECT_EQ(frame.data[3], 0xA5);
  std::array<std::int64_t, 5> values{};
  ASSERT_EQ(decode_pdo(mapping, frame, values), PdoStatus::kOk);
  EXPECT_EQ(values, (std::array<std::int64_t, 5>{1, 0x55, -2, 0x9, 0xA5}));
}

TEST(Pdo, MappingOverEightBytesIsAConfigureTimeError) {
  const PdoEntry entries[] = {
      {0x6040, 0, 16, false}, {0x607A, 0, 32, true}, {0x60FF, 0, 32, true}};  // 80 bits
  try {
    (void)make_pdo_mapping("node 3 RPDO1", 0x203, 1, entries);
    FAIL() << "an 80-bit mapping was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()), "node 3 RPDO1 maps 80 bits; a classical frame carries 64");
  }
  const PdoEntry too_long[] = {{0x2000, 0, 33, false}};
  EXPECT_THROW((void)make_pdo_mapping("x", 0x181, 1, too_long), std::invalid_argument);
  EXPECT_THROW((void)make_pdo_mapping("x", 0x800, 1, {}), std::invalid_argument);  // 12 bits
}

TEST(Pdo, RefusesOutOfRangeValuesShortFramesAndOtherIds) {
  const PdoMapping mapping = csp_rpdo(3);
  can::CanFrame frame;
  EXPECT_EQ(encode_pdo(mapping, std::array<std::int64_t, 2>{0x10000, 0}, frame),
            PdoStatus::kOutOfRange);
  EXPECT_EQ(encode_pdo(mapping, std::array<std::int64_t, 2>{0, 2147483648LL}, frame),
            PdoStatus::kOutOfRange);
  EXPECT_EQ(encode_pdo(mapping, std::array<std::int64_t, 1>{0}, frame), PdoStatus::kCountMismatch);
  ASSERT_EQ(encode_pdo(mapping, std::array<std::int64_t, 2>{6, 7}, frame), PdoStatus::kOk);
  std::array<std::int64_t, 2> values{};
  can::CanFrame short_frame = frame;
  short_frame.len = 5;
  EXPECT_EQ(decode_pdo(mapping, short_frame, values), PdoStatus::kWrongLength);
  can::CanFrame other = frame;
  other.id = 0x204;
  EXPECT_EQ(decode_pdo(mapping, other, values), PdoStatus::kWrongId);
  // Extra bytes are allowed and ignored.
  can::CanFrame longer = frame;
  longer.len = 8;
  longer.data[7] = 0xEE;
  ASSERT_EQ(decode_pdo(mapping, longer, values), PdoStatus::kOk);
  EXPECT_EQ(values[1], 7);
}

}  // namespace
}  // namespace moth::drivers::canopen
