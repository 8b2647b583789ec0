// The F/T frames byte for byte against a layout worked out by hand, the scaling round trip, and
// layout validation.
#include "drivers/ft/ft_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "drivers/ft/ft_layout.h"

namespace moth::drivers::ft {
namespace {

TEST(FtCodec, RftLikeFramesMatchTheHandComputedLayout) {
  const FtLayout layout = rft_like_layout();
  FtSample sample;
  sample.counts = {0x1234, -2, 1000, -300, 7, -32768};
  sample.status = 0x04;  // Fz overload
  can::CanFrame first, second;
  encode_sample(layout, sample, first, second);
  // Sample bytes: 0 tag 0x0B; 1-2 Fx 0x1234; 3-4 Fy 0xFFFE; 5-6 Fz 0x03E8; 7-8 Tx 0xFED4
  // (straddles the frames); 9-10 Ty 0x0007; 11-12 Tz 0x8000; 13 status; 14-15 zero.
  const std::uint8_t want_first[8] = {0x0B, 0x12, 0x34, 0xFF, 0xFE, 0x03, 0xE8, 0xFE};
  const std::uint8_t want_second[8] = {0xD4, 0x00, 0x07, 0x80, 0x00, 0x04, 0x00, 0x00};
  EXPECT_EQ(first.id, 0x001u);
  EXPECT_EQ(second.id, 0x002u);
  ASSERT_EQ(first.len, 8);
  ASSERT_EQ(second.len, 8);
  EXPECT_FALSE(first.fd || first.extended || second.fd || second.extended);
  for (int b = 0; b < 8; ++b) {
    EXPECT_EQ(first.data[b], want_first[b]) << "first frame byte " << b;
    EXPECT_EQ(second.data[b], want_second[b]) << "second frame byte " << b;
  }
  FtSample back;
  ASSERT_EQ(decode_sample(layout, first, second, back), DecodeResult::kOk);
  EXPECT_EQ(back.counts, sample.counts);
  EXPECT_EQ(back.status, 0x04);
  EXPECT_EQ(overloaded_axes(layout, back.status), 0x04);  // axis 2 = Fz
}

TEST(FtCodec, CommandFrames) {
  const FtLayout layout = rft_like_layout();
  can::CanFrame frame;
  encode_command(layout, FtCommand::kStart, frame);
  EXPECT_EQ(frame.id, 0x064u);
  EXPECT_EQ(frame.len, 8);
  EXPECT_EQ(frame.data[0], 0x0B);
  EXPECT_EQ(decode_command(layout, frame), FtCommand::kStart);
  encode_command(layout, FtCommand::kSetBias, frame);
  EXPECT_EQ(frame.data[0], 0x11);
  EXPECT_EQ(frame.data[1], 1);
  EXPECT_EQ(decode_command(layout, frame), FtCommand::kSetBias);
  encode_command(layout, FtCommand::kClearBias, frame);
  EXPECT_EQ(frame.data[1], 0);
  EXPECT_EQ(decode_command(layout, frame), FtCommand::kClearBias);
  encode_command(layout, FtCommand::kStop, frame);
  EXPECT_EQ(frame.data[0], 0x0C);
  EXPECT_EQ(decode_command(layout, frame), FtCommand::kStop);
  frame.data[0] = 0x77;
  EXPECT_EQ(decode_command(layout, frame), FtCommand::kNone);
}

TEST(FtCodec, ScalingRoundTripIsWithinHalfACount) {
  const FtLayout layout = rft_like_layout();
  // 1/16 N and 1/500 Nm per count; values across the slave rig's range (660/660/1980 N, 60 Nm).
  double worst[kAxes] = {};
  for (int k = 0; k <= 1000; ++k) {
    const double s = std::sin(0.37 * k), c = std::cos(0.91 * k);
    const Wrench wrench = {660 * s, -660 * c, 1980 * s * c, 60 * c, -60 * s, 59.99 * s * s};
    Counts counts;
    ASSERT_EQ(counts_of(layout, wrench, counts), 0) << "no saturation inside the range";
    FtSample sample{counts, 0};
    can::CanFrame first, second;
    encode_sample(layout, sample, first, second);
    FtSample back;
    ASSERT_EQ(decode_sample(layout, first, second, back), DecodeResult::kOk);
    const Wrench decoded = wrench_of(layout, back.counts);
    for (int i = 0; i < kAxes; ++i)
      worst[i] = std::max(worst[i], std::abs(decoded[i] - wrench[i]) * counts_per_unit(layout, i));
  }
  for (int i = 0; i < kAxes; ++i) EXPECT_LE(worst[i], 0.5 + 1e-9) << axis_name(i) << " in counts";
}

TEST(FtCodec, SaturatesBeyondInt16AndSaysWhich) {
  const FtLayout layout = rft_like_layout();
  Counts counts;
  const Wrench wrench = {2100.0, -2100.0, 1.0, 66.0, -70.0, 0.0};  // 33600, -33600, 33000, -35000
  EXPECT_EQ(counts_of(layout, wrench, counts), 0b011011);
  EXPECT_EQ(counts[0], 32767);
  EXPECT_EQ(counts[1], -32768);
  EXPECT_EQ(counts[2], 16);
  EXPECT_EQ(counts[3], 32767);
  EXPECT_EQ(counts[4], -32768);
}

TEST(FtCodec, AnotherSensorsLayoutFits) {
  // Forces in the first frame, torques in the second, status in the second's byte 6, no tag.
  FtLayout layout;
  layout.command_id = 0x300;
  layout.sample_ids = {0x301, 0x302};
  layout.value_offset = {0, 2, 4, 8, 10, 12};
  layout.status_offset = 14;
  layout.overload_mask = {0x80, 0x40, 0x20, 0x10, 0x08, 0x04};
  layout.tag_offset = kNoTag;
  layout.counts_per_N = 100.0;
  layout.counts_per_Nm = 2000.0;
  ASSERT_NO_THROW(validate(layout));
  FtSample sample{{100, -100, 0x0102, 2000, -1, 0}, status_of_overload(layout, 0b000101)};
  EXPECT_EQ(sample.status, 0x80 | 0x20);
  can::CanFrame first, second;
  encode_sample(layout, sample, first, second);
  EXPECT_EQ(first.data[4], 0x01);
  EXPECT_EQ(first.data[5], 0x02);
  EXPECT_EQ(second.data[0], 0x07);  // 2000 = 0x07D0
  EXPECT_EQ(second.data[1], 0xD0);
  EXPECT_EQ(second.data[6], 0xA0);
  FtSample back;
  ASSERT_EQ(decode_sample(layout, first, second, back), DecodeResult::kOk);
  const Wrench w = wrench_of(layout, back.counts);
  EXPECT_DOUBLE_EQ(w[0], 1.0);
  EXPECT_DOUBLE_EQ(w[3], 1.0);
  EXPECT_DOUBLE_EQ(w[4], -0.0005);
  EXPECT_EQ(overloaded_axes(layout, back.status), 0b000101);
}

TEST(FtCodec, MalformedPairsAreRefused) {
  const FtLayout layout = rft_like_layout();
  FtSample sample;
  can::CanFrame first, second;
  encode_sample(layout, sample, first, second);
  FtSample back;
  can::CanFrame shorter = second;
  shorter.len = 7;
  EXPECT_EQ(decode_sample(layout, first, shorter, back), DecodeResult::kWrongLength);
  can::CanFrame untagged = first;
  untagged.data[0] = 0x0A;
  EXPECT_EQ(decode_sample(layout, untagged, second, back), DecodeResult::kWrongTag);
  EXPECT_EQ(decode_sample(layout, second, first, back), DecodeResult::kWrongId);
}

std::string error_of(const FtLayout& layout) {
  try {
    validate(layout);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(FtLayoutValidation, NamesTheField) {
  FtLayout layout;
  layout.value_offset[3] = 12;  // overlaps Tz (11-12)
  EXPECT_NE(error_of(layout).find("value_offset[5]: expected bytes not used by another field, got "
                                  "byte 12, used by value_offset[3]"),
            std::string::npos)
      << error_of(layout);
  layout = FtLayout{};
  layout.status_offset = 16;
  EXPECT_NE(error_of(layout).find("status_offset: expected an offset within the 16-byte sample"),
            std::string::npos);
  layout = FtLayout{};
  layout.sample_ids[1] = layout.command_id;
  EXPECT_NE(error_of(layout).find("sample_ids[1]: expected an id distinct from command_id"),
            std::string::npos);
  layout = FtLayout{};
  layout.counts_per_Nm = 0.0;
  EXPECT_NE(error_of(layout).find("counts_per_Nm: expected a positive number"), std::string::npos);
  layout = FtLayout{};
  layout.overload_mask[1] = 0x03;
  EXPECT_NE(error_of(layout).find("overload_mask[1]: expected a single bit"), std::string::npos);
  layout = FtLayout{};
  layout.command_id = 0x800;
  EXPECT_NE(error_of(layout).find("command_id: expected an 11-bit identifier"), std::string::npos);
  EXPECT_EQ(error_of(FtLayout{}), "");
}

}  // namespace
}  // namespace moth::drivers::ft
