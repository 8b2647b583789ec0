#pragma once
// The sample both wire tests serialise, and its XCDR1 little-endian bytes worked out by hand.
// XCDR1 (plain CDR) aligns each primitive to its own size (doubles to 8, not 4 as XCDR2 does),
// counted from the start of the body, i.e. after the 4-byte encapsulation header. @final types
// carry no member or delimiter headers, so the body is the fields back to back.

#include <array>
#include <cstdint>

#include "geometry_msgs/msg/WrenchStamped.h"

namespace moth::hil::dds::test {

inline geometry_msgs_msg_dds__WrenchStamped_ sample_wrench_stamped() {
  geometry_msgs_msg_dds__WrenchStamped_ s{};
  s.header.stamp.sec = 12;
  s.header.stamp.nanosec = 345;
  s.header.frame_id = const_cast<char*>("ft");  // only read by the serialiser
  s.wrench.force = {1.0, 2.0, 3.0};
  s.wrench.torque = {4.0, 5.0, 6.0};
  return s;
}

// Encapsulation header: representation id CDR_LE = 0x0001, big-endian on the wire (so 00 01),
// then two bytes of options, zero.
inline constexpr std::array<std::uint8_t, 4> kEncapsulationCdrLe = {0x00, 0x01, 0x00, 0x00};

// Body offsets are from the first byte after the encapsulation header.
inline constexpr std::array<std::uint8_t, 64> kWrenchStampedBody = {
    // 0: header.stamp.sec, int32 12
    0x0c, 0x00, 0x00, 0x00,
    // 4: header.stamp.nanosec, uint32 345 = 0x159
    0x59, 0x01, 0x00, 0x00,
    // 8: header.frame_id length, uint32 3 ("ft" and its terminating NUL)
    0x03, 0x00, 0x00, 0x00,
    // 12: 'f' 't' NUL
    0x66, 0x74, 0x00,
    // 15: one byte of padding, so the first double starts at 16 (a multiple of 8)
    0x00,
    // 16: wrench.force.x, double 1.0 = 0x3ff0000000000000
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xf0, 0x3f,
    // 24: wrench.force.y, double 2.0 = 0x4000000000000000
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x40,
    // 32: wrench.force.z, double 3.0 = 0x4008000000000000
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x08, 0x40,
    // 40: wrench.torque.x, double 4.0 = 0x4010000000000000
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x10, 0x40,
    // 48: wrench.torque.y, double 5.0 = 0x4014000000000000
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x14, 0x40,
    // 56: wrench.torque.z, double 6.0 = 0x4018000000000000
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x18, 0x40,
    // 64: end
};

}  // namespace moth::hil::dds::test
