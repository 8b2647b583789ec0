#pragma once
// CANopen (CiA 301) identifiers of the predefined connection set and little-endian helpers.
// An 11-bit COB-ID is a function code plus the node id 1..127.
#include <cstdint>

#include "drivers/can/can_frame.h"

namespace moth::drivers::canopen {

inline constexpr std::uint32_t kNmtCobId = 0x000;
inline constexpr std::uint32_t kSyncCobId = 0x080;
inline constexpr std::uint32_t kEmcyBase = 0x080;
inline constexpr std::uint32_t kTpdoBase[4] = {0x180, 0x280, 0x380, 0x480};
inline constexpr std::uint32_t kRpdoBase[4] = {0x200, 0x300, 0x400, 0x500};
inline constexpr std::uint32_t kSdoTxBase = 0x580;  // server -> client (answers)
inline constexpr std::uint32_t kSdoRxBase = 0x600;  // client -> server (requests)
inline constexpr std::uint32_t kHeartbeatBase = 0x700;

inline constexpr std::uint8_t kMaxNodeId = 127;

constexpr bool is_valid_node_id(unsigned node_id) { return node_id >= 1 && node_id <= kMaxNodeId; }

inline std::uint16_t get_u16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
inline std::uint32_t get_u32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
inline void put_u16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
inline void put_u32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

// A classical data frame with `len` zeroed data bytes.
inline can::CanFrame make_frame(std::uint32_t id, std::uint8_t len) {
  can::CanFrame frame;
  frame.id = id;
  frame.len = len;
  return frame;
}

}  // namespace moth::drivers::canopen
