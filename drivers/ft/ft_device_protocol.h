#pragma once
// The sensor side of the F/T protocol (no physics): takes the host's commands and turns each
// SYNC's measurement, in counts, into the two frames of a sample. What an emulated sensor
// (plant/devices/ft_sensor_device.h) or a test speaks.
//
//   on_frame(command)  between SYNCs: start / stop / set bias / clear bias are queued;
//   latch()            at SYNC: the queued commands take effect, in the order received;
//   encode(...)        after the measurement: the sample's frames, when streaming.
// Bias: the first sample encoded after a set-bias command is the reference; it and every later
// sample are reported relative to it (so that one reads 0), until a clear-bias command.
// Allocation-free after configure.
#include <array>
#include <cstdint>

#include "drivers/can/can_frame.h"
#include "drivers/ft/ft_codec.h"
#include "drivers/ft/ft_layout.h"

namespace moth::drivers::ft {

class FtDeviceProtocol {
 public:
  static constexpr int kMaxQueuedCommands = 8;

  void configure(const FtLayout& layout);  // throws on a bad layout
  void reset() noexcept;                   // stopped, no bias, queue empty

  // True when `frame` is a command frame for this sensor (known or not; unknown codes and
  // commands beyond the queue's capacity are counted).
  bool on_frame(const can::CanFrame& frame) noexcept;
  void latch() noexcept;

  [[nodiscard]] bool streaming() const noexcept { return streaming_; }
  [[nodiscard]] bool bias_active() const noexcept { return bias_active_; }
  [[nodiscard]] const Counts& bias_counts() const noexcept { return bias_counts_; }

  // The sample of `raw` (counts as measured, before the bias) with the overload bits of
  // `overloaded_axes` (bit i: axis i). Returns false (frames untouched) when not streaming.
  bool encode(const Counts& raw, std::uint8_t overloaded_axes, can::CanFrame& first,
              can::CanFrame& second) noexcept;

  // The same for a wrench in N and Nm, quantised by the divisors (counts_of); an axis beyond
  // int16 is sent saturated with its overload bit set.
  bool encode_wrench(const Wrench& wrench_S, std::uint8_t overloaded_axes, can::CanFrame& first,
                     can::CanFrame& second) noexcept;

  [[nodiscard]] std::uint64_t unknown_commands() const noexcept { return unknown_commands_; }
  [[nodiscard]] std::uint64_t dropped_commands() const noexcept { return dropped_commands_; }
  [[nodiscard]] const FtLayout& layout() const noexcept { return layout_; }

 private:
  FtLayout layout_;
  std::array<FtCommand, kMaxQueuedCommands> queue_{};
  int queued_ = 0;
  bool streaming_ = false;
  bool bias_active_ = false;
  bool bias_pending_ = false;  // the next encoded sample becomes the reference
  Counts bias_counts_{};
  std::uint64_t unknown_commands_ = 0;
  std::uint64_t dropped_commands_ = 0;
};

}  // namespace moth::drivers::ft
