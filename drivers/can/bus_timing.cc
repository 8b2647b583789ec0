#include "drivers/can/bus_timing.h"

#include <stdexcept>
#include <string>

#include "drivers/can/can_frame.h"

namespace moth::drivers::can {
namespace {

// Stuff bits a field of `bits` bits may carry at most.
constexpr std::uint32_t max_stuff_bits(std::uint32_t bits) {
  return bits == 0 ? 0 : (bits - 1) / 4;
}

// Classical frame fields: SOF, identifier (11, or 11 + SRR + IDE + 18), RTR, IDE/r1, r0, DLC,
// data, CRC (15) are stuffed; CRC delimiter, ACK slot and delimiter, EOF (7) and the interframe
// space (3) are not.
constexpr std::uint32_t kClassicalStuffedFixed11 = 1 + 11 + 1 + 1 + 1 + 4 + 15;           // 34
constexpr std::uint32_t kClassicalStuffedFixed29 = 1 + 11 + 1 + 1 + 18 + 1 + 2 + 4 + 15;  // 54
constexpr std::uint32_t kClassicalTrailer = 1 + 1 + 1 + 7 + 3;                            // 13

}  // namespace

std::uint32_t classical_worst_case_bits(std::size_t data_bytes, bool extended_id) {
  if (data_bytes > kClassicMaxData) {
    throw std::invalid_argument("a classical CAN frame carries at most 8 data bytes, not " +
                                std::to_string(data_bytes));
  }
  const std::uint32_t stuffed =
      (extended_id ? kClassicalStuffedFixed29 : kClassicalStuffedFixed11) +
      8 * static_cast<std::uint32_t>(data_bytes);
  return stuffed + max_stuff_bits(stuffed) + kClassicalTrailer;
}

FrameCost worst_case_frame_cost(std::size_t data_bytes, bool extended_id, bool fd,
                                bool bit_rate_switch, const BitTiming& timing) {
  if (timing.nominal_bps == 0) throw std::invalid_argument("bit rate 0");
  FrameCost cost;
  if (!fd) {
    cost.nominal_bits = classical_worst_case_bits(data_bytes, extended_id);
    cost.time_s = static_cast<double>(cost.nominal_bits) / timing.nominal_bps;
    return cost;
  }
  if (!is_fd_length(data_bytes)) {
    throw std::invalid_argument("a CAN FD frame cannot carry " + std::to_string(data_bytes) +
                                " data bytes (0..8, 12, 16, 20, 24, 32, 48 or 64)");
  }
  const bool switched = bit_rate_switch && timing.data_bps > 0;
  // Arbitration phase, up to and including BRS: SOF, identifier, RRS (+ SRR, IDE, 18 bits for
  // 29-bit ids), IDE, FDF, res, BRS.
  const std::uint32_t arbitration = extended_id ? 1 + 11 + 1 + 1 + 18 + 1 + 1 + 1 + 1  // 36
                                                : 1 + 11 + 1 + 1 + 1 + 1 + 1;          // 17
  // Data phase: ESI, DLC, data; then the stuff-bit count (3 + parity) and the CRC, which carry
  // fixed stuff bits (one before the count and one every 4 bits after it).
  const std::uint32_t head = 1 + 4 + 8 * static_cast<std::uint32_t>(data_bytes);
  const std::uint32_t dynamic_stuff = max_stuff_bits(arbitration + head);
  const std::uint32_t crc = data_bytes <= 16 ? 17 : 21;
  const std::uint32_t crc_field = 4 + crc;
  const std::uint32_t fixed_stuff = (crc_field + 3) / 4 + 1;
  // The stuff bits fall where the equal bits are; charge the arbitration field its own share at
  // the (slower) nominal rate and the rest to the data phase.
  const std::uint32_t arbitration_stuff = max_stuff_bits(arbitration);
  const std::uint32_t data_phase = head + (dynamic_stuff - arbitration_stuff) + crc_field +
                                   fixed_stuff + 1;  // + CRC delimiter up to its sample point
  // Back at the nominal rate: ACK slot, ACK delimiter, EOF, interframe space.
  const std::uint32_t trailer = 1 + 1 + 7 + 3;
  cost.nominal_bits = arbitration + arbitration_stuff + trailer;
  if (switched) {
    cost.data_bits = data_phase;
    cost.time_s = static_cast<double>(cost.nominal_bits) / timing.nominal_bps +
                  static_cast<double>(cost.data_bits) / timing.data_bps;
  } else {
    cost.nominal_bits += data_phase;
    cost.time_s = static_cast<double>(cost.nominal_bits) / timing.nominal_bps;
  }
  return cost;
}

}  // namespace moth::drivers::can
