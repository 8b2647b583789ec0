#pragma once
// Worst-case time a frame occupies the bus, for the bus-load budget (`moth busload`,
// `moth check-config`). Worst case means maximal bit stuffing: the transmitter inserts a
// complementary bit after five equal bits, so a stuffed field of L bits carries at most
// floor((L - 1) / 4) stuff bits (Davis, Burns, Bril and Lukkien, "Controller Area Network
// (CAN) schedulability analysis: refuted, revisited and revised", Real-Time Systems 35(3),
// 2007, eq. 1). For a classical frame with an 11-bit identifier and s data bytes that gives
// 55 + 10 s bits, with a 29-bit identifier 80 + 10 s bits (both counting the 3-bit interframe
// space).
#include <cstddef>
#include <cstdint>

namespace moth::drivers::can {

struct BitTiming {
  std::uint32_t nominal_bps = 1'000'000;  // arbitration (and classical) bit rate
  std::uint32_t data_bps = 0;             // CAN FD data-phase rate with BRS; 0: no BRS
};

// What one frame costs on the wire.
struct FrameCost {
  std::uint32_t nominal_bits = 0;  // bits sent at the nominal rate
  std::uint32_t data_bits = 0;     // bits sent at the data rate (FD with BRS only)
  double time_s = 0.0;             // nominal_bits / nominal_bps + data_bits / data_bps
};

// Classical CAN: s = 0..8 data bytes.
[[nodiscard]] std::uint32_t classical_worst_case_bits(std::size_t data_bytes, bool extended_id);

// A classical frame, or a CAN FD frame (data_bytes one of the FD lengths up to 64; with
// bit_rate_switch and timing.data_bps > 0 the data phase runs at the data rate). The FD count
// follows ISO 11898-1:2015: dynamic stuffing up to the end of the data field, the stuff-bit
// count and the fixed stuff bits of the CRC field (one per 4 bits), CRC-17 up to 16 data bytes
// and CRC-21 above. Throws std::invalid_argument for a length the format cannot carry.
[[nodiscard]] FrameCost worst_case_frame_cost(std::size_t data_bytes, bool extended_id, bool fd,
                                              bool bit_rate_switch, const BitTiming& timing);

}  // namespace moth::drivers::can
