#pragma once
// std_msgs/Header from the executive's cycle time: moth's stamps are executive time (seconds
// since the run's first cycle), rounded to the nanosecond.
#include <cmath>
#include <cstdint>

#include "std_msgs/msg/Header.h"

namespace moth::hil::dds {

inline void set_stamp(std_msgs_msg_dds__Header_& header, double time_s, char* frame_id) noexcept {
  const std::int64_t ns = std::llround(time_s * 1e9);
  header.stamp.sec = static_cast<std::int32_t>(ns / 1'000'000'000);
  header.stamp.nanosec = static_cast<std::uint32_t>(ns % 1'000'000'000);
  header.frame_id = frame_id;
}

// The inverse, for readers (exact for stamps written by set_stamp).
inline double stamp_seconds(const builtin_interfaces_msg_dds__Time_& t) noexcept {
  return static_cast<double>(t.sec) + 1e-9 * static_cast<double>(t.nanosec);
}

}  // namespace moth::hil::dds
