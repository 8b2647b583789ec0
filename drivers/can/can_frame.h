#pragma once
// One CAN frame as the drivers see it: classical CAN (11/29-bit identifier, remote request,
// error frames, 0..8 data bytes) and CAN FD (up to 64 data bytes, bit-rate switch, error state
// indicator). Trivially copyable and of fixed size, so that frames live in arrays sized at
// configure time and are copied on the cycle path without touching the heap.
#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace moth::drivers::can {

inline constexpr std::uint32_t kStandardIdMask = 0x7FFu;       // 11 bits
inline constexpr std::uint32_t kExtendedIdMask = 0x1FFFFFFFu;  // 29 bits
inline constexpr std::size_t kClassicMaxData = 8;
inline constexpr std::size_t kFdMaxData = 64;

// SocketCAN's identifier encoding (linux/can.h), used by filters: the top three bits of a
// 32-bit word flag extended format, remote request and error frame. The same values as the
// kernel's, so that a CanFilter is passed to CAN_RAW_FILTER unchanged.
inline constexpr std::uint32_t kEffFlag = 0x80000000u;
inline constexpr std::uint32_t kRtrFlag = 0x40000000u;
inline constexpr std::uint32_t kErrFlag = 0x20000000u;
inline constexpr std::uint32_t kInvFilter = 0x20000000u;  // in CanFilter::id: invert the match

struct CanFrame {
  // Receive time in ns since the Unix epoch (CLOCK_REALTIME). SocketCanTransport: the kernel's
  // SO_TIMESTAMPNS stamp, taken when the frame reached the socket. InProcessBus: the time the
  // caller last gave the bus (set_time_ns) when the frame was sent. 0 on frames to be sent.
  std::int64_t receive_time_ns = 0;
  // Identifier without flag bits (11 or 29 bits). For an error frame: the error class bits
  // (CAN_ERR_* of linux/can/error.h), with the details in data[] as SocketCAN lays them out.
  std::uint32_t id = 0;
  // Interface the frame came from (the kernel's ifindex; InProcessBus: the bus's index).
  std::int32_t interface_index = 0;
  std::uint8_t len = 0;          // data bytes: 0..8 classical; FD: 0..8, 12, 16, 20, 24, 32, 48, 64
  bool extended = false;         // 29-bit identifier
  bool remote = false;           // remote transmission request (classical only)
  bool error = false;            // error frame (received only from the controller or an injector)
  bool fd = false;               // CAN FD frame
  bool bit_rate_switch = false;  // FD: data phase at the higher bit rate (BRS)
  bool error_passive = false;    // FD: the transmitter was error passive (ESI)
  std::array<std::uint8_t, kFdMaxData> data{};
};

static_assert(std::is_trivially_copyable_v<CanFrame>);
static_assert(sizeof(CanFrame) == 88, "CanFrame's layout is part of the transport contract");

// True for a data length a CAN FD frame can carry (the DLC codes 9..15 map to 12..64 bytes).
constexpr bool is_fd_length(std::size_t len) {
  return len <= 8 || len == 12 || len == 16 || len == 20 || len == 24 || len == 32 || len == 48 ||
         len == 64;
}

// True when the frame can be put on a bus: identifier within its format, a length the format
// allows, remote requests only in classical CAN, BRS/ESI only in FD.
constexpr bool is_valid(const CanFrame& frame) {
  const std::uint32_t id_mask = frame.error      ? kExtendedIdMask
                                : frame.extended ? kExtendedIdMask
                                                 : kStandardIdMask;
  if ((frame.id & ~id_mask) != 0) return false;
  if (frame.fd) return !frame.remote && !frame.error && is_fd_length(frame.len);
  return frame.len <= kClassicMaxData && !frame.bit_rate_switch && !frame.error_passive;
}

// The identifier in SocketCAN's encoding (flags in the top bits), as filters compare it.
constexpr std::uint32_t socketcan_id(const CanFrame& frame) {
  return frame.id | (frame.extended ? kEffFlag : 0u) | (frame.remote ? kRtrFlag : 0u) |
         (frame.error ? kErrFlag : 0u);
}

// An acceptance filter with the semantics of SocketCAN's struct can_filter: a frame whose
// socketcan_id() satisfies (socketcan_id & mask) == (id & mask) matches; with kInvFilter set in
// id the sense is inverted. A receiver takes a frame when any one of its filters matches.
struct CanFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0;  // 0: every frame matches

  // Exactly one identifier in one format, data frames and remote requests alike.
  static constexpr CanFilter exact(std::uint32_t id, bool extended = false) {
    return extended ? CanFilter{id | kEffFlag, kExtendedIdMask | kEffFlag}
                    : CanFilter{id, kStandardIdMask | kEffFlag};
  }
  // The same filter with its sense inverted (every frame it would not match).
  [[nodiscard]] constexpr CanFilter inverted() const { return {id ^ kInvFilter, mask}; }

  [[nodiscard]] constexpr bool matches(const CanFrame& frame) const {
    const std::uint32_t frame_id = socketcan_id(frame);
    const std::uint32_t filter_id = id & ~kInvFilter;
    const bool hit = (frame_id & mask) == (filter_id & mask);
    return (id & kInvFilter) != 0 ? !hit : hit;
  }
};

}  // namespace moth::drivers::can
