#include "drivers/canopen/pdo.h"

#include <stdexcept>

#include "drivers/can/can_frame.h"

namespace moth::drivers::canopen {

unsigned PdoMapping::total_bits() const {
  unsigned bits = 0;
  for (const PdoEntry& entry : mapped()) bits += entry.bit_length;
  return bits;
}

void validate(const PdoMapping& mapping, const std::string& what) {
  if ((mapping.cob_id & ~can::kStandardIdMask) != 0) {
    throw std::invalid_argument(what + ": COB-ID " + std::to_string(mapping.cob_id) +
                                " is not an 11-bit identifier");
  }
  if (mapping.entry_count > kMaxPdoEntries) {
    throw std::invalid_argument(what + ": " + std::to_string(mapping.entry_count) +
                                " mapped objects; at most 8");
  }
  for (std::size_t i = 0; i < mapping.entry_count; ++i) {
    const PdoEntry& entry = mapping.entries[i];
    if (entry.bit_length < 1 || entry.bit_length > 32) {
      throw std::invalid_argument(what + ": entry " + std::to_string(i + 1) + " has " +
                                  std::to_string(entry.bit_length) + " bits; expected 1..32");
    }
  }
  if (mapping.total_bits() > 64) {
    throw std::invalid_argument(what + " maps " + std::to_string(mapping.total_bits()) +
                                " bits; a classical frame carries 64");
  }
  if (mapping.transmission_type == 0 ||
      (mapping.transmission_type > 240 && mapping.transmission_type < 254)) {
    throw std::invalid_argument(what + ": transmission type " +
                                std::to_string(mapping.transmission_type) +
                                " not supported; expected 1..240 (synchronous) or 254/255");
  }
}

PdoMapping make_pdo_mapping(const std::string& what, std::uint32_t cob_id,
                            std::uint8_t transmission_type, std::span<const PdoEntry> entries) {
  if (entries.size() > kMaxPdoEntries) {
    throw std::invalid_argument(what + ": " + std::to_string(entries.size()) +
                                " mapped objects; at most 8");
  }
  PdoMapping mapping;
  mapping.cob_id = cob_id;
  mapping.transmission_type = transmission_type;
  for (std::size_t i = 0; i < entries.size(); ++i) mapping.entries[i] = entries[i];
  mapping.entry_count = static_cast<std::uint8_t>(entries.size());
  validate(mapping, what);
  return mapping;
}

const char* to_string(PdoStatus status) {
  switch (status) {
    case PdoStatus::kOk:
      return "ok";
    case PdoStatus::kWrongId:
      return "frame is not this PDO";
    case PdoStatus::kWrongLength:
      return "frame shorter than the PDO mapping";
    case PdoStatus::kCountMismatch:
      return "value count differs from the mapped objects";
    case PdoStatus::kOutOfRange:
      return "value does not fit its mapped bit length";
  }
  return "unknown";
}

PdoStatus encode_pdo(const PdoMapping& mapping, std::span<const std::int64_t> values,
                     can::CanFrame& frame) noexcept {
  if (values.size() != mapping.entry_count) return PdoStatus::kCountMismatch;
  std::uint64_t packed = 0;
  unsigned bit = 0;
  for (std::size_t i = 0; i < mapping.entry_count; ++i) {
    const PdoEntry& entry = mapping.entries[i];
    const std::int64_t value = values[i];
    const unsigned n = entry.bit_length;
    const std::int64_t lo = entry.is_signed ? -(std::int64_t{1} << (n - 1)) : 0;
    const std::int64_t hi =
        entry.is_signed ? (std::int64_t{1} << (n - 1)) - 1 : (std::int64_t{1} << n) - 1;
    if (value < lo || value > hi) return PdoStatus::kOutOfRange;
    const std::uint64_t mask = (std::uint64_t{1} << n) - 1;
    packed |= (static_cast<std::uint64_t>(value) & mask) << bit;
    bit += n;
  }
  frame = can::CanFrame{};
  frame.id = mapping.cob_id;
  frame.len = mapping.byte_length();
  for (std::size_t b = 0; b < frame.len; ++b) {
    frame.data[b] = static_cast<std::uint8_t>(packed >> (8 * b));
  }
  return PdoStatus::kOk;
}

PdoStatus decode_pdo(const PdoMapping& mapping, const can::CanFrame& frame,
                     std::span<std::int64_t> values) noexcept {
  if (frame.id != mapping.cob_id || frame.extended || frame.remote) return PdoStatus::kWrongId;
  if (values.size() != mapping.entry_count) return PdoStatus::kCountMismatch;
  if (frame.len < mapping.byte_length()) return PdoStatus::kWrongLength;
  std::uint64_t packed = 0;
  for (std::size_t b = 0; b < frame.len && b < 8; ++b) {
    packed |= static_cast<std::uint64_t>(frame.data[b]) << (8 * b);
  }
  unsigned bit = 0;
  for (std::size_t i = 0; i < mapping.entry_count; ++i) {
    const unsigned n = mapping.entries[i].bit_length;
    const std::uint64_t raw = (packed >> bit) & ((std::uint64_t{1} << n) - 1);
    std::int64_t value = static_cast<std::int64_t>(raw);
    if (mapping.entries[i].is_signed && (raw >> (n - 1)) != 0) {
      value = static_cast<std::int64_t>(raw | ~((std::uint64_t{1} << n) - 1));
    }
    values[i] = value;
    bit += n;
  }
  return PdoStatus::kOk;
}

}  // namespace moth::drivers::canopen
