#pragma once
// Encoding and decoding of the F/T protocol's frames (layout: ft_layout.h), shared by the host's
// driver and the device side. Pure functions on fixed-size data: allocation-free, RT-safe.
#include <array>
#include <cstdint>

#include "drivers/can/can_frame.h"
#include "drivers/ft/ft_layout.h"

namespace moth::drivers::ft {

using Counts = std::array<std::int16_t, kAxes>;
using Wrench = std::array<double, kAxes>;  // [Fx Fy Fz (N); Tx Ty Tz (Nm)], sensor frame

// One decoded sample: the six values in counts and the status byte.
struct FtSample {
  Counts counts{};
  std::uint8_t status = 0;
};

// Quantises a wrench to counts (round to nearest, ties away from zero), saturating at the int16
// limits. Returns the axes that saturated as a bit mask (bit i: axis i).
[[nodiscard]] std::uint8_t counts_of(const FtLayout& layout, const Wrench& wrench,
                                     Counts& counts) noexcept;
// Counts to N and Nm.
[[nodiscard]] Wrench wrench_of(const FtLayout& layout, const Counts& counts) noexcept;

// The status byte with the overload bits of the axes in `axes` (bit i: axis i) set.
[[nodiscard]] std::uint8_t status_of_overload(const FtLayout& layout, std::uint8_t axes) noexcept;
// The axes (bit i: axis i) whose overload bit is set in `status`.
[[nodiscard]] std::uint8_t overloaded_axes(const FtLayout& layout, std::uint8_t status) noexcept;

// The two frames of one sample (unused bytes 0, the tag written).
void encode_sample(const FtLayout& layout, const FtSample& sample, can::CanFrame& first,
                   can::CanFrame& second) noexcept;

enum class DecodeResult : std::uint8_t { kOk, kWrongId, kWrongLength, kWrongTag };
[[nodiscard]] const char* to_string(DecodeResult result) noexcept;
// The sample in `first` and `second`; `sample` untouched unless kOk.
[[nodiscard]] DecodeResult decode_sample(const FtLayout& layout, const can::CanFrame& first,
                                         const can::CanFrame& second, FtSample& sample) noexcept;

enum class FtCommand : std::uint8_t { kNone, kStart, kStop, kSetBias, kClearBias };
[[nodiscard]] const char* to_string(FtCommand command) noexcept;
// An 8-byte frame on command_id: byte 0 the code, byte 1 the bias flag, the rest 0.
void encode_command(const FtLayout& layout, FtCommand command, can::CanFrame& frame) noexcept;
// kNone for a frame that is not a command (another id, no data, an unknown code).
[[nodiscard]] FtCommand decode_command(const FtLayout& layout, const can::CanFrame& frame) noexcept;

}  // namespace moth::drivers::ft
