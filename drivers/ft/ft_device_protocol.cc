#include "drivers/ft/ft_device_protocol.h"

namespace moth::drivers::ft {

void FtDeviceProtocol::configure(const FtLayout& layout) {
  validate(layout);
  layout_ = layout;
  reset();
}

void FtDeviceProtocol::reset() noexcept {
  queued_ = 0;
  streaming_ = false;
  bias_active_ = false;
  bias_pending_ = false;
  bias_counts_.fill(0);
  unknown_commands_ = 0;
  dropped_commands_ = 0;
}

bool FtDeviceProtocol::on_frame(const can::CanFrame& frame) noexcept {
  if (frame.id != layout_.command_id || frame.extended || frame.error) return false;
  const FtCommand command = decode_command(layout_, frame);
  if (command == FtCommand::kNone) {
    ++unknown_commands_;
  } else if (queued_ == kMaxQueuedCommands) {
    ++dropped_commands_;
  } else {
    queue_[queued_++] = command;
  }
  return true;
}

void FtDeviceProtocol::latch() noexcept {
  for (int i = 0; i < queued_; ++i) {
    switch (queue_[i]) {
      case FtCommand::kStart:
        streaming_ = true;
        break;
      case FtCommand::kStop:
        streaming_ = false;
        break;
      case FtCommand::kSetBias:
        bias_pending_ = true;
        break;
      case FtCommand::kClearBias:
        bias_pending_ = false;
        bias_active_ = false;
        bias_counts_.fill(0);
        break;
      case FtCommand::kNone:
        break;
    }
  }
  queued_ = 0;
}

bool FtDeviceProtocol::encode(const Counts& raw, std::uint8_t overloaded_axes, can::CanFrame& first,
                              can::CanFrame& second) noexcept {
  if (bias_pending_) {  // taken from a measurement even while stopped
    bias_counts_ = raw;
    bias_active_ = true;
    bias_pending_ = false;
  }
  if (!streaming_) return false;
  FtSample sample;
  for (int i = 0; i < kAxes; ++i) {
    int value = raw[i] - bias_counts_[i];
    if (value > 32767) value = 32767;
    if (value < -32768) value = -32768;
    sample.counts[i] = static_cast<std::int16_t>(value);
  }
  sample.status = status_of_overload(layout_, overloaded_axes);
  encode_sample(layout_, sample, first, second);
  return true;
}

bool FtDeviceProtocol::encode_wrench(const Wrench& wrench_S, std::uint8_t overloaded_axes,
                                     can::CanFrame& first, can::CanFrame& second) noexcept {
  Counts counts;
  const std::uint8_t saturated = counts_of(layout_, wrench_S, counts);
  return encode(counts, static_cast<std::uint8_t>(overloaded_axes | saturated), first, second);
}

}  // namespace moth::drivers::ft
