#pragma once
// The F/T sensor's CAN protocol as data: which identifiers it uses, where each value sits in a
// sample, how counts scale to N and Nm, and the command codes. The default is laid out the way
// Robotous RFT sensors do it (drivers/README.md, "F/T sensor"); another sensor's layout is
// another FtLayout, read from the rig config, with no code change.
//
// A sample is two classical 8-byte frames, sample_ids[0] ("first") then sample_ids[1]
// ("second"). Offsets count in the 16-byte sample formed by the first frame's data followed by
// the second's, so a value may straddle the two frames (the RFT's Tx does). Each axis is a
// big-endian (high byte first) two's-complement int16; the status byte holds one overload bit
// per axis.
#include <array>
#include <cstddef>
#include <cstdint>

namespace moth::drivers::ft {

inline constexpr int kAxes = 6;                  // Fx Fy Fz Tx Ty Tz
inline constexpr std::size_t kFrameBytes = 8;    // classical frames, always 8 data bytes
inline constexpr std::size_t kSampleBytes = 16;  // the two frames of one sample
inline constexpr int kNoTag = -1;

struct FtLayout {
  std::uint32_t command_id = 0x064;                       // host -> sensor
  std::array<std::uint32_t, 2> sample_ids{0x001, 0x002};  // sensor -> host: first, second
  // Byte offset of each axis' high byte in the 16-byte sample (low byte at offset + 1).
  std::array<std::uint8_t, kAxes> value_offset{1, 3, 5, 7, 9, 11};
  std::uint8_t status_offset = 13;
  // The status bit that flags an overload of each axis (0: the sensor reports none for it).
  std::array<std::uint8_t, kAxes> overload_mask{0x01, 0x02, 0x04, 0x08, 0x10, 0x20};
  // A byte of the sample with a fixed value (the RFT's response code), checked on receive;
  // kNoTag: none.
  int tag_offset = 0;
  std::uint8_t tag_value = 0x0B;
  // Divisors: counts per N (Fx Fy Fz) and counts per Nm (Tx Ty Tz). One count is the quantum.
  // 16 and 500 put the slave rig's range (660/660/1980 N, 60 Nm) inside int16 with headroom
  // (full scale +-2047.9 N, +-65.5 Nm); see drivers/README.md for why.
  double counts_per_N = 16.0;
  double counts_per_Nm = 500.0;
  // Command frames: byte 0 is the code; the bias command's byte 1 is 1 (set) or 0 (clear).
  std::uint8_t start_code = 0x0B;  // start continuous output (one sample per SYNC)
  std::uint8_t stop_code = 0x0C;
  std::uint8_t bias_code = 0x11;
};

// The Robotous-RFT-like default (the values above).
inline FtLayout rft_like_layout() { return FtLayout{}; }

// Throws std::invalid_argument naming the field: identifiers outside 11 bits or not distinct,
// offsets outside the sample or overlapping, duplicate overload bits, non-positive or
// non-finite divisors, command codes not distinct.
void validate(const FtLayout& layout);

// Counts per unit of axis i (counts_per_N for 0..2, counts_per_Nm for 3..5).
[[nodiscard]] inline double counts_per_unit(const FtLayout& layout, int axis) noexcept {
  return axis < 3 ? layout.counts_per_N : layout.counts_per_Nm;
}

// "Fx" .. "Tz", and the unit of axis i.
[[nodiscard]] const char* axis_name(int axis) noexcept;
[[nodiscard]] const char* axis_unit(int axis) noexcept;

}  // namespace moth::drivers::ft
