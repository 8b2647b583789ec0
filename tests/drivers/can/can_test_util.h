#pragma once
// Frames for the CAN tests, in-process and on vcan alike.
#include <cstdint>

#include "drivers/can/can_frame.h"

namespace moth::drivers::can::test {

// A classical data frame with `len` bytes counting up from `first_byte`.
inline CanFrame data_frame(std::uint32_t id, std::uint8_t len, std::uint8_t first_byte = 0) {
  CanFrame frame;
  frame.id = id;
  frame.len = len;
  for (std::uint8_t i = 0; i < len; ++i) frame.data[i] = static_cast<std::uint8_t>(first_byte + i);
  return frame;
}

}  // namespace moth::drivers::can::test
