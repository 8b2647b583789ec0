#include "drivers/canopen/object_dictionary.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "drivers/canopen/sdo_abort.h"

namespace moth::drivers::canopen {

namespace {
std::uint32_t key(std::uint16_t index, std::uint8_t subindex) {
  return static_cast<std::uint32_t>(index) << 8 | subindex;
}
std::uint32_t key(const OdEntry& entry) { return key(entry.index, entry.subindex); }

std::string object_name(std::uint16_t index, std::uint8_t subindex) {
  char text[16];
  std::snprintf(text, sizeof(text), "0x%04X:%02X", index, subindex);
  return text;
}
}  // namespace

std::int64_t OdEntry::as_int() const {
  if (!is_signed || size_bytes >= 8) return static_cast<std::int64_t>(value);
  const unsigned bits = 8u * size_bytes;
  const std::uint64_t raw = value & ((std::uint64_t{1} << bits) - 1);
  if ((raw >> (bits - 1)) != 0)
    return static_cast<std::int64_t>(raw | ~((std::uint64_t{1} << bits) - 1));
  return static_cast<std::int64_t>(raw);
}

OdEntry& ObjectDictionary::add(const OdEntry& entry) {
  if (entry.size_bytes < 1 || entry.size_bytes > 4) {
    throw std::invalid_argument("object dictionary: " + object_name(entry.index, entry.subindex) +
                                " has " + std::to_string(entry.size_bytes) +
                                " bytes; expected 1..4");
  }
  const auto it = std::lower_bound(entries_.begin(), entries_.end(), key(entry),
                                   [](const OdEntry& e, std::uint32_t k) { return key(e) < k; });
  if (it != entries_.end() && key(*it) == key(entry)) {
    throw std::invalid_argument("object dictionary: " + object_name(entry.index, entry.subindex) +
                                " added twice");
  }
  return *entries_.insert(it, entry);
}

OdEntry* ObjectDictionary::find(std::uint16_t index, std::uint8_t subindex) noexcept {
  const auto it = std::lower_bound(entries_.begin(), entries_.end(), key(index, subindex),
                                   [](const OdEntry& e, std::uint32_t k) { return key(e) < k; });
  return it != entries_.end() && key(*it) == key(index, subindex) ? &*it : nullptr;
}

const OdEntry* ObjectDictionary::find(std::uint16_t index, std::uint8_t subindex) const noexcept {
  return const_cast<ObjectDictionary*>(this)->find(index, subindex);
}

bool ObjectDictionary::has_index(std::uint16_t index) const noexcept {
  const auto it = std::lower_bound(entries_.begin(), entries_.end(), key(index, 0),
                                   [](const OdEntry& e, std::uint32_t k) { return key(e) < k; });
  return it != entries_.end() && it->index == index;
}

OdEntry& ObjectDictionary::at(std::uint16_t index, std::uint8_t subindex) {
  OdEntry* entry = find(index, subindex);
  if (entry == nullptr) {
    throw std::out_of_range("object dictionary has no " + object_name(index, subindex));
  }
  return *entry;
}

std::uint32_t ObjectDictionary::sdo_write(std::uint16_t index, std::uint8_t subindex,
                                          std::uint32_t value, std::uint8_t size_bytes) noexcept {
  OdEntry* entry = find(index, subindex);
  if (entry == nullptr) return has_index(index) ? sdo_abort::kNoSubindex : sdo_abort::kNoObject;
  if (!entry->writable()) return sdo_abort::kReadOnly;
  if (size_bytes != 0 && size_bytes != entry->size_bytes) {
    return size_bytes > entry->size_bytes ? sdo_abort::kLengthTooHigh : sdo_abort::kLengthTooLow;
  }
  if (entry->size_bytes < 4) value &= (std::uint32_t{1} << (8 * entry->size_bytes)) - 1;
  if (write_check_) {
    const std::uint32_t abort_code = write_check_(*entry, value);
    if (abort_code != 0) return abort_code;
  }
  entry->value = value;
  return 0;
}

std::uint32_t ObjectDictionary::sdo_read(std::uint16_t index, std::uint8_t subindex,
                                         std::uint32_t& value,
                                         std::uint8_t& size_bytes) const noexcept {
  const OdEntry* entry = find(index, subindex);
  if (entry == nullptr) return has_index(index) ? sdo_abort::kNoSubindex : sdo_abort::kNoObject;
  if (!entry->readable()) return sdo_abort::kWriteOnly;
  value = entry->value;
  size_bytes = entry->size_bytes;
  return 0;
}

}  // namespace moth::drivers::canopen
