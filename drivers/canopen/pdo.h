#pragma once
// PDO (CiA 301 §7.2.2): the mapping model (COB-ID, transmission type, mapped objects) and the
// codec between one frame and typed values. Mapped objects are packed little-endian from bit 0
// of byte 0 in mapping order, each bit_length bits, as CiA 301 lays them out. A mapping that
// does not fit 8 bytes is refused when it is made (configure time), never on the cycle path.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "drivers/can/can_frame.h"

namespace moth::drivers::canopen {

inline constexpr std::size_t kMaxPdoEntries = 8;
inline constexpr std::uint32_t kPdoCobIdInvalid = 0x80000000u;  // bit 31 of 0x14xx/0x18xx sub 1

struct PdoEntry {
  std::uint16_t index = 0;
  std::uint8_t subindex = 0;
  std::uint8_t bit_length = 0;  // 1..32 (the SDO path carries at most 32-bit objects)
  bool is_signed = false;       // the object's type (from the dictionary): sign-extends on decode

  // The 32-bit mapping word of 0x16xx/0x1Axx: index << 16 | subindex << 8 | bit length.
  [[nodiscard]] constexpr std::uint32_t mapping_word() const {
    return static_cast<std::uint32_t>(index) << 16 | static_cast<std::uint32_t>(subindex) << 8 |
           bit_length;
  }
};

struct PdoMapping {
  std::uint32_t cob_id = 0;            // 11-bit identifier
  std::uint8_t transmission_type = 1;  // 1..240: synchronous, every n-th SYNC; 254/255 async
  std::array<PdoEntry, kMaxPdoEntries> entries{};
  std::uint8_t entry_count = 0;

  [[nodiscard]] std::span<const PdoEntry> mapped() const { return {entries.data(), entry_count}; }
  [[nodiscard]] unsigned total_bits() const;
  [[nodiscard]] std::uint8_t byte_length() const {
    return static_cast<std::uint8_t>((total_bits() + 7) / 8);
  }
};

// Builds a mapping; throws std::invalid_argument naming `what` (e.g. "node 3 RPDO1") when the
// COB-ID is not 11 bits, an entry's length is not 1..32, there are more than 8 entries, or the
// entries exceed 64 bits ("... maps 72 bits; a classical frame carries 64").
PdoMapping make_pdo_mapping(const std::string& what, std::uint32_t cob_id,
                            std::uint8_t transmission_type, std::span<const PdoEntry> entries);
void validate(const PdoMapping& mapping, const std::string& what);

enum class [[nodiscard]] PdoStatus : std::uint8_t{
    kOk = 0,
    kWrongId,        // decode: the frame's COB-ID is not the mapping's
    kWrongLength,    // decode: the frame is shorter than the mapping (CiA 301: not processed)
    kCountMismatch,  // the number of values is not the number of mapped entries
    kOutOfRange,     // encode: a value does not fit its bit length
};

const char* to_string(PdoStatus status);

// Packs one value per mapped entry into `frame` (id, len = byte_length(), data). Values are
// raw integers: unsigned entries take 0..2^n-1, signed ones -2^(n-1)..2^(n-1)-1.
PdoStatus encode_pdo(const PdoMapping& mapping, std::span<const std::int64_t> values,
                     can::CanFrame& frame) noexcept;
// Unpacks `frame` into one value per mapped entry (sign-extended where is_signed). Extra bytes
// beyond the mapping are ignored, as CiA 301 allows.
PdoStatus decode_pdo(const PdoMapping& mapping, const can::CanFrame& frame,
                     std::span<std::int64_t> values) noexcept;

}  // namespace moth::drivers::canopen
