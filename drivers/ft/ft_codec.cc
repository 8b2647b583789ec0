#include "drivers/ft/ft_codec.h"

#include <cmath>

namespace moth::drivers::ft {
namespace {
std::uint8_t sample_byte(const can::CanFrame& first, const can::CanFrame& second,
                         int offset) noexcept {
  return offset < static_cast<int>(kFrameBytes) ? first.data[offset]
                                                : second.data[offset - kFrameBytes];
}
void put_byte(can::CanFrame& first, can::CanFrame& second, int offset,
              std::uint8_t value) noexcept {
  if (offset < static_cast<int>(kFrameBytes))
    first.data[offset] = value;
  else
    second.data[offset - kFrameBytes] = value;
}
void start_frame(std::uint32_t id, can::CanFrame& frame) noexcept {
  frame = can::CanFrame{};
  frame.id = id;
  frame.len = kFrameBytes;
}
}  // namespace

std::uint8_t counts_of(const FtLayout& layout, const Wrench& wrench, Counts& counts) noexcept {
  std::uint8_t saturated = 0;
  for (int i = 0; i < kAxes; ++i) {
    const double scaled = std::round(wrench[i] * counts_per_unit(layout, i));
    if (!(scaled <= 32767.0) || !(scaled >= -32768.0)) {  // NaN saturates high
      saturated |= static_cast<std::uint8_t>(1u << i);
      counts[i] = scaled < 0.0 ? std::int16_t{-32768} : std::int16_t{32767};
    } else {
      counts[i] = static_cast<std::int16_t>(scaled);
    }
  }
  return saturated;
}

Wrench wrench_of(const FtLayout& layout, const Counts& counts) noexcept {
  Wrench wrench{};
  for (int i = 0; i < kAxes; ++i) wrench[i] = counts[i] / counts_per_unit(layout, i);
  return wrench;
}

std::uint8_t status_of_overload(const FtLayout& layout, std::uint8_t axes) noexcept {
  std::uint8_t status = 0;
  for (int i = 0; i < kAxes; ++i) {
    if ((axes >> i) & 1u) status |= layout.overload_mask[i];
  }
  return status;
}

std::uint8_t overloaded_axes(const FtLayout& layout, std::uint8_t status) noexcept {
  std::uint8_t axes = 0;
  for (int i = 0; i < kAxes; ++i) {
    if ((status & layout.overload_mask[i]) != 0) axes |= static_cast<std::uint8_t>(1u << i);
  }
  return axes;
}

void encode_sample(const FtLayout& layout, const FtSample& sample, can::CanFrame& first,
                   can::CanFrame& second) noexcept {
  start_frame(layout.sample_ids[0], first);
  start_frame(layout.sample_ids[1], second);
  for (int i = 0; i < kAxes; ++i) {
    const auto raw = static_cast<std::uint16_t>(sample.counts[i]);
    put_byte(first, second, layout.value_offset[i], static_cast<std::uint8_t>(raw >> 8));
    put_byte(first, second, layout.value_offset[i] + 1, static_cast<std::uint8_t>(raw & 0xFF));
  }
  put_byte(first, second, layout.status_offset, sample.status);
  if (layout.tag_offset != kNoTag) put_byte(first, second, layout.tag_offset, layout.tag_value);
}

const char* to_string(DecodeResult result) noexcept {
  switch (result) {
    case DecodeResult::kOk:
      return "ok";
    case DecodeResult::kWrongId:
      return "wrong identifier";
    case DecodeResult::kWrongLength:
      return "not 8 data bytes";
    case DecodeResult::kWrongTag:
      return "wrong tag byte";
  }
  return "?";
}

DecodeResult decode_sample(const FtLayout& layout, const can::CanFrame& first,
                           const can::CanFrame& second, FtSample& sample) noexcept {
  if (first.id != layout.sample_ids[0] || second.id != layout.sample_ids[1] || first.extended ||
      second.extended || first.remote || second.remote)
    return DecodeResult::kWrongId;
  if (first.len != kFrameBytes || second.len != kFrameBytes) return DecodeResult::kWrongLength;
  if (layout.tag_offset != kNoTag &&
      sample_byte(first, second, layout.tag_offset) != layout.tag_value)
    return DecodeResult::kWrongTag;
  for (int i = 0; i < kAxes; ++i) {
    const int at = layout.value_offset[i];
    const auto raw = static_cast<std::uint16_t>((sample_byte(first, second, at) << 8) |
                                                sample_byte(first, second, at + 1));
    sample.counts[i] = static_cast<std::int16_t>(raw);
  }
  sample.status = sample_byte(first, second, layout.status_offset);
  return DecodeResult::kOk;
}

const char* to_string(FtCommand command) noexcept {
  switch (command) {
    case FtCommand::kNone:
      return "none";
    case FtCommand::kStart:
      return "start";
    case FtCommand::kStop:
      return "stop";
    case FtCommand::kSetBias:
      return "set bias";
    case FtCommand::kClearBias:
      return "clear bias";
  }
  return "?";
}

void encode_command(const FtLayout& layout, FtCommand command, can::CanFrame& frame) noexcept {
  start_frame(layout.command_id, frame);
  switch (command) {
    case FtCommand::kStart:
      frame.data[0] = layout.start_code;
      break;
    case FtCommand::kStop:
      frame.data[0] = layout.stop_code;
      break;
    case FtCommand::kSetBias:
    case FtCommand::kClearBias:
      frame.data[0] = layout.bias_code;
      frame.data[1] = command == FtCommand::kSetBias ? 1 : 0;
      break;
    case FtCommand::kNone:
      frame.len = 0;
      break;
  }
}

FtCommand decode_command(const FtLayout& layout, const can::CanFrame& frame) noexcept {
  if (frame.id != layout.command_id || frame.extended || frame.remote || frame.len == 0)
    return FtCommand::kNone;
  const std::uint8_t code = frame.data[0];
  if (code == layout.start_code) return FtCommand::kStart;
  if (code == layout.stop_code) return FtCommand::kStop;
  if (code == layout.bias_code) {
    if (frame.len < 2) return FtCommand::kNone;
    return frame.data[1] != 0 ? FtCommand::kSetBias : FtCommand::kClearBias;
  }
  return FtCommand::kNone;
}

}  // namespace moth::drivers::ft
